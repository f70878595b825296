// SPDX-License-Identifier: BSD-3-Clause
// nrtrack/flightlog/throttle_map.hpp — PX4 normalised throttle ↔ collective thrust
// (docs/models.md#thrust-and-throttle-maps).
//
// The quadrotor logs record the normalised throttle sent to PX4, while the model's input is
// thrust in N; each platform has its own curve. The Holybro fits are two separate regressions
// and are NOT inverses of each other (docs/models.md#thrust-and-throttle-maps), so the direction matters: use
// thrust_from_throttle to turn a logged throttle into a model input.
#pragma once

#include <optional>
#include <string>

namespace nrtrack::flightlog {

enum class ThrustMap {
  holybro_x500v2,  // hardware: F = A t^2 + B t + C;  t = a F + b sqrt(F) + c
  iris_sitl,       // Gazebo Classic iris: F = 4k (1000 t + 100)^2, k = 5.84e-6
  gz_x500_sitl,    // Gazebo x500: F = 4k (1000 t + 10)^2, k = 8.54858e-6
};

// Throttle (positive convention) to thrust in N.
double thrust_from_throttle(ThrustMap map, double throttle);
// Thrust in N (>= 0) to throttle.
double throttle_from_thrust(ThrustMap map, double thrust_n);

std::string name_of(ThrustMap map);
// "holybro_x500v2", "iris_sitl", "gz_x500_sitl"
std::optional<ThrustMap> thrust_map_named(const std::string& name);
// The paper's platforms: "hardware" logs flew the Holybro X500 V2, "sim" logs the iris SITL.
std::optional<ThrustMap> thrust_map_for_platform(const std::string& platform);

}  // namespace nrtrack::flightlog
