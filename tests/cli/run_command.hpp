// SPDX-License-Identifier: BSD-3-Clause
// run_command.hpp — run the built nrtrack binary and capture exit code, stdout and stderr.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

struct CommandResult {
  int code = -1;
  std::string out, err;
};

inline std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// `args` is appended to the binary's path; stdout and stderr go to scratch files.
inline CommandResult nrtrack(const std::string& args) {
  static int counter = 0;
  const std::string base = std::string(NRTRACK_BINARY_DIR) + "/tests/cli_scratch_" +
                           std::to_string(::getpid()) + "_" + std::to_string(counter++);
  const std::string cmd = std::string(NRTRACK_BINARY_DIR) + "/bin/nrtrack " + args + " >" + base +
                          ".out 2>" + base + ".err </dev/null";
  const int status = std::system(cmd.c_str());
  CommandResult r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(base + ".out");
  r.err = slurp(base + ".err");
  std::remove((base + ".out").c_str());
  std::remove((base + ".err").c_str());
  return r;
}

inline std::string scratch_path(const std::string& name) {
  return std::string(NRTRACK_BINARY_DIR) + "/tests/" + name;
}

inline void write_text(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
}
