// cmd_simulate.cpp — `nrtrack simulate`: fly a controller on a vehicle along a trajectory and
// report tracking and compute statistics.
#include "resolve.hpp"
#include "simulate_run.hpp"
#include "suite.hpp"

#include <nrtrack/plot/run_plot.hpp>
#include <nrtrack/runlog/run_log.hpp>

#include <spdlog/spdlog.h>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <unistd.h>

namespace nrtrack::cli {
namespace {

struct CommandOptions {
  SimulateOptions run;
  std::map<std::string, CLI::Option*> run_options;  // by suite-file key, to see which were given
  bool list = false;
  std::string log, plot;
  bool json = false;
  SuiteCommand suite;
  std::string platform;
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

// Which of the run options the user typed (they override a suite file's values).
std::vector<std::string> given_keys(const CommandOptions& o) {
  std::vector<std::string> keys;
  for (const auto& [key, opt] : o.run_options)
    if (opt->count() > 0) keys.push_back(key);
  return keys;
}

void run_suite(CommandOptions& o, const Globals& g) {
  for (const char* k : {"vehicle", "controller", "trajectory", "config", "speed"})
    if (o.run_options.at(k)->count() > 0)
      throw Failure(std::string("--") + k + " does not go with --suite/--merge: the suite file "
                    "names its runs (edit a copy of it to change them)");
  if (!o.log.empty() || !o.plot.empty())
    throw Failure("--log and --plot are for a single run; a suite writes --report FILE.html");
  auto& c = o.suite;
  c.platform = o.platform;
  c.json = o.json;
  c.cli = o.run;
  c.cli_keys = given_keys(o);
  c.progress = !o.json && !g.quiet && isatty(STDERR_FILENO);
  if (!c.merge.empty()) {
    if (!c.suite.empty()) throw Failure("--merge takes the parts' results; give no --suite");
    return run_suite_command(c, nullptr);
  }
  auto registry = open_registry(g);
  run_suite_command(c, registry.get());
}

void run(CommandOptions& o, const Globals& g) {
  if (o.list) return list_trajectories();
  if (!o.suite.suite.empty() || !o.suite.merge.empty()) return run_suite(o, g);
  if (o.suite.jobs || !o.suite.shard.empty() || !o.suite.out.empty() || !o.suite.report.empty())
    throw Failure("--jobs, --shard, --out and --report go with --suite");
  auto registry = open_registry(g);
  std::optional<Platform> platform;
  if (!o.platform.empty() && o.platform != "none") platform = load_platform(o.platform);
  const bool show_progress = !o.json && !g.quiet && isatty(STDERR_FILENO);
  std::function<void(double, double)> progress;
  if (show_progress)
    progress = [](double t, double t_end) {
      std::fprintf(stderr, "\r  simulating %5.1f / %.1f s", t, t_end);
    };
  RunOutput out = simulate_run(o.run, *registry, platform ? &*platform : nullptr, progress);
  if (show_progress) std::fprintf(stderr, "\r%40s\r", "");

  if (!o.log.empty()) {
    try {
      runlog::write_csv(out.log, o.log);
    } catch (const runlog::LogError& e) {
      throw Failure(e.what(), kOutputFailed);
    }
  }
  if (!o.plot.empty()) {
    plot::RunPlotOptions popt;
    char line[160];
    const auto& m = out.tracking;
    std::snprintf(line, sizeof line,
                  "position RMSE %.4f m (clipped %.4f m), yaw RMSE %.4f rad, median step %.1f us",
                  m.rmse_position_m, m.rmse_position_clipped_m, m.rmse_yaw_rad, out.compute.median_us);
    popt.notes.push_back(line);
    if (out.diverged) popt.notes.push_back(out.message);
    try {
      plot::write_run_plot(out.log, o.plot, popt);
    } catch (const runlog::LogError& e) {
      throw Failure(e.what(), kOutputFailed);
    }
  }
  if (o.json) std::cout << out.json << "\n";
  else print_run_table(out);
  if (out.diverged) throw Failure(out.message, kRunFailed);
}

const Registration reg{"simulate", 10, [](CLI::App& parent, Globals& g) {
  auto o = std::make_shared<CommandOptions>();
  auto* cmd = parent.add_subcommand(
      "simulate", "Fly a controller on a simulated vehicle along a reference trajectory, or a "
                  "whole suite of runs (--suite)");
  auto& r = o->run;
  // A run option: also a suite-file key (docs/suites.md), so remember it by that key.
  auto add = [&](const std::string& key, auto& member, const std::string& help,
                 const std::string& alias = "") {
    CLI::Option* opt = cmd->add_option("--" + key + alias, member, help);
    o->run_options[key] = opt;
    return opt;
  };
  add("vehicle", r.vehicle,
      "Vehicle the controller models: a plugin name, an installed config name "
      "(quadrotor_hw) or a YAML file")->capture_default_str();
  add("controller", r.controller, "Controller plugin (nr, nmpc, fbl, ...)")->capture_default_str();
  add("config", r.config,
      "Controller config: an installed name (nr-blimp-hardware) or a YAML file (default: the "
      "installed configs/controllers/<controller>-<vehicle>.yaml)")->type_name("NAME|FILE");
  add("set", r.sets, "Override a controller parameter, e.g. --set alpha=20,20,20,10")
      ->type_name("KEY=VALUE");
  add("vehicle-set", r.vehicle_sets, "Override a vehicle model parameter, e.g. mass=1.6")
      ->type_name("KEY=VALUE");
  add("plant", r.plant,
      "Simulate a different vehicle than the controller's model (model mismatch): name or YAML")
      ->type_name("VEHICLE");
  add("plant-set", r.plant_sets, "Override a parameter of the simulated plant only")
      ->type_name("KEY=VALUE");
  add("trajectory", r.trajectory,
      "Reference: a name of the vehicle's set (see --list), set/name, or a YAML/CSV file", ",-t")
      ->capture_default_str();
  cmd->add_flag("--list", o->list, "List the built-in trajectories and exit");
  add("speed", r.speed, "Trajectory speed factor (2 = the papers' 2x variants)")
      ->capture_default_str();
  add("cushion", r.cushion, "Hover before and after the quadrotor trajectories, s "
      "(default: the set's, 8 s)")->type_name("S");
  add("duration", r.duration, "Simulated time, s (default: the trajectory's length)")
      ->type_name("S");
  add("plant-step", r.plant_step_ms, "Plant RK4 step, ms")->capture_default_str();
  add("seed", r.seed, "Seed for noise, gusts and platform compute times (same seed, same run)")
      ->capture_default_str();
  add("noise", r.noise,
      "Measurement noise standard deviation, one value for all states or one per state, in the "
      "states' units")->type_name("SIGMA[,...]");
  add("wind", r.wind, "Constant wind force on the vehicle, world frame (NED), N")
      ->type_name("FX,FY,FZ");
  add("gust", r.gust, "Gust force standard deviation per axis, N (Ornstein-Uhlenbeck)")
      ->capture_default_str();
  add("gust-tau", r.gust_tau, "Gust correlation time, s")->capture_default_str();
  add("input-delay", r.input_delay_ms, "Transport delay of every command, ms")
      ->capture_default_str();
  add("latency", r.latency,
      "Real-time emulation: FIXED_MS applies each command that long after its tick; "
      "'measured' uses the controller's measured compute time (times --cpu-scale). "
      "A controller still busy at a tick misses it and the last command stays.")
      ->type_name("FIXED_MS|measured");
  add("cpu-scale", r.cpu_scale,
      "With --latency measured: how many times slower the target CPU is than this one")
      ->capture_default_str();
  cmd->add_option("--platform", o->platform,
                  "The computer the controllers run on: an installed platform (paper-blimp-laptop, "
                  "paper-quadrotor-rpi4, this-machine) or a YAML file (docs/platforms.md); sets "
                  "compute time, architecture and power per controller")
      ->type_name("NAME|FILE");
  add("x0", r.x0, "Initial state (default: at rest on the reference's first point)")
      ->type_name("X1,...");
  add("u0", r.u0, "Initial input (default: the vehicle's equilibrium input)")->type_name("U1,...");
  cmd->add_option("--log", o->log, "Write the run as CSV (docs/log-format.md)")->type_name("FILE.csv");
  cmd->add_option("--plot", o->plot, "Draw the run: trajectory vs reference, errors, inputs with limits")
      ->type_name("FILE.svg|FILE.html");
  cmd->add_flag("--json", o->json, "Print the summary as JSON instead of a table");

  auto& su = o->suite;
  cmd->add_option("--suite", su.suite,
                  "Run every entry of a suite: an installed suite (paper-blimp, paper-quadrotor) or "
                  "a YAML file (docs/suites.md); the options above apply to every run")
      ->type_name("NAME|FILE");
  cmd->add_option("--jobs,-j", su.jobs, "Suite runs in parallel (default: all cores)")
      ->type_name("N")->check(CLI::NonNegativeNumber);
  cmd->add_option("--shard", su.shard,
                  "Run only entries I, I+N, I+2N, ... (1-based) of the suite; needs --out")
      ->type_name("I/N");
  cmd->add_option("--out", su.out, "Write this shard's results for --merge")->type_name("FILE.json");
  cmd->add_option("--merge", su.merge, "Print the combined result of shard files written by --out")
      ->type_name("PART.json ...")->expected(1, -1);
  cmd->add_option("--report", su.report,
                  "Write the suite's tables and figures as one self-contained HTML page")
      ->type_name("FILE.html");
  cmd->callback([o, &g] { run(*o, g); });
}};

}  // namespace
}  // namespace nrtrack::cli
