// SPDX-License-Identifier: BSD-3-Clause
// failure.hpp — the commands' and libs/run's name for nrtrack::Error (nrtrack/error.hpp): every
// `throw Failure(message[, kind])` is that one type, whose kind main() maps to the exit code.
#pragma once

#include <nrtrack/error.hpp>

namespace nrtrack::cli {

using Failure = nrtrack::Error;
inline constexpr ErrorKind kBadInput = ErrorKind::kBadInput;
inline constexpr ErrorKind kRunFailed = ErrorKind::kRunFailed;
inline constexpr ErrorKind kOutputFailed = ErrorKind::kOutput;

}  // namespace nrtrack::cli
