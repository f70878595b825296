// SPDX-License-Identifier: BSD-3-Clause
// nrtrack/ulog/format.hpp — message formats ('F' messages) and the byte layout they describe.
//
// A format is the text "name:type field;type[N] field;..." where a type is a C scalar or the
// name of another format (nesting). A subscription's samples are laid out by flattening its
// format: nested fields become "outer.inner", array elements "q[0]", as pyulog names them.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "nrtrack/ulog/basic_type.hpp"

namespace nrtrack::ulog {

struct Field {
  std::string type_name;           // base type without "[N]": "float" or a format name
  std::optional<BasicType> basic;  // empty: nested format named type_name
  uint32_t array_size = 1;         // N of "type[N]", 1 for a scalar
  bool is_array = false;
  std::string name;

  // Padding the logger inserts for alignment ("_padding0"); carries no data.
  bool is_padding() const { return name.starts_with("_padding"); }
};

struct MessageFormat {
  std::string name;
  std::vector<Field> fields;
};

// Parses the text of an 'F' message. On failure returns empty and, if `error` is set, says why.
std::optional<MessageFormat> parse_format(std::string_view text, std::string* error = nullptr);

using FormatMap = std::map<std::string, MessageFormat, std::less<>>;

// One scalar of a flattened format.
struct FlatField {
  std::string path;  // "timestamp", "q[0]", "accel.x", "esc[3].rpm"
  BasicType type;
  uint32_t offset;  // byte offset inside a sample
};

struct Layout {
  std::vector<FlatField> fields;  // in byte order, trailing "_padding*" fields removed
  uint32_t size = 0;              // bytes a sample keeps: trailing padding excluded
  uint32_t full_size = 0;         // bytes of the whole struct, trailing padding included
};

// Flattens format `name`, resolving nested types in `formats`. Fails (empty, with a reason in
// `error`) on a missing nested type, a cycle, or a struct larger than a message can carry.
std::optional<Layout> flatten_format(std::string_view name, const FormatMap& formats,
                                     std::string* error = nullptr);

}  // namespace nrtrack::ulog
