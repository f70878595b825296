// SPDX-License-Identifier: BSD-3-Clause
// metadata_text.hpp — the `# key: value` lines at the top of an nrtrack log.
//
// Keys and values may hold any text: a backslash escapes '\\', line breaks ("\n", "\r") and, in
// keys only, the ':' that would otherwise end the key ("\:"). So one metadata entry is always
// exactly one line and reads back unchanged.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace nrtrack::runlog {

std::string escape_metadata_key(std::string_view key);
std::string escape_metadata_value(std::string_view value);

struct MetadataEntry {
  std::string key, value;
};

// `line` without its '#' prefix and line break. nullopt: a comment line (no unescaped ':').
// Throws std::invalid_argument on a bad escape sequence.
std::optional<MetadataEntry> parse_metadata_line(std::string_view line);

}  // namespace nrtrack::runlog
