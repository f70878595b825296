// SPDX-License-Identifier: BSD-3-Clause
// csv_writer.cpp — write_csv: RunLog → nrtrack CSV (docs/log-format.md), atomically.
#include <nrtrack/runlog/number_text.hpp>
#include <nrtrack/runlog/run_log.hpp>

#include <nrtrack/runlog/atomic_file.hpp>
#include "metadata_text.hpp"
#include <nrtrack/runlog/csv_names.hpp>

#include <string>

namespace nrtrack::runlog {

namespace {
void check_column_name(const std::string& name, const std::string& path) {
  if (name.empty() || name.find_first_of(",\"\r\n") != std::string::npos)
    throw LogError::output("cannot write log '" + path + "': column name '" + name +
                           "' is empty or holds a comma, quote or line break");
}

template <typename T>
std::string joined(const std::vector<T>& values) {
  std::string out;
  for (size_t i = 0; i < values.size(); ++i) {
    if (i) out += ',';
    if constexpr (std::is_same_v<T, int>) out += std::to_string(values[i]);
    else append_number(out, values[i]);
  }
  return out;
}

void metadata_line(std::string& out, const std::string& key, const std::string& value) {
  out += "# ";
  out += escape_metadata_key(key);
  out += ": ";
  out += escape_metadata_value(value);
  out += '\n';
}
}  // namespace

void write_csv(const RunLog& log, const std::string& path) {
  try {
    check_shape(log);
  } catch (const LogError& e) {
    throw LogError::output("cannot write log '" + path + "': " + e.what());
  }
  for (const auto& name : log.state_names) check_column_name(name, path);
  for (const auto& name : log.input_names) check_column_name(name, path);
  for (const auto& [key, value] : log.metadata) {
    if (key.empty() || is_reserved_metadata_key(key))
      throw LogError::output("cannot write log '" + path + "': metadata key '" + key +
                             "' is empty or reserved by the log format");
  }

  std::string out;
  out.reserve(1 << 16);
  metadata_line(out, "format", kFormatTag);
  metadata_line(out, "nx", std::to_string(log.nx()));
  metadata_line(out, "nu", std::to_string(log.nu()));
  metadata_line(out, "output_state", joined(log.output_state));
  metadata_line(out, "input_lo", joined(log.input_lo));
  metadata_line(out, "input_hi", joined(log.input_hi));
  for (const auto& [key, value] : log.metadata) metadata_line(out, key, value);

  out += kTimeColumn;
  for (const auto& name : log.state_names) out += ',' + name;
  for (const auto& name : log.input_names) out += ',' + name;
  for (const char* name : kTrailingColumns) {
    out += ',';
    out += name;
  }
  out += '\n';

  AtomicFile file(path);
  const size_t nx = log.state_names.size(), nu = log.input_names.size();
  for (size_t r = 0; r < log.rows(); ++r) {
    append_number(out, log.t[r]);
    for (size_t i = 0; i < nx; ++i) {
      out += ',';
      append_number(out, log.x[r * nx + i]);
    }
    for (size_t i = 0; i < nu; ++i) {
      out += ',';
      append_number(out, log.u[r * nu + i]);
    }
    for (size_t i = 0; i < 4; ++i) {
      out += ',';
      append_number(out, log.ref[r * 4 + i]);
    }
    out += ',';
    append_number(out, log.solve_ns[r]);
    out += ',';
    append_number(out, log.flags[r]);
    out += '\n';
    // Bounded buffer: a long run never needs its whole text in memory.
    if (out.size() > (1u << 16)) {
      file.write(out);
      out.clear();
    }
  }
  file.write(out);
  file.commit();
}

}  // namespace nrtrack::runlog
