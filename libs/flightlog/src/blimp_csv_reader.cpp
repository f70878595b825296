// SPDX-License-Identifier: BSD-3-Clause
// blimp_csv_reader.cpp — the paper's blimp logger (BlimpLogger.py; docs/replay.md#blimp-log-format).
//
// 39 columns: time, 12 states (simulator ordering), 12 derivatives, 4 inputs, 4 reference
// samples, 4 error columns (wrong in the original code, so never read), solve_time in ns of
// process CPU time, and a metadata column: row 0 the row count, row 1 dT, then the controller's
// own strings.
#include <nrtrack/flightlog/csv_table.hpp>
#include <nrtrack/flightlog/readers.hpp>
#include <nrtrack/runlog/number_text.hpp>

#include "solve_ns.hpp"

#include <cmath>

namespace nrtrack::flightlog {

namespace {

const std::vector<std::string> kStates = {"vx", "vy", "vz", "wx",  "wy",    "wz",
                                          "x",  "y",  "z",  "phi", "theta", "psi"};
const std::vector<std::string> kInputs = {"fx", "fy", "fz", "tauz"};
const std::vector<std::string> kReference = {"x_ref", "y_ref", "z_ref", "psi_ref"};

// The controller from its metadata strings: CBF/FBL writes "gamma_th = ..." lines, NMPC writes
// Q, R and the horizon N, NR writes only its alpha vector.
std::string controller_from_notes(const std::vector<std::string>& notes) {
  for (const std::string& n : notes)
    if (n.rfind("gamma_", 0) == 0) return "fbl";
  if (notes.size() == 3) {
    double horizon = 0;
    if (runlog::parse_double(notes[2], horizon) && notes[0].rfind("[[", 0) == 0) return "nmpc";
  }
  if (notes.size() == 1 && notes[0].rfind("[[", 0) == 0) return "nr";
  return "";
}

// Input limits (fx, fy, fz, tauz) each controller enforced: NR's I-CBF bounds, NMPC's hard
// bounds; FBL has none of its own, so it gets the limits the paper's plots draw (docs/original-code.md#blimp-actuator-limits).
void set_limits(runlog::RunLog& log, const std::string& controller) {
  const double fz = controller == "nr" ? 0.4 : 0.2;
  log.input_hi = {0.035, 0.035, fz, 0.001};
  log.input_lo = {-0.035, -0.035, -fz, -0.001};
}

}  // namespace

FlightLog read_blimp_csv(const std::string& path, std::string_view text) {
  std::vector<std::string> numeric = {"time"};
  for (const auto* block : {&kStates, &kInputs, &kReference})
    numeric.insert(numeric.end(), block->begin(), block->end());
  numeric.push_back("solve_time");
  const CsvTable table = read_csv_table(path, text, numeric, "metadata", "blimp-csv");

  FlightLog out;
  out.path = path;
  out.format = "blimp-csv";
  out.vehicle = "blimp";

  // Metadata column: row 0 = row count, row 1 = dT, later rows = controller strings.
  double logged_rows = -1;
  for (const TextCell& cell : table.text) {
    if (cell.row == 0) runlog::parse_double(cell.value, logged_rows);
    else if (cell.row == 1) runlog::parse_double(cell.value, out.period_s);
    else out.notes.push_back(cell.value);
  }
  out.controller = controller_from_notes(out.notes);
  // The paper's simulator runs at dT = 0.033 s, hardware at 0.025 (NR, FBL) or 0.04 s (NMPC).
  if (std::fabs(out.period_s - 0.033) < 1e-9) out.platform = "sim";
  else if (std::fabs(out.period_s - 0.025) < 1e-9 || std::fabs(out.period_s - 0.04) < 1e-9)
    out.platform = "hardware";
  // Compared and printed as a double: the cell may hold any number, and one beyond the integer
  // types (1e30) has no integer to cast to.
  if (logged_rows >= 0 && logged_rows != static_cast<double>(table.rows)) {
    std::string said;
    runlog::append_number(said, logged_rows);
    out.warnings.push_back("the log's metadata says " + said + " rows, the file holds " +
                           std::to_string(table.rows) + " (cut short or appended to?)");
  }

  runlog::RunLog& log = out.log;
  log.state_names = kStates;
  log.input_names = kInputs;
  log.output_state = {6, 7, 8, 11};
  set_limits(log, out.controller);
  const size_t rows = table.rows;
  log.reserve(rows);
  log.t = table.column("time");
  std::vector<const std::vector<double>*> states, inputs, refs;
  for (const auto& n : kStates) states.push_back(&table.column(n));
  for (const auto& n : kInputs) inputs.push_back(&table.column(n));
  for (const auto& n : kReference) refs.push_back(&table.column(n));
  const std::vector<double>& solve = table.column("solve_time");
  for (size_t r = 0; r < rows; ++r) {
    for (const auto* c : states) log.x.push_back((*c)[r]);
    for (const auto* c : inputs) log.u.push_back((*c)[r]);
    for (const auto* c : refs) log.ref.push_back((*c)[r]);
    log.solve_ns.push_back(solve_ns_from(solve[r], 1.0));
    log.flags.push_back(runlog::kControllerTick);
  }
  out.extra.push_back({"solve_time", "ns", solve});
  out.compute_column = "solve_time";
  out.compute_column_to_ms = 1e-6;

  log.metadata["vehicle"] = out.vehicle;
  if (!out.controller.empty()) log.metadata["controller"] = out.controller;
  if (!out.platform.empty()) log.metadata["platform"] = out.platform;
  if (out.period_s > 0) {
    std::string dt;
    runlog::append_number(dt, out.period_s);
    log.metadata["dt"] = dt;
  }
  log.metadata["source_format"] = out.format;
  return out;
}

}  // namespace nrtrack::flightlog
