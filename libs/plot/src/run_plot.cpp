// SPDX-License-Identifier: BSD-3-Clause
// run_plot.cpp — run_svg, run_html and write_run_plot.
#include <nrtrack/plot/run_plot.hpp>

#include "document_file.hpp"
#include "run_figure.hpp"
#include "svg_writer.hpp"

#include <algorithm>
#include <cctype>

namespace nrtrack::plot {

std::string run_svg(const runlog::RunLog& log, const RunPlotOptions& options) {
  return render_svg(build_run_figure(log, options), options.max_points);
}

std::string run_html(const runlog::RunLog& log, const RunPlotOptions& options) {
  const RunFigure fig = build_run_figure(log, options);
  std::string html;
  html.reserve(1 << 18);
  html += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>";
  html += escape_xml(fig.title);
  html += "</title>\n<style>\n"
          "body{margin:0;padding:16px 20px;background:#f4f5f7;color:#222;"
          "font-family:'DejaVu Sans',Helvetica,Arial,sans-serif}\n"
          "h1{font-size:20px;margin:0 0 6px}\n"
          "p.note{margin:2px 0;font-size:13px;color:#444}\n"
          "figure{margin:12px 0;overflow-x:auto}\n"
          "svg{max-width:100%;height:auto;background:#f4f5f7}\n"
          "table{border-collapse:collapse;font-size:12px;margin-top:10px;background:#fff}\n"
          "td,th{border:1px solid #ddd;padding:3px 8px;text-align:left;vertical-align:top}\n"
          "th{background:#eef0f3}\n"
          "</style>\n</head>\n<body>\n<h1>";
  html += escape_xml(fig.title);
  html += "</h1>\n";
  for (const auto& line : fig.subtitle) html += "<p class=\"note\">" + escape_xml(line) + "</p>\n";
  html += "<figure>\n";
  // The same picture as the SVG file, without its own title (the page has one).
  RunFigure bare = fig;
  bare.subtitle.clear();
  html += render_svg(bare, options.max_points);
  html += "</figure>\n";
  if (!log.metadata.empty()) {
    html += "<table>\n<tr><th>metadata</th><th>value</th></tr>\n";
    for (const auto& [key, value] : log.metadata)
      html += "<tr><td>" + escape_xml(key) + "</td><td>" + escape_xml(value) + "</td></tr>\n";
    html += "</table>\n";
  }
  html += "</body>\n</html>\n";
  return html;
}

namespace {
bool ends_with_html(const std::string& path) {
  std::string lower = path;
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  const auto ends = [&](const std::string& suffix) {
    return lower.size() >= suffix.size() && lower.compare(lower.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  return ends(".html") || ends(".htm");
}
}  // namespace

void write_run_plot(const runlog::RunLog& log, const std::string& path, const RunPlotOptions& options) {
  std::string document;
  try {
    document = ends_with_html(path) ? run_html(log, options) : run_svg(log, options);
  } catch (const runlog::LogError& e) {
    throw runlog::LogError("cannot draw plot '" + path + "': " + e.what());
  }
  write_document(path, "plot", document);
}

}  // namespace nrtrack::plot
