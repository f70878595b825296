// SPDX-License-Identifier: BSD-3-Clause
// basic_type.cpp — the scalar types of the ULog specification and "type[N]" strings.
#include "nrtrack/ulog/basic_type.hpp"

#include <array>
#include <charconv>
#include <limits>

#include "little_endian.hpp"

namespace nrtrack::ulog {
namespace {

struct TypeRow {
  std::string_view name;
  BasicType type;
  uint32_t size;
};

constexpr std::array<TypeRow, 12> kTypes{{
    {"int8_t", BasicType::Int8, 1},
    {"uint8_t", BasicType::UInt8, 1},
    {"int16_t", BasicType::Int16, 2},
    {"uint16_t", BasicType::UInt16, 2},
    {"int32_t", BasicType::Int32, 4},
    {"uint32_t", BasicType::UInt32, 4},
    {"int64_t", BasicType::Int64, 8},
    {"uint64_t", BasicType::UInt64, 8},
    {"float", BasicType::Float, 4},
    {"double", BasicType::Double, 8},
    {"bool", BasicType::Bool, 1},
    {"char", BasicType::Char, 1},
}};

}  // namespace

std::optional<BasicType> basic_type_from_name(std::string_view name) {
  for (const auto& row : kTypes)
    if (row.name == name) return row.type;
  return std::nullopt;
}

std::string_view basic_type_name(BasicType type) { return kTypes[static_cast<size_t>(type)].name; }

uint32_t basic_type_size(BasicType type) { return kTypes[static_cast<size_t>(type)].size; }

bool is_integer(BasicType type) { return type != BasicType::Float && type != BasicType::Double; }

double decode_double(BasicType type, const uint8_t* p) {
  using detail::load_le;
  switch (type) {
    case BasicType::Int8:
      return load_le<int8_t>(p);
    case BasicType::UInt8:
      return load_le<uint8_t>(p);
    case BasicType::Int16:
      return load_le<int16_t>(p);
    case BasicType::UInt16:
      return load_le<uint16_t>(p);
    case BasicType::Int32:
      return load_le<int32_t>(p);
    case BasicType::UInt32:
      return load_le<uint32_t>(p);
    case BasicType::Int64:
      return static_cast<double>(load_le<int64_t>(p));
    case BasicType::UInt64:
      return static_cast<double>(load_le<uint64_t>(p));
    case BasicType::Float:
      return load_le<float>(p);
    case BasicType::Double:
      return load_le<double>(p);
    case BasicType::Bool:
      return load_le<uint8_t>(p);
    case BasicType::Char:
      return load_le<int8_t>(p);
  }
  return 0.0;
}

namespace {

// Float to integer without UB: NaN gives 0, out-of-range values saturate.
template <class I>
I float_to_integer(double v) {
  if (!(v == v)) return 0;
  constexpr double lo = static_cast<double>(std::numeric_limits<I>::min());
  constexpr double hi = static_cast<double>(std::numeric_limits<I>::max());
  if (v <= lo) return std::numeric_limits<I>::min();
  if (v >= hi) return std::numeric_limits<I>::max();
  return static_cast<I>(v);
}

}  // namespace

int64_t decode_int64(BasicType type, const uint8_t* p) {
  using detail::load_le;
  switch (type) {
    case BasicType::UInt64:
      return static_cast<int64_t>(load_le<uint64_t>(p));
    case BasicType::Int64:
      return load_le<int64_t>(p);
    case BasicType::Float:
    case BasicType::Double:
      return float_to_integer<int64_t>(decode_double(type, p));
    default:
      return static_cast<int64_t>(decode_double(type, p));  // exact for <= 32 bits
  }
}

uint64_t decode_uint64(BasicType type, const uint8_t* p) {
  using detail::load_le;
  switch (type) {
    case BasicType::UInt64:
      return load_le<uint64_t>(p);
    case BasicType::Float:
    case BasicType::Double:
      return float_to_integer<uint64_t>(decode_double(type, p));
    default:
      return static_cast<uint64_t>(decode_int64(type, p));
  }
}

std::optional<TypeSpec> parse_type_spec(std::string_view text) {
  TypeSpec spec;
  const size_t open = text.find('[');
  if (open == std::string_view::npos) {
    spec.base = text;
  } else {
    if (text.size() < open + 3 || text.back() != ']') return std::nullopt;
    const std::string_view digits = text.substr(open + 1, text.size() - open - 2);
    uint32_t n = 0;
    const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), n);
    if (ec != std::errc{} || end != digits.data() + digits.size() || n > 65535) return std::nullopt;
    spec.base = text.substr(0, open);
    spec.count = n;
    spec.is_array = true;
  }
  if (spec.base.empty()) return std::nullopt;
  spec.basic = basic_type_from_name(spec.base);
  return spec;
}

}  // namespace nrtrack::ulog
