// SPDX-License-Identifier: BSD-3-Clause
// nrtrack/ulog/basic_type.hpp — the C scalar types a ULog format may use, and type strings.
//
// A type string is what formats and info keys carry: "float", "uint8_t[16]", "char[40]", or the
// name of another format ("vehicle_status_s[2]" style nesting).
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

namespace nrtrack::ulog {

enum class BasicType : uint8_t {
  Int8,
  UInt8,
  Int16,
  UInt16,
  Int32,
  UInt32,
  Int64,
  UInt64,
  Float,
  Double,
  Bool,
  Char
};

std::optional<BasicType> basic_type_from_name(std::string_view name);
std::string_view basic_type_name(BasicType type);
uint32_t basic_type_size(BasicType type);
bool is_integer(BasicType type);

// Decoders for one little-endian value at `p` (at least basic_type_size(type) readable bytes).
// Integers convert exactly to double up to 2^53; bool and char give their raw byte value.
double decode_double(BasicType type, const uint8_t* p);
int64_t decode_int64(BasicType type, const uint8_t* p);    // floats truncate toward zero
uint64_t decode_uint64(BasicType type, const uint8_t* p);  // negative values wrap like a C cast

// A parsed type string. `base` views the input text.
struct TypeSpec {
  std::string_view base;           // "float", "char", "sensor_accel_s"
  std::optional<BasicType> basic;  // empty: base names another format
  uint32_t count = 1;              // N of "base[N]", 1 for a scalar
  bool is_array = false;           // written with [N] (even N == 1)
};

// Parses "base" or "base[N]" with 0 <= N <= 65535 (loggers write "char[0]" for an empty
// string); empty on malformed text.
std::optional<TypeSpec> parse_type_spec(std::string_view text);

}  // namespace nrtrack::ulog
