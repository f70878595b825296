// SPDX-License-Identifier: BSD-3-Clause
// simulate_run.cpp — one simulate run: options to a checked spec (instances, typed values), the
// closed loop, statistics and the JSON summary (see simulate_run.hpp).
#include "simulate_run.hpp"

#include "metrics_json.hpp"
#include "option_numbers.hpp"
#include "pil_controller.hpp"
#include "resolve.hpp"
#include "yaml_file.hpp"

#include <nrtrack/runlog/number_text.hpp>
#include <nrtrack/sim/simulator.hpp>

#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <cstdio>
#include <map>
#include <memory>
#include <random>

namespace nrtrack::cli {

using Json = nlohmann::ordered_json;

namespace {

// Binds a suite-file / command-line key to a member of SimulateOptions, once.
struct OptionField {
  const char* key;
  std::string SimulateOptions::*text = nullptr;
  double SimulateOptions::*number = nullptr;
  uint64_t SimulateOptions::*integer = nullptr;
  std::vector<std::string> SimulateOptions::*texts = nullptr;
  std::optional<double> SimulateOptions::*optional_number = nullptr;
  std::optional<TimeUnit> time = std::nullopt;  // a time: a bare number is in this unit, a suffix converts
};
// For the optional numbers (given or not, no sentinel value).
OptionField optional_field(const char* key, std::optional<double> SimulateOptions::*member) {
  OptionField f{key};
  f.optional_number = member;
  return f;
}
OptionField timed(OptionField f, TimeUnit unit) {
  f.time = unit;
  return f;
}

const std::vector<OptionField>& option_fields() {
  using O = SimulateOptions;
  static const std::vector<OptionField> fields = {
      {"vehicle", &O::vehicle},          {"controller", &O::controller},
      {"config", &O::config},            {"set", nullptr, nullptr, nullptr, &O::sets},
      {"vehicle-set", nullptr, nullptr, nullptr, &O::vehicle_sets},
      {"plant", &O::plant},              {"plant-set", nullptr, nullptr, nullptr, &O::plant_sets},
      {"trajectory", &O::trajectory},    {"speed", nullptr, &O::speed},
      {"start", &O::start},
      timed(optional_field("cushion", &O::cushion), TimeUnit::kSeconds),
      timed(optional_field("duration", &O::duration), TimeUnit::kSeconds),
      timed({"plant-step", nullptr, &O::plant_step_ms}, TimeUnit::kMilliseconds),
      {"seed", nullptr, nullptr, &O::seed},
      {"noise", &O::noise},              {"wind", &O::wind},
      {"gust", nullptr, &O::gust},
      timed({"gust-tau", nullptr, &O::gust_tau}, TimeUnit::kSeconds),
      timed({"input-delay", nullptr, &O::input_delay_ms}, TimeUnit::kMilliseconds),
      timed({"latency", &O::latency}, TimeUnit::kMilliseconds),  // or 'measured'
      {"cpu-scale", nullptr, &O::cpu_scale},
      {"x0", &O::x0},                    {"u0", &O::u0},
      {"pil", &O::pil},                  optional_field("mcu-hz", &O::mcu_hz),
      timed(optional_field("pil-timeout", &O::pil_timeout), TimeUnit::kSeconds),
  };
  return fields;
}

const OptionField* field_of(const std::string& key) {
  for (const auto& f : option_fields())
    if (key == f.key) return &f;
  return nullptr;
}

// Every number an option gives is finite and in its documented range (--help states them).
void check_range(double v, const char* option, double lo, const char* range, bool open_lo = false) {
  if (!std::isfinite(v) || (open_lo ? !(v > lo) : !(v >= lo)))
    throw Failure(std::string(option) + " must be " + range + " (got " + std::to_string(v) + ")");
}

// --pil replaces the controller plugin: what configures a plugin cannot act with it, and the
// PIL options act on nothing without it.
void check_pil_options(const SimulateOptions& o) {
  if (o.pil.empty()) {
    if (o.mcu_hz) throw Failure("--mcu-hz goes with --pil (it turns the process's counts into compute time)");
    if (o.pil_timeout) throw Failure("--pil-timeout goes with --pil");
    return;
  }
  if (!o.config.empty() || !o.sets.empty())
    throw Failure("--config and --set configure a controller plugin; with --pil the process is the "
                  "controller, its parameters compiled in");
  if (o.mcu_hz) check_range(*o.mcu_hz, "--mcu-hz", 0, "a positive, finite frequency in Hz", true);
  if (o.pil_timeout) check_range(*o.pil_timeout, "--pil-timeout", 0, "a positive, finite time in s", true);
  if (o.mcu_hz && !o.latency.empty())
    throw Failure("--mcu-hz and --latency both set the compute model; give one of them");
}

// Bounded work: a run that would not fit in memory or not finish in reasonable time is refused
// before it starts, with the numbers.
void check_work(const sim::Options& s, double trajectory_s, double period_s, int nx, int nu) {
  const double t_end = s.duration_s > 0 ? s.duration_s : trajectory_s;
  const double ticks = t_end / period_s + 1;
  const double bytes_per_tick = 8.0 * (nx + nu + 4 + 2) + 4;  // x, u, ref, t, solve_ns, flags
  const double gib = ticks * bytes_per_tick / (1024.0 * 1024 * 1024);
  constexpr double kMaxGiB = 4.0, kMaxPlantSteps = 2e9;
  char buf[240];
  if (gib > kMaxGiB) {
    std::snprintf(buf, sizeof buf, "the run would log %.3g ticks (%.1f GiB, more than %.0f GiB): "
                  "shorten --duration (%.4g s)", ticks, gib, kMaxGiB, t_end);
    throw Failure(buf);
  }
  const double plant_steps = t_end / s.plant_step_s;
  if (plant_steps > kMaxPlantSteps) {
    std::snprintf(buf, sizeof buf, "the run would take %.3g plant steps (more than %.0e, hours of "
                  "work): lengthen --plant-step (%.3g ms) or shorten --duration", plant_steps,
                  kMaxPlantSteps, s.plant_step_s * 1e3);
    throw Failure(buf);
  }
}

// FNV-1a of a file's bytes: enough to tell that a rerun's file is not the one flown (it guards
// against edits, not against someone forging a collision).
std::string file_fingerprint(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  uint64_t h = 1469598103934665603ull;
  for (char c; in.get(c);) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ull;
  char buf[32];  // "fnv1a64:" + 16 hex digits + NUL = 25
  std::snprintf(buf, sizeof buf, "fnv1a64:%016llx", static_cast<unsigned long long>(h));
  return buf;
}

// The CPU drawing the platform's power for as long as each step computes: an estimate, not a
// measurement.
RunOutput::Energy energy_estimate(const runlog::RunLog& log, const ComputeEntry* entry) {
  RunOutput::Energy e;
  if (!entry || !entry->power_w) {
    e.reason = entry ? "the platform gives no power figure" : "no --platform given";
    return e;
  }
  e.power_w = entry->power_w;
  std::vector<double> uj;
  for (auto ns : log.solve_ns)
    if (ns >= 0) uj.push_back(*entry->power_w * 1e-3 * static_cast<double>(ns));
  const auto s = metrics::compute(uj, 0.0);
  if (s.samples == 0) {
    e.reason = "no controller step ran";
  } else {
    e.per_step_uj_mean = s.mean_us;
    e.per_step_uj_std = s.std_us;
  }
  return e;
}

void write_energy(JsonWriter& j, const RunOutput::Energy& e) {
  j.key("energy").begin_object().field("estimate", true);
  if (!e.per_step_uj_mean) {
    j.key("per_step_uj_mean").null().key("per_step_uj_std").null();
    j.field("reason", e.reason);
  } else {
    j.field("per_step_uj_mean", *e.per_step_uj_mean).field("per_step_uj_std", *e.per_step_uj_std);
  }
  if (e.power_w) j.field("power_w", *e.power_w);
  j.end_object();
}

// The files a run reads, by the metadata key of their fingerprint; only those that are files on
// disk (a plugin's shipped defaults and built-in trajectories are part of the plugin).
std::vector<std::pair<std::string, std::string>> files_read(const SimulateOptions& o,
                                                             const VehicleSetup& model,
                                                             const VehicleSetup* plant,
                                                             const ControllerSetup* controller,
                                                             const Platform* platform) {
  const auto& keys = file_fingerprint_keys();
  const std::string paths[] = {o.trajectory, controller ? controller->config_path : "", model.config_path,
                               plant ? plant->config_path : "", platform ? platform->path : ""};
  std::vector<std::pair<std::string, std::string>> files;
  for (size_t i = 0; i < keys.size(); ++i) {
    std::error_code ec;
    if (!paths[i].empty() && std::filesystem::is_regular_file(paths[i], ec)) files.emplace_back(keys[i], paths[i]);
  }
  return files;
}

// A rerun flies the files the log recorded, or says which changed (both fingerprints).
void check_unchanged(const RerunCheck& rerun, const std::vector<std::pair<std::string, std::string>>& files,
                     const std::map<std::string, std::string>& now) {
  for (const auto& [key, path] : files) {
    const auto logged = rerun.fingerprints.find(key);
    if (logged == rerun.fingerprints.end() || logged->second == now.at(key)) continue;
    if (rerun.force) {
      spdlog::warn("{}: {} changed since the run was logged (logged {}, now {}); rerunning with it as it is "
                   "now (--force)", rerun.log, path, logged->second, now.at(key));
      continue;
    }
    throw Failure(rerun.log + ": " + path + " changed since the run was logged (logged " + logged->second +
                  ", now " + now.at(key) + "); --force reruns with the file as it is now");
  }
}

}  // namespace

sim::Options sim_options(const SimulateOptions& o, int nx, int nu) {
  sim::Options s;
  check_range(o.plant_step_ms, "--plant-step", 0, "a positive, finite time in ms", true);
  check_range(o.gust, "--gust", 0, "a finite force >= 0 N");
  check_range(o.gust_tau, "--gust-tau", 0, "a positive, finite time in s", true);
  check_range(o.input_delay_ms, "--input-delay", 0, "a finite time >= 0 ms");
  check_range(o.cpu_scale, "--cpu-scale", 0, "a positive, finite factor", true);
  s.plant_step_s = o.plant_step_ms * 1e-3;
  // --duration: unset (the trajectory's length) or a finite positive time.
  if (o.duration && !(*o.duration > 0 && std::isfinite(*o.duration)))
    throw Failure("--duration must be a positive, finite time in s (got " + std::to_string(*o.duration) + ")");
  s.duration_s = o.duration.value_or(-1.0);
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
      const double ms = parse_quantity(o.latency, TimeUnit::kMilliseconds, "--latency");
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

trajectory::Options trajectory_options(const SimulateOptions& o, const VehicleSetup& model) {
  trajectory::Options topt;
  check_range(o.speed, "--speed", 0, "a positive, finite factor", true);
  topt.speed = o.speed;
  if (o.cushion) {
    if (!(*o.cushion >= 0 && std::isfinite(*o.cushion)))
      throw Failure("--cushion must be a finite time >= 0 s");
    topt.cushion_s = *o.cushion;
  }
  // An option that cannot act is refused rather than silently ignored (make_trajectory refuses
  // --speed and --cushion for trajectories flown as written).
  if (const char* set = model.vehicle.info().trajectory_set; o.cushion && set && std::string(set) == "blimp")
    throw Failure("--cushion applies to the quadrotor trajectories; the blimp's hold is part of each path");
  if (!o.start.empty()) {
    const auto p = parse_numbers(o.start, trajectory::kOutputs, "--start");
    topt.start = trajectory::Vec4{p[0], p[1], p[2], p[3]};
  }
  return topt;
}

void start_at(const std::optional<trajectory::Vec4>& start, const plugins::Vehicle& plant, sim::Options& sopt) {
  if (!start || !sopt.x0.empty()) return;
  // The vehicle starts where the trajectory was anchored, at rest (its paths may not pass there:
  // the circles impose their radius at once, as the paper's do).
  std::vector<double> x(plant.nx()), u(plant.nu());
  plant.equilibrium(start->data(), x.data(), u.data());
  sopt.x0 = x;
  if (sopt.u0.empty()) sopt.u0 = u;
}

const std::vector<std::string>& file_fingerprint_keys() {
  static const std::vector<std::string> keys{"trajectory_file_hash", "controller_config_hash",
                                             "vehicle_config_hash", "plant_config_hash", "platform_file_hash"};
  return keys;
}

const std::vector<std::string>& simulate_option_keys() {
  static const std::vector<std::string> keys = [] {
    std::vector<std::string> k;
    for (const auto& f : option_fields()) k.push_back(f.key);
    return k;
  }();
  return keys;
}

void set_simulate_option(SimulateOptions& o, const std::string& key, const YAML::Node& value,
                         const std::string& where) {
  const OptionField* f = field_of(key);
  if (!f) {
    std::string known;
    for (const auto& k : simulate_option_keys()) known += (known.empty() ? "" : ", ") + k;
    throw Failure(where + ": key '" + key + "': not a simulate option (known: " + known + ")");
  }
  std::vector<std::string> items;
  if (value.IsScalar()) {
    items.push_back(value.Scalar());
  } else if (value.IsSequence()) {
    for (const auto& v : value) {
      if (!v.IsScalar()) throw Failure(where + ": key '" + key + "': expected a list of values");
      items.push_back(v.Scalar());
    }
  } else {
    throw Failure(where + ": key '" + key + "': expected a value or a list");
  }
  if (f->texts) {
    o.*(f->texts) = items;
    return;
  }
  std::string joined;
  for (const auto& i : items) joined += (joined.empty() ? "" : ",") + i;
  if (f->text) {
    o.*(f->text) = joined;
    return;
  }
  const std::string what = where + ": key '" + key + "'";
  const auto v = f->time ? std::vector<double>{parse_quantity(joined, *f->time, what)}
                         : parse_numbers(joined, 1, what);
  if (f->number) {
    o.*(f->number) = v[0];
  } else if (f->optional_number) {
    o.*(f->optional_number) = v[0];
  } else {
    if (!(v[0] >= 0) || v[0] != std::floor(v[0]) || v[0] > 1.8e19)
      throw Failure(where + ": key '" + key + "': expected a non-negative whole number");
    o.*(f->integer) = static_cast<uint64_t>(v[0]);
  }
}

std::map<std::string, CLI::Option*> add_run_options(CLI::App* cmd, SimulateOptions& r,
                                                    const std::vector<std::string>& skip) {
  // A run option: also a suite-file key (docs/suites.md), so remember it by that key.
  std::map<std::string, CLI::Option*> options;
  // Options in `skip` go to a scratch app that is thrown away, so the calls below stay one list.
  CLI::App scratch;
  auto add = [&](const std::string& key, auto& member, const std::string& help,
                 const std::string& alias = "") {
    if (std::find(skip.begin(), skip.end(), key) != skip.end())
      return scratch.add_option("--" + key, member, help);
    CLI::Option* opt = cmd->add_option("--" + key + alias, member, help);
    options[key] = opt;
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
  add("speed", r.speed, "Trajectory speed factor, > 0 (2 = the papers' 2x variants)")
      ->capture_default_str();
  add("start", r.start,
      "Start pose of the blimp's built-in trajectories, m, m, m, rad: lemniscates are centred on "
      "it, circles and helices start at its angle about (0, 0), as in the paper's code; the vehicle "
      "starts there at rest unless --x0 (default: 0.8,0,-1.3,0; any finite pose)")
      ->type_name("X,Y,Z,YAW");
  add("cushion", r.cushion, "Hover before and after the quadrotor trajectories, >= 0 (default: the "
      "set's, 8 s)");
  add("duration", r.duration, "Simulated time, > 0 (default: the trajectory's length)");
  add("plant-step", r.plant_step_ms, "Plant RK4 step, > 0")->capture_default_str();
  add("seed", r.seed, "Seed for noise, gusts and platform compute times, a whole number >= 0 (same "
      "seed, same run)")
      ->capture_default_str();
  add("noise", r.noise,
      "Measurement noise standard deviation, each >= 0: one value for all states or one per state, "
      "in the states' units")->type_name("SIGMA[,...]");
  add("wind", r.wind, "Constant wind force on the vehicle, world frame (NED), N, each any finite value")
      ->type_name("FX,FY,FZ");
  add("gust", r.gust, "Gust force standard deviation per axis, N, >= 0 (Ornstein-Uhlenbeck)")
      ->capture_default_str();
  add("gust-tau", r.gust_tau, "Gust correlation time, > 0")->capture_default_str();
  add("input-delay", r.input_delay_ms, "Transport delay of every command, >= 0")
      ->capture_default_str();
  add("latency", r.latency,
      time_help("Real-time emulation: a TIME >= 0 applies each command that long after its tick; "
                "'measured' uses the controller's measured compute time (times --cpu-scale). "
                "A controller still busy at a tick misses it and the last command stays.",
                TimeUnit::kMilliseconds))
      ->type_name("TIME|measured");
  add("cpu-scale", r.cpu_scale,
      "With --latency measured: how many times slower the target CPU is than this one, > 0")
      ->capture_default_str();
  add("x0", r.x0, "Initial state, each any finite value (default: at rest on the reference's first point)")
      ->type_name("X1,...");
  add("u0", r.u0, "Initial input, each any finite value (default: the vehicle's equilibrium input)")
      ->type_name("U1,...");
  add("pil", r.pil,
      "Processor in the loop: COMMAND (run by /bin/sh) is the controller, speaking the PIL line "
      "protocol on its stdin/stdout (docs/codegen.md), e.g. \"make -s -C gen run-pil\"; not with "
      "--controller, --config, --set")->type_name("COMMAND");
  add("mcu-hz", r.mcu_hz,
      "With --pil: the clock of the processor, Hz, > 0; each step's count / HZ is its compute time "
      "(blocking: a step longer than the period misses ticks). Without: the round trip's wall time")
      ->type_name("HZ");
  add("pil-timeout", r.pil_timeout, "With --pil: how long to wait for each line of the process, > 0 "
      "(default: 10 s)");
  // The time options take a unit suffix; their help says which unit a bare number is.
  for (auto& [key, opt] : options)
    if (const OptionField* f = field_of(key); f->time && !f->text) as_time_option(opt, *f->time);
  if (options.count("seed")) as_count_option(options.at("seed"), 0, UINT64_MAX);
  return options;
}

std::vector<std::string> simulate_option_values(const SimulateOptions& o, const std::string& key) {
  const OptionField* f = field_of(key);
  if (!f) return {};
  if (f->text) {
    const std::string& v = o.*(f->text);
    return v.empty() ? std::vector<std::string>{} : std::vector<std::string>{v};
  }
  if (f->texts) return o.*(f->texts);
  if (f->number) return {exact_number(o.*(f->number))};
  if (f->integer) return {std::to_string(o.*(f->integer))};
  if (f->optional_number && o.*(f->optional_number)) return {exact_number(*(o.*(f->optional_number)))};
  return {};
}

void copy_simulate_option(SimulateOptions& to, const SimulateOptions& from, const std::string& key) {
  const OptionField* f = field_of(key);
  if (!f) return;
  if (f->text) to.*(f->text) = from.*(f->text);
  if (f->number) to.*(f->number) = from.*(f->number);
  if (f->integer) to.*(f->integer) = from.*(f->integer);
  if (f->optional_number) to.*(f->optional_number) = from.*(f->optional_number);
  if (f->texts) to.*(f->texts) = from.*(f->texts);
}

RunSpec::RunSpec(const SimulateOptions& o, const plugins::Registry& registry, const Platform* platform,
                 const RerunCheck* rerun, const GivenInputs* given)
    : options(o), model(make_vehicle(registry, o.vehicle, o.vehicle_sets)) {
  if (!o.plant.empty() || !o.plant_sets.empty())
    plant_setup.emplace(make_vehicle(registry, o.plant.empty() ? o.vehicle : o.plant, o.plant_sets, "--plant-set"));
  const auto& plant = this->plant();
  if (plant.nx() != model.vehicle.nx() || plant.nu() != model.vehicle.nu())
    throw Failure("--plant '" + plant.name() + "' has a different state or input size than the "
                  "controller's model '" + model.vehicle.name() + "'");
  check_pil_options(o);
  if (o.pil.empty()) controller_setup.emplace(make_controller(registry, o.controller, o.config, o.sets, model));
  else pil = std::make_unique<PilController>(o.pil, o.pil_timeout.value_or(kDefaultPilTimeoutS), model.vehicle);
  plugins::Controller& controller = this->controller();

  const trajectory::Options topt = trajectory_options(o, model);
  std::shared_ptr<const trajectory::Trajectory> traj;
  if (given && given->reference) traj = given->reference;
  else traj = make_trajectory(o.trajectory, model, topt);
  trajectory = traj;

  auto& sopt = sim;
  sopt = sim_options(o, plant.nx(), plant.nu());
  start_at(topt.start, plant, sopt);
  check_work(sopt, traj->duration(), controller.period(), plant.nx(), plant.nu());
  // A run without one whole control period has no command acting on the vehicle: its figures
  // would be zeros from nothing.
  if (const double t_end = sopt.duration_s > 0 ? sopt.duration_s : traj->duration(); t_end < controller.period()) {
    char buf[320];
    std::snprintf(buf, sizeof buf, "the run (%.6g s%s) is shorter than one control period of '%s' (%.6g s): no "
                  "command would act; fly at least one period or raise the controller's rate",
                  t_end, sopt.duration_s > 0 ? ", --duration" : ", the trajectory's length",
                  controller.name().c_str(), controller.period());
    throw Failure(buf);
  }
  auto& entry = platform_entry;
  if (platform) {
    if (!o.latency.empty() || o.mcu_hz)
      throw Failure(std::string(o.mcu_hz ? "--mcu-hz" : "--latency") +
                    " and --platform both set the compute model; give one of them");
    entry = platform->find(controller.name(), model.vehicle.name(), traj->name());
    if (!entry)
      throw Failure(platform->path + ": no compute entry for controller '" + controller.name() +
                    "' on vehicle '" + model.vehicle.name() + "'");
    sopt.latency = entry->latency;
    sopt.latency.prediction_model = &model.vehicle;
    platform_name = platform->name;
    const bool installed = find_installed("platforms", platform->name) == platform->path;
    platform_option = installed ? platform->name : platform->path;
  }
  if (pil) {
    const double t_end = sopt.duration_s > 0 ? sopt.duration_s : traj->duration();
    pil->reserve(static_cast<size_t>(t_end / controller.period()) + 2);
  }
  // Data as the compute model: each step's time drawn from the given samples, seeded.
  std::shared_ptr<std::mt19937_64> draw;
  if (given && !given->compute_samples_s.empty()) {
    if (!o.latency.empty() || platform || o.mcu_hz)
      throw Failure("the run's compute times come from its log; --latency, --platform and --mcu-hz do not apply");
    draw = std::make_shared<std::mt19937_64>(o.seed ^ 0x5bd1e995u);
    sopt.latency.mode = sim::Latency::Mode::kReported;
    sopt.latency.architecture = given->architecture;
    sopt.latency.step_cost_s = [draw, s = &given->compute_samples_s] {
      return (*s)[std::uniform_int_distribution<size_t>(0, s->size() - 1)(*draw)];
    };
  }
  compute_model = draw ? given->compute_description : describe(sopt.latency);
  if (pil && o.mcu_hz) {
    sopt.latency.mode = sim::Latency::Mode::kReported;
    sopt.latency.step_cost_s = [p = pil.get(), hz = *o.mcu_hz] { return static_cast<double>(p->last_count()) / hz; };
    char buf[160];
    std::snprintf(buf, sizeof buf, "%s / %.6g Hz, blocking", pil->hello().unit.c_str(), *o.mcu_hz);
    compute_model = buf;
  }
  // The instruction-set level each plugin runs at (docs/plugins.md): a run repeats byte for byte
  // on the same levels, and may differ in its last digits on others.
  const std::pair<const char*, const plugins::LoadedPlugin*> isa_of[] = {
      {"vehicle", model.plugin}, {"plant", plant_setup ? plant_setup->plugin : model.plugin},
      {"controller", controller_setup ? controller_setup->plugin : nullptr}};
  for (const auto& [role, plugin] : isa_of)
    isa.emplace_back(role, plugin ? std::optional<std::string>(plugin->isa) : std::nullopt);
  if (rerun && !rerun->isa.empty() && rerun->isa != isa_text(isa))
    spdlog::warn("{}: the run was flown at instruction-set levels '{}', this one loads '{}': its figures may "
                 "differ in their last digits (NRTRACK_ISA picks a level; docs/plugins.md)",
                 rerun->log, rerun->isa, isa_text(isa));
  const auto files = files_read(o, model, plant_setup ? &*plant_setup : nullptr,
                                controller_setup ? &*controller_setup : nullptr, platform);
  for (const auto& [key, path] : files) fingerprints[key] = file_fingerprint(path);
  if (rerun) check_unchanged(*rerun, files, fingerprints);
}

RunSpec::~RunSpec() = default;

plugins::Controller& RunSpec::controller() { return pil ? pil->controller() : controller_setup->controller; }

std::string RunSpec::controller_config() const {
  return pil ? "pil: " + options.pil : controller_setup->config_path;
}

std::string isa_text(const IsaLevels& levels) {
  std::string text;
  for (const auto& [role, level] : levels)
    if (level) text += (text.empty() ? "" : ", ") + role + " " + *level;
  return text;
}

RunOutput fly(RunSpec& spec, const std::function<void(double, double)>& progress) {
  const SimulateOptions& o = spec.options;
  const auto& model = spec.model;
  const auto& plant = spec.plant();
  plugins::Controller& controller = spec.controller();
  const auto& traj = spec.trajectory;
  const auto& pil = spec.pil;
  const std::string config_path = spec.controller_config();
  spec.sim.progress = progress;
  sim::Result res;
  try {
    res = sim::simulate(plant, controller, *traj, spec.sim);
  } catch (const plugins::PluginError& e) {
    // A plugin's error while it flies is the run failing (created, its parameters were accepted).
    throw Failure(e.what(), kRunFailed);
  }

  RunOutput out;
  out.period_s = controller.period();
  out.track_begin_s = traj->track_begin();
  out.track_end_s = traj->track_end();
  out.duration_s = res.t_end;
  out.diverged = res.diverged;
  out.message = res.message;
  for (const auto& e : res.counters) out.events.emplace_back(e.name, e.value);
  out.vehicle = model.vehicle.name();
  out.plant = plant.name();
  out.controller = controller.name();
  out.trajectory = traj->name();
  out.speed = o.speed;
  out.seed = o.seed;
  // What flew, by file: `plant` above is the plugin, here the config (blimp_flown.yaml, ...).
  const auto config_of = [](const std::string& path) { return path.empty() ? std::string("defaults") : path; };
  out.vehicle_config = config_of(model.config_path);
  out.plant_config = config_of(spec.plant_setup ? spec.plant_setup->config_path : model.config_path);
  out.controller_config = pil ? config_path : config_of(config_path);
  out.compute_emulated = spec.sim.latency.mode != sim::Latency::Mode::kNone;
  out.compute_model = spec.compute_model;
  out.platform = spec.platform_name;
  out.isa = spec.isa;
  if (spec.platform_entry) out.platform_entry = spec.platform_entry->where;
  const std::string& compute_model = spec.compute_model;
  auto& log = res.log;
  log.metadata["vehicle"] = model.vehicle.name();
  log.metadata["vehicle_config"] = model.config_path.empty() ? "defaults" : model.config_path;
  log.metadata["plant"] = plant.name();
  log.metadata["controller"] = controller.name();
  log.metadata["controller_config"] = config_path.empty() ? "defaults" : config_path;
  log.metadata["trajectory"] = traj->name();
  log.metadata["speed"] = std::to_string(o.speed);
  log.metadata["seed"] = std::to_string(o.seed);
  log.metadata["period_s"] = std::to_string(out.period_s);
  log.metadata["compute_model"] = compute_model;
  if (pil) {
    // The log's columns are fixed (docs/log-format.md): the counts' summary goes in its metadata.
    out.pil = RunOutput::Pil{o.pil, pil->hello().unit, pil->counts(), o.mcu_hz};
    const auto& counts = out.pil->counts;
    log.metadata["pil_command"] = o.pil;
    log.metadata["pil_count_unit"] = pil->hello().unit;
    for (const auto& [key, v] : {std::pair{"pil_count_median", counts.median}, {"pil_count_max", counts.max}}) {
      std::string text;
      runlog::append_number(text, v);
      log.metadata[key] = text;
    }
  }
  if (!spec.platform_name.empty()) {
    log.metadata["platform"] = spec.platform_name;
    log.metadata["option.platform"] = Json::array({spec.platform_option}).dump();
  }
  log.metadata["nrtrack_version"] = NRTRACK_VERSION;
  log.metadata["isa"] = isa_text(spec.isa);
  // Every option that shaped the run, so the log describes it and `simulate --rerun` repeats it.
  for (const auto& key : simulate_option_keys()) {
    const auto values = simulate_option_values(o, key);
    if (pil && key == "controller") continue;  // the process is the controller
    if (!values.empty()) log.metadata["option." + key] = Json(values).dump(-1, ' ', false, Json::error_handler_t::replace);
  }
  for (const auto& [key, fingerprint] : spec.fingerprints) log.metadata[key] = fingerprint;

  out.tracking = metrics::tracking(log, out.track_begin_s, out.track_end_s);
  // A diverged run's figures over its partial log are no result.
  if (res.diverged) metrics::mark_undefined(out.tracking, "the run stopped early: " + res.message);
  out.compute = metrics::compute(metrics::solve_times_us(log), 0.0);
  out.compute.deadline_misses = res.deadline_misses;
  out.energy = energy_estimate(log, spec.platform_entry ? &*spec.platform_entry : nullptr);
  out.log = std::move(log);
  return out;
}

RunOutput simulate_run(const SimulateOptions& o, const plugins::Registry& registry,
                       const Platform* platform, const std::function<void(double, double)>& progress,
                       const RerunCheck* rerun, const GivenInputs* given) {
  RunSpec spec(o, registry, platform, rerun, given);
  return fly(spec, progress);
}

void write_run_fields(JsonWriter& j, const RunOutput& out) {
  j.field("vehicle", out.vehicle)
      .field("plant", out.plant)
      .field("controller", out.controller)
      .field("trajectory", out.trajectory)
      .field("speed", out.speed)
      .field("seed", static_cast<unsigned long long>(out.seed))
      .field("period_s", out.period_s)
      .field("duration_s", out.duration_s)
      .field("diverged", out.diverged);
  if (out.diverged) j.field("message", out.message);
  j.key("configs").begin_object()
      .field("vehicle", out.vehicle_config)
      .field("plant", out.plant_config)
      .field("controller", out.controller_config)
      .end_object();
  j.key("metrics").begin_object();
  write_tracking_fields(j, out.tracking);
  j.end_object();
  j.key("compute").begin_object();
  write_compute_fields(j, out.compute);
  j.field("source", out.compute_emulated ? "emulated" : "measured")
      .field("model", out.compute_model);
  if (!out.platform_entry.empty()) j.field("platform_entry", out.platform_entry);
  if (const auto& pil = out.pil) {
    j.key("pil").begin_object()
        .field("command", pil->command)
        .field("unit", pil->unit)
        .field("samples", pil->counts.samples)
        .field("median", pil->counts.median)
        .field("mean", pil->counts.mean)
        .field("max", pil->counts.max);
    if (pil->mcu_hz) j.field("mcu_hz", *pil->mcu_hz);
    else j.key("mcu_hz").null();
    j.end_object();
  }
  j.end_object();
  if (!out.platform.empty()) j.field("platform", out.platform);
  else j.key("platform").null();
  j.key("isa").begin_object();
  for (const auto& [role, level] : out.isa) {
    if (level) j.field(role, *level);
    else j.key(role).null();
  }
  j.end_object();
  write_energy(j, out.energy);
  j.key("events").begin_object();
  for (const auto& [name, value] : out.events) j.field(name, value);
  j.end_object();
}

std::string run_json(const RunOutput& run) {
  JsonWriter j;
  j.begin_object();
  write_run_fields(j, run);
  j.end_object();
  return j.str();
}

Json run_json_tree(const RunOutput& run) {
  JsonWriter j(JsonWriter::kTree);
  j.begin_object();
  write_run_fields(j, run);
  j.end_object();
  return j.tree();
}

void print_run_table(const RunOutput& run) {
  const auto& m = run.tracking;
  const auto& c = run.compute;
  const auto& md = run.log.metadata;
  auto meta = [&](const char* k) {
    auto it = md.find(k);
    return it == md.end() ? std::string() : it->second;
  };
  std::printf("nrtrack simulate: %s on %s, trajectory %s\n", meta("controller").c_str(),
              meta("vehicle").c_str(), meta("trajectory").c_str());
  const double t_end = run.log.rows() ? run.log.t.back() : 0.0;
  std::printf("  simulated            %8.2f s, %zu ticks at %.0f Hz%s\n", t_end, run.log.rows(),
              1.0 / run.period_s, run.diverged ? "  ** STOPPED EARLY **" : "");
  std::printf("\n  tracking\n");
  print_tracking_figures(m, "cushions/holds clipped", "x, y, z, yaw together: the paper's blimp figure",
                         "ticks");
  const bool emulated = meta("compute_model") != "instantaneous";
  std::printf("\n  controller compute (%s)\n",
              emulated ? ("emulated: " + meta("compute_model")).c_str() : "wall clock per step");
  if (c.samples == 0)
    std::printf("    n/a (no controller step ran)\n");
  else
    std::printf("    median %.2f us, mean %.2f us, p99 %.2f us, max %.2f us over %zu steps\n",
                c.median_us, c.mean_us, c.p99_us, c.max_us, c.samples);
  std::printf("    deadline misses    %zu   (period %.1f ms)\n", c.deadline_misses, run.period_s * 1e3);
  if (const std::string unit = meta("pil_count_unit"); !unit.empty())
    std::printf("    pil counts         median %s, max %s %s per step\n", meta("pil_count_median").c_str(),
                meta("pil_count_max").c_str(), unit.c_str());
  if (!run.events.empty()) {
    std::printf("    events             ");
    for (size_t i = 0; i < run.events.size(); ++i)
      std::printf("%s%s %g", i ? ", " : "", run.events[i].first.c_str(), run.events[i].second);
    std::printf("\n");
  }
}

}  // namespace nrtrack::cli
