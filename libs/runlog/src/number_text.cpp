// SPDX-License-Identifier: BSD-3-Clause
// number_text.cpp — std::to_chars / std::from_chars wrappers.
#include <nrtrack/runlog/number_text.hpp>

#include <charconv>
#include <system_error>

namespace nrtrack::runlog {

namespace {
template <typename T>
void append_chars(std::string& out, T v) {
  char buf[40];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

template <typename T>
bool parse_whole(std::string_view text, T& v) {
  if (text.empty()) return false;
  const char* first = text.data();
  const char* last = first + text.size();
  const auto r = std::from_chars(first, last, v);
  return r.ec == std::errc() && r.ptr == last;
}
}  // namespace

void append_number(std::string& out, double v) { append_chars(out, v); }
void append_number(std::string& out, int64_t v) { append_chars(out, v); }
void append_number(std::string& out, uint32_t v) { append_chars(out, v); }

bool parse_double(std::string_view text, double& v) {
  // from_chars rejects a leading '+', which other tools (and hand edits) sometimes write.
  if (!text.empty() && text.front() == '+') {
    text.remove_prefix(1);
    if (!text.empty() && (text.front() == '-' || text.front() == '+')) return false;
  }
  return parse_whole(text, v);
}

bool parse_int64(std::string_view text, int64_t& v) { return parse_whole(text, v); }
bool parse_uint32(std::string_view text, uint32_t& v) { return parse_whole(text, v); }

}  // namespace nrtrack::runlog
