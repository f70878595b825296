// SPDX-License-Identifier: BSD-3-Clause
// cmd_identify.cpp — `nrtrack identify LOG... --vehicle V --out FILE.yaml`: the vehicle fitted to
// its flights (cli_identify_*.cpp), written as a complete vehicle file, with each quantity's
// nominal and fitted value, its spread over held-out refits and the window residuals
// (docs/identify.md).
#include "subcommand.hpp"
#include "identify.hpp"
#include <nrtrack/run/json_writer.hpp>
#include <nrtrack/run/option_numbers.hpp>
#include <nrtrack/run/parallel_runs.hpp>
#include "suite.hpp"
#include <nrtrack/run/terminal_text.hpp>

#include <nrtrack/flightlog/readers.hpp>
#include <nrtrack/runlog/atomic_file.hpp>

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <optional>

namespace nrtrack::cli::identify {
namespace {

namespace fs = std::filesystem;

struct Options {
  std::vector<std::string> logs;
  std::string suite;
  std::string vehicle;  // "": the first flight's
  std::vector<std::string> vehicle_sets;
  std::string out;
  std::string holdout;       // "", trajectory, controller, flight
  std::string holdout_out;   // folder for the refits' vehicle files
  std::optional<double> window_s, every_s;  // unset: the vehicle recipe's
  int jobs = 0;
  bool json = false;
};

struct Named {
  std::string path, controller, trajectory;
};

// A vehicle scored on a set of flights: the recipe's own scoring (the yaw channel) and the
// translational one (positions, body velocities free, each flight's force fitted).
struct Scores {
  WindowScore fitted_channel, translation;
};

Scores score(const plugins::Vehicle& v, const Recipe& recipe, const FitResult& fit,
             const std::vector<const Flight*>& flights, int jobs) {
  const auto conditions = conditions_of(recipe, fit, flights.size(), v.nu());
  return {score_windows(v, flights, conditions, recipe.scoring, jobs),
          score_windows(v, flights, conditions, recipe.force_scoring, jobs)};
}

// Per output (x, y, z, yaw): squared residuals and their count, per flight.
struct Sums {
  std::array<double, 4> ss{}, n{};
  void add(const Sums& o) {
    for (size_t k = 0; k < 4; ++k) ss[k] += o.ss[k], n[k] += o.n[k];
  }
  // RMS per output; NaN where nothing was compared.
  std::array<double, 4> rms() const {
    std::array<double, 4> out;
    for (size_t k = 0; k < 4; ++k) out[k] = n[k] > 0 ? std::sqrt(ss[k] / n[k]) : std::nan("");
    return out;
  }
};
using Rms = std::array<double, 4>;

std::vector<Sums> sums_per_flight(const Scores& s, const Recipe& recipe) {
  std::vector<Sums> out(s.translation.flight_samples.size());
  const auto& own = recipe.scoring.outputs;
  for (const auto* part : {&s.fitted_channel, &s.translation}) {
    const bool translation = part == &s.translation;
    const Scoring& scoring = translation ? recipe.force_scoring : recipe.scoring;
    for (size_t f = 0; f < out.size(); ++f)
      for (size_t slot = 0; slot < scoring.outputs.size(); ++slot) {
        // An output the fitted channel scores is reported from it.
        if (translation && std::find(own.begin(), own.end(), scoring.outputs[slot]) != own.end()) continue;
        const size_t o = static_cast<size_t>(scoring.outputs[slot]);
        out[f].ss[o] += part->output_sum_squares[f][slot];
        out[f].n[o] += static_cast<double>(part->flight_samples[f]);
      }
  }
  return out;
}

Sums total(const std::vector<Sums>& v) {
  Sums t;
  for (const auto& s : v) t.add(s);
  return t;
}

// A value rounded to 3 significant digits: what the vehicle file holds (the fit's own precision
// is about 2, docs/identify.md), so the file does not change with the last bits of a fit.
double three_digits(double v) {
  if (v == 0 || !std::isfinite(v)) return v;
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return std::strtod(buf, nullptr);
}

// `text` as YAML comment lines of at most 100 columns, continuation lines indented.
std::string comment(const std::string& text, const std::string& lead) {
  std::string out, line = lead;
  size_t p = 0;
  while (p < text.size()) {
    const size_t space = text.find(' ', p);
    const std::string word = text.substr(p, space == std::string::npos ? std::string::npos : space - p);
    if (line.size() > lead.size() && line.size() + 1 + word.size() > 100) {
      out += line + "\n";
      line = "#     ";
    } else if (line.size() > lead.size() && line != "#     ") {
      line += ' ';
    }
    line += word;
    p = space == std::string::npos ? text.size() : space + 1;
  }
  return out + line + "\n";
}

// A complete vehicle file: every parameter, the fit's record (values, delay, what is held) in its header.
void write_vehicle_file(const std::string& path, const std::string& title, const Recipe& recipe, const FitResult& fit,
                        const std::vector<double>& nominal, const VehicleSetup& vehicle) {
  std::string text = comment(title, "# ");
  for (size_t i = 0; i < recipe.quantities.size(); ++i) {
    const Quantity& q = recipe.quantities[i];
    text += comment(q.name + " " + exact_number(fit.values[i]) + (q.unit.empty() ? "" : " " + q.unit) + " (nominal " +
                        exact_number(nominal[i]) + ")" +
                        (q.key.empty() ? ": not a parameter of the model; a condition of the flights" : ""),
                    "#   ");
  }
  text += comment("command delay " + exact_number(fit.delay_s) + " s: not a parameter of the model; fly it with "
                  "--input-delay " + exact_number(fit.delay_s * 1e3), "#   ");
  for (const auto& [param, why] : recipe.held) text += comment("held nominal: " + param + ": " + why, "#   ");
  text += vehicle.params.to_yaml();
  runlog::AtomicFile file(path, "vehicle file");
  file.write(text);
  file.commit();
}

struct Refit {
  std::string group;
  FitResult fit;
};

std::string group_of(const Named& n, const Flight& f, const std::string& kind) {
  if (kind == "controller") return f.controller.empty() ? std::string("unknown") : f.controller;
  if (kind == "trajectory") return n.trajectory;
  return f.label;
}

// The refit's vehicle file in --holdout-out: the group's name made a plain file name (a suite's
// trajectory may be a path, which must not lead out of the folder).
std::string refit_path(const std::string& folder, const std::string& vehicle, const std::string& group) {
  std::string name = group;
  for (char& c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.')) c = '_';
  if (!name.empty() && name[0] == '.') name[0] = '_';
  return (fs::path(folder) / (vehicle + "-without-" + name + ".yaml")).string();
}

void print_number(double v, int width) {
  if (std::isfinite(v)) std::printf(" %*.*g", width, 4, v);
  else std::printf(" %*s", width, "n/a");
}

void run(const Options& o, const Globals& g) {
  if (o.logs.empty() && o.suite.empty()) throw Failure("identify: give flight logs (LOG...) or --suite NAME|FILE");
  if (o.window_s && !(*o.window_s > 0)) throw Failure("--window must be a positive time (got " + exact_number(*o.window_s) + " s)");
  if (o.every_s && !(*o.every_s > 0)) throw Failure("--every must be a positive time (got " + exact_number(*o.every_s) + " s)");
  if (o.holdout_out.size() && o.holdout.empty()) throw Failure("--holdout-out goes with --holdout trajectory|controller|flight");
  std::vector<Named> named;
  for (const auto& p : o.logs) named.push_back({p, "", ""});
  if (!o.suite.empty()) {
    const Suite suite = load_suite(o.suite, SimulateOptions{}, {});
    for (const auto& e : suite.entries)
      if (e.kind == SuiteEntry::Kind::kFlight) named.push_back({e.log_path, e.options.controller, e.options.trajectory});
    if (named.empty()) throw Failure(suite.path + ": the suite names no flight logs (logs:)");
  }
  if (o.holdout == "trajectory")
    for (const auto& n : named)
      if (n.trajectory.empty())
        throw Failure(n.path + ": --holdout trajectory needs each flight's trajectory: give the flights with "
                      "--suite FILE (its logs: entries name them)");
  std::vector<std::string> inputs;
  for (const auto& n : named) inputs.push_back(n.path);
  check_outputs({{"--out", o.out}}, inputs);
  if (!o.holdout_out.empty()) {
    std::error_code ec;
    fs::create_directories(o.holdout_out, ec);
    if (ec || !fs::is_directory(o.holdout_out))
      throw Failure("--holdout-out '" + terminal_safe(o.holdout_out) + "': cannot create the folder: " + ec.message(),
                    kOutputFailed);
  }

  auto registry = open_registry(g);
  std::string vehicle_spec = o.vehicle;
  if (vehicle_spec.empty()) {
    vehicle_spec = replay::default_vehicle(flightlog::read_flight_log(named.front().path));
    if (vehicle_spec.empty())
      throw Failure(named.front().path + ": the log does not say which vehicle flew; give --vehicle NAME|FILE.yaml");
  }
  const VehicleSetup base = make_vehicle(*registry, vehicle_spec, o.vehicle_sets);
  const Recipe* recipe = recipe_for(base.plugin->desc->name);
  if (!recipe)
    throw Failure("identify: nrtrack has no identification for vehicle '" + std::string(base.plugin->desc->name) +
                  "' yet (it has: " + recipe_vehicles() + "; docs/identify.md)");
  const WindowPlan plan{o.window_s.value_or(recipe->plan.length_s), o.every_s.value_or(recipe->plan.every_s)};
  std::vector<Flight> flights;
  for (const auto& n : named) {
    flights.push_back(prepare_flight(n.path, base.vehicle, plan));
    for (int i = 0; i < base.vehicle.nx(); ++i) {
      const auto is_free = [i](const Scoring& s) {
        return std::find(s.free_states.begin(), s.free_states.end(), i) != s.free_states.end();
      };
      if (flights.back().column[static_cast<size_t>(i)] < 0 && !(is_free(recipe->scoring) && is_free(recipe->force_scoring)))
        throw Failure(n.path + ": the log does not hold state '" + base.vehicle.info().state_names[i] +
                      "', which the fit of vehicle '" + base.vehicle.name() + "' starts from");
    }
    flights.back().trajectory = n.trajectory;
    if (!n.controller.empty()) flights.back().controller = n.controller;
  }
  std::vector<const Flight*> all;
  size_t windows = 0, held_rows = 0;
  for (const auto& f : flights) {
    all.push_back(&f);
    windows += f.windows.size();
    held_rows += f.held_rows;
  }
  std::map<std::string, std::vector<size_t>> groups;  // --holdout: the flights of each group
  if (!o.holdout.empty()) {
    for (size_t i = 0; i < flights.size(); ++i) groups[group_of(named[i], flights[i], o.holdout)].push_back(i);
    if (groups.size() < 2) throw Failure("--holdout " + o.holdout + ": the flights form one group; nothing is left to fit on");
    if (!o.holdout_out.empty()) {  // checked like every output, before the work
      std::vector<std::pair<std::string, std::string>> outputs{{"--out", o.out}};
      for (const auto& [group, members] : groups)
        outputs.emplace_back("--holdout-out", refit_path(o.holdout_out, base.vehicle.name(), group));
      std::vector<std::string> inputs;
      for (const auto& f : flights) inputs.push_back(f.path);
      check_outputs(outputs, inputs);
    }
  }
  spdlog::info("identify {}: {} flights, {} windows", base.vehicle.name(), flights.size(), windows);

  // The fit on every flight, and the residuals with it and with the nominal vehicle.
  const FitResult fitted = fit(base, *recipe, all, o.jobs);
  std::vector<double> rounded = fitted.values;
  for (double& v : rounded) v = three_digits(v);
  const VehicleSetup out_vehicle = fitted_vehicle(base, *recipe, rounded);
  FitResult nominal_fit;
  nominal_fit.values = nominal_values(base, *recipe);
  FitResult rounded_fit = fitted;
  rounded_fit.values = rounded;
  const Scores fitted_scores = score(out_vehicle.vehicle, *recipe, rounded_fit, all, o.jobs);
  const std::vector<Sums> nominal_sums = sums_per_flight(score(base.vehicle, *recipe, nominal_fit, all, o.jobs), *recipe);
  const std::vector<Sums> fitted_sums = sums_per_flight(fitted_scores, *recipe);
  const auto& forces = fitted_scores.translation.forces;

  // Held-out refits: each group left out in turn, its flights scored by the fit that did not see them.
  std::vector<Refit> refits;
  std::vector<Sums> held_out_sums(flights.size());
  if (!o.holdout.empty()) {
    size_t done = 0;
    for (const auto& [group, members] : groups) {
      std::vector<const Flight*> train, test;
      for (size_t i = 0; i < flights.size(); ++i)
        (std::find(members.begin(), members.end(), i) == members.end() ? train : test).push_back(&flights[i]);
      Refit r{group, fit(base, *recipe, train, o.jobs)};
      const VehicleSetup v = fitted_vehicle(base, *recipe, r.fit.values);
      const std::vector<Sums> s = sums_per_flight(score(v.vehicle, *recipe, r.fit, test, o.jobs), *recipe);
      for (size_t k = 0; k < members.size(); ++k) held_out_sums[members[k]] = s[k];
      if (!o.holdout_out.empty()) {
        std::vector<double> rv = r.fit.values;
        for (double& x : rv) x = three_digits(x);
        const VehicleSetup file_vehicle = fitted_vehicle(base, *recipe, rv);
        const std::string path = refit_path(o.holdout_out, base.vehicle.name(), group);
        FitResult shown = r.fit;
        shown.values = rv;
        write_vehicle_file(path,
                           base.vehicle.name() + " identified without the " + o.holdout + " '" + group + "' (" +
                               std::to_string(train.size()) + " flights; nrtrack identify --holdout, docs/identify.md).",
                           *recipe, shown, nominal_fit.values, file_vehicle);
      }
      refits.push_back(std::move(r));
      spdlog::info("identify: held out {} '{}' ({}/{})", o.holdout, group, ++done, groups.size());
    }
  }

  // The vehicle file: complete (every parameter), the fit's record in its header.
  if (!o.out.empty()) {
    std::string source = o.suite.empty() ? "" : " --suite " + o.suite;
    for (const auto& p : o.logs) source += " " + fs::path(p).filename().string();
    write_vehicle_file(o.out,
                       base.vehicle.name() + " identified from " + std::to_string(flights.size()) +
                           " flights: nrtrack identify" + source + " --vehicle " + vehicle_spec +
                           " (docs/identify.md), output-error windows of " + exact_number(plan.length_s) +
                           " s every " + exact_number(plan.every_s) + " s.",
                       *recipe, rounded_fit, nominal_fit.values, out_vehicle);
  }

  const Rms rms_nominal = total(nominal_sums).rms(), rms_fitted = total(fitted_sums).rms(),
            rms_held = total(held_out_sums).rms();
  auto spread = [&](size_t i, double& lo, double& hi) {
    lo = INFINITY, hi = -INFINITY;
    for (const auto& r : refits) {
      const double v = i < r.fit.values.size() ? r.fit.values[i] : r.fit.delay_s;
      lo = std::min(lo, v), hi = std::max(hi, v);
    }
  };
  const char* kOut[] = {"x", "y", "z", "yaw"};

  if (o.json) {
    JsonWriter j;
    j.begin_object().field("vehicle", base.vehicle.name()).field("windows", windows).field("window_s", plan.length_s);
    j.field("every_s", plan.every_s).field("held_rows", held_rows);
    if (o.holdout.empty()) j.key("holdout").null();
    else j.field("holdout", o.holdout);
    j.key("quantities").begin_array();
    for (size_t i = 0; i <= recipe->quantities.size(); ++i) {
      const bool delay = i == recipe->quantities.size();
      j.begin_object().field("name", delay ? std::string("delay") : recipe->quantities[i].name);
      j.field("unit", delay ? std::string("s") : recipe->quantities[i].unit);
      j.field("nominal", delay ? 0.0 : nominal_fit.values[i]).field("fitted", delay ? fitted.delay_s : rounded[i]);
      if (refits.empty()) {
        j.key("held_out").null();
      } else {
        double lo, hi;
        spread(i, lo, hi);
        j.key("held_out").begin_object().field("min", lo).field("max", hi).field("refits", refits.size()).end_object();
      }
      j.end_object();
    }
    j.end_array().key("held").begin_array();
    for (const auto& [param, why] : recipe->held) j.begin_object().field("parameter", param).field("why", why).end_object();
    j.end_array().key("residuals").begin_object();
    auto rms_json = [&](const std::string& k, const Rms& r, bool present) {
      if (!present) {
        j.key(k).null();
        return;
      }
      j.key(k).begin_object();
      for (int out = 0; out < 4; ++out) j.field(kOut[out], r[static_cast<size_t>(out)]);
      j.end_object();
    };
    rms_json("nominal", rms_nominal, true);
    rms_json("fitted", rms_fitted, true);
    rms_json("held_out", rms_held, !refits.empty());
    j.end_object().key("flights").begin_array();
    for (size_t f = 0; f < flights.size(); ++f) {
      j.begin_object().field("log", flights[f].path).field("controller", flights[f].controller);
      if (flights[f].trajectory.empty()) j.key("trajectory").null();
      else j.field("trajectory", flights[f].trajectory);
      j.field("windows", flights[f].windows.size()).field("held_rows", flights[f].held_rows);
      j.array("force_n", {forces[f][0], forces[f][1], forces[f][2]});
      rms_json("rms_nominal", nominal_sums[f].rms(), true);
      rms_json("rms_fitted", fitted_sums[f].rms(), true);
      rms_json("rms_held_out", held_out_sums[f].rms(), !refits.empty());
      j.end_object();
    }
    j.end_array().field("evaluations", fitted.evaluations).field("stop", fitted.stop);
    if (o.out.empty()) j.key("out").null();
    else j.field("out", o.out);
    j.end_object();
    std::cout << j.str() << "\n";
    return;
  }

  std::printf("identify %s: %zu flights, %zu windows of %s s every %s s (%zu held samples skipped)\n\n",
              base.vehicle.name().c_str(), flights.size(), windows, exact_number(plan.length_s).c_str(),
              exact_number(plan.every_s).c_str(), held_rows);
  std::printf("%-18s %-6s %11s %11s", "quantity", "unit", "nominal", "fitted");
  if (!refits.empty()) std::printf("   held-out refits (%s, %zu): min .. max", o.holdout.c_str(), refits.size());
  std::printf("\n");
  for (size_t i = 0; i <= recipe->quantities.size(); ++i) {
    const bool delay = i == recipe->quantities.size();
    std::printf("%-18s %-6s", delay ? "delay" : recipe->quantities[i].name.c_str(),
                delay ? "s" : recipe->quantities[i].unit.c_str());
    print_number(delay ? 0.0 : nominal_fit.values[i], 11);
    print_number(delay ? fitted.delay_s : rounded[i], 11);
    if (!refits.empty()) {
      double lo, hi;
      spread(i, lo, hi);
      std::printf("   %.4g .. %.4g", lo, hi);
    }
    std::printf("\n");
  }
  std::printf("\nheld at their nominal values:\n");
  for (const auto& [param, why] : recipe->held) std::printf("  %s: %s\n", param.c_str(), why.c_str());
  std::printf("\nwindow residuals, RMS of simulated minus logged (initial velocities and each flight's force fitted)\n");
  std::printf("%-30s %10s %10s %10s %10s\n", "", "x [m]", "y [m]", "z [m]", "yaw [rad]");
  auto row = [&](const char* name, const Rms& r) {
    std::printf("%-30s", name);
    for (double v : r) print_number(v, 10);
    std::printf("\n");
  };
  row("nominal", rms_nominal);
  row("fitted (all flights)", rms_fitted);
  if (!refits.empty()) row(("fitted without the flight's " + o.holdout).c_str(), rms_held);
  // Per flight: the force and the residual of the channel the recipe fits (yaw for the blimp, z for the quadrotor).
  const size_t shown = static_cast<size_t>(recipe->scoring.outputs.back());
  const std::string out_name = kOut[shown];
  std::printf("\n%-26s %-5s %-17s %27s %10s %10s%s\n", "flight", "ctrl", "trajectory", "force x, y, z [N]",
              (out_name + " nom").c_str(), (out_name + " fit").c_str(),
              refits.empty() ? "" : ("  " + out_name + " held-out").c_str());
  for (size_t f = 0; f < flights.size(); ++f) {
    std::printf("%-26s %-5s %-17s %9.4f %8.4f %8.4f", terminal_safe(flights[f].label).c_str(),
                flights[f].controller.c_str(), flights[f].trajectory.empty() ? "-" : flights[f].trajectory.c_str(),
                forces[f][0], forces[f][1], forces[f][2]);
    print_number(nominal_sums[f].rms()[shown], 10);
    print_number(fitted_sums[f].rms()[shown], 10);
    if (!refits.empty()) print_number(held_out_sums[f].rms()[shown], 13);
    std::printf("\n");
  }
  if (!o.out.empty()) std::printf("\nwrote %s\n", terminal_safe(o.out).c_str());
}

const Registration reg{"identify", 35, [](CLI::App& parent, Globals& g) {
  auto o = std::make_shared<Options>();
  auto* cmd = parent.add_subcommand("identify", "Fit the vehicle's identifiable parameters to flights and write "
                                                "the vehicle file (docs/identify.md)");
  cmd->add_option("logs", o->logs, "Flight logs (any format replay reads; states a log lacks start each window free)")
      ->type_name("LOG...");
  cmd->add_option("--suite", o->suite, "Take the flights from a suite's logs: entries (they name each flight's "
                                       "trajectory, which --holdout trajectory needs)")->type_name("NAME|FILE.yaml");
  cmd->add_option("--vehicle", o->vehicle, "The vehicle to start from: plugin, installed config or YAML file "
                                           "(default: the first flight's, quadrotor hardware: quadrotor_hw)")
      ->type_name("NAME|FILE");
  cmd->add_option("--vehicle-set", o->vehicle_sets, "Override a parameter of the starting vehicle")
      ->type_name("KEY=VALUE");
  cmd->add_option("--out", o->out, "Write the fitted vehicle here (a complete vehicle file)")->type_name("FILE.yaml");
  cmd->add_option("--holdout", o->holdout, "Cross-validate: refit without each trajectory, controller or flight "
                                           "and score the flights each refit did not see")
      ->check(CLI::IsMember({"trajectory", "controller", "flight"}))->type_name("GROUP");
  cmd->add_option("--holdout-out", o->holdout_out, "Write each refit's vehicle file into this folder "
                                                   "(<vehicle>-without-<group>.yaml)")->type_name("DIR");
  as_time_option(cmd->add_option("--window", o->window_s, "Length of the output-error windows, > 0 (default: the "
                                 "vehicle's, 4 s blimp, 2 s quadrotor)"), TimeUnit::kSeconds);
  as_time_option(cmd->add_option("--every", o->every_s, "A window starts this often, > 0 (default: the vehicle's, "
                                 "2 s blimp, 1 s quadrotor)"), TimeUnit::kSeconds);
  as_count_option(cmd->add_option("--jobs,-j", o->jobs, "Threads, 0 to " + std::to_string(kMaxJobs) +
                                                        " (0: all cores)")->capture_default_str(), 0, kMaxJobs);
  cmd->add_flag("--json", o->json, "Print the fit as JSON");
  cmd->callback([o, &g] { run(*o, g); });
}};

}  // namespace
}  // namespace nrtrack::cli::identify
