// SPDX-License-Identifier: BSD-3-Clause
// flight_setup.cpp — see flight_setup.hpp.
#include "flight_setup.hpp"

#include <stdexcept>

namespace nrtrack::testing {

const plugins::Registry& registry() {
  static plugins::Registry r;
  static const bool loaded = (r.load({NRTRACK_PLUGIN_DIR}), true);
  (void)loaded;
  return r;
}

namespace {

config::ParamSet params_from(const nrtrack_plugin& plugin, const std::string& file,
                             const std::vector<std::string>& sets) {
  config::ParamSet p(plugin);
  p.apply(config::ConfigFile::load(file));
  for (const auto& s : sets) p.set(s);
  return p;
}

plugins::Vehicle vehicle_from(const std::string& name) {
  const std::string file = std::string(NRTRACK_SOURCE_DIR) + "/configs/vehicles/" + name + ".yaml";
  const auto cfg = config::ConfigFile::load(file);
  const auto& plugin = registry().find(NRTRACK_KIND_VEHICLE, cfg.plugin());
  config::ParamSet p(*plugin.desc);
  p.apply(cfg);
  return plugins::Vehicle(plugin, p.values());
}

}  // namespace

Flight fly(const std::string& vehicle, const std::string& controller, const std::string& traj,
           double speed, const std::vector<std::string>& sets, const sim::Options& options,
           const std::string& plant) {
  const auto model = vehicle_from(vehicle);
  const auto truth = vehicle_from(plant.empty() ? vehicle : plant);
  const auto& cplugin = registry().find(NRTRACK_KIND_CONTROLLER, controller);
  const auto params = params_from(*cplugin.desc,
                                  std::string(NRTRACK_CONFIG_DIR) + "/controllers/" +
                                      controller + "-" + model.name() + ".yaml",
                                  sets);
  plugins::Controller ctrl(cplugin, params.values(), model);
  trajectory::Options topt;
  topt.speed = speed;
  const auto ref = trajectory::make(model.info().trajectory_set, traj, topt);
  Flight f;
  f.result = sim::simulate(truth, ctrl, *ref, options);
  f.track_begin = ref->track_begin();
  f.track_end = ref->track_end();
  f.metrics = metrics::tracking(f.result.log, f.track_begin, f.track_end);
  return f;
}

}  // namespace nrtrack::testing
