// SPDX-License-Identifier: BSD-3-Clause
// metadata_text.cpp — escaping of metadata keys and values.
#include "metadata_text.hpp"

#include <stdexcept>

namespace nrtrack::runlog {

namespace {
std::string escape(std::string_view text, bool escape_colon) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case ':':
        if (escape_colon) out += "\\:";
        else out += ':';
        break;
      default: out += c;
    }
  }
  return out;
}

std::string unescape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '\\') {
      out += text[i];
      continue;
    }
    if (++i == text.size()) throw std::invalid_argument("metadata ends in a lone backslash");
    switch (text[i]) {
      case '\\': out += '\\'; break;
      case 'n': out += '\n'; break;
      case 'r': out += '\r'; break;
      case ':': out += ':'; break;
      default:
        throw std::invalid_argument(std::string("unknown escape sequence '\\") + text[i] +
                                    "' in metadata");
    }
  }
  return out;
}
}  // namespace

std::string escape_metadata_key(std::string_view key) { return escape(key, true); }
std::string escape_metadata_value(std::string_view value) { return escape(value, false); }

std::optional<MetadataEntry> parse_metadata_line(std::string_view line) {
  // The writer puts one space after '#'.
  if (!line.empty() && line.front() == ' ') line.remove_prefix(1);
  size_t colon = std::string_view::npos;
  for (size_t i = 0; i < line.size(); ++i) {
    if (line[i] == '\\') {
      ++i;
    } else if (line[i] == ':') {
      colon = i;
      break;
    }
  }
  if (colon == std::string_view::npos || colon == 0) return std::nullopt;
  std::string_view value = line.substr(colon + 1);
  // Exactly one separating space, so values keep any leading spaces of their own.
  if (!value.empty() && value.front() == ' ') value.remove_prefix(1);
  return MetadataEntry{unescape(line.substr(0, colon)), unescape(value)};
}

}  // namespace nrtrack::runlog
