// SPDX-License-Identifier: BSD-3-Clause
// cli_suite_output.cpp — the paper's tables and the report of a suite result (suite_output.hpp).
#include "suite_output.hpp"

#include <nrtrack/run/metrics_json.hpp>
#include "subcommand.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>

namespace nrtrack::cli {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string upper(std::string s) {
  for (auto& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

std::string speed_text(double s) { return fmt("%gx", s); }

// One table row: a trajectory at a speed.
struct RowKey {
  std::string trajectory;
  double speed;
  bool operator==(const RowKey&) const = default;
};

std::vector<RowKey> row_keys(const Json& result) {
  std::vector<RowKey> rows;
  auto add = [&](const Json& e) {
    RowKey k{e["trajectory"].get<std::string>(), e["speed"].get<double>()};
    if (std::find(rows.begin(), rows.end(), k) == rows.end()) rows.push_back(k);
  };
  for (const auto& r : result["runs"]) add(r);
  for (const auto& f : result["flights"]) add(f);
  return rows;
}

bool show_speed(const std::vector<RowKey>& rows) {
  for (const auto& r : rows)
    if (r.speed != 1.0) return true;
  return false;
}

std::string row_label(const RowKey& k, bool with_speed) {
  return with_speed ? k.trajectory + " " + speed_text(k.speed) : k.trajectory;
}

const Json* find_entry(const Json& list, const RowKey& k, const std::string& controller) {
  for (const auto& e : list)
    if (e["trajectory"] == k.trajectory && e["speed"].get<double>() == k.speed &&
        e["controller"] == controller)
      return &e;
  return nullptr;
}

double number_or_nan(const Json& obj, const std::string& key) {
  if (!obj.is_object() || !obj.contains(key) || !obj[key].is_number()) return kNaN;
  return obj[key].get<double>();
}

// The figure of a run (NaN with `why` when there is none).
double run_value(const Json& run, const std::string& key, std::string& why) {
  if (run["diverged"].get<bool>()) {
    why = "diverged";
    return kNaN;
  }
  const Json& m = run["metrics"];
  const double v = number_or_nan(m, key);
  if (std::isnan(v))
    why = "n/a (" + (m.contains("reason") ? m["reason"].get<std::string>()
                     : m.contains("clipped_reason") ? m["clipped_reason"].get<std::string>()
                                                    : "no " + key) + ")";
  return v;
}

double flight_value(const Json& flight, const std::string& key, std::string& why) {
  const Json& paper = flight["replay"]["paper"];
  const double v = number_or_nan(paper, key);
  if (std::isnan(v))
    why = paper.contains("reason") ? "n/a (" + paper["reason"].get<std::string>() + ")" : "n/a";
  return v;
}

// A table with a trajectory column and one column per controller.
plot::ReportTable controller_table(const std::string& caption, const std::vector<std::string>& controllers) {
  plot::ReportTable t;
  t.caption = caption;
  t.columns.push_back("trajectory");
  for (const auto& c : controllers) t.columns.push_back(upper(c));
  return t;
}

// Index of the smallest finite value, or values.size() when there is none.
size_t smallest(const std::vector<double>& values) {
  size_t arg = values.size();
  for (size_t i = 0; i < values.size(); ++i)
    if (!std::isnan(values[i]) && (arg == values.size() || values[i] < values[arg])) arg = i;
  return arg;
}

// Appends the row, its best cell marked, and counts whether the first controller won it.
void add_row(plot::ReportTable& t, std::vector<std::string> cells, const std::vector<double>& values,
             size_t& first_wins, size_t& rows) {
  std::vector<bool> best(cells.size(), false);
  const size_t arg = smallest(values);
  if (arg < values.size()) {
    best[arg + 1] = true;
    ++rows;
    if (arg == 0) ++first_wins;
  }
  t.cells.push_back(std::move(cells));
  t.best.push_back(std::move(best));
}

void count_note(plot::ReportTable& t, const std::vector<std::string>& controllers, const char* verb,
                size_t first_wins, size_t rows, const char* what = "trajectories") {
  if (rows && !controllers.empty())
    t.footnotes.push_back(upper(controllers[0]) + " " + verb + " on " + std::to_string(first_wins) +
                          " of " + std::to_string(rows) + " " + what + ".");
}

bool any_value(const std::vector<double>& values) {
  return smallest(values) < values.size();
}

// Rows x controllers of one figure; marks the smallest of each row.
plot::ReportTable figure_table(const Json& result, const std::string& caption, bool flights,
                               const std::string& key, const std::vector<RowKey>& rows,
                               std::vector<std::vector<double>>* values_out) {
  const auto controllers = result["controllers"].get<std::vector<std::string>>();
  plot::ReportTable t = controller_table(caption, controllers);
  const bool with_speed = show_speed(rows);
  const Json& list = result[flights ? "flights" : "runs"];
  size_t first_best = 0, rows_with_values = 0;
  for (const auto& k : rows) {
    std::vector<std::string> cells{row_label(k, with_speed)};
    std::vector<double> values;
    for (const auto& c : controllers) {
      const Json* e = find_entry(list, k, c);
      std::string why = "-";
      const double v = e ? (flights ? flight_value(*e, key, why) : run_value(*e, key, why)) : kNaN;
      values.push_back(v);
      cells.push_back(std::isnan(v) ? why : figure_text(v));
    }
    if (!any_value(values)) continue;  // nothing of this kind for the row (e.g. no flight log)
    add_row(t, std::move(cells), values, first_best, rows_with_values);
    if (values_out) values_out->push_back(values);
  }
  count_note(t, controllers, "lowest", first_best, rows_with_values);
  return t;
}

// The twin of `controller` in a flight's conditions (null when the flight has none).
const Json* twin_of(const Json& flight, const std::string& controller) {
  if (!flight.contains("twins")) return nullptr;
  for (const auto& t : flight["twins"])
    if (t["controller"] == controller) return &t;
  return nullptr;
}

// A twin's figure (`block`: "paper" or "ratio"), NaN with `why` when it has none.
double twin_value(const Json* twin, const char* block, const std::string& key, std::string& why) {
  if (!twin) return kNaN;
  const double v = number_or_nan((*twin)[block], key);
  if (std::isnan(v)) why = twin->contains("reason") ? "n/a (" + (*twin)["reason"].get<std::string>() + ")" : "n/a";
  return v;
}

bool any_twins(const Json& result) {
  for (const auto& f : result["flights"])
    if (f.contains("twins")) return true;
  return false;
}

// The twins of a figure (docs/suites.md#twins): each flight's own twin, its ratio to the flight,
// and every controller flown in each flight's conditions.
void twin_tables(const Json& result, const std::string& label, const std::string& key, const std::vector<RowKey>& rows,
                 std::vector<plot::ReportTable>& out) {
  const auto controllers = result["controllers"].get<std::vector<std::string>>();
  const bool with_speed = show_speed(rows);
  plot::ReportTable own = controller_table("Twins (each flight flown again in its own conditions): " + label, controllers);
  plot::ReportTable ratio = controller_table("Twin / flight: " + label, controllers);
  plot::ReportTable cf = controller_table(
      "Counterfactual twins: " + label + ", every controller in each flight's conditions", controllers);
  size_t own_first = 0, own_rows = 0, cf_first = 0, cf_rows = 0;
  for (const auto& k : rows) {
    std::vector<std::string> cells{row_label(k, with_speed)}, ratio_cells = cells;
    std::vector<double> values;
    for (const auto& c : controllers) {
      const Json* f = find_entry(result["flights"], k, c);
      std::string why = "-", ratio_why = "-";
      const double v = f ? twin_value(twin_of(*f, c), "paper", key, why) : kNaN;
      const double q = f ? twin_value(twin_of(*f, c), "ratio", key, ratio_why) : kNaN;
      values.push_back(v);
      cells.push_back(std::isnan(v) ? why : figure_text(v));
      ratio_cells.push_back(std::isnan(q) ? ratio_why : fmt("%.2f", q));
    }
    if (!any_value(values)) continue;
    add_row(own, std::move(cells), values, own_first, own_rows);
    ratio.cells.push_back(std::move(ratio_cells));
    ratio.best.emplace_back(controllers.size() + 1, false);
    for (const auto& flown : controllers) {  // one row per flight: its conditions
      const Json* f = find_entry(result["flights"], k, flown);
      if (!f || !f->contains("twins")) continue;
      std::vector<std::string> row{row_label(k, with_speed) + ", " + upper(flown) + "'s flight"};
      std::vector<double> cv;
      for (const auto& c : controllers) {
        std::string why = "-";
        cv.push_back(twin_value(twin_of(*f, c), "paper", key, why));
        row.push_back(std::isnan(cv.back()) ? why : figure_text(cv.back()));
      }
      if (any_value(cv)) add_row(cf, std::move(row), cv, cf_first, cf_rows);
    }
  }
  if (own.cells.empty()) return;
  count_note(own, controllers, "lowest", own_first, own_rows);
  ratio.footnotes.push_back("The twin's figure over the flight's, by the flight's own rule (docs/replay.md#flight-twin---twin).");
  count_note(cf, controllers, "lowest", cf_first, cf_rows, "flights' conditions");
  out.push_back(std::move(own));
  out.push_back(std::move(ratio));
  if (!cf.cells.empty()) out.push_back(std::move(cf));
}

// Compute mean +- std per step in ms with deadline misses, and each controller's ratio to the
// first controller's mean.
plot::ReportTable compute_table(const Json& result, bool flights, const std::vector<RowKey>& rows,
                                std::vector<std::vector<double>>* values_out) {
  const auto controllers = result["controllers"].get<std::vector<std::string>>();
  plot::ReportTable t = controller_table(
      flights ? "Flights: compute per step [ms], the logs' own timing (mean ± std)"
              : "Simulation: compute per step [ms], mean ± std (deadline misses), ×" +
                    upper(controllers.empty() ? "" : controllers[0]),
      controllers);
  const bool with_speed = show_speed(rows);
  const Json& list = result[flights ? "flights" : "runs"];
  size_t first_fastest = 0, rows_with_values = 0;
  for (const auto& k : rows) {
    std::vector<std::string> cells{row_label(k, with_speed)};
    std::vector<double> means;
    for (const auto& c : controllers) {
      const Json* e = find_entry(list, k, c);
      double mean = kNaN, sd = kNaN;
      std::string misses;
      if (e && flights) {
        mean = number_or_nan((*e)["replay"]["paper"], "compute_mean_ms");
        sd = number_or_nan((*e)["replay"]["paper"], "compute_std_ms");
      } else if (e) {
        const Json& cj = (*e)["compute"];
        mean = 1e-3 * number_or_nan(cj, "mean_us");
        sd = 1e-3 * number_or_nan(cj, "std_us");
        misses = " (" + std::to_string(cj["deadline_misses"].get<size_t>()) + ")";
      }
      means.push_back(mean);
      if (std::isnan(mean)) {
        cells.push_back(e ? "n/a" : "-");
        continue;
      }
      std::string cell = fmt(mean < 10 ? "%.3f" : "%.2f", mean) + " ± " +
                         (std::isnan(sd) ? std::string("n/a") : fmt(sd < 10 ? "%.3f" : "%.2f", sd)) + misses;
      if (means.size() > 1 && !std::isnan(means[0]) && means[0] > 0) cell += " " + fmt("×%.3g", mean / means[0]);
      cells.push_back(cell);
    }
    if (!any_value(means)) continue;
    add_row(t, std::move(cells), means, first_fastest, rows_with_values);
    if (values_out) values_out->push_back(means);
  }
  count_note(t, controllers, "fastest", first_fastest, rows_with_values);
  if (!flights && !result["runs"].empty()) {
    const Json& c0 = result["runs"][0]["compute"];
    t.footnotes.push_back(std::string("Compute ") +
                          (c0["source"] == "emulated"
                               ? "emulated by the platform (" +
                                     (result["platform"].is_string() ? result["platform"].get<std::string>()
                                                                     : std::string("--latency")) + ")"
                               : "measured on this machine") +
                          "; (n) = deadline misses, ticks at which the controller was still busy.");
  }
  return t;
}

struct Tables {
  std::vector<plot::ReportTable> tables;
  std::vector<plot::ReportBars> bars;
};

Tables build(const Json& result) {
  Tables out;
  const auto rows = row_keys(result);
  const auto controllers = result["controllers"].get<std::vector<std::string>>();
  const bool has_flights = !result["flights"].empty();
  for (const auto& figure : result["figures"]) {
    const std::string label = figure["label"].get<std::string>();
    std::vector<std::vector<double>> values;
    auto t = figure_table(result, "Simulation: " + label, false, figure["run"].get<std::string>(),
                          rows, &values);
    if (!t.cells.empty()) {
      plot::ReportBars b;
      b.title = "Simulation: " + label;
      for (const auto& row : t.cells) b.groups.push_back(row[0]);
      for (const auto& c : controllers) b.controllers.push_back(upper(c));
      b.values = values;
      out.bars.push_back(b);
      out.tables.push_back(std::move(t));
    }
    const std::string fkey = figure["flight"].get<std::string>();
    if (has_flights && !fkey.empty()) {
      std::vector<std::vector<double>> fvalues;
      auto ft = figure_table(result, "Flights (replayed logs): " + label + ", the paper's analysis",
                             true, fkey, rows, &fvalues);
      if (!ft.cells.empty()) {
        plot::ReportBars b;
        b.title = "Flights: " + label;
        for (const auto& row : ft.cells) b.groups.push_back(row[0]);
        for (const auto& c : controllers) b.controllers.push_back(upper(c));
        b.values = fvalues;
        out.bars.push_back(b);
        out.tables.push_back(std::move(ft));
      }
      if (any_twins(result)) twin_tables(result, label, fkey, rows, out.tables);
    }
  }
  std::vector<std::vector<double>> means;
  auto ct = compute_table(result, false, rows, &means);
  if (!ct.cells.empty()) {
    plot::ReportBars b;
    b.title = "Simulation: compute per step";
    b.unit = "ms";
    b.log_scale = true;
    for (const auto& row : ct.cells) b.groups.push_back(row[0]);
    for (const auto& c : controllers) b.controllers.push_back(upper(c));
    b.values = means;
    out.bars.push_back(b);
    out.tables.push_back(std::move(ct));
  }
  if (has_flights) {
    auto fct = compute_table(result, true, rows, nullptr);
    if (!fct.cells.empty()) out.tables.push_back(std::move(fct));
  }
  return out;
}

// Display width of UTF-8 text (code points; the tables use only narrow characters).
size_t width(const std::string& s) {
  size_t n = 0;
  for (unsigned char c : s) n += (c & 0xC0) != 0x80;
  return n;
}

}  // namespace

Json suite_result(Json header, const std::vector<Json>& entries) {
  header["runs"] = Json::array();
  header["flights"] = Json::array();
  for (const auto& e : entries) {
    if (e.contains("run")) header["runs"].push_back(e["run"]);
    else header["flights"].push_back(e["flight"]);
  }
  return header;
}

std::vector<plot::ReportTable> suite_tables(const Json& result) { return build(result).tables; }

void print_suite_tables(const Json& result) {
  const size_t runs = result["runs"].size(), flights = result["flights"].size();
  std::printf("nrtrack simulate --suite %s%s: %zu runs%s\n", result["suite"].get<std::string>().c_str(),
              result["platform"].is_null()
                  ? " (no platform: compute measured here, instantaneous commands)"
                  : (" on " + result["platform"].get<std::string>()).c_str(),
              runs, flights ? (", " + std::to_string(flights) + " flight logs").c_str() : "");
  for (const auto& t : suite_tables(result)) {
    std::vector<size_t> w(t.columns.size(), 0);
    for (size_t c = 0; c < t.columns.size(); ++c) w[c] = width(t.columns[c]);
    for (const auto& row : t.cells)
      for (size_t c = 0; c < row.size() && c < w.size(); ++c) w[c] = std::max(w[c], width(row[c]) + 1);
    std::printf("\n%s\n", t.caption.c_str());
    auto cell = [&](const std::string& s, size_t c, bool best) {
      const std::string text = (best ? "*" : c ? " " : "") + s;
      std::printf("%s%s%*s", c ? "  " : "  ", text.c_str(),
                  static_cast<int>(w[c] + (c ? 1 : 0) - width(text)), "");
    };
    for (size_t c = 0; c < t.columns.size(); ++c) cell(t.columns[c], c, false);
    std::printf("\n");
    for (size_t r = 0; r < t.cells.size(); ++r) {
      for (size_t c = 0; c < t.cells[r].size(); ++c)
        cell(t.cells[r][c], c, r < t.best.size() && c < t.best[r].size() && t.best[r][c]);
      std::printf("\n");
    }
    for (const auto& f : t.footnotes) std::printf("  %s\n", f.c_str());
  }
  if (result.contains("notes") && !result["notes"].empty()) {
    std::printf("\nNotes\n");
    for (const auto& n : result["notes"]) std::printf("  - %s\n", n.get<std::string>().c_str());
  }
}

void write_suite_report_file(const Json& result, const std::vector<ReportInput>& inputs,
                             const std::string& description, const std::string& path) {
  plot::SuiteReport rep;
  rep.title = "nrtrack suite " + result["suite"].get<std::string>() +
              (result["platform"].is_null() ? "" : " on " + result["platform"].get<std::string>());
  if (!description.empty()) rep.notes.push_back(description);
  if (!result["runs"].empty()) {
    const Json& r0 = result["runs"][0];
    rep.notes.push_back("Simulated with nrtrack " NRTRACK_VERSION ", seed " +
                        std::to_string(r0["seed"].get<unsigned long long>()) + "; compute " +
                        (r0["compute"]["source"] == "emulated" ? "emulated by the platform"
                                                               : "measured on this machine") +
                        ". Energy figures are estimates (platform power × compute time).");
  }
  if (result.contains("notes"))
    for (const auto& n : result["notes"]) rep.notes.push_back(n.get<std::string>());
  auto b = build(result);
  rep.tables = std::move(b.tables);
  rep.bars = std::move(b.bars);
  const auto rows = row_keys(result);
  const bool with_speed = show_speed(rows);
  for (const auto& k : rows) {
    plot::ReportSection s;
    s.title = row_label(k, with_speed);
    for (const auto& in : inputs) {
      const Json& e = *in.entry;
      if (e["trajectory"] != k.trajectory || e["speed"].get<double>() != k.speed) continue;
      plot::ReportSeries series;
      series.controller = e["controller"].get<std::string>();
      series.label = upper(series.controller) + (in.twin ? " (twin)" : in.flight ? " (flight)" : " (sim)");
      series.log = in.log;
      series.flight = in.flight;
      series.twin = in.twin;
      series.period_s = in.period_s;
      if (!in.flight && !in.twin && e["diverged"].get<bool>())
        series.note = series.label + ": " + e["message"].get<std::string>();
      s.series.push_back(series);
    }
    rep.sections.push_back(std::move(s));
  }
  plot::write_suite_report(rep, path);
}

}  // namespace nrtrack::cli
