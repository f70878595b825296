// SPDX-License-Identifier: BSD-3-Clause
// nrtrack/ulog/value.hpp — a typed value from an info, multi-info or parameter message.
//
// Those messages carry a type string and raw bytes ("int32_t" + 4 bytes, "char[12]" + text);
// Value keeps both and decodes on request.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "nrtrack/ulog/basic_type.hpp"

namespace nrtrack::ulog {

class Value {
 public:
  Value() = default;
  Value(std::string_view type_name, std::span<const uint8_t> bytes);

  const std::string& type_name() const { return type_name_; }  // as logged: "char[12]"
  std::optional<BasicType> basic_type() const { return basic_; }
  uint32_t array_size() const { return count_; }
  bool is_array() const { return is_array_; }
  std::span<const uint8_t> bytes() const { return bytes_; }

  bool is_string() const { return basic_ == BasicType::Char && is_array_; }
  bool is_number() const { return basic_.has_value() && !is_string(); }

  // The bytes as text (any type; meant for char[N]).
  std::string as_string() const;
  // Element `index` of a scalar or array of a basic type; std::out_of_range when there is none.
  double as_double(size_t index = 0) const;
  int64_t as_int64(size_t index = 0) const;
  uint64_t as_uint64(size_t index = 0) const;

  // Text as pyulog prints it: integers in decimal, floats in Python's shortest repr ("0.5",
  // "1e-05"), bool as True/False, char[N] as the text; other arrays as "[a, b, ...]", nested
  // types as hex bytes.
  std::string to_string() const;

  friend bool operator==(const Value&, const Value&) = default;

 private:
  std::string type_name_;
  std::optional<BasicType> basic_;
  uint32_t count_ = 1;
  bool is_array_ = false;
  std::vector<uint8_t> bytes_;
};

// Python's repr() of a double: shortest round-trip digits, exponent form outside [1e-4, 1e16).
std::string python_float_repr(double v);

}  // namespace nrtrack::ulog
