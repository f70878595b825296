// instances.cpp — RAII ownership of plugin-created objects.
#include <nrtrack/plugin_loader/instances.hpp>

#include <limits>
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
    : name_(plugin.desc->name), info_(plugin.desc->vehicle), vt_(plugin.vehicle_vt.get()) {
  nrtrack_error err{};
  self_ = vt_->create(values, &err);
  if (!self_) throw error_from("vehicle '" + name_ + "' refused its parameters", err);
}
Vehicle::Vehicle(Vehicle&& o) noexcept
    : name_(std::move(o.name_)), info_(o.info_), vt_(o.vt_), self_(std::exchange(o.self_, nullptr)) {}
Vehicle& Vehicle::operator=(Vehicle&& o) noexcept {
  if (this != &o) {
    if (self_) vt_->destroy(self_);
    name_ = std::move(o.name_);
    info_ = o.info_;
    vt_ = o.vt_;
    self_ = std::exchange(o.self_, nullptr);
  }
  return *this;
}
bool Vehicle::input_limits(double* lo, double* hi) const {
  for (int i = 0; i < nu(); ++i) {
    lo[i] = -std::numeric_limits<double>::infinity();
    hi[i] = std::numeric_limits<double>::infinity();
  }
  return vt_->input_limits && vt_->input_limits(self_, lo, hi) == 0;
}

Vehicle::~Vehicle() {
  if (self_) vt_->destroy(self_);
}

Controller::Controller(const LoadedPlugin& plugin, const nrtrack_param_value* values,
                       const Vehicle& model)
    : name_(plugin.desc->name), vt_(plugin.controller_vt.get()), nu_(model.nu()) {
  if (!plugin.supports(model.name()))
    throw PluginError("controller '" + name_ + "' does not support vehicle '" + model.name() +
                      "' (it supports: " + plugin.desc->supported_vehicles + ")");
  nrtrack_error err{};
  const nrtrack_vehicle_model m = model.model();
  self_ = vt_->create(values, &m, &err);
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

void Controller::reset(double t, const double* x, const double* u0) {
  nrtrack_error err{};
  if (vt_->reset(self_, t, x, u0, &err) != 0) throw error_from("controller '" + name_ + "' reset", err);
}

bool Controller::step(double t, const double* x, const nrtrack_reference& ref, double* u,
                      std::string* error) {
  nrtrack_error err{};
  if (vt_->step(self_, t, x, &ref, u, &err) == 0) return true;
  if (error) *error = err.message[0] ? err.message : "controller step failed";
  return false;
}

std::vector<nrtrack_counter> Controller::counters() const {
  const int n = vt_->counters(self_, nullptr, 0);
  std::vector<nrtrack_counter> out(n > 0 ? n : 0);
  if (n > 0) vt_->counters(self_, out.data(), n);
  return out;
}

}  // namespace nrtrack::plugins
