// SPDX-License-Identifier: BSD-3-Clause
// cli_tune_output.cpp — tune results as table, JSON, CSV and plot (see tune_output.hpp).
#include "tune.hpp"
#include "tune_output.hpp"

#include <nrtrack/run/metrics_json.hpp>
#include <nrtrack/run/resolve.hpp>

#include <nrtrack/plot/tune_plot.hpp>
#include <nrtrack/runlog/run_log.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace nrtrack::cli::tune {

namespace {

const char* const kFigures[] = {"rmse_position_m", "rmse_position_clipped_m", "rmse_yaw_rad",
                                "rmse_combined"};

std::string numbers(const Json& v, const char* f = "%.3g", const char* sep = ",") {
  std::string s;
  char buf[32];
  for (const auto& x : v) {
    std::snprintf(buf, sizeof buf, f, x.get<double>());
    s += (s.empty() ? "" : sep) + std::string(buf);
  }
  return s;
}

std::string interval(const Json& v) {
  if (!v.is_array()) return "n/a";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.4g .. %.4g", v[0].get<double>(), v[1].get<double>());
  return buf;
}

Json result_json(const Json& h, const std::vector<Json>& points, const Json& optimized) {
  Json out;
  for (const char* k : {"kind", "vehicle", "controller", "config", "trajectories", "objective",
                        "seed", "seeds", "platform", "channel", "alpha_channels", "base_alpha",
                        "base_lookahead_s", "options"})
    out[k] = h[k];
  if (h["kind"] == "optimize") {
    out["optimized"] = optimized;
    return out;
  }
  out["points"] = points;
  const Json summary = summarize(points, h["kind"].get<std::string>());
  for (const auto& [k, v] : summary.items()) out[k] = v;
  return out;
}

void print_table(const Json& r) {
  const std::string kind = r["kind"];
  std::printf("tune %s: %s on %s; objective %s\n", kind.c_str(),
              r["controller"].get<std::string>().c_str(), r["vehicle"].get<std::string>().c_str(),
              r["objective"].get<std::string>().c_str());
  std::string trajs;
  for (const auto& t : r["trajectories"]) trajs += (trajs.empty() ? "" : ", ") + t.get<std::string>();
  std::printf("  trajectories %s; config alpha [%s] on %s, lookahead %.4g s\n", trajs.c_str(),
              numbers(r["base_alpha"], "%g", ", ").c_str(),
              [&] {
                std::string s;
                for (const auto& c : r["alpha_channels"]) s += (s.empty() ? "" : ",") + c.get<std::string>();
                return s;
              }().c_str(),
              r["base_lookahead_s"].get<double>());
  if (kind == "optimize") {
    const Json& o = r["optimized"];
    std::printf("\n  search path (%s)\n  %4s  %-34s %8s  %-9s %s\n", o["algorithm"].get<std::string>().c_str(),
                "eval", "alpha", "T s", "status", "objective");
    for (const auto& p : o["path"]) {
      const std::string a = p.contains("alpha_matrix") ? "matrix [" + numbers(p["alpha_matrix"]) + "]"
                                                       : numbers(p["alpha"]);
      std::printf("  %4zu  %-34s %8.4g  %-9s %s\n", p["evaluation"].get<size_t>(), a.c_str(),
                  p["lookahead_s"].get<double>(), p["status"].get<std::string>().c_str(),
                  p["objective"].is_number() ? std::to_string(p["objective"].get<double>()).c_str() : "n/a");
    }
    const bool base_ok = o["baseline_objective"].is_number();
    std::printf("\n  start   alpha [%s], T %.4g s: %s\n", numbers(r["base_alpha"], "%g", ", ").c_str(),
                r["base_lookahead_s"].get<double>(),
                base_ok ? std::to_string(o["baseline_objective"].get<double>()).c_str()
                        : ("n/a (" + o["baseline_status"].get<std::string>() + ")").c_str());
    char change[48] = "";
    if (base_ok)
      std::snprintf(change, sizeof change, " (%+.1f %%)",
                    100.0 * (o["objective"].get<double>() / o["baseline_objective"].get<double>() - 1.0));
    std::printf("  best    %s [%s], T %.6g s: %.6g%s, %zu evaluations, %s\n",
                o.contains("alpha_matrix") ? "alpha_matrix" : "alpha",
                numbers(o.contains("alpha_matrix") ? o["alpha_matrix"] : o["alpha"], "%.5g", ", ").c_str(),
                o["lookahead_s"].get<double>(), o["objective"].get<double>(), change,
                o["evaluations"].get<size_t>(), o["stop"].get<std::string>().c_str());
    return;
  }
  std::printf("\n  %8s  %-24s %8s  %-9s %11s %11s %10s %10s\n", "scale", "alpha", "T s", "status",
              "pos RMSE m", "clipped m", "yaw rad", "combined");
  for (const auto& p : r["points"]) {
    std::printf("  %8.4g  %-24s %8.4g  %-9s", p["scale"].get<double>(), numbers(p["alpha"]).c_str(),
                p["lookahead_s"].get<double>(), p["status"].get<std::string>().c_str());
    if (p["status"] == "stable") {
      for (const char* f : kFigures)  // a figure a run lacked (see evaluate) is n/a
        std::printf(" %10s", p[f].is_number() ? figure_text(p[f].get<double>()).c_str() : "n/a");
    } else {
      std::string why = p["reason"].is_string() ? p["reason"].get<std::string>() : "";
      if (why.size() > 90) why = why.substr(0, 87) + "...";
      std::printf("  n/a (%s)", why.c_str());
    }
    std::printf("\n");
  }
  if (kind == "map") {
    std::printf("\n");
    for (const auto& row : r["rows"])
      std::printf("  T %-8.4g stable alpha scale %-18s plateau %s\n", row["lookahead_s"].get<double>(),
                  interval(row["stable_interval"]).c_str(), interval(row["plateau"]).c_str());
    if (r["best"].is_object())
      std::printf("  best: scale %.4g, T %.4g s, %s %.6g\n", r["best"]["scale"].get<double>(),
                  r["best"]["lookahead_s"].get<double>(), r["objective"].get<std::string>().c_str(),
                  r["best"]["objective"].get<double>());
    return;
  }
  const bool alpha = kind == "alpha";
  const Json best = r[alpha ? "best_scale" : "best_lookahead_s"];
  std::printf("\n  stable interval  %s %s\n", alpha ? "scale" : "T", interval(r["stable_interval"]).c_str());
  std::printf("  plateau          %s %s   (stable, within 5 %% of the best)\n", alpha ? "scale" : "T",
              interval(r["plateau"]).c_str());
  if (best.is_number())
    std::printf("  best             %s %.4g: %s %.6g\n", alpha ? "scale" : "T", best.get<double>(),
                r["objective"].get<std::string>().c_str(), r["best_objective"].get<double>());
  else
    std::printf("  best             n/a (no stable point in the grid)\n");
}

std::string csv_text(const Json& r) {
  std::string text = "scale,alpha,lookahead_s,status,reason,rmse_position_m,rmse_position_clipped_m,"
                     "rmse_yaw_rad,rmse_combined\n";
  for (const auto& p : r["points"]) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.10g", p["scale"].get<double>());
    text += buf;
    text += "," + numbers(p["alpha"], "%.10g", " ");
    std::snprintf(buf, sizeof buf, ",%.10g,", p["lookahead_s"].get<double>());
    text += buf + p["status"].get<std::string>() + ",";
    std::string why = p["reason"].is_string() ? p["reason"].get<std::string>() : "";
    for (auto& ch : why)
      if (ch == '"' || ch == '\n') ch = '\'';
    text += "\"" + why + "\"";
    for (const char* f : kFigures) {
      if (p[f].is_number()) {
        std::snprintf(buf, sizeof buf, ",%.10g", p[f].get<double>());
        text += buf;
      } else {
        text += ",";
      }
    }
    text += "\n";
  }
  return text;
}

void write_plot(const Json& r, const std::string& path) {
  const std::string kind = r["kind"];
  const std::string title = "nrtrack tune " + kind + ": " + r["controller"].get<std::string>() +
                            " on " + r["vehicle"].get<std::string>();
  std::string trajs;
  for (const auto& t : r["trajectories"]) trajs += (trajs.empty() ? "" : ", ") + t.get<std::string>();
  const std::string objective = r["objective"];
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::string svg;
  if (kind == "map") {
    plot::TuneMap m;
    m.title = title;
    m.notes = {"trajectories: " + trajs, "cells: mean " + objective + " of stable points; "
               "others by status (unst = unstable, dive = diverged, satu = saturated)"};
    m.x_label = "alpha scale (x config)";
    m.y_label = "lookahead T [s]";
    for (const auto& p : r["points"]) {
      const double x = p["scale"], y = p["lookahead_s"];
      if (std::find(m.xs.begin(), m.xs.end(), x) == m.xs.end()) m.xs.push_back(x);
      if (std::find(m.ys.begin(), m.ys.end(), y) == m.ys.end()) m.ys.push_back(y);
    }
    m.values.assign(m.ys.size(), std::vector<double>(m.xs.size(), nan));
    m.status.assign(m.ys.size(), std::vector<std::string>(m.xs.size(), "invalid"));
    for (const auto& p : r["points"]) {
      const size_t c = std::find(m.xs.begin(), m.xs.end(), p["scale"].get<double>()) - m.xs.begin();
      const size_t w = std::find(m.ys.begin(), m.ys.end(), p["lookahead_s"].get<double>()) - m.ys.begin();
      m.values[w][c] = p["objective"].is_number() ? p["objective"].get<double>() : nan;
      m.status[w][c] = p["status"];
      if (r["best"].is_object() && p["scale"] == r["best"]["scale"] &&
          p["lookahead_s"] == r["best"]["lookahead_s"]) {
        m.has_best = true;
        m.best_row = w;
        m.best_col = c;
      }
    }
    svg = plot::tune_map_svg(m);
  } else {
    const bool alpha = kind == "alpha";
    plot::TuneCurve c;
    c.title = title;
    c.notes = {"trajectories: " + trajs + "; stable interval " + interval(r["stable_interval"]) +
               ", plateau " + interval(r["plateau"])};
    c.x_label = alpha ? "alpha scale (x config alpha, channel " + r["channel"].get<std::string>() + ")"
                      : "lookahead T [s]";
    c.y_label = objective;
    for (const auto& p : r["points"])
      c.points.push_back({p[alpha ? "scale" : "lookahead_s"].get<double>(),
                          p["objective"].is_number() ? p["objective"].get<double>() : nan,
                          p["status"].get<std::string>()});
    if (r["plateau"].is_array()) {
      c.has_plateau = true;
      c.plateau_lo = r["plateau"][0];
      c.plateau_hi = r["plateau"][1];
    }
    const Json best = r[alpha ? "best_scale" : "best_lookahead_s"];
    if (best.is_number()) {
      c.has_best = true;
      c.best_x = best;
    }
    svg = plot::tune_curve_svg(c);
  }
  plot::write_tune_plot(svg, title, path);
}

}  // namespace

void print_outputs(const Json& header, const std::vector<Json>& points, const Json& optimized,
                   const Outputs& o) {
  const Json r = result_json(header, points, optimized);
  if (r["kind"] != "optimize") {
    if (!o.csv.empty()) write_file_atomically(o.csv, csv_text(r));
    if (!o.plot.empty()) write_plot(r, o.plot);
  }
  if (o.json) std::printf("%s\n", r.dump().c_str());
  else print_table(r);
  const bool none = r["kind"] == "map" ? !r["best"].is_object()
                    : r["kind"] == "optimize" ? false
                    : !r[r["kind"] == "alpha" ? "best_scale" : "best_lookahead_s"].is_number();
  if (none) throw Failure("no stable point in the grid", kRunFailed);
}

}  // namespace nrtrack::cli::tune
