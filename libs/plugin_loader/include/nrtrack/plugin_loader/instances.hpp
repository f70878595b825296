// SPDX-License-Identifier: BSD-3-Clause
// nrtrack/plugin_loader/instances.hpp — owning C++ handles on plugin instances.
#pragma once

#include <nrtrack/abi.h>
#include <nrtrack/plugin_loader/registry.hpp>

#include <string>
#include <vector>

namespace nrtrack::plugins {

// A vehicle instance the host owns: created from the plugin on construction, destroyed with
// it. Every call goes through sdk::Vehicle, which checks each result and throws PluginError
// naming this vehicle and the function that failed.
class Vehicle : public sdk::Vehicle {
 public:
  // `values` must hold one entry per schema parameter, in schema order (see config::ParamSet).
  // Throws PluginError when the vehicle refuses them (PluginError::key names the parameter).
  Vehicle(const LoadedPlugin& plugin, const nrtrack_param_value* values);
  Vehicle(Vehicle&&) noexcept;
  Vehicle& operator=(Vehicle&&) noexcept;
  Vehicle(const Vehicle&) = delete;
  Vehicle& operator=(const Vehicle&) = delete;
  ~Vehicle();
};

// A controller instance bound to one vehicle model (which must outlive it).
class Controller {
 public:
  // Throws PluginError when the controller does not support the vehicle or refuses its
  // parameters (PluginError::key names the parameter).
  Controller(const LoadedPlugin& plugin, const nrtrack_param_value* values, const Vehicle& model);
  Controller(Controller&&) noexcept;
  Controller& operator=(Controller&&) noexcept;
  Controller(const Controller&) = delete;
  ~Controller();

  const std::string& name() const { return name_; }
  // The control period (s); throws PluginError unless it is positive and finite.
  double period() const;
  // Throws PluginError on failure.
  void reset(double t, const double* x, const double* u0);
  // Returns false (and fills `error`) when no command could be computed: a status, not an
  // exception, because the closed loop reports it as a run's outcome.
  bool step(double t, const double* x, const nrtrack_reference& ref, double* u,
            std::string* error = nullptr);
  // Throws PluginError on failure.
  void input_limits(double* lo, double* hi) const;
  std::vector<nrtrack_counter> counters() const;

 private:
  PluginError failure(const char* function, const std::string& what) const;
  std::string name_;
  const nrtrack_controller_vtable* vt_ = nullptr;
  void* self_ = nullptr;
  int nu_ = 0;
};

}  // namespace nrtrack::plugins
