// SPDX-License-Identifier: BSD-3-Clause
// nrtrack/runlog/file_text.hpp — a whole text file in memory, read in one go.
//
// Log readers parse from one buffer with string_views: one allocation per file, none per cell.
#pragma once

#include <cstddef>
#include <string>

namespace nrtrack::runlog {

// How much each kind of input may hold: a reader stops there, so an endless input (/dev/zero, a
// pipe that never closes) or a file far beyond its kind's size is refused in bounded time and
// memory instead of parsed for minutes.
inline constexpr size_t kMaxSettingsBytes = size_t{1} << 20;  // configs, suites, platforms, mappings: a few kB
inline constexpr size_t kMaxDataBytes = size_t{4} << 30;      // logs, trajectories, shard results

// The file's text (a leading UTF-8 byte-order mark dropped); throws LogError naming the path
// when it cannot be opened or read, or holds more than `max_bytes`.
std::string read_file_text(const std::string& path, size_t max_bytes = kMaxDataBytes);

}  // namespace nrtrack::runlog
