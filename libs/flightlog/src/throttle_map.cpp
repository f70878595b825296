// SPDX-License-Identifier: BSD-3-Clause
// throttle_map.cpp — the platform curves of docs/models.md#thrust-and-throttle-maps,
// constants as the authors' code has them.
#include <nrtrack/flightlog/throttle_map.hpp>

#include <algorithm>
#include <cmath>

namespace nrtrack::flightlog {

namespace {
// Holybro X500 V2, fitted throttle -> force and force -> throttle.
constexpr double kHolybroA = 19.2463167420814, kHolybroB = 41.8467162352942,
                 kHolybroC = -7.19353022443441;
constexpr double kHolybroa = 0.00705385408507030, kHolybrob = 0.0807474474438391,
                 kHolybroc = 0.0252575818743285;
// Gazebo motor model: omega = sqrt(F / 4k), throttle = (omega - offset) / 1000.
constexpr double kIrisK = 5.84e-6, kIrisOffset = 100.0;
constexpr double kGzX500K = 8.54858e-6, kGzX500Offset = 10.0;

double gazebo_thrust(double k, double offset, double throttle) {
  const double omega = 1000.0 * throttle + offset;
  return 4.0 * k * omega * omega;
}
double gazebo_throttle(double k, double offset, double thrust) {
  return (std::sqrt(std::max(thrust, 0.0) / (4.0 * k)) - offset) / 1000.0;
}
}  // namespace

double thrust_from_throttle(ThrustMap map, double t) {
  switch (map) {
    case ThrustMap::holybro_x500v2: return kHolybroA * t * t + kHolybroB * t + kHolybroC;
    case ThrustMap::iris_sitl: return gazebo_thrust(kIrisK, kIrisOffset, t);
    case ThrustMap::gz_x500_sitl: return gazebo_thrust(kGzX500K, kGzX500Offset, t);
  }
  return 0.0;
}

double throttle_from_thrust(ThrustMap map, double f) {
  switch (map) {
    case ThrustMap::holybro_x500v2: {
      const double fp = std::max(f, 0.0);
      return kHolybroa * fp + kHolybrob * std::sqrt(fp) + kHolybroc;
    }
    case ThrustMap::iris_sitl: return gazebo_throttle(kIrisK, kIrisOffset, f);
    case ThrustMap::gz_x500_sitl: return gazebo_throttle(kGzX500K, kGzX500Offset, f);
  }
  return 0.0;
}

std::string name_of(ThrustMap map) {
  switch (map) {
    case ThrustMap::holybro_x500v2: return "holybro_x500v2";
    case ThrustMap::iris_sitl: return "iris_sitl";
    case ThrustMap::gz_x500_sitl: return "gz_x500_sitl";
  }
  return "";
}

std::optional<ThrustMap> thrust_map_named(const std::string& name) {
  for (ThrustMap m : {ThrustMap::holybro_x500v2, ThrustMap::iris_sitl, ThrustMap::gz_x500_sitl})
    if (name_of(m) == name) return m;
  return std::nullopt;
}

std::optional<ThrustMap> thrust_map_for_platform(const std::string& platform) {
  if (platform == "hardware") return ThrustMap::holybro_x500v2;
  if (platform == "sim") return ThrustMap::iris_sitl;
  return std::nullopt;
}

}  // namespace nrtrack::flightlog
