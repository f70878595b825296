// SPDX-License-Identifier: BSD-3-Clause
// temp_files.hpp — scratch files for the replay tests, removed afterwards.
#pragma once

#include <nrtrack/flightlog/readers.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

namespace nrtrack::testing {

class TempDir {
 public:
  TempDir() {
    static int counter = 0;
    path_ = std::filesystem::temp_directory_path() /
            ("nrtrack-replay-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  std::string file(const std::string& name) const { return (path_ / name).string(); }
  std::string write(const std::string& name, const std::string& content) const {
    const std::string p = file(name);
    std::ofstream(p, std::ios::binary) << content;
    return p;
  }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

inline std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline std::string data_file(const std::string& relative) {
  return std::string(NRTRACK_TEST_DATA_DIR) + "/" + relative;
}

inline flightlog::ReadOptions forced_format(const std::string& format) {
  flightlog::ReadOptions o;
  o.format = format;
  return o;
}

inline flightlog::ReadOptions with_mapping(const std::string& mapping_path) {
  flightlog::ReadOptions o;
  o.mapping_path = mapping_path;
  return o;
}

}  // namespace nrtrack::testing
