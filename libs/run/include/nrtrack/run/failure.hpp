// SPDX-License-Identifier: BSD-3-Clause
// failure.hpp — the exception every run library and command throws: a message and the exit code
// main() turns it into (the README's exit-code contract).
#pragma once

#include <stdexcept>
#include <string>

namespace nrtrack::cli {

// Exit codes: 1 = the run itself failed (divergence, solver failure), 2 = bad input (files,
// names, values), 3 = an output could not be written.
enum ExitCode : int { kRunFailed = 1, kBadInput = 2, kOutputFailed = 3 };

struct Failure : std::runtime_error {
  Failure(const std::string& message, int exit_code = kBadInput)
      : std::runtime_error(message), code(exit_code) {}
  int code;
};

}  // namespace nrtrack::cli
