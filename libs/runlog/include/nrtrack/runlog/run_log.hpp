// SPDX-License-Identifier: BSD-3-Clause
// nrtrack/runlog/run_log.hpp — one run (simulated or replayed) as columns in memory, and
// nrtrack's own CSV log format (docs/log-format.md).
#pragma once

#include <nrtrack/error.hpp>

#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace nrtrack::runlog {

// Flags column bits.
enum RowFlag : uint32_t {
  kControllerTick = 1u << 0,  // the controller produced a new command at this row
  kDeadlineMiss = 1u << 1,    // the controller overran its period; the last command was reused
  kSaturated = 1u << 2,       // some input at or beyond its limit
  kControllerEvent = 1u << 3, // the controller counted an event (damped pinv, budget hit, ...)
};

struct RunLog {
  std::map<std::string, std::string> metadata;  // vehicle, controller, trajectory, seed, ...
  std::vector<std::string> state_names;         // nx
  std::vector<std::string> input_names;         // nu
  std::vector<int> output_state;                // 4: state index of x, y, z, yaw
  std::vector<double> input_lo, input_hi;       // nu each (+-inf when unlimited)

  // Rows, stored row-major per block: x[r * nx + i].
  std::vector<double> t;          // s
  std::vector<double> x;          // rows * nx
  std::vector<double> u;          // rows * nu
  std::vector<double> ref;        // rows * 4: x_ref, y_ref, z_ref, yaw_ref
  std::vector<int64_t> solve_ns;  // controller compute time, -1 where it did not run
  std::vector<uint32_t> flags;    // RowFlag bits

  int nx() const { return static_cast<int>(state_names.size()); }
  int nu() const { return static_cast<int>(input_names.size()); }
  size_t rows() const { return t.size(); }
  void reserve(size_t rows);
};

// A log or file that cannot be read (bad input) or written (ErrorKind::kOutput).
struct LogError : Error {
  using Error::Error;
  // Whatever stops a file being written is an output failure (exit 3), whatever the cause.
  static LogError output(const std::string& message) { return LogError(message, ErrorKind::kOutput); }
};

// Throws LogError when the blocks disagree in size (x not rows*nx, ref not rows*4, limits not nu,
// an output_state index outside the state vector, ...).
void check_shape(const RunLog& log);

// The metadata keys the CSV format uses itself; RunLog::metadata may not use them.
bool is_reserved_metadata_key(const std::string& key);

// Writes to `path` through a temporary file in the same folder and a rename, so a failure never
// leaves a half-written log. Throws LogError naming the path.
void write_csv(const RunLog& log, const std::string& path);
// Reads a file written by write_csv; errors name the file and the row.
RunLog read_csv(const std::string& path);
// The same on a file's text already in memory; `path` is only used in error messages.
RunLog parse_csv(const std::string& path, std::string_view text);

}  // namespace nrtrack::runlog
