// SPDX-License-Identifier: BSD-3-Clause
// cmd_model.cpp — `nrtrack model eval`: the vehicle model and its exact Jacobians at a point.
#include "subcommand.hpp"
#include <nrtrack/run/json_writer.hpp>
#include <nrtrack/run/resolve.hpp>

#include <cstdio>
#include <iostream>

namespace nrtrack::cli {
namespace {

struct ModelEvalOptions {
  std::string vehicle = "blimp";
  std::vector<std::string> vehicle_sets;
  std::string x, u;
  bool json = false;
};

void run(const ModelEvalOptions& o, const Globals& g) {
  auto registry = open_registry(g);
  auto setup = make_vehicle(*registry, o.vehicle, o.vehicle_sets);
  const auto& v = setup.vehicle;
  const int nx = v.nx(), nu = v.nu();
  std::vector<double> x(nx, 0.0), u(nu, 0.0);
  if (!o.x.empty()) x = parse_numbers(o.x, nx, "--x");
  if (!o.u.empty()) u = parse_numbers(o.u, nu, "--u");
  std::vector<double> xdot(nx), A(nx * nx), B(nx * nu);
  v.jacobian(x.data(), u.data(), xdot.data(), A.data(), B.data());  // column-major
  if (o.json) {
    JsonWriter j;
    j.begin_object().array("xdot", xdot);
    j.key("dfdx").begin_array();
    for (int r = 0; r < nx; ++r) {
      j.begin_array();
      for (int c = 0; c < nx; ++c) j.value(A[c * nx + r]);
      j.end_array();
    }
    j.end_array().key("dfdu").begin_array();
    for (int r = 0; r < nx; ++r) {
      j.begin_array();
      for (int c = 0; c < nu; ++c) j.value(B[c * nx + r]);
      j.end_array();
    }
    j.end_array().end_object();
    std::cout << j.str() << "\n";
    return;
  }
  const auto& info = v.info();
  std::printf("%s: f(x, u) and exact Jacobians (forward-mode AD)\n\n", v.name().c_str());
  std::printf("%-8s %14s %14s   d/dt\n", "state", "x", "xdot");
  for (int i = 0; i < nx; ++i)
    std::printf("%-8s %14.8g %14.8g   %s\n", info.state_names[i], x[i], xdot[i],
                info.state_units ? info.state_units[i] : "");
  std::printf("\ninput:");
  for (int i = 0; i < nu; ++i) std::printf(" %s=%g", info.input_names[i], u[i]);
  std::printf("\n\ndf/dx (rows: state derivatives)\n%8s", "");
  for (int c = 0; c < nx; ++c) std::printf(" %10s", info.state_names[c]);
  std::printf("\n");
  for (int r = 0; r < nx; ++r) {
    std::printf("%-8s", info.state_names[r]);
    for (int c = 0; c < nx; ++c) std::printf(" %10.4g", A[c * nx + r]);
    std::printf("\n");
  }
  std::printf("\ndf/du\n%8s", "");
  for (int c = 0; c < nu; ++c) std::printf(" %10s", info.input_names[c]);
  std::printf("\n");
  for (int r = 0; r < nx; ++r) {
    std::printf("%-8s", info.state_names[r]);
    for (int c = 0; c < nu; ++c) std::printf(" %10.4g", B[c * nx + r]);
    std::printf("\n");
  }
}

const Registration reg{"model", 40, [](CLI::App& parent, Globals& g) {
  auto* model = parent.add_subcommand("model", "Inspect vehicle models");
  model->require_subcommand(1);
  auto o = std::make_shared<ModelEvalOptions>();
  auto* eval = model->add_subcommand("eval", "Evaluate f(x, u), df/dx and df/du at one point");
  eval->add_option("--vehicle", o->vehicle, "Vehicle plugin, installed config name or YAML file")
      ->capture_default_str();
  // --vehicle-set, as in every command: --set is a controller's parameter everywhere.
  eval->add_option("--vehicle-set", o->vehicle_sets, "Override a vehicle model parameter, e.g. mass=1.6")
      ->type_name("KEY=VALUE");
  eval->add_option("--x", o->x, "State, nx comma-separated values in the vehicle's state order "
                   "(default zeros)")->type_name("X1,...");
  eval->add_option("--u", o->u, "Input, nu comma-separated values (default zeros)")->type_name("U1,...");
  eval->add_flag("--json", o->json, "Print {\"xdot\", \"dfdx\", \"dfdu\"} (rows = state derivatives)");
  eval->callback([o, &g] { run(*o, g); });
}};

}  // namespace
}  // namespace nrtrack::cli
