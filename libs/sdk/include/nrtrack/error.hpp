// SPDX-License-Identifier: BSD-3-Clause
// nrtrack/error.hpp — the one error type of nrtrack's libraries: what went wrong (its kind), which
// key, option or file it concerns, and the message. The command maps the kind to its exit code in
// one place (main.cpp); the Python module to an exception type.
#pragma once

#include <stdexcept>
#include <string>
#include <utility>

namespace nrtrack {

enum class ErrorKind {
  kBadInput,   // a file, name or value the user gave: exit 2, ValueError
  kRunFailed,  // the run itself failed (divergence, a solver, a process): exit 1, RuntimeError
  kOutput,     // an output could not be written: exit 3, OSError
};

// The README's exit-code contract.
constexpr int exit_code(ErrorKind kind) {
  return kind == ErrorKind::kBadInput ? 2 : kind == ErrorKind::kRunFailed ? 1 : 3;
}

struct Error : std::runtime_error {
  explicit Error(const std::string& message, ErrorKind error_kind = ErrorKind::kBadInput, std::string what_key = {})
      : std::runtime_error(message), kind(error_kind), key(std::move(what_key)) {}
  ErrorKind kind;
  std::string key;  // the key, option or file the message names, when one is known
};

}  // namespace nrtrack
