// SPDX-License-Identifier: BSD-3-Clause
// targets.cpp — the fuzz targets by name, and the two-part input split they share.
#include "inputs.hpp"

#include <algorithm>
#include <array>

namespace nrtrack::fuzz {

std::span<const Target> targets() {
  static constexpr std::array<Target, 7> kTargets = {{
      {"flightlog", flightlog_input},
      {"mapped_csv", mapped_csv_input},
      {"ulog", ulog_input},
      {"config", config_input},
      {"trajectory", trajectory_input},
      {"suite_shard", suite_shard_input},
      {"tune_shard", tune_shard_input},
  }};
  return kTargets;
}

const Target* find_target(std::string_view name) {
  for (const Target& t : targets())
    if (name == t.name) return &t;
  return nullptr;
}

std::pair<std::string, std::string> split_input(Bytes input) {
  const std::string_view text = as_text(input);
  for (size_t start = 0; start <= text.size();) {
    const size_t end = std::min(text.find('\n', start), text.size());
    if (text.substr(start, end - start) == kSeparator)
      return {std::string(text.substr(0, start)),
              std::string(text.substr(std::min(end + 1, text.size())))};
    start = end + 1;
  }
  return {std::string(text), std::string()};
}

}  // namespace nrtrack::fuzz
