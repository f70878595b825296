// SPDX-License-Identifier: BSD-3-Clause
// run_plot_test.cpp — the run figure: every panel is there, limits are drawn, nothing breaks on
// empty, non-finite or hostile input, and files are written atomically.
#include <nrtrack/plot/run_plot.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <unistd.h>

namespace nrtrack::plot {
namespace {

runlog::RunLog circle(size_t rows) {
  runlog::RunLog log;
  log.metadata = {{"vehicle", "blimp"}, {"controller", "nr"}, {"trajectory", "circle_horz"}};
  log.state_names = {"x", "y", "z", "psi"};
  log.input_names = {"fx", "tau_z"};
  log.output_state = {0, 1, 2, 3};
  log.input_lo = {-0.035, -std::numeric_limits<double>::infinity()};
  log.input_hi = {0.035, std::numeric_limits<double>::infinity()};
  for (size_t r = 0; r < rows; ++r) {
    const double t = 0.025 * static_cast<double>(r), a = 0.1 * t;
    log.t.push_back(t);
    log.x.insert(log.x.end(), {0.8 * std::cos(a) + 0.01, 0.8 * std::sin(a), -1.3, a});
    log.ref.insert(log.ref.end(), {0.8 * std::cos(a), 0.8 * std::sin(a), -1.3, a});
    log.u.insert(log.u.end(), {0.03 * std::sin(t), 0.0005});
    log.solve_ns.push_back(r % 3 ? 800000 : -1);
    log.flags.push_back(0);
  }
  return log;
}

size_t count(const std::string& text, const std::string& part) {
  size_t n = 0;
  for (size_t p = text.find(part); p != std::string::npos; p = text.find(part, p + 1)) ++n;
  return n;
}

TEST(RunPlot, EveryPanelWithTitlesLabelsAndLegend) {
  const std::string svg = run_svg(circle(400));
  EXPECT_EQ(svg.rfind("<svg xmlns=\"http://www.w3.org/2000/svg\"", 0), 0u);
  EXPECT_NE(svg.find("</svg>\n"), std::string::npos);
  for (const char* title : {">x<", ">y<", ">height (\u2212z)<", ">psi (yaw)<", ">top view (x\u2013y)<",
                            ">side view (x\u2013height)<", ">position error<", ">compute time per step<", ">fx<",
                            ">tau_z<", ">t [s]<", ">fx [N]<", ">tau_z [N\u00b7m]<", ">flight<", ">reference<",
                            ">limit<", ">blimp \u00b7 nr \u00b7 circle_horz<"})
    EXPECT_NE(svg.find(title), std::string::npos) << title;
  // fx has two finite limits; tau_z's infinite ones are not drawn.
  EXPECT_EQ(count(svg, "stroke=\"#d62728\" stroke-width=\"1.20\" stroke-dasharray=\"5 3\" stroke-opacity"), 2u);
  EXPECT_EQ(svg.find("nan"), std::string::npos);
  EXPECT_EQ(svg.find("inf"), std::string::npos);
}

TEST(RunPlot, LeadingReferenceIsShifted) {
  RunPlotOptions o;
  o.reference_lead_s = 0.8;
  const std::string svg = run_svg(circle(100), o);
  EXPECT_NE(svg.find("reference drawn 0.8 s later"), std::string::npos);
}

TEST(RunPlot, LongSeriesAreThinned) {
  RunPlotOptions o;
  o.max_points = 500;
  const std::string small = run_svg(circle(200000), o);
  EXPECT_LT(small.size(), 400000u);  // 200k rows would be megabytes unthinned
}

TEST(RunPlot, EmptyAndNonFiniteLogsStillDraw) {
  const std::string empty = run_svg(circle(0));
  EXPECT_NE(empty.find("no data"), std::string::npos);
  runlog::RunLog log = circle(50);
  for (size_t r = 10; r < 20; ++r) log.x[r * 4] = std::numeric_limits<double>::quiet_NaN();
  for (double& v : log.ref) v = std::numeric_limits<double>::infinity();
  const std::string svg = run_svg(log);
  EXPECT_EQ(svg.find("nan"), std::string::npos);
  EXPECT_EQ(svg.find("inf"), std::string::npos);
}

TEST(RunPlot, TextIsEscaped) {
  runlog::RunLog log = circle(10);
  log.metadata["trajectory"] = "<script>alert('x')</script> & more";
  const std::string html = run_html(log);
  EXPECT_EQ(html.find("<script>"), std::string::npos);
  EXPECT_NE(html.find("&lt;script&gt;alert(&#39;x&#39;)&lt;/script&gt; &amp; more"), std::string::npos);
  // A standalone SVG is XML: bytes that are not UTF-8 would make it unreadable.
  log.metadata["vehicle"] = "blimp\xff\xc3 \u03c8";
  const std::string svg = run_svg(log);
  EXPECT_EQ(svg.find('\xff'), std::string::npos);
  EXPECT_NE(svg.find("blimp\uFFFD\uFFFD \u03c8"), std::string::npos);
}

TEST(RunPlot, AlternativeInputsAreOverlaid) {
  runlog::RunLog log = circle(30);
  RunPlotOptions o;
  o.alternative_inputs.assign(log.u.size(), 0.01);
  o.alternative_label = "nmpc";
  const std::string svg = run_svg(log, o);
  EXPECT_EQ(count(svg, ">nmpc<"), 2u);  // one legend entry per input panel
  EXPECT_EQ(count(svg, ">logged<"), 2u);
}

TEST(RunPlot, InconsistentLogIsAnError) {
  runlog::RunLog log = circle(10);
  log.u.pop_back();
  EXPECT_THROW(run_svg(log), runlog::LogError);
}

TEST(WriteRunPlot, ChoosesFormatByExtensionAndFailsCleanly) {
  const auto dir = std::filesystem::temp_directory_path() / ("nrtrack-plot-test-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  write_run_plot(circle(20), (dir / "a.svg").string());
  write_run_plot(circle(20), (dir / "a.HTML").string());
  std::ifstream svg(dir / "a.svg"), html(dir / "a.HTML");
  std::stringstream s1, s2;
  s1 << svg.rdbuf();
  s2 << html.rdbuf();
  EXPECT_EQ(s1.str().rfind("<svg", 0), 0u);
  EXPECT_EQ(s2.str().rfind("<!DOCTYPE html>", 0), 0u);
  try {
    write_run_plot(circle(20), (dir / "missing" / "b.svg").string());
    FAIL();
  } catch (const runlog::LogError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot write plot"), std::string::npos) << e.what();
  }
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), {}), 2);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace nrtrack::plot
