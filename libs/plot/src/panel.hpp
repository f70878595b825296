// panel.hpp — one chart: framed axes with grid, ticks, axis labels, title, legend, data series
// and horizontal limit lines.
#pragma once

#include "svg_writer.hpp"

#include <string>
#include <vector>

namespace nrtrack::plot {

struct Series {
  std::string label;
  std::vector<double> x, y;  // same length; non-finite values break the line
  Stroke stroke;
};

struct LimitLine {
  double y;
};

struct Panel {
  std::string title;
  std::string x_label, y_label;
  std::vector<Series> series;
  std::vector<LimitLine> limits;  // drawn dashed red, one legend entry "limit"
  bool equal_aspect = false;      // one unit is the same length on both axes (projections)
};

struct Box {
  double x, y, w, h;
};

// Draws `panel` into `box`; `id` must be unique in the document (clip path).
void draw_panel(SvgWriter& svg, const Panel& panel, const Box& box, const std::string& id,
                size_t max_points);

// Thinned copy of a series for drawing: at most about max_points points, keeping each bucket's
// minimum and maximum so spikes stay visible. Non-finite points are kept as breaks.
void thin_series(const std::vector<double>& x, const std::vector<double>& y, size_t max_points,
                 std::vector<double>& out_x, std::vector<double>& out_y);

}  // namespace nrtrack::plot
