// cmd_simulate.cpp — `nrtrack simulate`: fly a controller on a vehicle along a trajectory and
// report tracking and compute statistics.
#include "metrics_json.hpp"
#include "resolve.hpp"

#include <nrtrack/metrics/metrics.hpp>
#include <nrtrack/plot/run_plot.hpp>
#include <nrtrack/runlog/run_log.hpp>
#include <nrtrack/sim/simulator.hpp>

#include <spdlog/spdlog.h>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <unistd.h>

namespace nrtrack::cli {
namespace {

struct SimulateOptions {
  std::string vehicle = "blimp";
  std::string plant;  // empty: the controller's vehicle
  std::string controller = "nr";
  std::string config;
  std::vector<std::string> sets, vehicle_sets, plant_sets;
  std::string trajectory = "circle_horz";
  bool list = false;
  double speed = 1.0;
  double cushion = -1.0;
  double duration = -1.0;
  double plant_step_ms = 1.0;
  uint64_t seed = 1;
  std::string noise, wind, x0, u0;
  double gust = 0.0, gust_tau = 2.0;
  double input_delay_ms = 0.0;
  std::string latency;
  double cpu_scale = 1.0;
  std::string log, plot;
  bool json = false;
};

void list_trajectories() {
  std::string set;
  for (const auto& t : trajectory::list()) {
    if (t.set != set) {
      std::printf("%s%s:\n", set.empty() ? "" : "\n", t.set.c_str());
      set = t.set;
    }
    std::printf("  %-18s %s\n", t.name.c_str(), t.description.c_str());
  }
  std::printf("\nAlso: a YAML file of waypoints or a CSV of samples (see docs/trajectories.md).\n");
}

sim::Options sim_options(const SimulateOptions& o, int nx, int nu) {
  sim::Options s;
  if (!(o.plant_step_ms > 0)) throw Failure("--plant-step must be positive");
  s.plant_step_s = o.plant_step_ms * 1e-3;
  s.duration_s = o.duration;
  s.seed = o.seed;
  if (!o.noise.empty()) {
    auto v = parse_numbers(o.noise, 0, "--noise");
    if (v.size() == 1) v.assign(nx, v[0]);
    if (static_cast<int>(v.size()) != nx)
      throw Failure("--noise: give 1 or " + std::to_string(nx) + " standard deviations");
    for (double d : v)
      if (d < 0) throw Failure("--noise: standard deviations must be non-negative");
    s.noise_std = v;
  }
  if (!o.wind.empty()) {
    const auto w = parse_numbers(o.wind, 3, "--wind");
    s.wind_force_n = {w[0], w[1], w[2]};
  }
  if (o.gust < 0 || !(o.gust_tau > 0)) throw Failure("--gust must be >= 0 and --gust-tau > 0");
  s.gust_std_n = o.gust;
  s.gust_tau_s = o.gust_tau;
  if (o.input_delay_ms < 0) throw Failure("--input-delay must be non-negative");
  s.input_delay_s = o.input_delay_ms * 1e-3;
  if (!o.latency.empty()) {
    if (o.latency == "measured") {
      s.latency.mode = sim::Latency::Mode::kMeasured;
    } else {
      const double ms = parse_numbers(o.latency, 1, "--latency")[0];
      if (ms < 0) throw Failure("--latency must be non-negative milliseconds or 'measured'");
      s.latency.mode = sim::Latency::Mode::kFixed;
      s.latency.fixed_s = ms * 1e-3;
    }
  }
  if (!(o.cpu_scale > 0)) throw Failure("--cpu-scale must be positive");
  s.latency.cpu_scale = o.cpu_scale;
  if (!o.x0.empty()) s.x0 = parse_numbers(o.x0, nx, "--x0");
  if (!o.u0.empty()) s.u0 = parse_numbers(o.u0, nu, "--u0");
  return s;
}

void print_table(const sim::Result& r, const metrics::Tracking& m, const metrics::Compute& c,
                 const std::string& vehicle, const std::string& controller,
                 const std::string& traj, double period) {
  std::printf("nrtrack simulate: %s on %s, trajectory %s\n", controller.c_str(), vehicle.c_str(),
              traj.c_str());
  std::printf("  simulated            %8.2f s, %zu ticks at %.0f Hz%s\n", r.t_end, r.ticks,
              1.0 / period, r.diverged ? "  ** STOPPED EARLY **" : "");
  std::printf("\n  tracking\n");
  std::printf("    position RMSE      %10.5f m\n", m.rmse_position_m);
  std::printf("    position RMSE      %10.5f m   (cushions/holds clipped)\n", m.rmse_position_clipped_m);
  std::printf("    yaw RMSE           %10.5f rad\n", m.rmse_yaw_rad);
  std::printf("    combined RMSE      %10.5f     (x, y, z, yaw together: the paper's blimp figure)\n",
              m.rmse_combined);
  std::printf("    max position error %10.5f m\n", m.max_position_error_m);
  std::printf("    input saturated    %9.2f %%   of ticks\n", 100.0 * m.saturation_fraction);
  std::printf("\n  controller compute (wall clock per step)\n");
  std::printf("    median %.2f us, mean %.2f us, p99 %.2f us, max %.2f us over %zu steps\n",
              c.median_us, c.mean_us, c.p99_us, c.max_us, c.samples);
  std::printf("    deadline misses    %zu   (period %.1f ms)\n", r.deadline_misses, period * 1e3);
  if (!r.counters.empty()) {
    std::printf("    events             ");
    for (size_t i = 0; i < r.counters.size(); ++i)
      std::printf("%s%s %g", i ? ", " : "", r.counters[i].name, r.counters[i].value);
    std::printf("\n");
  }
}

void run(const SimulateOptions& o, const Globals& g) {
  if (o.list) return list_trajectories();
  auto registry = open_registry(g);
  auto model = make_vehicle(*registry, o.vehicle, o.vehicle_sets);
  std::optional<VehicleSetup> plant_setup;
  if (!o.plant.empty() || !o.plant_sets.empty())
    plant_setup.emplace(make_vehicle(*registry, o.plant.empty() ? o.vehicle : o.plant, o.plant_sets));
  const auto& plant = plant_setup ? plant_setup->vehicle : model.vehicle;
  if (plant.nx() != model.vehicle.nx() || plant.nu() != model.vehicle.nu())
    throw Failure("--plant '" + plant.name() + "' has a different state or input size than the "
                  "controller's model '" + model.vehicle.name() + "'");
  auto ctrl = make_controller(*registry, o.controller, o.config, o.sets, model);

  trajectory::Options topt;
  if (!(o.speed > 0)) throw Failure("--speed must be positive");
  topt.speed = o.speed;
  if (o.cushion >= 0) topt.cushion_s = o.cushion;
  auto traj = make_trajectory(o.trajectory, model.vehicle.info().trajectory_set, topt);

  auto sopt = sim_options(o, plant.nx(), plant.nu());
  const bool show_progress = !o.json && !g.quiet && isatty(STDERR_FILENO);
  if (show_progress)
    sopt.progress = [](double t, double t_end) {
      std::fprintf(stderr, "\r  simulating %5.1f / %.1f s", t, t_end);
    };
  sim::Result res;
  try {
    res = sim::simulate(plant, ctrl.controller, *traj, sopt);
  } catch (const plugins::PluginError& e) {
    throw Failure(e.what(), kRunFailed);
  } catch (const std::runtime_error& e) {
    throw Failure(e.what());
  }
  if (show_progress) std::fprintf(stderr, "\r%40s\r", "");

  auto& log = res.log;
  log.metadata["vehicle"] = model.vehicle.name();
  log.metadata["vehicle_config"] = model.config_path.empty() ? "defaults" : model.config_path;
  log.metadata["plant"] = plant.name();
  log.metadata["controller"] = ctrl.controller.name();
  log.metadata["controller_config"] = ctrl.config_path.empty() ? "defaults" : ctrl.config_path;
  log.metadata["trajectory"] = traj->name();
  log.metadata["speed"] = std::to_string(o.speed);
  log.metadata["seed"] = std::to_string(o.seed);
  log.metadata["period_s"] = std::to_string(ctrl.controller.period());
  log.metadata["nrtrack_version"] = NRTRACK_VERSION;

  const auto m = metrics::tracking(log, traj->track_begin(), traj->track_end());
  std::vector<double> solve_us;
  solve_us.reserve(log.rows());
  for (auto ns : log.solve_ns)
    if (ns >= 0) solve_us.push_back(1e-3 * static_cast<double>(ns));
  const double period = ctrl.controller.period();
  auto c = metrics::compute(std::move(solve_us), 0.0);
  c.deadline_misses = res.deadline_misses;

  if (!o.log.empty()) {
    try {
      runlog::write_csv(log, o.log);
    } catch (const runlog::LogError& e) {
      throw Failure(e.what(), kOutputFailed);
    }
  }
  if (!o.plot.empty()) {
    plot::RunPlotOptions popt;
    char line[160];
    std::snprintf(line, sizeof line,
                  "position RMSE %.4f m (clipped %.4f m), yaw RMSE %.4f rad, median step %.1f us",
                  m.rmse_position_m, m.rmse_position_clipped_m, m.rmse_yaw_rad, c.median_us);
    popt.notes.push_back(line);
    if (res.diverged) popt.notes.push_back(res.message);
    try {
      plot::write_run_plot(log, o.plot, popt);
    } catch (const runlog::LogError& e) {
      throw Failure(e.what(), kOutputFailed);
    }
  }

  if (o.json) {
    JsonWriter j;
    j.begin_object()
        .field("vehicle", model.vehicle.name())
        .field("controller", ctrl.controller.name())
        .field("trajectory", traj->name())
        .field("duration_s", res.t_end)
        .field("diverged", res.diverged);
    if (res.diverged) j.field("message", res.message);
    j.key("metrics").begin_object();
    write_tracking_fields(j, m);
    j.end_object();
    j.key("compute").begin_object();
    write_compute_fields(j, c);
    j.end_object();
    j.key("events").begin_object();
    for (const auto& e : res.counters) j.field(e.name, e.value);
    j.end_object().end_object();
    std::cout << j.str() << "\n";
  } else {
    print_table(res, m, c, model.vehicle.name(), ctrl.controller.name(), traj->name(), period);
  }
  if (res.diverged) throw Failure(res.message, kRunFailed);
}

const Registration reg{"simulate", 10, [](CLI::App& parent, Globals& g) {
  auto o = std::make_shared<SimulateOptions>();
  auto* cmd = parent.add_subcommand(
      "simulate", "Fly a controller on a simulated vehicle along a reference trajectory");
  cmd->add_option("--vehicle", o->vehicle,
                  "Vehicle the controller models: a plugin name, an installed config name "
                  "(quadrotor_hw) or a YAML file")->capture_default_str();
  cmd->add_option("--controller", o->controller, "Controller plugin (nr, nmpc, fbl, ...)")
      ->capture_default_str();
  cmd->add_option("--config", o->config,
                  "Controller YAML (default: the installed configs/controllers/<controller>-<vehicle>.yaml)")
      ->type_name("FILE");
  cmd->add_option("--set", o->sets, "Override a controller parameter, e.g. --set alpha=20,20,20,10")
      ->type_name("KEY=VALUE");
  cmd->add_option("--vehicle-set", o->vehicle_sets, "Override a vehicle model parameter, e.g. mass=1.6")
      ->type_name("KEY=VALUE");
  cmd->add_option("--plant", o->plant,
                  "Simulate a different vehicle than the controller's model (model mismatch): "
                  "name or YAML")->type_name("VEHICLE");
  cmd->add_option("--plant-set", o->plant_sets, "Override a parameter of the simulated plant only")
      ->type_name("KEY=VALUE");
  cmd->add_option("--trajectory,-t", o->trajectory,
                  "Reference: a name of the vehicle's set (see --list), set/name, or a YAML/CSV file")
      ->capture_default_str();
  cmd->add_flag("--list", o->list, "List the built-in trajectories and exit");
  cmd->add_option("--speed", o->speed, "Trajectory speed factor (2 = the papers' 2x variants)")
      ->capture_default_str();
  cmd->add_option("--cushion", o->cushion, "Hover before and after the quadrotor trajectories, s "
                  "(default: the set's, 8 s)")->type_name("S");
  cmd->add_option("--duration", o->duration, "Simulated time, s (default: the trajectory's length)")
      ->type_name("S");
  cmd->add_option("--plant-step", o->plant_step_ms, "Plant RK4 step, ms")->capture_default_str();
  cmd->add_option("--seed", o->seed, "Seed for noise and gusts (same seed, same run)")->capture_default_str();
  cmd->add_option("--noise", o->noise,
                  "Measurement noise standard deviation, one value for all states or one per "
                  "state, in the states' units")->type_name("SIGMA[,...]");
  cmd->add_option("--wind", o->wind, "Constant wind force on the vehicle, world frame (NED), N")
      ->type_name("FX,FY,FZ");
  cmd->add_option("--gust", o->gust, "Gust force standard deviation per axis, N (Ornstein-Uhlenbeck)")
      ->capture_default_str();
  cmd->add_option("--gust-tau", o->gust_tau, "Gust correlation time, s")->capture_default_str();
  cmd->add_option("--input-delay", o->input_delay_ms, "Transport delay of every command, ms")
      ->capture_default_str();
  cmd->add_option("--latency", o->latency,
                  "Real-time emulation: FIXED_MS applies each command that long after its tick; "
                  "'measured' uses the controller's measured compute time (times --cpu-scale). "
                  "A controller still busy at a tick misses it and the last command stays.")
      ->type_name("FIXED_MS|measured");
  cmd->add_option("--cpu-scale", o->cpu_scale,
                  "With --latency measured: how many times slower the target CPU is than this one")
      ->capture_default_str();
  cmd->add_option("--log", o->log, "Write the run as CSV (docs/log-format.md)")->type_name("FILE.csv");
  cmd->add_option("--plot", o->plot, "Draw the run: trajectory vs reference, errors, inputs with limits")
      ->type_name("FILE.svg|FILE.html");
  cmd->add_flag("--json", o->json, "Print the summary as JSON instead of a table");
  cmd->add_option("--x0", o->x0, "Initial state (default: at rest on the reference's first point)")
      ->type_name("X1,...");
  cmd->add_option("--u0", o->u0, "Initial input (default: the vehicle's equilibrium input)")
      ->type_name("U1,...");
  cmd->callback([o, &g] { run(*o, g); });
}};

}  // namespace
}  // namespace nrtrack::cli
