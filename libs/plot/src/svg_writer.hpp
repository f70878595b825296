// SPDX-License-Identifier: BSD-3-Clause
// svg_writer.hpp — builds SVG markup: shapes, text and polylines, with text escaped.
#pragma once

#include <string>
#include <utility>
#include <string_view>
#include <vector>

namespace nrtrack::plot {

struct Point {
  double x, y;
};

struct Stroke {
  Stroke(std::string color_ = "#000", double width_ = 1.0, std::string dash_ = "", double opacity_ = 1.0)
      : color(std::move(color_)), width(width_), dash(std::move(dash_)), opacity(opacity_) {}
  std::string color;
  double width;
  std::string dash;  // e.g. "6 4"; empty = solid
  double opacity;
};

enum class Anchor { start, middle, end };

struct TextStyle {
  double size = 12;
  Anchor anchor = Anchor::start;
  bool bold = false;
  std::string color = "#222";
  double rotate = 0;  // degrees about the anchor point
};

class SvgWriter {
 public:
  SvgWriter(double width, double height);

  void rect(double x, double y, double w, double h, const std::string& fill,
            const std::string& stroke = "", double stroke_width = 1.0);
  void line(double x1, double y1, double x2, double y2, const Stroke& stroke);
  // Draws each run of points as one <polyline>; callers split at gaps.
  void polyline(const std::vector<Point>& points, const Stroke& stroke);
  void text(double x, double y, std::string_view content, const TextStyle& style = {});
  void begin_clip(const std::string& id, double x, double y, double w, double h);
  void end_clip();
  void comment(std::string_view text);

  // The finished document.
  std::string finish();

 private:
  void number(double v);
  void attribute(const char* name, double v);  // ` name="v"`
  std::string out_;
};

// Text made safe for SVG/HTML content and attribute values: markup characters escaped, control
// characters blanked, bytes that are not valid UTF-8 replaced by U+FFFD.
std::string escape_xml(std::string_view text);

// Rough advance of `text` (UTF-8) at font `size` in a sans-serif face (DejaVu Sans, the widest
// of the usual ones): enough to lay out legends and labels without measuring glyphs.
double text_width(std::string_view text, double size);

}  // namespace nrtrack::plot
