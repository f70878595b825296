// SPDX-License-Identifier: BSD-3-Clause
// fuzz_files.hpp — the committed fuzz inputs (seeds/<target>/, regressions/<target>/) for the
// tests of this folder.
#pragma once

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace nrtrack::fuzz::testing {

inline std::filesystem::path fuzz_file(const std::string& kind, const std::string& target,
                                       const std::string& name) {
  return std::filesystem::path(NRTRACK_FUZZ_DIR) / kind / target / name;
}

inline std::string file_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

inline std::string regression(const std::string& target, const std::string& name) {
  return file_bytes(fuzz_file("regressions", target, name));
}

}  // namespace nrtrack::fuzz::testing
