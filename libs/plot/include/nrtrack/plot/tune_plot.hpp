// SPDX-License-Identifier: BSD-3-Clause
// nrtrack/plot/tune_plot.hpp — the figures of `nrtrack tune`: the objective against the swept
// value on a log axis with unstable, diverged and invalid regions shaded and the plateau marked
// (the paper's Fig. 2), and the alpha x T stability map as a heat map. SVG, or HTML around it.
#pragma once

#include <string>
#include <vector>

namespace nrtrack::plot {

struct TunePoint {
  double x = 0;        // the swept value (alpha scale or lookahead)
  double y = 0;        // the objective; NaN when the point is not stable
  std::string status;  // "stable", "saturated", "unstable", "diverged", "invalid"
};

struct TuneCurve {
  std::string title, x_label, y_label;
  std::vector<std::string> notes;
  bool log_x = true;
  std::vector<TunePoint> points;    // ascending x
  bool has_plateau = false;
  double plateau_lo = 0, plateau_hi = 0;
  bool has_best = false;
  double best_x = 0;
};

struct TuneMap {
  std::string title, x_label, y_label;
  std::vector<std::string> notes;
  std::vector<double> xs, ys;              // ascending; cells are [row y][column x]
  std::vector<std::vector<double>> values; // objective, NaN when not stable
  std::vector<std::vector<std::string>> status;
  bool has_best = false;
  size_t best_row = 0, best_col = 0;
};

std::string tune_curve_svg(const TuneCurve& curve);
std::string tune_map_svg(const TuneMap& map);

// Writes `svg` to `path` (HTML around it for *.html/*.htm) atomically; throws runlog::LogError.
void write_tune_plot(const std::string& svg, const std::string& title, const std::string& path);

}  // namespace nrtrack::plot
