// SPDX-License-Identifier: BSD-3-Clause
// instances.cpp — RAII ownership of plugin-created objects.
#include <nrtrack/plugin_loader/instances.hpp>

#include <algorithm>
#include <cmath>
#include <utility>

namespace nrtrack::plugins {

namespace {
PluginError error_from(const std::string& what, const nrtrack_error& e) {
  PluginError err(what + ": " + (e.message[0] ? e.message : "unknown error"));
  err.key = e.key;
  return err;
}
}  // namespace

Vehicle::Vehicle(const LoadedPlugin& plugin, const nrtrack_param_value* values)
    : sdk::Vehicle({plugin.desc->vehicle, plugin.vehicle_vt.get(), nullptr}, plugin.desc->name) {
  nrtrack_error err{};
  m_.self = m_.vt->create(values, &err);
  if (!m_.self) throw error_from("vehicle '" + name_ + "' refused its parameters", err);
}
Vehicle::Vehicle(Vehicle&& o) noexcept : sdk::Vehicle(std::move(o)) { o.m_.self = nullptr; }
Vehicle& Vehicle::operator=(Vehicle&& o) noexcept {
  if (this != &o) {
    if (m_.self) m_.vt->destroy(m_.self);
    sdk::Vehicle::operator=(std::move(o));
    o.m_.self = nullptr;
  }
  return *this;
}
Vehicle::~Vehicle() {
  if (m_.self) m_.vt->destroy(m_.self);
}

Controller::Controller(const LoadedPlugin& plugin, const nrtrack_param_value* values,
                       const Vehicle& model)
    : name_(plugin.desc->name), vt_(plugin.controller_vt.get()), nu_(model.nu()) {
  if (!plugin.supports(model.name()))
    throw PluginError("controller '" + name_ + "' does not support vehicle '" + model.name() +
                      "' (it supports: " + plugin.desc->supported_vehicles + ")");
  nrtrack_error err{};
  self_ = vt_->create(values, &model.model(), &err);
  if (!self_) throw error_from("controller '" + name_ + "' refused its parameters", err);
}
Controller::Controller(Controller&& o) noexcept
    : name_(std::move(o.name_)), vt_(o.vt_), self_(std::exchange(o.self_, nullptr)), nu_(o.nu_) {}
Controller& Controller::operator=(Controller&& o) noexcept {
  if (this != &o) {
    if (self_) vt_->destroy(self_);
    name_ = std::move(o.name_);
    vt_ = o.vt_;
    self_ = std::exchange(o.self_, nullptr);
    nu_ = o.nu_;
  }
  return *this;
}
Controller::~Controller() {
  if (self_) vt_->destroy(self_);
}

PluginError Controller::failure(const char* function, const std::string& what) const {
  return PluginError("controller '" + name_ + "': " + function + " " + what);
}

double Controller::period() const {
  const double p = vt_->period(self_);
  if (!(p > 0) || !std::isfinite(p)) throw failure("period", "gave " + std::to_string(p) + " s");
  return p;
}

void Controller::reset(double t, const double* x, const double* u0) {
  nrtrack_error err{};
  if (vt_->reset(self_, t, x, u0, &err) != 0)
    throw error_from("controller '" + name_ + "': reset failed", err);
}

bool Controller::step(double t, const double* x, const nrtrack_reference& ref, double* u,
                      std::string* error) {
  nrtrack_error err{};
  if (vt_->step(self_, t, x, &ref, u, &err) == 0) return true;
  if (error) *error = err.message[0] ? err.message : "controller step failed";
  return false;
}

void Controller::input_limits(double* lo, double* hi) const {
  if (const int rc = vt_->input_limits(self_, lo, hi))
    throw failure("input_limits", "failed (returned " + std::to_string(rc) + ")");
}

std::vector<nrtrack_counter> Controller::counters() const {
  const int n = vt_->counters(self_, nullptr, 0);
  if (n < 0) throw failure("counters", "failed (returned " + std::to_string(n) + ")");
  std::vector<nrtrack_counter> out(n);
  if (n > 0) {
    const int again = vt_->counters(self_, out.data(), n);
    if (again < 0) throw failure("counters", "failed (returned " + std::to_string(again) + ")");
    out.resize(std::min(n, again));
  }
  return out;
}

}  // namespace nrtrack::plugins
