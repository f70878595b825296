// SPDX-License-Identifier: BSD-3-Clause
// test_log_writer.hpp — a minimal ULog writer for tests: builds a file image message by message.
//
// It writes exactly what it is told (including nonsense), so tests can make valid files for
// round trips and damaged ones for the error paths. Every message method returns the byte
// offset of the message it wrote.
#pragma once

#include <array>
#include <bit>
#include <cstdint>
#include <cstring>
#include <string_view>
#include <vector>

namespace nrtrack::ulog::test {

static_assert(std::endian::native == std::endian::little, "the test writer copies host bytes");

// Little-endian payload bytes, appended field by field.
class Payload {
 public:
  template <class T>
  Payload& add(T v) {
    uint8_t b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    for (uint8_t byte : b) bytes_.push_back(byte);  // (insert() trips a GCC 12 false warning)
    return *this;
  }
  Payload& text(std::string_view s) {
    bytes_.insert(bytes_.end(), s.begin(), s.end());
    return *this;
  }
  Payload& zeros(size_t n) {
    bytes_.insert(bytes_.end(), n, 0);
    return *this;
  }
  const std::vector<uint8_t>& bytes() const { return bytes_; }

 private:
  std::vector<uint8_t> bytes_;
};

class TestLogWriter {
 public:
  explicit TestLogWriter(uint64_t start_us = 1'000'000, uint8_t version = 1);

  size_t flag_bits(std::array<uint8_t, 8> compat = {}, std::array<uint8_t, 8> incompat = {},
                   std::array<uint64_t, 3> appended_offsets = {});
  size_t format(std::string_view text);
  size_t info(std::string_view type, std::string_view key, const std::vector<uint8_t>& value);
  size_t info_string(std::string_view key, std::string_view text);
  size_t multi_info(bool continued, std::string_view type, std::string_view key,
                    const std::vector<uint8_t>& value);
  size_t parameter_int32(std::string_view name, int32_t value);
  size_t parameter_float(std::string_view name, float value);
  size_t parameter_default(uint8_t default_types, std::string_view name, float value);
  size_t add_subscription(uint8_t multi_id, uint16_t msg_id, std::string_view name);
  size_t remove_subscription(uint16_t msg_id);
  size_t data(uint16_t msg_id, const std::vector<uint8_t>& sample);
  size_t logging(char level, uint64_t timestamp_us, std::string_view text);
  size_t tagged_logging(char level, uint16_t tag, uint64_t timestamp_us, std::string_view text);
  size_t sync();
  size_t dropout(uint16_t duration_ms);
  // Any message: header with the payload's size (or `size_override`) and type, then the payload.
  size_t message(uint8_t type, const std::vector<uint8_t>& payload, int size_override = -1);

  std::vector<uint8_t>& bytes() { return bytes_; }
  size_t size() const { return bytes_.size(); }

 private:
  size_t keyed(uint8_t type, const std::vector<uint8_t>& prefix, std::string_view type_and_key,
               const std::vector<uint8_t>& value);
  std::vector<uint8_t> bytes_;
};

}  // namespace nrtrack::ulog::test
