// SPDX-License-Identifier: BSD-3-Clause
// tune_plot.cpp — the tune figures (see tune_plot.hpp).
#include <nrtrack/plot/tune_plot.hpp>

#include "axis_ticks.hpp"
#include "document_file.hpp"
#include "svg_writer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace nrtrack::plot {

namespace {

constexpr double kW = 880, kH = 460, kLeft = 78, kRight = 24, kTop = 64, kBottom = 62;

std::string status_color(const std::string& s) {
  if (s == "diverged") return "#f4c7c3";
  if (s == "unstable") return "#fbe3b6";
  if (s == "saturated") return "#e6dcf5";
  if (s == "invalid") return "#dddddd";
  return "";
}

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

// Decade ticks (1, 2, 5 within each decade when the range is short) for a log axis.
std::vector<double> log_ticks(double lo, double hi) {
  std::vector<double> t;
  const int d0 = static_cast<int>(std::floor(std::log10(lo))), d1 = static_cast<int>(std::ceil(std::log10(hi)));
  const bool fine = d1 - d0 <= 2;
  for (int d = d0; d <= d1; ++d)
    for (double m : fine ? std::vector<double>{1, 2, 5} : std::vector<double>{1}) {
      const double v = m * std::pow(10.0, d);
      if (v >= lo * (1 - 1e-9) && v <= hi * (1 + 1e-9)) t.push_back(v);
    }
  return t;
}

void header(SvgWriter& svg, const std::string& title, const std::vector<std::string>& notes) {
  svg.text(kLeft, 26, title, {16, Anchor::start, true});
  double y = 44;
  for (const auto& n : notes) {
    svg.text(kLeft, y, n, {11.5, Anchor::start, false, "#555"});
    y += 14;
  }
}

}  // namespace

std::string tune_curve_svg(const TuneCurve& c) {
  const double top = kTop + 14.0 * static_cast<double>(c.notes.size());
  SvgWriter svg(kW, kH + 14.0 * static_cast<double>(c.notes.size()));
  svg.rect(0, 0, kW, kH + 14.0 * static_cast<double>(c.notes.size()), "#ffffff");
  header(svg, c.title, c.notes);
  const double pw = kW - kLeft - kRight, ph = kH - kTop - kBottom;
  const double y0 = top, x0 = kLeft;
  if (c.points.empty()) {
    svg.text(kW / 2, y0 + ph / 2, "no points", {14, Anchor::middle});
    return svg.finish();
  }
  double xlo = c.points.front().x, xhi = c.points.back().x;
  const bool logx = c.log_x && xlo > 0;
  if (!(xhi > xlo)) xhi = xlo * 1.5 + 1e-9;
  auto fx = [&](double x) {
    const double f = logx ? (std::log(x) - std::log(xlo)) / (std::log(xhi) - std::log(xlo))
                          : (x - xlo) / (xhi - xlo);
    return x0 + f * pw;
  };
  double ylo = std::numeric_limits<double>::infinity(), yhi = -ylo;
  for (const auto& p : c.points)
    if (std::isfinite(p.y) && p.y > 0) ylo = std::min(ylo, p.y), yhi = std::max(yhi, p.y);
  const bool any = std::isfinite(ylo);
  // Near the edges of the stable region RMSE can span decades: then a log value axis.
  if (!any) ylo = 0.01, yhi = 1;
  const bool logy = yhi > 10 * ylo;
  AxisScale lin = nice_scale(ylo - 0.08 * (yhi - ylo), yhi + 0.08 * (yhi - ylo), 5);
  if (!logy && lin.lo < 0 && ylo >= 0) lin = nice_scale(0, yhi + 0.08 * (yhi - ylo), 5);
  const double lylo = std::log10(ylo) - 0.05, lyhi = std::log10(yhi) + 0.05;
  auto fy = [&](double y) {
    const double f = logy ? (std::log10(y) - lylo) / (lyhi - lylo) : (y - lin.lo) / (lin.hi - lin.lo);
    return y0 + ph - f * ph;
  };

  // Regions: each point owns the span to the midpoints with its neighbours.
  auto edge = [&](size_t i, bool left) {
    if (left) return i == 0 ? x0 : 0.5 * (fx(c.points[i - 1].x) + fx(c.points[i].x));
    return i + 1 == c.points.size() ? x0 + pw : 0.5 * (fx(c.points[i].x) + fx(c.points[i + 1].x));
  };
  for (size_t i = 0; i < c.points.size(); ++i) {
    const std::string col = status_color(c.points[i].status);
    if (!col.empty()) svg.rect(edge(i, true), y0, edge(i, false) - edge(i, true), ph, col);
  }
  if (c.has_plateau) {
    size_t a = 0, b = 0;
    for (size_t i = 0; i < c.points.size(); ++i) {
      if (c.points[i].x <= c.plateau_lo * (1 + 1e-12)) a = i;
      if (c.points[i].x <= c.plateau_hi * (1 + 1e-12)) b = i;
    }
    const double l = std::max(x0, fx(c.points[a].x) - 3), r = std::min(x0 + pw, fx(c.points[b].x) + 3);
    svg.rect(l, y0, r - l, ph, "#dff3e4");
    svg.rect(l, y0 + ph - 6, r - l, 6, "#2e9d57");
  }
  // Grid and axes.
  for (double t : logy ? log_ticks(std::pow(10.0, lylo), std::pow(10.0, lyhi)) : lin.ticks) {
    svg.line(x0, fy(t), x0 + pw, fy(t), Stroke("#e3e5e8", 1));
    svg.text(x0 - 8, fy(t) + 4, logy ? fmt(t) : tick_label(t, lin.step), {11, Anchor::end, false, "#444"});
  }
  const std::vector<double> xt = logx ? log_ticks(xlo, xhi) : nice_scale(xlo, xhi, 6).ticks;
  for (double t : xt) {
    if (t < xlo * (1 - 1e-9) || t > xhi * (1 + 1e-9)) continue;
    svg.line(fx(t), y0, fx(t), y0 + ph, Stroke("#e3e5e8", 1));
    svg.text(fx(t), y0 + ph + 16, fmt(t), {11, Anchor::middle, false, "#444"});
  }
  svg.rect(x0, y0, pw, ph, "none", "#888", 1);
  svg.text(x0 + pw / 2, y0 + ph + 36, c.x_label + (logx ? " (log)" : ""), {12.5, Anchor::middle});
  svg.text(20, y0 + ph / 2, c.y_label + (logy ? " (log)" : ""), {12.5, Anchor::middle, false, "#222", -90});
  // The objective over the stable points, broken where a point is not stable.
  std::vector<Point> run;
  auto flush = [&] {
    if (run.size() > 1) svg.polyline(run, Stroke("#1f5fa8", 2));
    run.clear();
  };
  for (const auto& p : c.points) {
    if (std::isfinite(p.y) && (p.y > 0 || !logy)) {
      run.push_back({fx(p.x), fy(p.y)});
      svg.rect(fx(p.x) - 2.5, fy(p.y) - 2.5, 5, 5, "#1f5fa8");
    } else {
      flush();
    }
  }
  flush();
  if (c.has_best)
    for (const auto& p : c.points)
      if (p.x == c.best_x && std::isfinite(p.y)) {
        svg.rect(fx(p.x) - 5, fy(p.y) - 5, 10, 10, "none", "#c0392b", 2);
        svg.text(fx(p.x), fy(p.y) - 10, "best " + fmt(p.x), {11, Anchor::middle, true, "#c0392b"});
      }
  // Legend.
  double lx = x0 + 8;
  const double ly = y0 + 8;
  for (const auto& [label, col] : std::vector<std::pair<std::string, std::string>>{
           {"plateau (within 5 % of the best)", "#dff3e4"}, {"saturated", "#e6dcf5"},
           {"unstable", "#fbe3b6"}, {"diverged", "#f4c7c3"}, {"invalid", "#dddddd"}}) {
    svg.rect(lx, ly, 12, 12, col, "#999", 0.5);
    svg.text(lx + 16, ly + 10, label, {11});
    lx += 24 + 6.2 * static_cast<double>(label.size());
  }
  if (!any) svg.text(x0 + pw / 2, y0 + ph / 2, "no stable point", {16, Anchor::middle, true, "#c0392b"});
  return svg.finish();
}

std::string tune_map_svg(const TuneMap& m) {
  const double extra = 14.0 * static_cast<double>(m.notes.size());
  const double h = kH + 40 + extra;
  SvgWriter svg(kW, h);
  svg.rect(0, 0, kW, h, "#ffffff");
  header(svg, m.title, m.notes);
  const double x0 = kLeft + 10, y0 = kTop + extra, pw = kW - x0 - 130, ph = kH - kTop - kBottom + 40;
  const size_t nx = m.xs.size(), ny = m.ys.size();
  if (!nx || !ny) return svg.finish();
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& row : m.values)
    for (double v : row)
      if (std::isfinite(v) && v > 0) lo = std::min(lo, v), hi = std::max(hi, v);
  const bool any = std::isfinite(lo);
  if (any && !(hi > lo)) hi = lo * 1.01;
  // Viridis-like ramp from low (good, dark blue-green) to high (yellow), on log RMSE.
  auto color = [&](double v) {
    static const double stops[][3] = {{68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}};
    double f = any ? (std::log(v) - std::log(lo)) / (std::log(hi) - std::log(lo)) : 0;
    f = std::clamp(f, 0.0, 1.0) * 4;
    const int i = std::min(3, static_cast<int>(f));
    const double t = f - i;
    char buf[16];
    std::snprintf(buf, sizeof buf, "#%02x%02x%02x",
                  static_cast<int>(stops[i][0] + t * (stops[i + 1][0] - stops[i][0])),
                  static_cast<int>(stops[i][1] + t * (stops[i + 1][1] - stops[i][1])),
                  static_cast<int>(stops[i][2] + t * (stops[i + 1][2] - stops[i][2])));
    return std::string(buf);
  };
  const double cw = pw / static_cast<double>(nx), chh = ph / static_cast<double>(ny);
  for (size_t r = 0; r < ny; ++r)
    for (size_t col = 0; col < nx; ++col) {
      const double x = x0 + cw * static_cast<double>(col);
      const double y = y0 + ph - chh * static_cast<double>(r + 1);  // T grows upwards
      const double v = m.values[r][col];
      const std::string& st = m.status[r][col];
      if (std::isfinite(v) && st == "stable") {
        svg.rect(x, y, cw, chh, color(v), "#ffffff", 1);
        if (cw > 38) svg.text(x + cw / 2, y + chh / 2 + 4, fmt(v), {10, Anchor::middle, false,
                                                                  std::log(v) > 0.5 * (std::log(lo) + std::log(hi)) ? "#222" : "#fff"});
      } else {
        svg.rect(x, y, cw, chh, status_color(st).empty() ? "#eeeeee" : status_color(st), "#ffffff", 1);
        if (cw > 24) svg.text(x + cw / 2, y + chh / 2 + 4, st.substr(0, 4), {10, Anchor::middle, false, "#7a4a00"});
      }
      if (m.has_best && r == m.best_row && col == m.best_col)
        svg.rect(x + 1.5, y + 1.5, cw - 3, chh - 3, "none", "#c0392b", 3);
    }
  for (size_t col = 0; col < nx; ++col)
    if (nx <= 12 || col % ((nx + 11) / 12) == 0)
      svg.text(x0 + cw * (static_cast<double>(col) + 0.5), y0 + ph + 16, fmt(m.xs[col]), {10.5, Anchor::middle});
  for (size_t r = 0; r < ny; ++r)
    svg.text(x0 - 8, y0 + ph - chh * (static_cast<double>(r) + 0.5) + 4, fmt(m.ys[r]), {10.5, Anchor::end});
  svg.text(x0 + pw / 2, y0 + ph + 36, m.x_label, {12.5, Anchor::middle});
  svg.text(22, y0 + ph / 2, m.y_label, {12.5, Anchor::middle, false, "#222", -90});
  // Colour bar.
  if (any) {
    const double bx = x0 + pw + 30, bh = ph;
    for (int i = 0; i < 40; ++i) {
      const double v = std::exp(std::log(lo) + (std::log(hi) - std::log(lo)) * (i + 0.5) / 40.0);
      svg.rect(bx, y0 + bh - bh * (i + 1) / 40.0, 18, bh / 40.0 + 0.5, color(v));
    }
    svg.text(bx + 24, y0 + bh, fmt(lo), {10.5});
    svg.text(bx + 24, y0 + 10, fmt(hi), {10.5});
    svg.text(bx, y0 - 8, "RMSE", {11, Anchor::start, true});
  } else {
    svg.text(x0 + pw / 2, y0 + ph / 2, "no stable point", {16, Anchor::middle, true, "#c0392b"});
  }
  return svg.finish();
}

void write_tune_plot(const std::string& svg, const std::string& title, const std::string& path) {
  const bool html = path.ends_with(".html") || path.ends_with(".htm");
  if (!html) return write_document(path, "plot", svg);
  std::string page = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" +
                     escape_xml(title) +
                     "</title>\n<style>body{margin:0;padding:16px 20px;background:#f4f5f7;"
                     "font-family:'DejaVu Sans',Helvetica,Arial,sans-serif}svg{max-width:100%;"
                     "height:auto;background:#fff;border-radius:6px}</style>\n</head>\n<body>\n";
  // The SVG document without its XML prolog, inline.
  const size_t start = svg.find("<svg");
  page += start == std::string::npos ? svg : svg.substr(start);
  page += "\n</body>\n</html>\n";
  write_document(path, "plot", page);
}

}  // namespace nrtrack::plot
