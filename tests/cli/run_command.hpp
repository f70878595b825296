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

// `args` is appended to the binary's path; stdout and stderr go to scratch files. Leading
// NAME=value words ("NRTRACK_ISA=baseline simulate ...") are the command's environment.
inline CommandResult nrtrack(const std::string& args) {
  static int counter = 0;
  const std::string base = std::string(NRTRACK_BINARY_DIR) + "/tests/cli_scratch_" +
                           std::to_string(::getpid()) + "_" + std::to_string(counter++);
  size_t env_end = 0;
  for (size_t word = 0;;) {
    const size_t space = args.find(' ', word), equals = args.find('=', word);
    const bool assignment = equals != std::string::npos && equals < space && equals > word &&
                            args.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_", word) == equals;
    if (!assignment || space == std::string::npos) break;
    env_end = word = space + 1;
  }
  const std::string cmd = args.substr(0, env_end) + std::string(NRTRACK_BINARY_DIR) + "/bin/nrtrack " +
                          args.substr(env_end) + " >" + base + ".out 2>" + base + ".err </dev/null";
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
