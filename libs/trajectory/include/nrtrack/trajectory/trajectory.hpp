// SPDX-License-Identifier: BSD-3-Clause
// nrtrack/trajectory/trajectory.hpp — reference trajectories r(t) = [x, y, z, yaw] (NED, rad).
//
// Built-in families follow the papers' code (docs/trajectories.md); users add their
// own as YAML waypoints or CSV samples. Yaw is continuous (unwrapped).
#pragma once

#include <nrtrack/error.hpp>

#include <array>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace nrtrack::trajectory {

constexpr int kOutputs = 4;  // x, y, z, yaw
using Vec4 = std::array<double, kOutputs>;

// Bad trajectory name or file; the message lists the known names or names the file and line.
struct TrajectoryError : Error {
  using Error::Error;
};

class Trajectory {
 public:
  virtual ~Trajectory() = default;
  // r(t), and where non-null its first and second time derivatives. Outside [0, duration()] the
  // end values hold with zero derivatives.
  virtual void sample(double t, double* r, double* rdot, double* rddot) const = 0;
  // Total length in s, including hover cushions or final hold.
  virtual double duration() const = 0;
  // True when rdot and rddot are exact derivatives everywhere (false for piecewise-linear ones,
  // whose rdot is exact between corners and rddot is zero).
  virtual bool smooth() const = 0;
  // The tracked segment without the hover cushions, for the "clipped" metrics.
  virtual double track_begin() const { return 0.0; }
  virtual double track_end() const { return duration(); }
  virtual std::string name() const = 0;
};

struct Options {
  double speed = 1.0;                // 2.0 = the papers' "2x" variants; scales every period
  std::optional<Vec4> start;         // blimp start pose; default (0.8, 0, -1.3, 0); the
                                     // quadrotor paths are fixed in space and refuse one
  std::optional<double> cushion_s;   // quadrotor hover before and after; default 8 s; blimp: unused
};

struct Info {
  std::string set;          // "blimp", "quadrotor"
  std::string name;         // "circle_horz"
  std::string description;  // one line, with the paper's name
};

// All built-in trajectories, or those of one set (an unknown set throws TrajectoryError).
std::vector<Info> list(const std::string& set = "");
// A built-in trajectory; throws TrajectoryError listing the known names of that set.
std::unique_ptr<Trajectory> make(const std::string& set, const std::string& name,
                                 const Options& options = {});
// A user trajectory from YAML waypoints (*.yaml, *.yml) or CSV samples (*.csv); errors name the
// file and line.
std::unique_ptr<Trajectory> load_file(const std::string& path);
// The same on the file's content already in memory: `path` picks the reader by its extension
// and names the file in messages.
std::unique_ptr<Trajectory> parse_file(const std::string& path, const std::string& text);
// A trajectory through samples held in memory (a flight log's reference): the clamped cubic
// spline of a CSV of samples, so r, ṙ and r̈ are consistent. `times` strictly increasing from
// >= 0, at least two; throws TrajectoryError naming `name` and the sample otherwise.
std::unique_ptr<Trajectory> through_samples(const std::string& name, const std::vector<double>& times,
                                            const std::vector<Vec4>& points);

}  // namespace nrtrack::trajectory
