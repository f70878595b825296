// SPDX-License-Identifier: BSD-3-Clause
// catalogue.hpp — how each built-in set registers its trajectories with list() and make().
#pragma once

#include <nrtrack/trajectory/trajectory.hpp>

#include <memory>
#include <span>

namespace nrtrack::trajectory {

struct Entry {
  const char* name;
  const char* description;
  // Options arrive checked: speed finite and > 0, cushion finite and >= 0, start finite.
  std::unique_ptr<Trajectory> (*build)(const Options&);
};

std::span<const Entry> blimp_entries();
std::span<const Entry> quadrotor_entries();

}  // namespace nrtrack::trajectory
