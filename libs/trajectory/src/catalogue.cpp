// SPDX-License-Identifier: BSD-3-Clause
// catalogue.cpp — list() and make(): the built-in sets by name, and the checks on Options.
#include "catalogue.hpp"

#include <cmath>
#include <string>

namespace nrtrack::trajectory {
namespace {

struct Set {
  const char* name;
  std::span<const Entry> (*entries)();
  bool from_start_pose;  // the paths are built from the pose the vehicle starts at (Options::start)
};

// The blimp's paths start wherever the blimp is, as in the authors' code; the quadrotor's are
// fixed in space.
constexpr Set kSets[] = {{"blimp", blimp_entries, true}, {"quadrotor", quadrotor_entries, false}};

const Set& find_set(const std::string& set) {
  for (const Set& s : kSets)
    if (set == s.name) return s;
  std::string known;
  for (const Set& s : kSets) known += (known.empty() ? "" : ", ") + std::string(s.name);
  throw TrajectoryError("unknown trajectory set '" + set + "'; known: " + known);
}

void check(const Set& set, const Options& o, const std::string& what) {
  if (!std::isfinite(o.speed) || o.speed <= 0.0)
    throw TrajectoryError(what + ": speed must be a positive number, got " + std::to_string(o.speed));
  if (o.cushion_s && (!std::isfinite(*o.cushion_s) || *o.cushion_s < 0.0))
    throw TrajectoryError(what + ": cushion must be >= 0 s, got " + std::to_string(*o.cushion_s));
  if (o.start && !set.from_start_pose)
    throw TrajectoryError(what + ": the " + set.name + " trajectories are fixed in space; a start pose cannot "
                          "move them (start the vehicle elsewhere with its initial state)");
  if (o.start)
    for (double v : *o.start)
      if (!std::isfinite(v)) throw TrajectoryError(what + ": start pose must be finite");
}

}  // namespace

std::vector<Info> list(const std::string& set) {
  std::vector<Info> out;
  for (const Set& s : kSets) {
    if (!set.empty() && set != s.name) continue;
    for (const Entry& e : s.entries()) out.push_back({s.name, e.name, e.description});
  }
  if (!set.empty() && out.empty()) find_set(set);  // throws, naming the known sets
  return out;
}

std::unique_ptr<Trajectory> make(const std::string& set, const std::string& name, const Options& options) {
  const Set& s = find_set(set);
  for (const Entry& e : s.entries()) {
    if (name != e.name) continue;
    check(s, options, set + " " + name);
    return e.build(options);
  }
  std::string known;
  for (const Entry& e : s.entries()) known += (known.empty() ? "" : ", ") + std::string(e.name);
  throw TrajectoryError("unknown trajectory '" + name + "' for " + set + "; known: " + known);
}

}  // namespace nrtrack::trajectory
