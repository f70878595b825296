// SPDX-License-Identifier: BSD-3-Clause
// user_file.cpp — load_file(): picks the reader by extension; the rules and messages both share.
#include "user_file.hpp"

#include <nrtrack/runlog/file_text.hpp>
#include <nrtrack/runlog/run_log.hpp>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace nrtrack::trajectory {

void fail(const std::string& path, int line, const std::string& message) {
  if (line > 0) throw TrajectoryError(path + ":" + std::to_string(line) + ": " + message);
  throw TrajectoryError(path + ": " + message);
}

std::string number_text(double v) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

bool parse_number(std::string_view text, double& value) {
  const auto is_space = [](char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; };
  while (!text.empty() && is_space(text.front())) text.remove_prefix(1);
  while (!text.empty() && is_space(text.back())) text.remove_suffix(1);
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  if (text.empty()) return false;
  const auto res = std::from_chars(text.data(), text.data() + text.size(), value);
  return res.ec == std::errc() && res.ptr == text.data() + text.size() && std::isfinite(value);
}

std::string point_prefix(const char* unit, std::size_t index) {
  return *unit ? std::string(unit) + " " + std::to_string(index + 1) + ": " : std::string();
}

void check_waypoints(const std::string& path, const std::vector<Waypoint>& points, const char* unit,
                     int end_line) {
  if (points.size() < 2)
    fail(path, end_line, "need at least 2 points, got " + std::to_string(points.size()));
  if (points.front().t < 0.0)
    fail(path, points.front().line, point_prefix(unit, 0) + "time " + number_text(points.front().t) + " s is negative");
  for (std::size_t i = 1; i < points.size(); ++i)
    if (!(points[i].t > points[i - 1].t))
      fail(path, points[i].line,
           point_prefix(unit, i) + "time " + number_text(points[i].t) + " s is not after the previous point's " +
               number_text(points[i - 1].t) + " s (line " + std::to_string(points[i - 1].line) + ")");
}

namespace {

// True for a YAML file, false for CSV; anything else is refused before the file is opened.
bool is_yaml_file(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  const bool yaml = ext == ".yaml" || ext == ".yml";
  if (!yaml && ext != ".csv")
    fail(path, 0, "unknown trajectory file type '" + ext + "' (expected .yaml, .yml or .csv)");
  return yaml;
}

}  // namespace

std::unique_ptr<Trajectory> parse_file(const std::string& path, const std::string& text) {
  return is_yaml_file(path) ? read_yaml_waypoints(path, text) : read_csv_samples(path, text);
}

std::unique_ptr<Trajectory> through_samples(const std::string& name, const std::vector<double>& times,
                                            const std::vector<Vec4>& points) {
  if (times.size() != points.size()) throw TrajectoryError(name + ": as many times as points are needed");
  std::vector<Waypoint> w;
  w.reserve(times.size());
  for (size_t i = 0; i < times.size(); ++i) w.push_back({times[i], points[i], static_cast<int>(i + 1)});
  check_waypoints(name, w, "sample", 0);
  return make_waypoint_track(name, "sample", name, w, Interpolation::cubic);
}

// Tens of thousands of waypoints; beyond that a CSV of samples is the format.
constexpr size_t kMaxWaypointFileBytes = size_t{16} << 20;

std::unique_ptr<Trajectory> load_file(const std::string& path) {
  is_yaml_file(path);  // a wrong extension is reported before the file is opened
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) fail(path, 0, "is a directory, not a trajectory file");
  if (!std::ifstream(path, std::ios::binary)) fail(path, 0, "cannot open trajectory file");
  std::string text;
  try {
    text = runlog::read_file_text(path, is_yaml_file(path) ? kMaxWaypointFileBytes : runlog::kMaxDataBytes);
  } catch (const runlog::LogError& e) {
    throw TrajectoryError(e.what());
  }
  return parse_file(path, text);
}

}  // namespace nrtrack::trajectory
