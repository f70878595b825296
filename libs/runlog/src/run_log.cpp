// SPDX-License-Identifier: BSD-3-Clause
// run_log.cpp — the RunLog container itself: reserve and the shape check.
#include <nrtrack/runlog/run_log.hpp>

#include <string>

namespace nrtrack::runlog {

void RunLog::reserve(size_t rows) {
  t.reserve(rows);
  x.reserve(rows * static_cast<size_t>(nx()));
  u.reserve(rows * static_cast<size_t>(nu()));
  ref.reserve(rows * 4);
  solve_ns.reserve(rows);
  flags.reserve(rows);
}

namespace {
void expect_size(const char* block, size_t actual, size_t expected) {
  if (actual != expected)
    throw LogError(std::string("inconsistent run log: ") + block + " holds " + std::to_string(actual) +
                   " values, expected " + std::to_string(expected));
}
}  // namespace

void check_shape(const RunLog& log) {
  const size_t rows = log.rows();
  const size_t nx = log.state_names.size(), nu = log.input_names.size();
  expect_size("x", log.x.size(), rows * nx);
  expect_size("u", log.u.size(), rows * nu);
  expect_size("ref", log.ref.size(), rows * 4);
  expect_size("solve_ns", log.solve_ns.size(), rows);
  expect_size("flags", log.flags.size(), rows);
  expect_size("input_lo", log.input_lo.size(), nu);
  expect_size("input_hi", log.input_hi.size(), nu);
  for (int index : log.output_state)
    if (index < 0 || static_cast<size_t>(index) >= nx)
      throw LogError("inconsistent run log: output_state index " + std::to_string(index) +
                     " is outside the " + std::to_string(nx) + " states");
}

bool is_reserved_metadata_key(const std::string& key) {
  return key == "format" || key == "nx" || key == "nu" || key == "output_state" ||
         key == "input_lo" || key == "input_hi";
}

}  // namespace nrtrack::runlog
