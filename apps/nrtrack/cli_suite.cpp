// SPDX-License-Identifier: BSD-3-Clause
// cli_suite.cpp — suite files, the parallel runner, shards and merge (see suite.hpp).
#include "suite.hpp"

#include <nrtrack/run/option_numbers.hpp>
#include <nrtrack/run/parallel_runs.hpp>
#include "replay.hpp"
#include <nrtrack/run/resolve.hpp>
#include "shard_file.hpp"
#include "suite_output.hpp"
#include <nrtrack/run/yaml_file.hpp>

#include <nrtrack/config/param_set.hpp>
#include <nrtrack/flightlog/readers.hpp>

#include <spdlog/spdlog.h>

#include <cstdio>
#include <filesystem>
#include <map>
#include <tuple>

namespace nrtrack::cli {

namespace fs = std::filesystem;

namespace {

bool looks_like_path(const std::string& s) {
  return s.find('/') != std::string::npos || s.ends_with(".yaml") || s.ends_with(".yml") ||
         s.ends_with(".csv") || s.ends_with(".log");
}

// Paths in a suite file are relative to the file's folder.
std::string relative_to(const std::string& file, const std::string& path) {
  if (path.empty() || fs::path(path).is_absolute()) return path;
  return (fs::path(file).parent_path() / path).lexically_normal().string();
}

// Keys of a suite file's `runs:` entries besides the simulate options.
const std::vector<std::string> kRunKeys = {"controllers", "trajectories", "speeds", "configs"};

// The options whose value may be a file path (resolved against the suite's folder).
std::string* path_option(SimulateOptions& o, const std::string& key) {
  if (key == "config") return &o.config;
  if (key == "vehicle") return &o.vehicle;
  if (key == "plant") return &o.plant;
  if (key == "trajectory") return &o.trajectory;
  return nullptr;
}

void read_options(const YamlFile& f, const YAML::Node& map, SimulateOptions& o,
                  const std::vector<std::string>& skip) {
  for (const auto& kv : map) {
    const std::string k = f.key(kv.first);
    if (std::find(skip.begin(), skip.end(), k) != skip.end()) continue;
    set_simulate_option(o, k, kv.second, f.where(kv.first));
    if (std::string* p = path_option(o, k); p && looks_like_path(*p)) *p = relative_to(f.path, *p);
  }
}

}  // namespace

Suite load_suite(const std::string& spec, const SimulateOptions& cli,
                 const std::vector<std::string>& cli_keys) {
  const std::string path = looks_like_path(spec) ? spec : find_installed("suites", spec);
  if (path.empty())
    throw Failure("--suite '" + spec + "': no such installed suite (configs/suites/) and not a "
                  "YAML file");
  const YamlFile f = load_yaml_map(path);
  f.only_keys(f.root, {"name", "description", "platform", "notes", "figures", "defaults", "runs", "logs", "twins"},
              "a suite file");
  // `twins: true` asks every log entry for its twins (an entry's own `twins:` overrides it).
  const bool twins_default = f.root["twins"] ? f.flag(f.root["twins"], "twins") : false;
  Suite s;
  s.path = path;
  s.name = f.root["name"] ? f.text(f.root["name"], "name") : fs::path(path).stem().string();
  if (f.root["description"]) s.description = f.text(f.root["description"], "description");
  if (f.root["platform"]) s.platform = f.text(f.root["platform"], "platform");
  if (f.root["notes"]) s.notes = f.list(f.root["notes"], "notes");

  if (const auto figs = f.root["figures"]) {
    if (!figs.IsSequence()) f.fail(figs, "figures", "expected a list of {label, run, flight}");
    for (const auto& fig : figs) {
      if (!fig.IsMap()) f.fail(fig, "figures", "expected {label, run, flight}");
      f.only_keys(fig, {"label", "run", "flight"}, "a figure");
      if (!fig["run"]) f.fail(fig, "run", "missing: the key of a run's \"metrics\"");
      SuiteFigure sf;
      sf.run = f.text(fig["run"], "run");
      sf.label = fig["label"] ? f.text(fig["label"], "label") : sf.run;
      if (fig["flight"]) sf.flight = f.text(fig["flight"], "flight");
      s.figures.push_back(sf);
    }
  } else {
    s.figures.push_back({"position RMSE (clipped) [m]", "rmse_position_clipped_m", ""});
  }

  SimulateOptions base;
  if (const auto d = f.root["defaults"]) {
    if (!d.IsMap()) f.fail(d, "defaults", "expected a map of simulate options");
    read_options(f, d, base, {});
  }
  auto add_controller = [&](const std::string& c) {
    if (std::find(s.controllers.begin(), s.controllers.end(), c) == s.controllers.end())
      s.controllers.push_back(c);
  };
  // The tables have one cell per (controller, trajectory, speed) of the runs, and of the flights:
  // a second entry for a cell would run and be lost, so it is refused, naming both entries.
  std::map<std::tuple<bool, std::string, std::string, double>, std::string> cells;
  auto add_entry = [&](SuiteEntry e, const YAML::Node& node) {
    const bool flight = e.kind == SuiteEntry::Kind::kFlight;
    const auto& o = e.options;
    const auto cell = std::make_tuple(flight, o.controller, o.trajectory, o.speed);
    if (const auto [it, fresh] = cells.emplace(cell, f.where(node)); !fresh)
      throw Failure(f.where(node) + ": a second " + (flight ? "flight log" : "run") + " of " + o.controller +
                    " on " + o.trajectory + " at speed " + exact_number(o.speed) + " (the first: " +
                    it->second + "); the tables have one cell for each: drop one, or give it another "
                    "trajectory or speed");
    add_controller(e.options.controller);
    s.entries.push_back(std::move(e));
  };
  const YAML::Node runs = f.root["runs"];
  if (!runs || !runs.IsSequence() || runs.size() == 0)
    throw Failure(f.where(runs ? runs : f.root) + ": key 'runs': expected a list of run entries");
  for (const auto& r : runs) {
    if (!r.IsMap()) throw Failure(f.where(r) + ": a run entry is a map (controllers, trajectories, ...)");
    SimulateOptions entry = base;
    read_options(f, r, entry, kRunKeys);
    const auto controllers = r["controllers"] ? f.list(r["controllers"], "controllers")
                                              : std::vector<std::string>{entry.controller};
    const auto trajectories = r["trajectories"] ? f.list(r["trajectories"], "trajectories")
                                                : std::vector<std::string>{entry.trajectory};
    std::vector<double> speeds{entry.speed};
    if (r["speeds"]) {
      speeds.clear();
      for (const auto& v : f.list(r["speeds"], "speeds"))
        speeds.push_back(parse_numbers(v, 1, f.where(r["speeds"]) + ": key 'speeds'")[0]);
    }
    std::map<std::string, std::string> configs;
    if (const auto c = r["configs"]) {
      if (!c.IsMap()) f.fail(c, "configs", "expected a map controller: config");
      for (const auto& kv : c)
        configs[f.key(kv.first)] = [&] {
          const std::string v = f.text(kv.second, "configs");
          return looks_like_path(v) ? relative_to(f.path, v) : v;
        }();
    }
    for (const auto& [name, cfg] : configs)
      if (std::find(controllers.begin(), controllers.end(), name) == controllers.end())
        f.fail(r["configs"], "configs", "names controller '" + name + "', which this entry does not run");
    const double runs_here = static_cast<double>(trajectories.size()) * speeds.size() * controllers.size();
    if (static_cast<double>(s.entries.size()) + runs_here > kMaxRunsPerJob)
      throw Failure(f.where(r) + ": the suite would fly more than " + std::to_string(kMaxRunsPerJob) +
                    " runs (controllers x trajectories x speeds of its entries): split it into several suites");
    for (const auto& t : trajectories)
      for (double sp : speeds)
        for (const auto& c : controllers) {
          SuiteEntry e;
          e.options = entry;
          e.options.controller = c;
          e.options.trajectory = looks_like_path(t) ? relative_to(f.path, t) : t;
          e.options.speed = sp;
          if (auto it = configs.find(c); it != configs.end()) e.options.config = it->second;
          add_entry(std::move(e), r);
        }
  }
  if (const auto logs = f.root["logs"]) {
    if (!logs.IsSequence()) f.fail(logs, "logs", "expected a list of {controller, trajectory, file}");
    for (const auto& l : logs) {
      if (!l.IsMap()) f.fail(l, "logs", "expected {controller, trajectory, speed, file}");
      f.only_keys(l, {"controller", "trajectory", "speed", "file", "twins"}, "a log entry");
      for (const char* k : {"controller", "trajectory", "file"})
        if (!l[k]) f.fail(l, k, "missing");
      SuiteEntry e;
      e.kind = SuiteEntry::Kind::kFlight;
      e.options.controller = f.text(l["controller"], "controller");
      e.options.trajectory = f.text(l["trajectory"], "trajectory");
      if (l["speed"]) e.options.speed = f.number(l["speed"], "speed");
      e.log_path = relative_to(f.path, f.text(l["file"], "file"));
      e.twins = l["twins"] ? f.flag(l["twins"], "twins") : twins_default;
      add_entry(std::move(e), l);
    }
  }
  // Options given on the command line apply to every run, over the file's values.
  for (auto& e : s.entries)
    if (e.kind == SuiteEntry::Kind::kRun)
      for (const auto& k : cli_keys) copy_simulate_option(e.options, cli, k);
  return s;
}

namespace {

// One entry's outcome: the JSON object plus what the report draws.
struct EntryResult {
  Json json;
  std::optional<RunOutput> run;
  std::optional<flightlog::FlightLog> flight;
  runlog::RunLog flight_aligned;
  std::optional<RunOutput> twin;  // the flight's own twin, for the report
};

// The flight's twins (docs/suites.md#twins): its own controller's, then every other suite
// controller's in the same conditions. A twin that cannot fly is null with the reason.
Json fly_twins(const flightlog::FlightLog& log, const flightlog::Report& report, const Suite& suite,
               const plugins::Registry& registry, EntryResult& r) {
  Json twins = Json::array();
  std::vector<std::string> order{log.controller};
  for (const auto& c : suite.controllers)
    if (c != log.controller) order.push_back(c);
  for (const auto& c : order) {
    replay::Options o;
    o.twin = true;
    if (c != log.controller) o.controller = c;
    Json t{{"controller", c}, {"flown", c == log.controller}};
    try {
      replay::Twin tw = replay::fly_twin(log, report, o, registry);
      Json paper = Json::object(), ratio = Json::object();
      for (const auto& [key, value] : tw.paper) {
        paper[key] = value ? Json(*value) : Json();
        const double flight = replay::flight_paper_figure(report, key);
        ratio[key] = value && flight > 0 ? Json(*value / flight) : Json();
      }
      t["paper"] = paper;
      t["ratio"] = ratio;
      if (c == log.controller) r.twin = std::move(tw.run);
    } catch (const Failure& f) {
      t["paper"] = Json();
      t["reason"] = f.what();
    }
    twins.push_back(std::move(t));
  }
  return twins;
}

EntryResult replay_flight(const SuiteEntry& e, const Suite& suite, const plugins::Registry& registry) {
  EntryResult r;
  flightlog::FlightLog log;
  flightlog::Report report;
  log = flightlog::read_flight_log(e.log_path);
  report = flightlog::analyse(log);
  r.flight_aligned = flightlog::aligned_for_tracking(log);
  Json j;
  j["controller"] = e.options.controller;
  j["trajectory"] = e.options.trajectory;
  j["speed"] = e.options.speed;
  j["file"] = fs::path(e.log_path).filename().string();
  Json replayed = Json::parse(replay::report_json(log, report, {}));
  replayed.erase("log");  // a machine path: the same suite gives the same JSON anywhere
  j["replay"] = std::move(replayed);
  if (e.twins) j["twins"] = fly_twins(log, report, suite, registry, r);
  r.json = std::move(j);
  r.flight = std::move(log);
  return r;
}

// Runs entries[i] for every i in `todo`; results in `todo` order.
std::vector<EntryResult> run_entries(const Suite& suite, const std::vector<size_t>& todo,
                                     const plugins::Registry& registry, const Platform* platform,
                                     int jobs, bool progress) {
  std::vector<EntryResult> results(todo.size());
  auto task = [&](size_t k) {
    const SuiteEntry& e = suite.entries[todo[k]];
    try {
      if (e.kind == SuiteEntry::Kind::kFlight) {
        results[k] = replay_flight(e, suite, registry);
      } else {
        RunOutput out = simulate_run(e.options, registry, platform);
        results[k].json = run_json_tree(out);
        results[k].run = std::move(out);
      }
    } catch (const Failure& f) {
      throw Failure(suite.path + ": " + e.options.controller + " on " + e.options.trajectory +
                        ": " + f.what(),
                    f.kind);
    }
  };
  std::function<void(size_t, size_t)> show;
  if (progress)
    show = [&](size_t done, size_t count) {
      std::fprintf(stderr, "\r  suite %s: %zu / %zu done      ", suite.name.c_str(), done, count);
    };
  run_parallel(todo.size(), jobs, task, show);
  if (progress) std::fprintf(stderr, "\r%60s\r", "");
  return results;
}

Json suite_header(const Suite& suite, const std::string& platform) {
  Json j;
  j["suite"] = suite.name;
  j["platform"] = platform.empty() ? Json() : Json(platform);
  Json figs = Json::array();
  for (const auto& f : suite.figures) figs.push_back({{"label", f.label}, {"run", f.run}, {"flight", f.flight}});
  j["figures"] = figs;
  j["controllers"] = suite.controllers;
  j["notes"] = suite.notes;
  return j;
}

// What makes two parts one job besides the header: every entry's options (paths relative to the
// suite's folder, so the same suite merges from machines that installed it elsewhere).
Json job_of(const Suite& suite) {
  const fs::path folder = fs::path(suite.path).parent_path();
  auto relative = [&](const std::string& p) { return fs::path(p).lexically_relative(folder).string(); };
  Json entries = Json::array();
  for (const auto& e : suite.entries) {
    Json j = Json::object();
    if (e.kind == SuiteEntry::Kind::kFlight) {
      j = {{"flight", relative(e.log_path)}, {"controller", e.options.controller},
           {"trajectory", e.options.trajectory}, {"speed", e.options.speed}};
      if (e.twins) j["twins"] = true;
    } else {
      SimulateOptions o = e.options;
      for (const auto& key : simulate_option_keys()) {
        if (std::string* p = path_option(o, key); p && looks_like_path(*p)) *p = relative(*p);
        if (const auto values = simulate_option_values(o, key); !values.empty()) j[key] = values;
      }
    }
    entries.push_back(std::move(j));
  }
  return {{"entries", entries}};
}

}  // namespace

void run_suite_command(const SuiteCommand& c, const plugins::Registry* registry) {
  if (!c.merge.empty()) {
    if (!c.report.empty())
      throw Failure("--report needs the runs' time series: run the suite itself, not --merge");
    if (!c.out.empty() || !c.shard.empty())
      throw Failure("--merge prints the merged result; --out and --shard do not apply");
    const Merged m = merge_shard_parts(c.merge, ShardKind::kSuite);
    const Json merged = suite_result(m.header, m.results);
    if (c.json) std::printf("%s\n", merged.dump().c_str());
    else print_suite_tables(merged);
    return;
  }
  Suite suite = load_suite(c.suite, c.cli, c.cli_keys);
  const Shard shard = parse_shard(c.shard);
  if (!c.shard.empty() && c.out.empty())
    throw Failure("--shard needs --out FILE.json for its part of the results");
  if (!c.out.empty() && !c.report.empty())
    throw Failure("--report draws a whole suite; with --out (a shard's part) give no --report");
  std::vector<std::string> inputs{suite.path};
  for (const auto& e : suite.entries)
    if (e.kind == SuiteEntry::Kind::kFlight) inputs.push_back(e.log_path);
    else if (!e.options.config.empty()) inputs.push_back(e.options.config);
  check_outputs({{"--out", c.out}, {"--report", c.report}}, inputs);

  std::optional<Platform> platform;
  const std::string platform_spec = !c.platform.empty() ? c.platform : suite.platform;
  if (!platform_spec.empty() && platform_spec != "none") platform = load_platform(platform_spec);

  std::vector<size_t> todo;
  for (size_t i = 0; i < suite.entries.size(); ++i)
    if (shard.covers(i)) todo.push_back(i);
  spdlog::debug("suite {}: {} of {} entries", suite.name, todo.size(), suite.entries.size());
  auto results = run_entries(suite, todo, *registry, platform ? &*platform : nullptr, c.jobs, c.progress);
  std::vector<Json> entries;
  for (auto& r : results) entries.push_back(Json{{r.run ? "run" : "flight", r.json}});

  const Json header = suite_header(suite, platform ? platform->name : "");
  if (!c.out.empty()) {
    write_file_atomically(c.out, shard_part(header, job_of(suite), shard, suite.entries.size(), todo, entries)
                                     .dump(-1, ' ', false, Json::error_handler_t::replace) + "\n");
    if (!c.json)
      std::printf("%s: entries %zu of %zu (shard %s) written to %s\n", suite.name.c_str(),
                  todo.size(), suite.entries.size(), shard.text().c_str(), c.out.c_str());
    return;
  }
  const Json all = suite_result(header, entries);
  if (c.json) std::printf("%s\n", all.dump().c_str());
  else print_suite_tables(all);
  if (!c.report.empty()) {
    std::vector<ReportInput> inputs_for_report;
    size_t run_i = 0, flight_i = 0;
    for (auto& r : results) {
      const Json* entry = r.run ? &all["runs"][run_i++] : &all["flights"][flight_i++];
      inputs_for_report.push_back({entry, r.run ? &r.run->log : &r.flight_aligned,
                                   r.run ? r.run->period_s : (r.flight ? r.flight->period_s : 0.0),
                                   !r.run});
      if (r.twin) inputs_for_report.push_back({entry, &r.twin->log, r.twin->period_s, false, true});
    }
    write_suite_report_file(all, inputs_for_report, suite.description, c.report);
  }
}

}  // namespace nrtrack::cli
