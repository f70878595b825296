// SPDX-License-Identifier: BSD-3-Clause
// test_log_writer.cpp — message encodings of the ULog specification, for tests only.
#include "test_log_writer.hpp"

#include <string>

namespace nrtrack::ulog::test {

TestLogWriter::TestLogWriter(uint64_t start_us, uint8_t version) {
  const uint8_t magic[7] = {0x55, 0x4c, 0x6f, 0x67, 0x01, 0x12, 0x35};
  bytes_.assign(magic, magic + 7);
  bytes_.push_back(version);
  Payload ts;
  ts.add(start_us);
  bytes_.insert(bytes_.end(), ts.bytes().begin(), ts.bytes().end());
}

size_t TestLogWriter::message(uint8_t type, const std::vector<uint8_t>& payload,
                              int size_override) {
  const size_t offset = bytes_.size();
  const uint16_t size = size_override >= 0 ? static_cast<uint16_t>(size_override)
                                           : static_cast<uint16_t>(payload.size());
  Payload header;
  header.add(size).add(type);
  bytes_.insert(bytes_.end(), header.bytes().begin(), header.bytes().end());
  bytes_.insert(bytes_.end(), payload.begin(), payload.end());
  return offset;
}

size_t TestLogWriter::flag_bits(std::array<uint8_t, 8> compat, std::array<uint8_t, 8> incompat,
                                std::array<uint64_t, 3> appended_offsets) {
  Payload p;
  for (uint8_t b : compat) p.add(b);
  for (uint8_t b : incompat) p.add(b);
  for (uint64_t o : appended_offsets) p.add(o);
  return message('B', p.bytes());
}

size_t TestLogWriter::format(std::string_view text) {
  return message('F', Payload().text(text).bytes());
}

size_t TestLogWriter::keyed(uint8_t type, const std::vector<uint8_t>& prefix,
                            std::string_view type_and_key, const std::vector<uint8_t>& value) {
  std::vector<uint8_t> payload = prefix;
  payload.push_back(static_cast<uint8_t>(type_and_key.size()));
  payload.insert(payload.end(), type_and_key.begin(), type_and_key.end());
  payload.insert(payload.end(), value.begin(), value.end());
  return message(type, payload);
}

size_t TestLogWriter::info(std::string_view type, std::string_view key,
                           const std::vector<uint8_t>& value) {
  return keyed('I', {}, std::string(type) + " " + std::string(key), value);
}

size_t TestLogWriter::info_string(std::string_view key, std::string_view text) {
  return info("char[" + std::to_string(text.size()) + "]", key, Payload().text(text).bytes());
}

size_t TestLogWriter::multi_info(bool continued, std::string_view type, std::string_view key,
                                 const std::vector<uint8_t>& value) {
  return keyed('M', {static_cast<uint8_t>(continued)}, std::string(type) + " " + std::string(key),
               value);
}

size_t TestLogWriter::parameter_int32(std::string_view name, int32_t value) {
  return keyed('P', {}, "int32_t " + std::string(name), Payload().add(value).bytes());
}

size_t TestLogWriter::parameter_float(std::string_view name, float value) {
  return keyed('P', {}, "float " + std::string(name), Payload().add(value).bytes());
}

size_t TestLogWriter::parameter_default(uint8_t default_types, std::string_view name, float value) {
  return keyed('Q', {default_types}, "float " + std::string(name), Payload().add(value).bytes());
}

size_t TestLogWriter::add_subscription(uint8_t multi_id, uint16_t msg_id, std::string_view name) {
  return message('A', Payload().add(multi_id).add(msg_id).text(name).bytes());
}

size_t TestLogWriter::remove_subscription(uint16_t msg_id) {
  return message('R', Payload().add(msg_id).bytes());
}

size_t TestLogWriter::data(uint16_t msg_id, const std::vector<uint8_t>& sample) {
  std::vector<uint8_t> payload = Payload().add(msg_id).bytes();
  payload.insert(payload.end(), sample.begin(), sample.end());
  return message('D', payload);
}

size_t TestLogWriter::logging(char level, uint64_t timestamp_us, std::string_view text) {
  return message('L',
                 Payload().add(static_cast<uint8_t>(level)).add(timestamp_us).text(text).bytes());
}

size_t TestLogWriter::tagged_logging(char level, uint16_t tag, uint64_t timestamp_us,
                                     std::string_view text) {
  return message(
      'C',
      Payload().add(static_cast<uint8_t>(level)).add(tag).add(timestamp_us).text(text).bytes());
}

size_t TestLogWriter::sync() {
  const uint8_t magic[8] = {0x2F, 0x73, 0x13, 0x20, 0x25, 0x0C, 0xBB, 0x12};
  return message('S', std::vector<uint8_t>(magic, magic + 8));
}

size_t TestLogWriter::dropout(uint16_t duration_ms) {
  return message('O', Payload().add(duration_ms).bytes());
}

}  // namespace nrtrack::ulog::test
