// SPDX-License-Identifier: BSD-3-Clause
// inputs.hpp — one function per fuzz target: it feeds one input to the code under test the way
// nrtrack does, lets out only the error type that code documents, and checks invariants cheap
// enough to run on every input.
//
// The libFuzzer executables (fuzzer_main.cpp) and the regression test (regression_test.cpp)
// call the same functions, so the test reproduces exactly what the fuzzer ran.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

namespace nrtrack::fuzz {

using Bytes = std::span<const uint8_t>;

// Thrown when an invariant fails: libFuzzer reports the uncaught exception as a crash, and the
// regression test as a failure carrying the message.
struct InvariantBroken : std::logic_error {
  using std::logic_error::logic_error;
};

void flightlog_input(Bytes input);   // a log of any CSV format (or a ULog), then its analysis
void mapped_csv_input(Bytes input);  // a column mapping, kSeparator, the CSV it maps
void ulog_input(Bytes input);        // a PX4 ULog: the container's queries, then the FlightLog
void config_input(Bytes input);      // a config file, kSeparator, one --set assignment a line
void trajectory_input(Bytes input);  // a trajectory file, tried as YAML and as CSV
void suite_shard_input(Bytes input); // `simulate --merge`: one or two suite part files (kSeparator)
void tune_shard_input(Bytes input);  // `tune merge`: one or two tune part files (kSeparator)

struct Target {
  const char* name;  // the folder of its seeds and regressions, and fuzz_<name> the executable
  void (*run)(Bytes);
};
std::span<const Target> targets();
const Target* find_target(std::string_view name);

// Two-part inputs are split at the first line that is exactly this one. It is a comment in
// YAML and in the CSVs' eyes only a stray line, so each part stays an ordinary file.
inline constexpr std::string_view kSeparator = "#--8<--";

// The input's text before and after the separator line (all of it and "" when there is none).
std::pair<std::string, std::string> split_input(Bytes input);

inline std::string_view as_text(Bytes input) {
  return {reinterpret_cast<const char*>(input.data()), input.size()};
}

}  // namespace nrtrack::fuzz
