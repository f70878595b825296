// SPDX-License-Identifier: BSD-3-Clause
// cmd_replay.cpp — `nrtrack replay LOG`: a flight log turned into the numbers and pictures a
// user needs (docs/replay.md): how well it tracked, how long the controller took, how well the
// model predicts the vehicle, and what another controller would have commanded.
#include "subcommand.hpp"
#include <nrtrack/run/option_numbers.hpp>
#include <nrtrack/run/parallel_runs.hpp>
#include "replay.hpp"
#include <nrtrack/run/resolve.hpp>

#include <nrtrack/flightlog/readers.hpp>
#include <nrtrack/plot/run_plot.hpp>

#include <spdlog/spdlog.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>

namespace nrtrack::cli::replay {
namespace {

flightlog::FlightLog read(const Options& o) {
  flightlog::ReadOptions ro;
  ro.format = o.format;
  ro.mapping_path = o.mapping;
  ro.allow_damaged = o.allow_damaged;
  return flightlog::read_flight_log(o.log, ro);
}

// The NR lookahead of each vehicle's paper configuration: what its predictions are used for.
double default_lookahead(const flightlog::FlightLog& log) { return log.vehicle == "blimp" ? 1.2 : 0.8; }

void write_plot(const Options& o, const flightlog::FlightLog& log, const flightlog::Report& report,
                const Extras& extras) {
  plot::RunPlotOptions po;
  po.title = std::filesystem::path(log.path).filename().string() + " \u2014 " +
             (log.vehicle.empty() ? std::string("vehicle unknown") : log.vehicle) +
             (log.controller.empty() ? "" : ", " + log.controller) +
             (log.platform.empty() ? "" : " (" + log.platform + ")");
  po.reference_lead_s = log.reference_lead_s;
  char buf[160];
  if (report.has_tracking) {
    std::snprintf(buf, sizeof buf, "position RMSE %.5f m, yaw RMSE %.5f rad, combined RMSE %.5f",
                  report.tracking.rmse_position_m, report.tracking.rmse_yaw_rad, report.tracking.rmse_combined);
    po.notes.push_back(buf);
  } else {
    po.notes.push_back("no tracking figures: " + log.no_reference);
  }
  if (report.paper.rmse_blimp) {
    std::snprintf(buf, sizeof buf, "paper's blimp RMSE %.5f; compute %.3f \u00b1 %.3f ms (%s, rows 5..)",
                  *report.paper.rmse_blimp, report.paper.compute_ms.mean, report.paper.compute_ms.std,
                  report.paper.compute_column.c_str());
    po.notes.push_back(buf);
  } else if (report.paper.quad_clipped && report.paper.quad_clipped->defined && report.paper.quad_with_transients &&
             report.paper.quad_with_transients->defined) {
    std::snprintf(buf, sizeof buf, "paper's quadrotor RMSE %.5f clipped, %.5f with transients; compute %.3f \u00b1 %.3f ms",
                  report.paper.quad_clipped->rmse, report.paper.quad_with_transients->rmse,
                  report.paper.compute_ms.mean, report.paper.compute_ms.std);
    po.notes.push_back(buf);
  }
  if (extras.counterfactual) {
    po.alternative_inputs = extras.counterfactual->commands;
    po.alternative_label = extras.counterfactual->controller;
  }
  if (extras.twin) {  // drawn over the flight from its start row
    po.companion = &extras.twin->run.log;
    po.companion_label = "twin (" + extras.twin->controller + ")";
    po.companion_t0 = log.log.t[extras.twin->start_row];
  }
  plot::write_run_plot(log.log, o.plot, po);
}

// Every number in its documented range, and no option given where it cannot act.
void check_options(const Options& o) {
  if (o.lookahead_s && !(*o.lookahead_s > 0 && std::isfinite(*o.lookahead_s)))
    throw Failure("--lookahead must be a positive, finite time (got " + exact_number(*o.lookahead_s) + " s)");
  if (!o.model_fit && (o.lookahead_s || o.fit_stride != 1))
    throw Failure("--lookahead and --fit-stride go with --model-fit");
  if (o.controller.empty() && !o.twin) {
    if (!o.config.empty() || !o.sets.empty()) throw Failure("--config and --set go with --controller NAME");
    if (o.reset_each_row) throw Failure("--reset-each-row goes with --controller NAME");
    if (!o.commands_csv.empty()) throw Failure("--commands-csv needs --controller NAME");
  }
  if (!o.twin && !o.twin_sets.empty()) throw Failure("--twin-set goes with --twin");
  if (o.twin && (o.reset_each_row || !o.commands_csv.empty()))
    throw Failure("--reset-each-row and --commands-csv compare a controller on the logged states; "
                  "--twin flies it (give one of them)");
  if (!o.model_fit && o.controller.empty() && !o.twin &&
      (!o.vehicle.empty() || !o.vehicle_sets.empty() || !o.thrust_map.empty()))
    throw Failure("--vehicle, --vehicle-set and --thrust-map choose the model of --model-fit or "
                  "--controller; give one of those");
}

void run(const Options& o, const Globals& g) {
  if (o.topics) return list_topics(o);
  check_options(o);
  // Outputs before any work: writable, never the log or a config, never each other.
  const std::vector<std::string> inputs{o.log, o.mapping, o.config, o.vehicle};
  check_outputs({{"--plot", o.plot}, {"--commands-csv", o.commands_csv}}, inputs);
  const flightlog::FlightLog log = read(o);
  for (const auto& w : log.warnings) spdlog::debug("{}: {}", log.path, w);
  flightlog::Report report;
  try {
    report = flightlog::analyse(log);
  } catch (const runlog::LogError& e) {
    throw Failure(log.path + ": " + e.what(), kBadInput);
  }

  Extras extras;
  std::unique_ptr<plugins::Registry> registry;
  std::optional<VehicleSetup> vehicle;
  if (o.twin) {
    registry = open_registry(g);
    extras.twin = fly_twin(log, report, o, *registry);
  }
  if (o.model_fit || (!o.controller.empty() && !o.twin)) {
    const std::string spec = o.vehicle.empty() ? default_vehicle(log) : o.vehicle;
    if (spec.empty())
      throw Failure(log.path + ": the log does not say which vehicle flew; give --vehicle NAME|FILE.yaml");
    registry = open_registry(g);
    vehicle.emplace(make_vehicle(*registry, spec, o.vehicle_sets));
  }
  std::optional<ModelIo> io;
  if (vehicle) io = model_io(log, vehicle->vehicle, o.thrust_map);

  if (o.model_fit) {
    if (!io->usable) {
      extras.model_fit_unavailable = io->why_not;
    } else {
      const double lookahead = o.lookahead_s.value_or(default_lookahead(log));
      extras.model_fit = fit_model(log, vehicle->vehicle, *io, lookahead, o.fit_stride);
    }
  }
  if (!o.controller.empty() && !o.twin) {
    if (!io->usable) throw Failure(log.path + ": --controller cannot run on this log: " + io->why_not);
    if (!log.no_reference.empty()) throw Failure(log.path + ": --controller needs a reference: " + log.no_reference);
    auto setup = make_controller(*registry, o.controller, o.config, o.sets, *vehicle);
    extras.counterfactual = run_counterfactual(log, setup.controller, *io, o.reset_each_row);
    if (!o.commands_csv.empty()) write_commands_csv(log, *extras.counterfactual, o.commands_csv);
  }

  if (!o.plot.empty()) write_plot(o, log, report, extras);
  if (o.json) std::cout << report_json(log, report, extras) << "\n";
  else print_table(log, report, extras);
  // A log that gave nothing to measure is a failed replay, whatever was printed.
  if (log.log.rows() == 0) throw Failure(log.path + ": no data rows: nothing to replay", kRunFailed);
}

const Registration reg{"replay", 30, [](CLI::App& parent, Globals& g) {
  auto o = std::make_shared<Options>();
  auto* cmd = parent.add_subcommand(
      "replay", "Analyse a flight log: tracking, compute time, model fit, another controller's commands");
  cmd->add_option("log", o->log, "The log: the paper's blimp or quadrotor CSV, an nrtrack log, any CSV "
                                 "with --mapping, or a PX4 ULog")->required()->type_name("LOG");
  cmd->add_option("--format", o->format, "Force the reader: blimp-csv, quad-nr-csv, quad-mpc-csv, nrtrack, "
                                         "mapped-csv, ulog (default: detected)")->type_name("NAME");
  cmd->add_option("--mapping", o->mapping, "YAML column mapping for any other CSV (docs/replay.md)")
      ->type_name("FILE.yaml");
  cmd->add_flag("--json", o->json, "Print the report as JSON");
  cmd->add_option("--plot", o->plot, "Draw the flight: outputs against the reference, projections, "
                                     "compute time, inputs with limits")->type_name("FILE.svg|FILE.html");
  cmd->add_flag("--topics", o->topics, "List the topics, info and dropouts of a ULog and stop");
  cmd->add_flag("--allow-damaged", o->allow_damaged, "Replay the readable part of a damaged ULog");
  cmd->add_flag("--model-fit", o->model_fit, "Predict from each logged state with the logged inputs and "
                                             "report the prediction errors");
  cmd->add_option("--vehicle", o->vehicle, "Vehicle model for --model-fit / --controller (default: the "
                                           "log's; quadrotor hardware logs: quadrotor_hw)")->type_name("NAME|FILE");
  cmd->add_option("--vehicle-set", o->vehicle_sets, "Override a vehicle parameter, e.g. mass=2.0")
      ->type_name("KEY=VALUE");
  as_time_option(cmd->add_option("--lookahead", o->lookahead_s, "Model-fit prediction horizon "
                                 "(default: NR's, 1.2 s blimp, 0.8 s quadrotor)"), TimeUnit::kSeconds);
  as_count_option(cmd->add_option("--fit-stride", o->fit_stride, "Predict from every N-th row")
                      ->capture_default_str(), 1, SIZE_MAX);
  cmd->add_option("--thrust-map", o->thrust_map, "Throttle-to-thrust curve: holybro_x500v2, iris_sitl, "
                                                 "gz_x500_sitl (default: from the log's platform)")->type_name("NAME");
  cmd->add_option("--controller", o->controller, "Run this controller on each logged state and reference "
                                                 "(not applied) and compare its commands")->type_name("NAME");
  cmd->add_option("--config", o->config, "Controller config for --controller: an installed name "
                  "(nr-blimp-hardware) or a YAML file")->type_name("NAME|FILE");
  cmd->add_option("--set", o->sets, "Override a controller parameter")->type_name("KEY=VALUE");
  cmd->add_flag("--reset-each-row", o->reset_each_row, "Restart the controller at every row from the logged "
                                                       "previous input");
  cmd->add_option("--commands-csv", o->commands_csv, "Write the logged and the controller's commands per row")
      ->type_name("FILE.csv");
  cmd->add_flag("--twin", o->twin, "Fly the flight's twin: its reference, start, controller (--controller for "
                                   "another) and compute times, in the conditions estimated from the log; "
                                   "flight and twin side by side (docs/replay.md#flight-twin---twin)");
  cmd->add_option("--twin-set", o->twin_sets, "Override what the twin estimated or states, with a simulate "
                                              "option: wind=0,0,0.02, noise=0, gust=0, input-delay=0, plant=blimp")
      ->type_name("KEY=VALUE");
  cmd->callback([o, &g] { run(*o, g); });
}};

}  // namespace
}  // namespace nrtrack::cli::replay
