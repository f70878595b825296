// SPDX-License-Identifier: BSD-3-Clause
// value.cpp — typed info/parameter values and their pyulog-style text.
#include "nrtrack/ulog/value.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <system_error>

namespace nrtrack::ulog {

Value::Value(std::string_view type_name, std::span<const uint8_t> bytes)
    : type_name_(type_name), bytes_(bytes.begin(), bytes.end()) {
  if (const auto spec = parse_type_spec(type_name)) {
    basic_ = spec->basic;
    count_ = spec->count;
    is_array_ = spec->is_array;
  }
}

std::string Value::as_string() const { return std::string(bytes_.begin(), bytes_.end()); }

namespace {

const uint8_t* element(const Value& v, size_t index) {
  if (!v.basic_type())
    throw std::out_of_range("value of type '" + v.type_name() + "' is not numeric");
  const size_t size = basic_type_size(*v.basic_type());
  if ((index + 1) * size > v.bytes().size())
    throw std::out_of_range("value of type '" + v.type_name() + "' has no element " +
                            std::to_string(index));
  return v.bytes().data() + index * size;
}

}  // namespace

double Value::as_double(size_t index) const {
  return decode_double(*basic_, element(*this, index));
}
int64_t Value::as_int64(size_t index) const { return decode_int64(*basic_, element(*this, index)); }
uint64_t Value::as_uint64(size_t index) const {
  return decode_uint64(*basic_, element(*this, index));
}

std::string python_float_repr(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  // Shortest round-trip digits in scientific form ("-1.2345e-05"): the same digits Python picks.
  char buf[64];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::scientific);
  if (ec != std::errc{}) return "nan";
  const std::string_view sci(buf, static_cast<size_t>(end - buf));
  const size_t e = sci.find('e');
  std::string_view mantissa = sci.substr(0, e);
  const int exponent = std::stoi(std::string(sci.substr(e + 1)));
  std::string out;
  if (!mantissa.empty() && mantissa.front() == '-') {
    out += '-';
    mantissa.remove_prefix(1);
  }
  std::string digits;
  for (char c : mantissa)
    if (c != '.') digits += c;

  if (exponent < -4 || exponent >= 16) {  // Python's repr switches to exponent form here
    out += digits[0];
    if (digits.size() > 1) out.append(".").append(digits, 1);
    char exp_text[16];
    std::snprintf(exp_text, sizeof exp_text, "e%c%02d", exponent < 0 ? '-' : '+',
                  std::abs(exponent));
    return out + exp_text;
  }
  if (exponent < 0)
    return out + "0." + std::string(static_cast<size_t>(-exponent - 1), '0') + digits;
  const size_t int_digits = static_cast<size_t>(exponent) + 1;
  if (digits.size() <= int_digits)
    return out + digits + std::string(int_digits - digits.size(), '0') + ".0";
  return out + digits.substr(0, int_digits) + "." + digits.substr(int_digits);
}

namespace {

std::string element_text(BasicType type, const uint8_t* p) {
  switch (type) {
    case BasicType::Float:
    case BasicType::Double:
      return python_float_repr(decode_double(type, p));
    case BasicType::Bool:
      return *p ? "True" : "False";
    case BasicType::Char:
      return std::string(1, static_cast<char>(*p));
    case BasicType::UInt64:
      return std::to_string(decode_uint64(type, p));
    default:
      return std::to_string(decode_int64(type, p));
  }
}

}  // namespace

std::string Value::to_string() const {
  if (is_string() || (basic_ == BasicType::Char && bytes_.size() != 1)) return as_string();
  if (!basic_) {
    static constexpr char kHex[] = "0123456789abcdef";
    std::string out;
    for (uint8_t b : bytes_) {
      out += kHex[b >> 4];
      out += kHex[b & 0xF];
    }
    return out;
  }
  const size_t size = basic_type_size(*basic_);
  const size_t n = bytes_.size() / size;
  if (!is_array_ && n == 1) return element_text(*basic_, bytes_.data());
  std::string out = "[";
  for (size_t i = 0; i < n; ++i) {
    if (i) out += ", ";
    out += element_text(*basic_, bytes_.data() + i * size);
  }
  return out + "]";
}

}  // namespace nrtrack::ulog
