// SPDX-License-Identifier: BSD-3-Clause
// pyulog_printout.cpp — pyulog's info/messages printouts (formatting rules of its info.py and
// messages.py, re-expressed in C++ for the comparison tests).
#include "pyulog_printout.hpp"

#include <algorithm>
#include <cstdio>
#include <vector>

namespace nrtrack::ulog::test {
namespace {

std::string hms(uint64_t us) {
  const uint64_t s = us / 1'000'000;
  char buf[64];
  std::snprintf(buf, sizeof buf, "%llu:%02llu:%02llu", static_cast<unsigned long long>(s / 3600),
                static_cast<unsigned long long>(s / 60 % 60),
                static_cast<unsigned long long>(s % 60));
  return buf;
}

std::string pad_right(std::string s, size_t width) {
  if (s.size() < width) s.append(width - s.size(), ' ');
  return s;
}

std::string pad_left(std::string s, size_t width) {
  if (s.size() < width) s.insert(0, width - s.size(), ' ');
  return s;
}

}  // namespace

std::string python_str_repr(std::string_view s) {
  const bool has_single = s.find('\'') != std::string_view::npos;
  const bool has_double = s.find('"') != std::string_view::npos;
  const char quote = (has_single && !has_double) ? '"' : '\'';
  std::string out(1, quote);
  for (unsigned char c : s) {
    if (c == quote || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\r') {
      out += "\\r";
    } else if (c == '\t') {
      out += "\\t";
    } else if (c < 0x20 || c == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", c);
      out += buf;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out + quote;
}

std::string pyulog_info_text(const LogContainer& log) {
  std::string out;
  out += "Logging start time: " + hms(log.start_timestamp()) +
         ", duration: " + hms(log.last_timestamp() - log.start_timestamp()) + "\n";
  const DropoutStats dropouts = log.dropout_stats();
  if (dropouts.count == 0) {
    out += "No Dropouts\n";
  } else {
    char buf[160];
    std::snprintf(buf, sizeof buf,
                  "Dropouts: count: %zu, total duration: %.1f s, max: %u ms, mean: %llu ms\n",
                  dropouts.count, static_cast<double>(dropouts.total_ms) / 1000.0, dropouts.max_ms,
                  static_cast<unsigned long long>(dropouts.total_ms / dropouts.count));
    out += buf;
  }
  out += "Info Messages:\n";
  for (const auto& [key, value] : log.info_strings()) out += " " + key + ": " + value + "\n";
  if (!log.multi_info().empty()) {
    out += "Info Multiple Messages:\n";
    for (const auto& [key, lists] : log.multi_info()) {
      out += " " + key + ": [";
      for (size_t i = 0; i < lists.size(); ++i) {
        out += i ? ", [" : "[";
        for (size_t j = 0; j < lists[i].size(); ++j) {
          if (j) out += ", ";
          out += python_str_repr(lists[i][j].to_string());
        }
        out += "]";
      }
      out += "]\n";
    }
  }
  out += "\n";
  out += pad_right("Name (multi id, message size in bytes)", 41) +
         " number of data points, total bytes\n";
  // pyulog sorts by name + str(multi_id).
  std::vector<TopicSummary> topics = log.topics();
  std::sort(topics.begin(), topics.end(), [](const TopicSummary& a, const TopicSummary& b) {
    return a.name + std::to_string(a.multi_id) < b.name + std::to_string(b.multi_id);
  });
  for (const TopicSummary& t : topics) {
    const std::string name_id =
        t.name + " (" + std::to_string(t.multi_id) + ", " + std::to_string(t.message_size) + ")";
    out.append(" ").append(pad_right(name_id, 40)).append(" ");
    out.append(pad_left(std::to_string(t.samples), 7)).append(" ");
    out.append(pad_left(std::to_string(t.samples * t.message_size), 10)).append("\n");
  }
  return out;
}

std::string pyulog_messages_text(const LogContainer& log) {
  std::string out;
  for (const LoggedMessage& m : log.logged_messages()) {
    if (m.tagged) continue;  // ulog_messages lists plain strings only
    out += hms(m.timestamp_us) + " " + std::string(m.level_name()) + ": " + m.text + "\n";
  }
  return out;
}

}  // namespace nrtrack::ulog::test
