// SPDX-License-Identifier: BSD-3-Clause
// cmd_tune.cpp — `nrtrack tune alpha|lookahead|map|merge`: sweep NR's speed-up alpha (all
// channels or one), its lookahead T, or both on a grid; classify every point; find the stable
// interval, the plateau and the best point; or search alpha (and T) with NLopt (--optimize) and
// write the configuration found (docs/tune.md).
#include "subcommand.hpp"
#include <nrtrack/run/option_numbers.hpp>
#include <nrtrack/run/resolve.hpp>
#include "shard_file.hpp"
#include "tune.hpp"
#include "tune_output.hpp"

#include <nlopt.hpp>
#include <spdlog/spdlog.h>

#include <charconv>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <unistd.h>

namespace nrtrack::cli::tune {
namespace {

struct Command {
  std::string kind;  // alpha, lookahead, map
  SimulateOptions run;
  std::map<std::string, CLI::Option*> run_options;
  std::vector<std::string> trajectories{"circle_horz"};
  // Unset: the kind's default (a value given is checked, never replaced by the default).
  std::optional<double> from, to, t_from, t_to;
  std::optional<int> points, t_points;
  bool linear = false;
  std::string channel = "all";
  std::string objective = "rmse_position_clipped_m";
  int seeds = 1;
  std::string platform;
  int jobs = 0;
  std::string shard, out;
  Outputs outputs;
  // --optimize
  bool optimize = false, with_lookahead = false, matrix = false;
  std::string algorithm = "bobyqa";
  int max_evals = 80;
  std::string write;
  std::vector<std::string> merge;  // tune merge
  // This kind's own options by name, so run() can refuse one given where it cannot act.
  std::map<std::string, CLI::Option*> own;
};

// Bounded work: a sweep (or one shard of it) that would take days is refused before it starts.

// `axis` is "" for --from/--to/--points, "t-" for the map's lookahead axis (--t-from, ...).
std::vector<double> grid(double from, double to, int n, bool linear, const std::string& what,
                         const std::string& axis = "") {
  if (!(from > 0) || !(to > from) || !std::isfinite(to))
    throw Failure(what + ": need 0 < --" + axis + "from < --" + axis + "to (finite)");
  if (n < 2 || n > 10000) throw Failure(what + ": --" + axis + "points must be 2 to 10000");
  std::vector<double> v(n);
  for (int i = 0; i < n; ++i) {
    const double f = static_cast<double>(i) / (n - 1);
    v[i] = linear ? from + f * (to - from) : from * std::pow(to / from, f);
  }
  return v;
}

// What the base config says, and the names of its alpha channels.
struct Base {
  std::vector<double> alpha;
  double lookahead_s = 0;
  std::vector<std::string> channels;
  std::string config_path;
};

Base read_base(const Command& c, const plugins::Registry& registry) {
  auto model = make_vehicle(registry, c.run.vehicle, c.run.vehicle_sets);
  auto ctrl = make_controller(registry, c.run.controller, c.run.config, c.run.sets, model);
  Base b;
  b.config_path = ctrl.config_path;
  b.alpha = ctrl.params.get("alpha");
  const auto lookahead = ctrl.params.get("lookahead_s");
  const auto alpha_on = ctrl.params.get("alpha_on");
  if (b.alpha.empty() || lookahead.empty() || alpha_on.empty())
    throw Failure("tune: controller '" + c.run.controller + "' has no alpha/lookahead_s/alpha_on "
                  "parameters (tune is for nr and plugins with the same keys)");
  if (!ctrl.params.get("alpha_matrix").empty())
    throw Failure("tune: the config sets alpha_matrix; tune scales the alpha vector (use "
                  "--optimize --matrix to search a matrix)");
  b.lookahead_s = lookahead[0];
  const auto& info = model.vehicle.info();
  if (alpha_on[0] == 0)
    for (int i = 0; i < info.ny; ++i) b.channels.push_back(info.state_names[info.output_state[i]]);
  else
    for (int i = 0; i < info.nu; ++i) b.channels.push_back(info.input_names[i]);
  if (b.alpha.size() == 1) b.alpha.assign(b.channels.size(), b.alpha[0]);
  return b;
}

// --channel all|NAME|INDEX (1-based) -> the channel indices scaled.
std::vector<size_t> channels(const std::string& spec, const Base& b) {
  std::vector<size_t> all(b.alpha.size());
  for (size_t i = 0; i < all.size(); ++i) all[i] = i;
  if (spec == "all") return all;
  for (size_t i = 0; i < b.channels.size(); ++i)
    if (spec == b.channels[i]) return {i};
  size_t k = 0;
  const auto [end, ec] = std::from_chars(spec.data(), spec.data() + spec.size(), k);
  if (ec == std::errc() && end == spec.data() + spec.size() && k >= 1 && k <= b.alpha.size())
    return {k - 1};
  std::string names;
  for (const auto& n : b.channels) names += (names.empty() ? "" : ", ") + n;
  throw Failure("--channel '" + spec + "': expected all, a channel name (" + names +
                ") or an index 1-" + std::to_string(b.alpha.size()));
}

std::vector<Point> make_grid(const Command& c, const Base& b) {
  const auto scaled = channels(c.channel, b);
  auto alpha_at = [&](double s) {
    std::vector<double> a = b.alpha;
    for (size_t i : scaled) a[i] *= s;
    return a;
  };
  std::vector<Point> pts;
  const double a_from = c.from.value_or(0.25), a_to = c.to.value_or(4.0);
  const int a_n = c.points.value_or(9);
  if (c.kind == "alpha") {
    for (double s : grid(a_from, a_to, a_n, c.linear, "tune alpha"))
      pts.push_back({s, alpha_at(s), {}, b.lookahead_s});
  } else if (c.kind == "lookahead") {
    const double f = c.from.value_or(b.lookahead_s / 4), t = c.to.value_or(4 * b.lookahead_s);
    for (double T : grid(f, t, c.points.value_or(9), c.linear, "tune lookahead"))
      pts.push_back({1.0, b.alpha, {}, T});
  } else {
    const double f = c.t_from.value_or(b.lookahead_s / 4);
    const double t = c.t_to.value_or(4 * b.lookahead_s);
    for (double T : grid(f, t, c.t_points.value_or(5), c.linear, "tune map (lookahead)", "t-"))
      for (double s : grid(a_from, a_to, a_n, c.linear, "tune map (alpha)"))
        pts.push_back({s, alpha_at(s), {}, T});
  }
  return pts;
}

// Bounded work, counted before anything is built: a sweep's points (this shard's) or an
// optimisation's evaluation budget, times trajectories and seeds.
void check_runs(const Command& c, const Job& job, const Shard& shard) {
  const double per_point = static_cast<double>(job.trajectories.size()) * static_cast<double>(job.seeds.size());
  if (c.optimize) {
    const double runs = c.max_evals * per_point;
    if (runs > kMaxRunsPerJob)
      throw Failure("tune " + c.kind + " --optimize: up to " + std::to_string(static_cast<size_t>(runs)) +
                    " runs (--max-evals x trajectories x --seeds, more than " + std::to_string(kMaxRunsPerJob) +
                    "): a smaller --max-evals or fewer --seeds or trajectories");
    return;
  }
  const double a_n = c.points.value_or(9);
  const double points = c.kind == "map" ? a_n * c.t_points.value_or(5) : a_n;
  // Entries I-1, I-1+N, ... of the grid.
  const double mine = std::floor((points - static_cast<double>(shard.index)) / static_cast<double>(shard.count)) + 1;
  const double runs = std::max(0.0, mine) * per_point;
  if (runs > kMaxRunsPerJob)
    throw Failure("tune " + c.kind + ": " + std::to_string(static_cast<size_t>(runs)) + " runs (points x "
                  "trajectories x seeds, more than " + std::to_string(kMaxRunsPerJob) + "): fewer --points, "
                  "or spread the grid over machines with --shard I/N");
}

Job make_job(const Command& c, const Platform* platform) {
  if (c.trajectories.empty()) throw Failure("tune: give at least one --trajectory");
  if (c.seeds < 1 || c.seeds > 1000) throw Failure("--seeds must be 1 to 1000");
  Job job;
  job.base = c.run;
  job.trajectories = c.trajectories;
  for (int i = 0; i < c.seeds; ++i) job.seeds.push_back(c.run.seed + static_cast<uint64_t>(i));
  job.platform = platform;
  job.objective = c.objective;
  return job;
}

// What every part of one sweep shares, and what the output needs besides the points.
Json header(const Command& c, const Base& b, const std::vector<Point>& pts) {
  Json h;
  h["kind"] = c.kind;
  h["vehicle"] = c.run.vehicle;
  h["controller"] = c.run.controller;
  h["config"] = b.config_path.empty() ? Json() : Json(b.config_path);
  h["trajectories"] = c.trajectories;
  h["seeds"] = c.seeds;
  h["seed"] = c.run.seed;
  h["objective"] = c.objective;
  h["platform"] = c.platform.empty() ? Json() : Json(c.platform);
  h["base_alpha"] = b.alpha;
  h["base_lookahead_s"] = b.lookahead_s;
  h["alpha_channels"] = b.channels;
  h["channel"] = c.channel;
  Json opts = Json::object();
  for (const auto& [key, opt] : c.run_options)
    if (opt->count() > 0 && key != "controller" && key != "vehicle") {
      Json v = Json::array();
      for (const auto& r : opt->results()) v.push_back(r);
      opts[key] = v;
    }
  h["options"] = opts;
  Json grid = Json::array();
  for (const auto& p : pts) grid.push_back({p.scale, p.lookahead_s});
  h["grid"] = grid;
  return h;
}

// --optimize: NLopt over log(alpha) (and log T), or the matrix entries, minimising the mean
// objective; a point that is not stable is infeasible (a penalty above any stable value).
Json optimize(const Command& c, const Base& b, const Job& job, const plugins::Registry& registry,
              bool progress) {
  if (c.channel != "all") throw Failure("--optimize searches every channel; give no --channel");
  const size_t n = b.alpha.size();
  const double lo = c.from.value_or(0.1), hi = c.to.value_or(10.0);
  if (!(lo > 0 && lo < 1.0 && hi > 1.0 && std::isfinite(hi)))
    throw Failure("--optimize: --from and --to bound alpha as multiples of the config's: need "
                  "0 < --from < 1 < --to (finite)");
  const double t_lo = c.t_from.value_or(b.lookahead_s / 4);
  const double t_hi = c.t_to.value_or(4 * b.lookahead_s);
  if (c.with_lookahead && !(t_lo > 0 && t_lo < b.lookahead_s && b.lookahead_s < t_hi && std::isfinite(t_hi)))
    throw Failure("--optimize --with-lookahead: need 0 < --t-from < the config's lookahead < --t-to (finite)");

  // Variables: matrix entries (diagonal from the config, off-diagonal 0), or log alpha; then log T.
  std::vector<double> x0, xl, xu;
  if (c.matrix) {
    const double amax = *std::max_element(b.alpha.begin(), b.alpha.end());
    for (size_t i = 0; i < n; ++i)
      for (size_t j = 0; j < n; ++j) {
        x0.push_back(i == j ? b.alpha[i] : 0.0);
        xl.push_back(i == j ? lo * b.alpha[i] : -0.5 * amax);
        xu.push_back(i == j ? hi * b.alpha[i] : 0.5 * amax);
      }
  } else {
    for (double a : b.alpha) {
      if (!(a > 0)) throw Failure("--optimize: the config's alpha must be positive to search log alpha");
      x0.push_back(std::log(a));
      xl.push_back(std::log(lo * a));
      xu.push_back(std::log(hi * a));
    }
  }
  if (c.with_lookahead) {
    x0.push_back(std::log(b.lookahead_s));
    xl.push_back(std::log(t_lo));
    xu.push_back(std::log(t_hi));
  }
  auto point_of = [&](const std::vector<double>& x) {
    Point p;
    p.scale = 0;
    if (c.matrix) p.alpha_matrix.assign(x.begin(), x.begin() + static_cast<long>(n * n));
    else
      for (size_t i = 0; i < n; ++i) p.alpha.push_back(std::exp(x[i]));
    p.lookahead_s = c.with_lookahead ? std::exp(x.back()) : b.lookahead_s;
    if (!c.matrix) p.scale = 1.0;
    return p;
  };

  Json path = Json::array();
  auto eval = [&](const Point& p) {
    Json r = evaluate(job, {p}, registry, c.jobs, false)[0];
    Json step = {{"evaluation", path.size()}, {"alpha", r["alpha"]}, {"lookahead_s", r["lookahead_s"]},
                 {"status", r["status"]}, {"objective", r["objective"]}};
    if (!p.alpha_matrix.empty()) step["alpha_matrix"] = p.alpha_matrix;
    path.push_back(step);
    if (progress)
      std::fprintf(stderr, "\r  optimize: evaluation %zu / %d", path.size(), c.max_evals);
    return r;
  };
  // A point that is not stable is infeasible: its value lies above every stable one, graded by
  // its own RMSE (when it has one) so that a search started outside the stable region still
  // finds its way in; a diverged point is worse still.
  constexpr double kInfeasible = 1e3, kDiverged = 1e6;
  auto value_of = [&](const Json& r) {
    if (r["objective"].is_number()) return r["objective"].get<double>();
    double raw = 0;
    for (const auto& run : r["runs"]) {
      if (!run.contains("objective") || !run["objective"].is_number()) return kDiverged;
      raw += run["objective"].get<double>() / static_cast<double>(r["runs"].size());
    }
    return kInfeasible + raw;
  };
  const Json baseline = eval(point_of(x0));
  const double base_value = value_of(baseline);
  static const std::map<std::string, nlopt::algorithm> kAlgorithms = {
      {"bobyqa", nlopt::LN_BOBYQA}, {"cobyla", nlopt::LN_COBYLA},
      {"neldermead", nlopt::LN_NELDERMEAD}, {"sbplx", nlopt::LN_SBPLX}};
  const auto algo = kAlgorithms.find(c.algorithm);
  if (algo == kAlgorithms.end())
    throw Failure("--algorithm '" + c.algorithm + "': expected bobyqa, cobyla, neldermead or sbplx");
  nlopt::opt opt(algo->second, static_cast<unsigned>(x0.size()));
  opt.set_lower_bounds(xl);
  opt.set_upper_bounds(xu);
  opt.set_maxeval(c.max_evals - 1);  // the baseline was the first evaluation
  opt.set_xtol_rel(1e-4);
  std::vector<double> dx(x0.size());
  for (size_t i = 0; i < x0.size(); ++i) dx[i] = std::min(0.5, 0.25 * (xu[i] - xl[i]));
  opt.set_initial_step(dx);
  Json best = baseline;
  double best_value = base_value;
  auto fn = [&](const std::vector<double>& x) {
    const Json r = eval(point_of(x));
    const double v = value_of(r);
    if (v < best_value) {
      best_value = v;
      best = r;
    }
    return v;
  };
  using Fn = decltype(fn);
  opt.set_min_objective(
      [](const std::vector<double>& x, std::vector<double>&, void* data) {
        return (*static_cast<Fn*>(data))(x);
      },
      &fn);
  nlopt::srand(c.run.seed);  // the derivative-free methods are deterministic; this pins the rest
  std::vector<double> x = x0;
  double value = 0;
  std::string stop;
  try {
    const auto result = opt.optimize(x, value);
    stop = result == nlopt::MAXEVAL_REACHED ? "evaluation budget reached" : "converged";
  } catch (const nlopt::roundoff_limited&) {
    stop = "stopped by round-off";
  } catch (const std::exception& e) {
    stop = std::string("stopped: ") + e.what();
  }
  if (progress) std::fprintf(stderr, "\r%50s\r", "");
  if (!best["objective"].is_number())
    throw Failure("--optimize: no stable point found in " + std::to_string(path.size()) +
                      " evaluations (best: " + best["reason"].get<std::string>() + ")",
                  kRunFailed);
  Json o;
  o["algorithm"] = c.algorithm;
  o["alpha"] = best["alpha"];
  if (best.contains("alpha_matrix")) o["alpha_matrix"] = best["alpha_matrix"];
  o["lookahead_s"] = best["lookahead_s"];
  o["objective"] = best["objective"];
  o["baseline_objective"] = baseline["objective"];  // null when the start was not stable
  o["baseline_status"] = baseline["status"];
  o["evaluations"] = path.size();
  o["stop"] = stop;
  o["best_point"] = best;
  o["path"] = path;
  return o;
}

// Writes the best configuration as a complete controller config: every key of the plugin's
// schema as the run used it, so `simulate --config FILE` reproduces it to the last digit.
void write_config(const Command& c, const Json& optimized, const plugins::Registry& registry) {
  auto sets = c.run.sets;
  auto text = [](const Json& v) {
    std::string s;
    for (const auto& x : v) {
      char buf[32];
      const auto r = std::to_chars(buf, buf + sizeof buf, x.get<double>());
      s += (s.empty() ? "" : ",") + std::string(buf, r.ptr);
    }
    return s;
  };
  if (optimized.contains("alpha_matrix")) sets.push_back("alpha_matrix=" + text(optimized["alpha_matrix"]));
  else sets.push_back("alpha=" + text(optimized["alpha"]));
  sets.push_back("lookahead_s=" + text(Json::array({optimized["lookahead_s"]})));
  auto model = make_vehicle(registry, c.run.vehicle, c.run.vehicle_sets);
  auto ctrl = make_controller(registry, c.run.controller, c.run.config, sets, model);
  char head[400];
  std::snprintf(head, sizeof head,
                "# Written by nrtrack tune alpha --optimize (%s, %zu evaluations): mean %s %.6g over\n"
                "# the tuned trajectories against %.6g for the starting config.\n",
                c.algorithm.c_str(), optimized["evaluations"].get<size_t>(), c.objective.c_str(),
                optimized["objective"].get<double>(), optimized["baseline_objective"].get<double>());
  write_file_atomically(c.write, head + ctrl.params.to_yaml());
}

void run(Command& c, const Globals& g) {
  const bool progress = !c.outputs.json && !g.quiet && isatty(STDERR_FILENO);
  if (!c.merge.empty()) {
    check_outputs({{"--csv", c.outputs.csv}, {"--plot", c.outputs.plot}}, c.merge);
    const Merged m = merge_shard_parts(c.merge, ShardKind::kTune);
    return print_outputs(m.header, m.results, Json(), c.outputs);
  }
  check_outputs({{"--out", c.out}, {"--write", c.write}, {"--csv", c.outputs.csv}, {"--plot", c.outputs.plot}},
                {c.run.config, c.run.vehicle, c.run.trajectory});
  if (!c.shard.empty() && c.out.empty()) throw Failure("--shard needs --out FILE.json");
  if (c.optimize && (!c.shard.empty() || !c.out.empty()))
    throw Failure("--optimize is one search; --shard/--out are for sweeps");
  if (!c.write.empty() && !c.optimize) throw Failure("--write goes with --optimize");
  if (c.optimize && (!c.outputs.csv.empty() || !c.outputs.plot.empty()))
    throw Failure("--csv and --plot draw sweeps; --optimize prints its search path");
  if (c.matrix && !c.optimize) throw Failure("--matrix goes with --optimize");
  if (c.with_lookahead && !c.optimize) throw Failure("--with-lookahead goes with --optimize");
  auto given = [&](const char* name) {
    const auto it = c.own.find(name);
    return it != c.own.end() && it->second->count() > 0;
  };
  for (const char* name : {"--algorithm", "--max-evals"})
    if (given(name) && !c.optimize) throw Failure(std::string(name) + " goes with --optimize");
  if (c.kind == "alpha" && !c.with_lookahead && (given("--t-from") || given("--t-to")))
    throw Failure("--t-from and --t-to bound T for --optimize --with-lookahead; tune alpha "
                  "flies the config's T");
  if (c.optimize && (given("--points") || c.linear))
    throw Failure("--points and --linear shape a sweep's grid; --optimize has none");
  const Shard shard = parse_shard(c.shard);
  auto registry = open_registry(g);
  std::optional<Platform> platform;
  if (!c.platform.empty() && c.platform != "none") platform = load_platform(c.platform);
  const Base base = read_base(c, *registry);
  const Job job = make_job(c, platform ? &*platform : nullptr);
  check_runs(c, job, shard);

  if (c.optimize) {
    const auto pts = std::vector<Point>{{1.0, base.alpha, {}, base.lookahead_s}};
    Json h = header(c, base, pts);
    h["kind"] = "optimize";
    const Json o = optimize(c, base, job, *registry, progress);
    if (!c.write.empty()) write_config(c, o, *registry);
    return print_outputs(h, {}, o, c.outputs);
  }
  const auto pts = make_grid(c, base);
  std::vector<size_t> mine;
  std::vector<Point> todo;
  for (size_t i = 0; i < pts.size(); ++i)
    if (shard.covers(i)) {
      mine.push_back(i);
      todo.push_back(pts[i]);
    }
  const Json h = header(c, base, pts);
  auto results = evaluate(job, todo, *registry, c.jobs, progress);
  if (!c.out.empty()) {
    write_file_atomically(c.out, shard_part(h, Json::object(), shard, pts.size(), mine, results)
                                     .dump(-1, ' ', false, Json::error_handler_t::replace) + "\n");
    if (!c.outputs.json)
      std::printf("tune %s: points %zu of %zu (shard %s) written to %s\n", c.kind.c_str(),
                  mine.size(), pts.size(), shard.text().c_str(), c.out.c_str());
    return;
  }
  print_outputs(h, results, Json(), c.outputs);
}

void add_sweep_options(CLI::App* cmd, Command& c) {
  // A processor in the loop has its parameters compiled in: nothing for tune to sweep.
  c.run_options = add_run_options(cmd, c.run, {"trajectory", "pil", "mcu-hz", "pil-timeout"});
  cmd->add_option("--trajectory,-t", c.trajectories,
                  "Reference(s): several are combined (mean RMSE, stable only where all are)")
      ->capture_default_str()->expected(1, -1);
  cmd->add_option("--platform", c.platform, "Emulated computer (docs/platforms.md)")->type_name("NAME|FILE");
  cmd->add_option("--objective", c.objective,
                  "The figure minimised and compared: rmse_position_clipped_m, rmse_position_m, "
                  "rmse_yaw_rad or rmse_combined")->capture_default_str()
      ->check(CLI::IsMember({"rmse_position_clipped_m", "rmse_position_m", "rmse_yaw_rad", "rmse_combined"}));
  as_count_option(cmd->add_option("--seeds", c.seeds, "Runs per trajectory with seeds --seed, --seed+1, "
                                  "... (noise, gusts), 1 to 1000")->capture_default_str(), 1, 1000);
  as_count_option(cmd->add_option("--jobs,-j", c.jobs, "Runs in parallel, 0 to " +
                                  std::to_string(kMaxJobs) + " (default or 0: all cores)")
                      ->type_name("N"), 0, kMaxJobs);
  cmd->add_option("--shard", c.shard, "Run only points I, I+N, ... (1-based); needs --out")->type_name("I/N");
  cmd->add_option("--out", c.out, "Write this shard's points for `tune merge`")->type_name("FILE.json");
  cmd->add_option("--csv", c.outputs.csv, "Also write the points as CSV")->type_name("FILE.csv");
  cmd->add_option("--plot", c.outputs.plot,
                  "Draw RMSE against the swept value (log axis), unstable and diverged regions "
                  "shaded, the plateau marked; a heat map for `map`")->type_name("FILE.svg|FILE.html");
  cmd->add_flag("--json", c.outputs.json, "Print the points and the summary as JSON");
  cmd->add_flag("--linear", c.linear, "Space the grid linearly (default: geometrically)");
}

// The lookahead grid's ends: --from/--to of `lookahead`, --t-from/--t-to of `map`.
void add_lookahead_bounds(CLI::App* cmd, std::optional<double>& from, std::optional<double>& to,
                          const std::string& prefix) {
  as_time_option(cmd->add_option(prefix + "from", from, "Shortest T, > 0 (default: the config's T / 4)"),
                 TimeUnit::kSeconds);
  as_time_option(cmd->add_option(prefix + "to", to,
                                 "Longest T, > " + prefix + "from (default: 4 x the config's T)"),
                 TimeUnit::kSeconds);
}

const Registration reg{"tune", 20, [](CLI::App& parent, Globals& g) {
  auto* tune = parent.add_subcommand("tune", "Tune NR's speed-up alpha and lookahead T: sweeps, "
                                             "the alpha x T stability map, an optimiser");
  tune->require_subcommand(1);
  auto make = [&](const char* name, const char* help) {
    auto c = std::make_shared<Command>();
    c->kind = name;
    auto* cmd = tune->add_subcommand(name, help);
    cmd->callback([c, &g] { run(*c, g); });
    return std::make_pair(cmd, c);
  };
  {
    auto [cmd, c] = make("alpha", "Sweep the speed-up alpha (scale x the config's; all channels or "
                                  "--channel) and classify each point, or --optimize it");
    add_sweep_options(cmd, *c);
    cmd->add_option("--from", c->from, "Smallest scale of the config's alpha, > 0 (default 0.25; "
                    "--optimize: lower bound, default 0.1)")->type_name("SCALE");
    cmd->add_option("--to", c->to, "Largest scale, > --from (default 4; --optimize: upper bound, default 10)")
        ->type_name("SCALE");
    as_count_option(cmd->add_option("--points", c->points, "Grid points, 2 to 10000 (default 9)")
                        ->type_name("N"), 2, 10000);
    cmd->add_option("--channel", c->channel, "Scale all channels, or one: a name (thrust, x, ...) or "
                    "an index from 1")->capture_default_str();
    cmd->add_flag("--optimize", c->optimize, "Search alpha with NLopt instead of sweeping");
    cmd->add_option("--algorithm", c->algorithm, "bobyqa, cobyla, neldermead or sbplx")->capture_default_str();
    cmd->add_flag("--with-lookahead", c->with_lookahead, "Also search the lookahead T (bounds "
                  "--t-from, --t-to; default T/4 to 4T)");
    as_time_option(cmd->add_option("--t-from", c->t_from, "Lower bound of T, > 0"), TimeUnit::kSeconds);
    as_time_option(cmd->add_option("--t-to", c->t_to, "Upper bound of T, > --t-from"), TimeUnit::kSeconds);
    cmd->add_flag("--matrix", c->matrix, "Search a full alpha_matrix (diagonal start from the config)");
    as_count_option(cmd->add_option("--max-evals", c->max_evals, "Evaluation budget of --optimize, 2 to 100000")
                        ->capture_default_str(), 2, 100000);
    cmd->add_option("--write", c->write, "Write the best configuration as a complete controller "
                    "YAML (--optimize)")->type_name("FILE.yaml");
    for (const char* n : {"--algorithm", "--max-evals", "--t-from", "--t-to", "--points"})
      c->own[n] = cmd->get_option(n);
  }
  {
    auto [cmd, c] = make("lookahead", "Sweep the lookahead T (s) with the config's alpha");
    add_sweep_options(cmd, *c);
    add_lookahead_bounds(cmd, c->from, c->to, "--");
    as_count_option(cmd->add_option("--points", c->points, "Grid points, 2 to 10000 (default 9)")
                        ->type_name("N"), 2, 10000);
  }
  {
    auto [cmd, c] = make("map", "Sweep alpha x T on a grid: the stability map (a heat map with --plot)");
    add_sweep_options(cmd, *c);
    cmd->add_option("--from", c->from, "Smallest alpha scale, > 0 (default 0.25)")->type_name("SCALE");
    cmd->add_option("--to", c->to, "Largest alpha scale, > --from (default 4)")->type_name("SCALE");
    as_count_option(cmd->add_option("--points", c->points, "Alpha grid points, 2 to 10000 (default 9)")
                        ->type_name("N"), 2, 10000);
    add_lookahead_bounds(cmd, c->t_from, c->t_to, "--t-");
    as_count_option(cmd->add_option("--t-points", c->t_points, "T grid points, 2 to 10000 (default 5)")
                        ->type_name("N"), 2, 10000);
    cmd->add_option("--channel", c->channel, "Scale all alpha channels, or one")->capture_default_str();
  }
  {
    auto c = std::make_shared<Command>();
    auto* cmd = tune->add_subcommand("merge", "Print the whole result of shard files written by "
                                              "tune ... --shard I/N --out FILE");
    cmd->add_option("parts", c->merge, "Part files")->required()->expected(1, -1)->type_name("PART.json");
    cmd->add_option("--csv", c->outputs.csv, "Also write the points as CSV")->type_name("FILE.csv");
    cmd->add_option("--plot", c->outputs.plot, "Draw the sweep")->type_name("FILE.svg|FILE.html");
    cmd->add_flag("--json", c->outputs.json, "Print JSON");
    cmd->callback([c, &g] { run(*c, g); });
  }
}};

}  // namespace
}  // namespace nrtrack::cli::tune
