// SPDX-License-Identifier: BSD-3-Clause
// run_figure.hpp — the panels of a run figure, built from a RunLog.
#pragma once

#include "panel.hpp"

#include <nrtrack/plot/run_plot.hpp>

#include <string>
#include <vector>

namespace nrtrack::plot {

struct RunFigure {
  std::string title;
  std::vector<std::string> subtitle;  // run summary and caller's notes
  std::vector<std::vector<Panel>> rows;
};

RunFigure build_run_figure(const runlog::RunLog& log, const RunPlotOptions& options);

// The figure laid out on one SVG canvas.
std::string render_svg(const RunFigure& figure, size_t max_points);

}  // namespace nrtrack::plot
