// SPDX-License-Identifier: BSD-3-Clause
// cmd_simulate.cpp — `nrtrack simulate`: fly a controller on a vehicle along a trajectory and
// report tracking and compute statistics.
#include "subcommand.hpp"
#include <nrtrack/run/option_numbers.hpp>
#include <nrtrack/run/parallel_runs.hpp>
#include <nrtrack/run/resolve.hpp>
#include <nrtrack/run/simulate_run.hpp>
#include "suite.hpp"
#include <nrtrack/run/terminal_text.hpp>

#include <nrtrack/plot/run_plot.hpp>
#include <nrtrack/runlog/run_log.hpp>

#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include <spdlog/spdlog.h>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <optional>
#include <unistd.h>

namespace nrtrack::cli {
namespace {

struct CommandOptions {
  SimulateOptions run;
  std::string rerun;  // a log whose recorded options are the starting point
  bool force = false;  // rerun even when a file the log recorded changed
  std::map<std::string, CLI::Option*> run_options;  // by suite-file key, to see which were given
  bool list = false;
  std::string log, plot;
  bool json = false;
  SuiteCommand suite;
  std::string platform;
};

void list_trajectories(const Globals& g) {
  std::string set;
  for (const auto& t : trajectory::list()) {
    if (t.set != set) {
      std::printf("%s%s:\n", set.empty() ? "" : "\n", t.set.c_str());
      set = t.set;
    }
    std::printf("  %-18s %s\n", t.name.c_str(), t.description.c_str());
  }
  // Those a vehicle plugin ships (trajectories/<name>.yaml in its folder).
  const auto registry = open_registry(g);
  for (const auto& p : registry->plugins()) {
    if (p.desc->kind != NRTRACK_KIND_VEHICLE) continue;
    const auto names = shipped_trajectories(p);
    if (names.empty()) continue;
    std::printf("\nshipped by vehicle %s:\n", terminal_safe(p.desc->name).c_str());
    for (const auto& n : names) std::printf("  %s\n", terminal_safe(n).c_str());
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
  for (const char* k : {"vehicle", "controller", "trajectory", "config", "speed", "pil"})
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
    // The merged runs were flown already: an option that would shape them cannot act.
    const std::string given = !c.cli_keys.empty()    ? "--" + c.cli_keys[0]
                              : !c.platform.empty() ? "--platform"
                              : c.jobs              ? "--jobs"
                                                    : "";
    if (!given.empty())
      throw Failure(given + " does not go with --merge: the parts were run with their own options "
                    "(give them to each --shard run)");
    return run_suite_command(c, nullptr);
  }
  auto registry = open_registry(g);
  run_suite_command(c, registry.get());
}

// --rerun LOG: the options the log recorded (option.<key> metadata), then what the command
// line gives on top. A log is data: it never names a process to start (a PIL run reruns with
// --pil given again here), and the files it recorded are checked against their fingerprints.
RerunCheck apply_rerun(CommandOptions& o) {
  const runlog::RunLog log = runlog::read_csv(o.rerun);
  SimulateOptions recorded;
  bool any = false;
  std::string recorded_pil;
  for (const auto& [key, value] : log.metadata) {
    if (!key.starts_with("option.")) continue;
    any = true;
    YAML::Node list(YAML::NodeType::Sequence);
    try {
      for (const auto& v : nlohmann::json::parse(value)) list.push_back(v.get<std::string>());
    } catch (const nlohmann::json::exception&) {
      throw Failure(o.rerun + ": metadata '" + key + "' is not a list of option values");
    }
    const std::string name = key.substr(7);
    if (list.size() == 0) throw Failure(o.rerun + ": metadata '" + key + "' is an empty list");
    if (name == "platform") {
      if (o.platform.empty()) o.platform = list[0].as<std::string>();
      continue;
    }
    if (name == "pil") {
      recorded_pil = list[0].as<std::string>();
      continue;
    }
    set_simulate_option(recorded, name, list.size() == 1 && name != "set" && name != "vehicle-set" &&
                                            name != "plant-set" ? list[0] : list,
                        o.rerun + ": metadata '" + key + "'");
  }
  if (!any) throw Failure(o.rerun + ": the log records no run options (written by an older nrtrack, "
                          "or not by simulate)");
  const bool pil_given = o.run_options.at("pil")->count() > 0;
  const bool controller_given = o.run_options.at("controller")->count() > 0;
  if (!recorded_pil.empty() && !pil_given && !controller_given)
    throw Failure(o.rerun + ": the run was flown with --pil '" + recorded_pil + "'; a log never starts a "
                  "process: give the command yourself (--rerun LOG --pil COMMAND) or fly a plugin "
                  "(--controller NAME)");
  if (controller_given) recorded.mcu_hz.reset(), recorded.pil_timeout.reset();  // they belong to the process
  for (const auto& key : given_keys(o)) copy_simulate_option(recorded, o.run, key);
  o.run = recorded;
  RerunCheck check{o.rerun, {}, o.force, {}};
  if (auto it = log.metadata.find("isa"); it != log.metadata.end()) check.isa = it->second;
  for (const auto& key : file_fingerprint_keys())
    if (auto it = log.metadata.find(key); it != log.metadata.end()) check.fingerprints[key] = it->second;
  return check;
}

void run(CommandOptions& o, const Globals& g) {
  if (o.list) return list_trajectories(g);
  if (o.run_options.at("pil")->count() > 0 && o.run_options.at("controller")->count() > 0)
    throw Failure("--pil and --controller both name the controller; give one of them");
  std::optional<RerunCheck> rerun;
  if (!o.rerun.empty()) {
    if (!o.suite.suite.empty() || !o.suite.merge.empty()) throw Failure("--rerun repeats one run; not with --suite/--merge");
    rerun = apply_rerun(o);
  } else if (o.force) {
    throw Failure("--force goes with --rerun (it reruns a log whose files changed)");
  }
  if (!o.suite.suite.empty() || !o.suite.merge.empty()) return run_suite(o, g);
  if (o.suite.jobs || !o.suite.shard.empty() || !o.suite.out.empty() || !o.suite.report.empty())
    throw Failure("--jobs, --shard, --out and --report go with --suite");
  // Outputs before any work: writable, never an input, never each other.
  const std::vector<std::string> inputs{o.run.trajectory, o.run.config, o.run.vehicle, o.run.plant, o.platform};
  check_outputs({{"--log", o.log}, {"--plot", o.plot}}, inputs);
  auto registry = open_registry(g);
  std::optional<Platform> platform;
  if (!o.platform.empty() && o.platform != "none") platform = load_platform(o.platform);
  const bool show_progress = !o.json && !g.quiet && isatty(STDERR_FILENO);
  std::function<void(double, double)> progress;
  if (show_progress)
    progress = [](double t, double t_end) {
      std::fprintf(stderr, "\r  simulating %5.1f / %.1f s", t, t_end);
    };
  RunOutput out = simulate_run(o.run, *registry, platform ? &*platform : nullptr, progress,
                               rerun ? &*rerun : nullptr);
  if (show_progress) std::fprintf(stderr, "\r%40s\r", "");

  if (!o.log.empty()) runlog::write_csv(out.log, o.log);
  if (!o.plot.empty()) {
    plot::RunPlotOptions popt;
    char line[160];
    const auto& m = out.tracking;
    std::snprintf(line, sizeof line,
                  "position RMSE %.4f m (clipped %.4f m), yaw RMSE %.4f rad, median step %.1f us",
                  m.rmse_position_m, m.rmse_position_clipped_m, m.rmse_yaw_rad, out.compute.median_us);
    popt.notes.push_back(line);
    if (out.diverged) popt.notes.push_back(out.message);
    plot::write_run_plot(out.log, o.plot, popt);
  }
  if (o.json) std::cout << run_json(out) << "\n";
  else print_run_table(out);
  if (out.diverged) throw Failure(out.message, kRunFailed);
}

const Registration reg{"simulate", 10, [](CLI::App& parent, Globals& g) {
  auto o = std::make_shared<CommandOptions>();
  auto* cmd = parent.add_subcommand(
      "simulate", "Fly a controller on a simulated vehicle along a reference trajectory, or a "
                  "whole suite of runs (--suite)");
  o->run_options = add_run_options(cmd, o->run);
  cmd->add_flag("--list", o->list, "List the built-in trajectories and exit");
  cmd->add_option("--platform", o->platform,
                  "The computer the controllers run on: an installed platform (paper-blimp-laptop, "
                  "paper-quadrotor-rpi4, this-machine) or a YAML file (docs/platforms.md); sets "
                  "compute time, architecture and power per controller")
      ->type_name("NAME|FILE");
  cmd->add_option("--log", o->log, "Write the run as CSV (docs/log-format.md)")->type_name("FILE.csv");
  cmd->add_option("--plot", o->plot, "Draw the run: trajectory vs reference, errors, inputs with limits")
      ->type_name("FILE.svg|FILE.html");
  cmd->add_flag("--json", o->json, "Print the summary as JSON instead of a table");
  cmd->add_option("--rerun", o->rerun,
                  "Repeat the run a log recorded (its options; any given here apply on top)")
      ->type_name("LOG.csv");
  cmd->add_flag("--force", o->force,
                "With --rerun: fly even when a file the log recorded (trajectory, configs, platform) "
                "has changed since (its fingerprint differs); without it such a rerun is refused");

  auto& su = o->suite;
  cmd->add_option("--suite", su.suite,
                  "Run every entry of a suite: an installed suite (paper-blimp, paper-quadrotor) or "
                  "a YAML file (docs/suites.md); the options above apply to every run")
      ->type_name("NAME|FILE");
  as_count_option(cmd->add_option("--jobs,-j", su.jobs, "Suite runs in parallel, 0 to " +
                                  std::to_string(kMaxJobs) + " (default or 0: all cores)")
                      ->type_name("N"), 0, kMaxJobs);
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
