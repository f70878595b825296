// SPDX-License-Identifier: BSD-3-Clause
// mapped_csv_reader.cpp — any CSV log through a YAML column mapping (column_mapping.hpp).
#include <nrtrack/flightlog/column_mapping.hpp>
#include <nrtrack/flightlog/csv_table.hpp>
#include <nrtrack/flightlog/readers.hpp>
#include <nrtrack/runlog/number_text.hpp>

#include "solve_ns.hpp"

#include <numbers>

namespace nrtrack::flightlog {

namespace {

// ENU (x east, y north, z up, yaw from east, counter-clockwise) to NED (x north, y east, z down,
// yaw from north, clockwise): swap x and y, negate z, yaw' = pi/2 - yaw.
void enu_to_ned(double& x, double& y, double& z, double& yaw) {
  std::swap(x, y);
  z = -z;
  yaw = std::numbers::pi / 2 - yaw;
}

}  // namespace

FlightLog read_mapped_csv(const std::string& path, std::string_view text,
                          const std::string& mapping_path) {
  return read_mapped_csv(path, text, load_column_mapping(mapping_path));
}

FlightLog read_mapped_csv(const std::string& path, std::string_view text, const ColumnMapping& m) {
  const std::string& mapping_path = m.path;
  std::vector<std::string> numeric = {m.time.column};
  for (const auto& c : m.states) numeric.push_back(c.column);
  for (const auto& c : m.inputs) numeric.push_back(c.column);
  for (const auto& c : m.reference) numeric.push_back(c.column);
  if (m.compute) numeric.push_back(m.compute->column);
  const CsvTable table = read_csv_table(path, text, numeric, m.metadata_column,
                                        "mapped-csv (mapping '" + mapping_path + "')");

  FlightLog out;
  out.path = path;
  out.format = "mapped-csv";
  out.vehicle = m.vehicle;
  out.controller = m.controller;
  out.platform = m.platform;
  out.reference_lead_s = m.reference_lead_s;
  out.period_s = m.period_s;
  for (const TextCell& cell : table.text) out.notes.push_back(cell.value);

  runlog::RunLog& log = out.log;
  for (const auto& c : m.states) log.state_names.push_back(c.name);
  for (const auto& c : m.inputs) {
    log.input_names.push_back(c.name);
    log.input_lo.push_back(c.lo);
    log.input_hi.push_back(c.hi);
  }
  log.output_state.assign(m.outputs.begin(), m.outputs.end());

  const size_t rows = table.rows, nx = m.states.size();
  log.reserve(rows);
  // Column lookups resolved once, not per row.
  struct Source {
    const std::vector<double>* values;
    double scale;
  };
  const auto sources = [&](const auto& columns) {
    std::vector<Source> out;
    for (const MappedColumn& c : columns) out.push_back({&table.column(c.column), c.scale});
    return out;
  };
  const std::vector<Source> states = sources(m.states), inputs = sources(m.inputs),
                            refs = sources(m.reference);
  const std::vector<double>& time = table.column(m.time.column);
  const std::vector<double>* compute = m.compute ? &table.column(m.compute->column) : nullptr;
  for (size_t r = 0; r < rows; ++r) {
    log.t.push_back(time[r] * m.time.scale);
    for (const Source& s : states) log.x.push_back((*s.values)[r] * s.scale);
    for (const Source& s : inputs) log.u.push_back((*s.values)[r] * s.scale);
    double ref[4];
    for (int i = 0; i < 4; ++i) ref[i] = (*refs[i].values)[r] * refs[i].scale;
    if (m.frame == "enu") {
      double* x = &log.x[r * nx];
      enu_to_ned(x[m.outputs[0]], x[m.outputs[1]], x[m.outputs[2]], x[m.outputs[3]]);
      enu_to_ned(ref[0], ref[1], ref[2], ref[3]);
    }
    log.ref.insert(log.ref.end(), ref, ref + 4);
    log.solve_ns.push_back(compute ? solve_ns_from((*compute)[r], m.compute->scale * 1e9) : -1);
    log.flags.push_back(compute ? runlog::kControllerTick : 0u);
  }
  if (m.compute) {
    out.extra.push_back({m.compute->column, m.compute->unit, table.column(m.compute->column)});
    out.compute_column = m.compute->column;
    out.compute_column_to_ms = m.compute->scale * 1e3;
  }
  if (!m.vehicle.empty()) log.metadata["vehicle"] = m.vehicle;
  if (!m.controller.empty()) log.metadata["controller"] = m.controller;
  if (!m.platform.empty()) log.metadata["platform"] = m.platform;
  log.metadata["frame"] = m.frame == "enu" ? "enu (converted to ned)" : "ned";
  log.metadata["column_mapping"] = mapping_path;
  log.metadata["source_format"] = out.format;
  return out;
}

}  // namespace nrtrack::flightlog
