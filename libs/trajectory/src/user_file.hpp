// SPDX-License-Identifier: BSD-3-Clause
// user_file.hpp — what the YAML and CSV readers share: the parsed waypoint, the rules both
// formats obey, the error format "path:line: message" and the track they build.
#pragma once

#include <nrtrack/trajectory/trajectory.hpp>

#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace nrtrack::trajectory {

struct Waypoint {
  double t;
  Vec4 p;    // x, y, z, yaw
  int line;  // 1-based line in the file, for error messages
};

enum class Interpolation { linear, cubic };

// Throws TrajectoryError "path:line: message" (or "path: message" when line <= 0).
[[noreturn]] void fail(const std::string& path, int line, const std::string& message);

// Shortest round-trip text of a number, for messages ("2.5", not "2.500000").
std::string number_text(double v);

// Parses a whole string_view as a finite double (leading '+' allowed, surrounding spaces
// ignored); false if it is not one.
bool parse_number(std::string_view text, double& value);

// "waypoint 3: " for point index 2 when `unit` is "waypoint"; "" when `unit` is "" (CSV rows
// are named by their line alone).
std::string point_prefix(const char* unit, std::size_t index);

// The rules common to both formats: at least two points, a first time >= 0 and strictly
// increasing times. `unit` prefixes messages (see point_prefix); `end_line` is where "too few
// points" is reported.
void check_waypoints(const std::string& path, const std::vector<Waypoint>& points, const char* unit,
                     int end_line);

// The readers. `text` is the file's content; errors name `path` and the line.
std::unique_ptr<Trajectory> read_yaml_waypoints(const std::string& path, const std::string& text);
std::unique_ptr<Trajectory> read_csv_samples(const std::string& path, const std::string& text);

// The interpolating trajectory (waypoint_track.cpp); `points` already passed check_waypoints.
// A piece that does not fit in doubles (times a denormal apart, values near 1e308) is refused
// naming its end point: its r(t) would be infinite or NaN, with no error anywhere else.
std::unique_ptr<Trajectory> make_waypoint_track(const std::string& path, const char* unit, std::string name,
                                                const std::vector<Waypoint>& points, Interpolation how);

}  // namespace nrtrack::trajectory
