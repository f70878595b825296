// nrtrack/runlog/file_text.hpp — a whole text file in memory, read in one go.
//
// Log readers parse from one buffer with string_views: one allocation per file, none per cell.
#pragma once

#include <string>

namespace nrtrack::runlog {

// The file's bytes; throws LogError naming the path when it cannot be opened or read.
std::string read_file_text(const std::string& path);

}  // namespace nrtrack::runlog
