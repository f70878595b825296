// SPDX-License-Identifier: BSD-3-Clause
// nrtrack/flightlog/column_mapping.hpp — how the columns of an arbitrary CSV log map onto a
// RunLog: which column is time, each state, input and reference, with units and frame.
//
// The YAML layout (docs/replay.md has the full reference):
//
//   vehicle: quadrotor            # optional: blimp, quadrotor, ... (picks the model for --model-fit)
//   controller: pid               # optional, shown in reports
//   platform: hardware            # optional: hardware | sim
//   frame: enu                    # ned (default) or enu; enu positions/yaw are turned into NED
//   time: {column: t_us, unit: us}
//   states:                       # in order; a plain string means {column: <it>, name: <it>}
//     - {name: x, column: px, unit: m}
//     - {name: yaw, column: heading, unit: deg}
//   outputs: [x, y, z, yaw]       # state names of x, y, z, yaw (default: those names)
//   inputs:
//     - {name: thrust, column: T, unit: N, lo: 0, hi: 27}
//   reference: {x: px_sp, y: py_sp, z: pz_sp, yaw: {column: heading_sp, unit: deg}}
//                                 # an entry without unit/scale is in its state's unit
//   reference_lead_s: 0           # the logged reference is r(t + lead)
//   compute: {column: solve_ms, unit: ms}
//   period_s: 0.01
//   metadata_column: notes        # optional text column
#pragma once

#include <array>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace nrtrack::flightlog {

struct MappedColumn {
  std::string name;    // the RunLog name (states, inputs)
  std::string column;  // the CSV header name
  std::string unit;    // as written in the mapping ("" = SI / none)
  double scale = 1.0;  // multiplies the cell to give SI units (s, m, rad, N, ...)
  double lo = -std::numeric_limits<double>::infinity();  // input limits in SI units
  double hi = std::numeric_limits<double>::infinity();
};

struct ColumnMapping {
  std::string path;
  std::string vehicle, controller, platform;
  std::string frame = "ned";
  MappedColumn time;
  std::vector<MappedColumn> states;
  std::vector<MappedColumn> inputs;
  std::array<MappedColumn, 4> reference;  // x, y, z, yaw
  std::array<int, 4> outputs{};           // state indices of x, y, z, yaw
  std::optional<MappedColumn> compute;    // scale gives seconds
  double reference_lead_s = 0;
  double period_s = 0;
  std::string metadata_column;
};

// Throws runlog::LogError naming the mapping file and the YAML line.
ColumnMapping load_column_mapping(const std::string& path);
// The same on the file's text already in memory; `path` only names it in messages.
ColumnMapping parse_column_mapping(const std::string& path, const std::string& yaml_text);

// SI factor of a unit name ("m", "cm", "mm", "deg", "rad", "s", "ms", "us", "ns", "N", ...);
// nullopt for an unknown unit.
std::optional<double> unit_scale(const std::string& unit);

}  // namespace nrtrack::flightlog
