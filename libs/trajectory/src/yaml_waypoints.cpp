// SPDX-License-Identifier: BSD-3-Clause
// yaml_waypoints.cpp — reads a YAML waypoint file:
//
//   name: my_square            # optional; default: the file's stem
//   interpolation: cubic       # optional: linear (default) or cubic
//   waypoints:
//     - {t: 0,  x: 0,   y: 0, z: -1, yaw: 0}
//     - {t: 10, x: 1.0, y: 0, z: -1, yaw: 1.57}
//
// Every waypoint needs all of t, x, y, z, yaw (s, m, rad; NED; yaw unwrapped, taken as written).
// Unknown keys are errors, so a typo cannot silently fall back to a default. Waypoints are
// numbered from 1 in messages; lines come from the YAML marks.
#include "user_file.hpp"

#include <yaml-cpp/yaml.h>

#include <array>
#include <filesystem>

namespace nrtrack::trajectory {
namespace {

constexpr std::array<const char*, 5> kKeys = {"t", "x", "y", "z", "yaw"};

int line_of(const YAML::Node& node, int fallback) {
  const YAML::Mark m = node.Mark();
  return m.line >= 0 ? m.line + 1 : fallback;
}

std::string key_text(const YAML::Node& key) { return key.IsScalar() ? key.Scalar() : std::string("?"); }

Waypoint read_waypoint(const std::string& path, const YAML::Node& node, int index, int list_line) {
  const int line = line_of(node, list_line);
  const std::string where = "waypoint " + std::to_string(index) + ": ";
  if (!node.IsMap()) fail(path, line, where + "expected a mapping {t, x, y, z, yaw}");
  std::array<double, kKeys.size()> value{};
  std::array<bool, kKeys.size()> seen{};
  for (const auto& kv : node) {
    const std::string key = key_text(kv.first);
    const int key_line = line_of(kv.first, line);
    std::size_t j = 0;
    while (j < kKeys.size() && key != kKeys[j]) ++j;
    if (j == kKeys.size()) fail(path, key_line, where + "unknown key '" + key + "' (expected t, x, y, z, yaw)");
    if (seen[j]) fail(path, key_line, where + "duplicate key '" + key + "'");
    seen[j] = true;
    const YAML::Node& v = kv.second;
    if (!v.IsScalar()) fail(path, key_line, where + "'" + key + "' has no number");
    if (!parse_number(v.Scalar(), value[j]))
      fail(path, line_of(v, key_line), where + "'" + key + "' is not a finite number: '" + v.Scalar() + "'");
  }
  for (std::size_t j = 0; j < kKeys.size(); ++j)
    if (!seen[j]) fail(path, line, where + "missing key '" + kKeys[j] + "'");
  return {value[0], {value[1], value[2], value[3], value[4]}, line};
}

}  // namespace

std::unique_ptr<Trajectory> read_yaml_waypoints(const std::string& path, const std::string& text) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    fail(path, e.mark.line >= 0 ? e.mark.line + 1 : 1, e.msg);
  }
  if (!root.IsMap()) fail(path, line_of(root, 1), "expected a mapping with a 'waypoints' list");

  std::string name = std::filesystem::path(path).stem().string();
  Interpolation how = Interpolation::linear;
  YAML::Node list;
  bool have_list = false;
  for (const auto& kv : root) {
    const std::string key = key_text(kv.first);
    const int key_line = line_of(kv.first, 1);
    const YAML::Node& v = kv.second;
    if (key == "waypoints") {
      list = v;
      have_list = true;
    } else if (key == "interpolation") {
      const std::string s = v.IsScalar() ? v.Scalar() : std::string();
      if (s == "linear") how = Interpolation::linear;
      else if (s == "cubic") how = Interpolation::cubic;
      else fail(path, key_line, "interpolation must be 'linear' or 'cubic', got '" + s + "'");
    } else if (key == "name") {
      if (!v.IsScalar() || v.Scalar().empty()) fail(path, key_line, "name must be a non-empty string");
      name = v.Scalar();
      // The name is printed in tables and plots: one line of plain text.
      for (size_t i = 0; i < name.size(); ++i) {
        const unsigned char c = static_cast<unsigned char>(name[i]), next = i + 1 < name.size() ? name[i + 1] : 0;
        if (c < 0x20 || c == 0x7F || (c == 0xC2 && next >= 0x80 && next < 0xA0))  // C0, DEL, C1
          fail(path, key_line, "name must be one line of plain text (no control characters)");
      }
    } else {
      fail(path, key_line, "unknown key '" + key + "' (expected waypoints, interpolation, name)");
    }
  }
  if (!have_list) fail(path, 1, "missing key 'waypoints'");
  const int list_line = line_of(list, 1);
  if (!list.IsSequence()) fail(path, list_line, "'waypoints' must be a list of {t, x, y, z, yaw}");

  std::vector<Waypoint> points;
  points.reserve(list.size());
  int index = 0;
  for (const auto& node : list) points.push_back(read_waypoint(path, node, ++index, list_line));
  check_waypoints(path, points, "waypoint", points.empty() ? list_line : points.back().line);
  return make_waypoint_track(path, "waypoint", std::move(name), points, how);
}

}  // namespace nrtrack::trajectory
