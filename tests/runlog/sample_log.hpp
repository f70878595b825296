// SPDX-License-Identifier: BSD-3-Clause
// sample_log.hpp — a small RunLog with awkward values, shared by the runlog tests.
#pragma once

#include <nrtrack/runlog/run_log.hpp>

#include <cmath>
#include <filesystem>
#include <limits>
#include <string>
#include <unistd.h>

namespace nrtrack::runlog::testing {

inline RunLog sample_log(size_t rows = 5) {
  RunLog log;
  log.metadata = {{"vehicle", "blimp"},
                  {"controller", "nr"},
                  {"note", "line one\nline two: with colon \\ and backslash"},
                  {"key: with colon", "  leading spaces"},
                  {"empty", ""}};
  log.state_names = {"x", "y", "z", "yaw"};
  log.input_names = {"fx", "tauz"};
  log.output_state = {0, 1, 2, 3};
  log.input_lo = {-0.035, -std::numeric_limits<double>::infinity()};
  log.input_hi = {0.035, std::numeric_limits<double>::infinity()};
  for (size_t r = 0; r < rows; ++r) {
    const double k = static_cast<double>(r);
    log.t.push_back(0.025 * (k + 1));
    // Values whose shortest text is long, tiny, huge or negative zero: all must survive exactly.
    log.x.insert(log.x.end(), {0.1 * k + 1.0 / 3.0, -1e-310 * (k + 1), 1.7976931348623157e308 / (k + 1),
                               r == 0 ? -0.0 : std::nextafter(1.0, 2.0) * k});
    log.u.insert(log.u.end(), {0.035, -2.5e-5 * k});
    log.ref.insert(log.ref.end(), {0.8, 0.0, -1.3, 0.01 * k});
    log.solve_ns.push_back(r % 2 ? -1 : static_cast<int64_t>(68'000'000 + r));
    log.flags.push_back(kControllerTick | (r == 3 ? kSaturated : 0u));
  }
  return log;
}

// A fresh empty folder under the system temp folder, removed by the destructor.
struct TempDir {
  std::filesystem::path path;
  TempDir() {
    path = std::filesystem::temp_directory_path() /
           ("nrtrack-runlog-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter()++));
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  static int& counter() {
    static int n = 0;
    return n;
  }
  std::string file(const std::string& name) const { return (path / name).string(); }
};

}  // namespace nrtrack::runlog::testing
