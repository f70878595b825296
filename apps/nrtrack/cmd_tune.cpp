// cmd_tune.cpp — `nrtrack tune alpha`: sweep NR's speed-up factor alpha, keeping the ratios
// between its channels, and report the tracking error against it (the paper's sensitivity
// study). Diverging runs are reported, not fatal.
#include "json_writer.hpp"
#include "resolve.hpp"

#include <nrtrack/metrics/metrics.hpp>
#include <nrtrack/sim/simulator.hpp>

#include <spdlog/spdlog.h>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <unistd.h>

namespace nrtrack::cli {
namespace {

struct TuneOptions {
  std::string vehicle = "quadrotor";
  std::string controller = "nr";
  std::string config;
  std::vector<std::string> sets;
  std::string trajectory = "circle_horz";
  double speed = 1.0;
  double from = 0.25, to = 4.0;
  int points = 9;
  bool linear = false;
  uint64_t seed = 1;
  std::string noise;
  bool json = false;
  std::string csv;
};

struct TunePoint {
  double scale;
  std::vector<double> alpha;
  bool diverged;
  double t_end;
  metrics::Tracking m;
};

void run(const TuneOptions& o, const Globals& g) {
  if (!(o.from > 0) || !(o.to > o.from) || o.points < 2)
    throw Failure("tune alpha: need 0 < --from < --to and --points >= 2");
  auto registry = open_registry(g);
  auto model = make_vehicle(*registry, o.vehicle);
  // The base alpha is whatever the config (plus --set) says.
  auto base = make_controller(*registry, o.controller, o.config, o.sets, model);
  const auto alpha0 = base.params.get("alpha");
  if (alpha0.empty()) throw Failure("controller '" + o.controller + "' has no 'alpha' parameter");
  trajectory::Options topt;
  topt.speed = o.speed;
  auto traj = make_trajectory(o.trajectory, model.vehicle.info().trajectory_set, topt);
  sim::Options sopt;
  sopt.seed = o.seed;
  if (!o.noise.empty()) {
    auto v = parse_numbers(o.noise, 0, "--noise");
    if (v.size() == 1) v.assign(model.vehicle.nx(), v[0]);
    if (static_cast<int>(v.size()) != model.vehicle.nx())
      throw Failure("--noise: give 1 or " + std::to_string(model.vehicle.nx()) + " values");
    sopt.noise_std = v;
  }

  std::vector<TunePoint> points;
  const bool tty = !o.json && !g.quiet && isatty(STDERR_FILENO);
  for (int i = 0; i < o.points; ++i) {
    const double f = static_cast<double>(i) / (o.points - 1);
    const double scale = o.linear ? o.from + f * (o.to - o.from)
                                  : o.from * std::pow(o.to / o.from, f);
    std::vector<double> alpha(alpha0);
    std::string set = "alpha=";
    for (size_t k = 0; k < alpha.size(); ++k) {
      alpha[k] *= scale;
      set += (k ? "," : "") + std::to_string(alpha[k]);
    }
    auto sets = o.sets;
    sets.push_back(set);
    auto ctrl = make_controller(*registry, o.controller, o.config, sets, model);
    if (tty) std::fprintf(stderr, "\r  tune alpha: run %d/%d (scale %.3g)   ", i + 1, o.points, scale);
    else spdlog::info("tune alpha: run {}/{} (scale {:.3g})", i + 1, o.points, scale);
    const auto res = sim::simulate(model.vehicle, ctrl.controller, *traj, sopt);
    points.push_back({scale, alpha, res.diverged, res.t_end,
                      metrics::tracking(res.log, traj->track_begin(), traj->track_end())});
  }
  if (tty) std::fprintf(stderr, "\r%60s\r", "");

  const TunePoint* best = nullptr;
  for (const auto& p : points)
    if (!p.diverged && (!best || p.m.rmse_position_clipped_m < best->m.rmse_position_clipped_m)) best = &p;

  if (!o.csv.empty()) {
    std::string text = "scale,alpha,diverged,rmse_position_m,rmse_position_clipped_m,rmse_yaw_rad,rmse_combined\n";
    for (const auto& p : points) {
      char buf[256];
      std::string a;
      for (size_t k = 0; k < p.alpha.size(); ++k) a += (k ? " " : "") + std::to_string(p.alpha[k]);
      std::snprintf(buf, sizeof buf, "%.6g,%s,%d,%.8g,%.8g,%.8g,%.8g\n", p.scale, a.c_str(),
                    p.diverged ? 1 : 0, p.m.rmse_position_m, p.m.rmse_position_clipped_m,
                    p.m.rmse_yaw_rad, p.m.rmse_combined);
      text += buf;
    }
    write_file_atomically(o.csv, text);
  }
  if (o.json) {
    JsonWriter j;
    j.begin_object().field("vehicle", model.vehicle.name()).field("controller", o.controller)
        .field("trajectory", traj->name());
    j.key("points").begin_array();
    for (const auto& p : points) {
      j.begin_object().field("scale", p.scale).array("alpha", p.alpha).field("diverged", p.diverged)
          .field("rmse_position_m", p.m.rmse_position_m)
          .field("rmse_position_clipped_m", p.m.rmse_position_clipped_m)
          .field("rmse_yaw_rad", p.m.rmse_yaw_rad).field("rmse_combined", p.m.rmse_combined)
          .end_object();
    }
    j.end_array();
    if (best) j.field("best_scale", best->scale);
    j.end_object();
    std::cout << j.str() << "\n";
    return;
  }
  std::printf("tune alpha: %s on %s, %s (alpha = scale x [", o.controller.c_str(),
              model.vehicle.name().c_str(), traj->name().c_str());
  for (size_t k = 0; k < alpha0.size(); ++k) std::printf("%s%g", k ? ", " : "", alpha0[k]);
  std::printf("])\n\n%8s  %-28s %14s %14s %12s\n", "scale", "alpha", "pos RMSE m", "clipped m", "yaw rad");
  for (const auto& p : points) {
    std::string a;
    for (size_t k = 0; k < p.alpha.size(); ++k) {
      char buf[16];
      std::snprintf(buf, sizeof buf, "%s%.3g", k ? "," : "", p.alpha[k]);
      a += buf;
    }
    if (p.diverged)
      std::printf("%8.3g  %-28s %14s   (diverged at %.1f s)\n", p.scale, a.c_str(), "-", p.t_end);
    else
      std::printf("%8.3g  %-28s %14.5f %14.5f %12.5f%s\n", p.scale, a.c_str(), p.m.rmse_position_m,
                  p.m.rmse_position_clipped_m, p.m.rmse_yaw_rad, &p == best ? "  <- best" : "");
  }
}

const Registration reg{"tune", 20, [](CLI::App& parent, Globals& g) {
  auto* tune = parent.add_subcommand("tune", "Parameter sweeps");
  tune->require_subcommand(1);
  auto o = std::make_shared<TuneOptions>();
  auto* cmd = tune->add_subcommand(
      "alpha", "Sweep the speed-up factor alpha (all channels scaled together) and report RMSE");
  cmd->add_option("--vehicle", o->vehicle, "Vehicle plugin, config name or YAML")->capture_default_str();
  cmd->add_option("--controller", o->controller, "Controller with an 'alpha' parameter")->capture_default_str();
  cmd->add_option("--config", o->config, "Controller YAML (default: the installed paper config)")->type_name("FILE");
  cmd->add_option("--set", o->sets, "Override a controller parameter")->type_name("KEY=VALUE");
  cmd->add_option("--trajectory,-t", o->trajectory, "Reference trajectory")->capture_default_str();
  cmd->add_option("--speed", o->speed, "Trajectory speed factor")->capture_default_str();
  cmd->add_option("--from", o->from, "Smallest scale of the config's alpha")->capture_default_str();
  cmd->add_option("--to", o->to, "Largest scale of the config's alpha")->capture_default_str();
  cmd->add_option("--points", o->points, "Number of runs")->capture_default_str();
  cmd->add_flag("--linear", o->linear, "Space the scales linearly (default: geometrically)");
  cmd->add_option("--seed", o->seed, "Seed for --noise")->capture_default_str();
  cmd->add_option("--noise", o->noise, "Measurement noise std, one or nx values")->type_name("SIGMA[,...]");
  cmd->add_option("--csv", o->csv, "Also write the sweep as CSV")->type_name("FILE");
  cmd->add_flag("--json", o->json, "Print {points: [{scale, alpha, diverged, rmse_*}], best_scale}");
  cmd->callback([o, &g] { run(*o, g); });
}};

}  // namespace
}  // namespace nrtrack::cli
