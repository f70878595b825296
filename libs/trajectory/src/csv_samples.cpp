// SPDX-License-Identifier: BSD-3-Clause
// csv_samples.cpp — reads a CSV sample file, joined by straight lines:
//
//   # comment lines and blank lines are skipped
//   t,x,y,z,yaw[,anything else]
//   0,0,0,-1,0
//
// Columns are found by header name in any order; extra columns are ignored but every row must
// have as many cells as the header. Units s, m, rad (NED; yaw unwrapped, taken as written).
#include "user_file.hpp"

#include <array>
#include <filesystem>
#include <string_view>
#include <vector>

namespace nrtrack::trajectory {
namespace {

constexpr std::array<std::string_view, 5> kColumns = {"t", "x", "y", "z", "yaw"};

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

void split(std::string_view line, std::vector<std::string_view>& cells) {
  cells.clear();
  for (;;) {
    const std::size_t comma = line.find(',');
    cells.push_back(trim(line.substr(0, comma)));
    if (comma == std::string_view::npos) return;
    line.remove_prefix(comma + 1);
  }
}

}  // namespace

std::unique_ptr<Trajectory> read_csv_samples(const std::string& path, const std::string& text) {
  std::string_view rest = text;
  if (rest.starts_with("\xEF\xBB\xBF")) rest.remove_prefix(3);  // UTF-8 byte-order mark

  std::vector<std::string_view> cells;
  std::array<std::size_t, kColumns.size()> column{};
  std::size_t width = 0;  // cells per row; 0 until the header is read
  std::vector<Waypoint> points;
  int line_no = 0;
  while (!rest.empty()) {
    const std::size_t nl = rest.find('\n');
    const std::string_view line = trim(rest.substr(0, nl));
    rest.remove_prefix(nl == std::string_view::npos ? rest.size() : nl + 1);
    ++line_no;
    if (line.empty() || line.front() == '#') continue;
    split(line, cells);

    if (width == 0) {
      for (std::size_t j = 0; j < kColumns.size(); ++j) {
        column[j] = cells.size();
        for (std::size_t c = 0; c < cells.size(); ++c) {
          if (cells[c] != kColumns[j]) continue;
          if (column[j] != cells.size())
            fail(path, line_no, "duplicate column '" + std::string(kColumns[j]) + "' in the header");
          column[j] = c;
        }
        if (column[j] == cells.size())
          fail(path, line_no, "missing column '" + std::string(kColumns[j]) + "' in the header (need t, x, y, z, yaw)");
      }
      width = cells.size();
      continue;
    }

    if (cells.size() != width)
      fail(path, line_no, "expected " + std::to_string(width) + " cells, got " + std::to_string(cells.size()));
    std::array<double, kColumns.size()> v{};
    for (std::size_t j = 0; j < kColumns.size(); ++j)
      if (!parse_number(cells[column[j]], v[j]))
        fail(path, line_no, "column '" + std::string(kColumns[j]) + "' is not a finite number: '" +
                                std::string(cells[column[j]]) + "'");
    points.push_back({v[0], {v[1], v[2], v[3], v[4]}, line_no});
  }
  if (width == 0) fail(path, line_no > 0 ? line_no : 1, "no header line (need t, x, y, z, yaw)");
  check_waypoints(path, points, "", line_no);
  return make_waypoint_track(path, "", std::filesystem::path(path).stem().string(), points,
                             Interpolation::linear);
}

}  // namespace nrtrack::trajectory
