// nrtrack/plugin_loader/instances.hpp — owning C++ handles on plugin instances.
#pragma once

#include <nrtrack/abi.h>
#include <nrtrack/plugin_loader/registry.hpp>

#include <string>
#include <vector>

namespace nrtrack::plugins {

// A vehicle instance: the model f(x, u) with its Jacobians, plus its description.
class Vehicle {
 public:
  // `values` must hold one entry per schema parameter, in schema order (see config::ParamSet).
  Vehicle(const LoadedPlugin& plugin, const nrtrack_param_value* values);
  Vehicle(Vehicle&&) noexcept;
  Vehicle& operator=(Vehicle&&) noexcept;
  Vehicle(const Vehicle&) = delete;
  ~Vehicle();

  const std::string& name() const { return name_; }
  const nrtrack_vehicle_info& info() const { return *info_; }
  int nx() const { return info_->nx; }
  int nu() const { return info_->nu; }
  int ny() const { return info_->ny; }
  nrtrack_vehicle_model model() const { return {info_, vt_, self_}; }

  void f(const double* x, const double* u, double* xdot) const { vt_->f(self_, x, u, xdot); }
  void jacobian(const double* x, const double* u, double* xdot, double* A, double* B) const {
    vt_->jacobian(self_, x, u, xdot, A, B);
  }
  void equilibrium(const double* y, double* x, double* u) const {
    vt_->equilibrium(self_, y, x, u);
  }
  // The actuators' limits (nu each); +-infinity where the vehicle states none. False when the
  // plugin has no limits at all (older plugins, or none declared).
  bool input_limits(double* lo, double* hi) const;

 private:
  std::string name_;
  const nrtrack_vehicle_info* info_ = nullptr;
  const nrtrack_vehicle_vtable* vt_ = nullptr;
  void* self_ = nullptr;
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
  double period() const { return vt_->period(self_); }
  // Throws PluginError on failure.
  void reset(double t, const double* x, const double* u0);
  // Returns false (and fills `error`) when no command could be computed.
  bool step(double t, const double* x, const nrtrack_reference& ref, double* u,
            std::string* error = nullptr);
  void input_limits(double* lo, double* hi) const { vt_->input_limits(self_, lo, hi); }
  std::vector<nrtrack_counter> counters() const;

 private:
  std::string name_;
  const nrtrack_controller_vtable* vt_ = nullptr;
  void* self_ = nullptr;
  int nu_ = 0;
};

}  // namespace nrtrack::plugins
