// cli_suite.cpp — suite files, the parallel runner, shards and merge (see suite.hpp).
#include "suite.hpp"

#include "replay.hpp"
#include "resolve.hpp"
#include "suite_output.hpp"
#include "yaml_file.hpp"

#include <nrtrack/config/param_set.hpp>
#include <nrtrack/flightlog/readers.hpp>

#include <spdlog/spdlog.h>

#include <atomic>
#include <charconv>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>
#include <unistd.h>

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
    const std::string k = kv.first.as<std::string>();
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
  f.only_keys(f.root, {"name", "description", "platform", "notes", "figures", "defaults", "runs", "logs"},
              "a suite file");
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
        configs[kv.first.as<std::string>()] = [&] {
          const std::string v = f.text(kv.second, "configs");
          return looks_like_path(v) ? relative_to(f.path, v) : v;
        }();
    }
    for (const auto& [name, cfg] : configs)
      if (std::find(controllers.begin(), controllers.end(), name) == controllers.end())
        f.fail(r["configs"], "configs", "names controller '" + name + "', which this entry does not run");
    for (const auto& t : trajectories)
      for (double sp : speeds)
        for (const auto& c : controllers) {
          SuiteEntry e;
          e.options = entry;
          e.options.controller = c;
          e.options.trajectory = looks_like_path(t) ? relative_to(f.path, t) : t;
          e.options.speed = sp;
          if (auto it = configs.find(c); it != configs.end()) e.options.config = it->second;
          add_controller(c);
          s.entries.push_back(std::move(e));
        }
  }
  if (const auto logs = f.root["logs"]) {
    if (!logs.IsSequence()) f.fail(logs, "logs", "expected a list of {controller, trajectory, file}");
    for (const auto& l : logs) {
      if (!l.IsMap()) f.fail(l, "logs", "expected {controller, trajectory, speed, file}");
      f.only_keys(l, {"controller", "trajectory", "speed", "file"}, "a log entry");
      for (const char* k : {"controller", "trajectory", "file"})
        if (!l[k]) f.fail(l, k, "missing");
      SuiteEntry e;
      e.kind = SuiteEntry::Kind::kFlight;
      e.options.controller = f.text(l["controller"], "controller");
      e.options.trajectory = f.text(l["trajectory"], "trajectory");
      if (l["speed"]) e.options.speed = f.number(l["speed"], "speed");
      e.log_path = relative_to(f.path, f.text(l["file"], "file"));
      add_controller(e.options.controller);
      s.entries.push_back(std::move(e));
    }
  }
  // Options given on the command line apply to every run, over the file's values.
  for (auto& e : s.entries)
    if (e.kind == SuiteEntry::Kind::kRun)
      for (const auto& k : cli_keys) copy_simulate_option(e.options, cli, k);
  return s;
}

namespace {

struct Shard {
  size_t index = 1, count = 1;  // 1-based index
  bool covers(size_t entry) const { return entry % count == index - 1; }
};

Shard parse_shard(const std::string& text) {
  Shard s;
  if (text.empty()) return s;
  const auto slash = text.find('/');
  auto whole = [&](const std::string& t, size_t& v) {
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    return ec == std::errc() && end == t.data() + t.size();
  };
  if (slash == std::string::npos || !whole(text.substr(0, slash), s.index) ||
      !whole(text.substr(slash + 1), s.count) || s.count < 1 || s.index < 1 || s.index > s.count)
    throw Failure("--shard '" + text + "': expected I/N with 1 <= I <= N, e.g. --shard 2/4");
  return s;
}

// One entry's outcome: the JSON object plus what the report draws.
struct EntryResult {
  Json json;
  std::optional<RunOutput> run;
  std::optional<flightlog::FlightLog> flight;
  runlog::RunLog flight_aligned;
};

EntryResult replay_flight(const SuiteEntry& e) {
  EntryResult r;
  flightlog::FlightLog log;
  flightlog::Report report;
  try {
    log = flightlog::read_flight_log(e.log_path);
    report = flightlog::analyse(log);
    r.flight_aligned = flightlog::aligned_for_tracking(log);
  } catch (const runlog::LogError& err) {
    throw Failure(err.what());
  }
  Json j;
  j["controller"] = e.options.controller;
  j["trajectory"] = e.options.trajectory;
  j["speed"] = e.options.speed;
  j["file"] = fs::path(e.log_path).filename().string();
  Json replayed = Json::parse(replay::report_json(log, report, {}));
  replayed.erase("log");  // a machine path: the same suite gives the same JSON anywhere
  j["replay"] = std::move(replayed);
  r.json = std::move(j);
  r.flight = std::move(log);
  return r;
}

// Runs entries[i] for every i in `todo` on `jobs` threads; results in `todo` order.
std::vector<EntryResult> run_entries(const Suite& suite, const std::vector<size_t>& todo,
                                     const plugins::Registry& registry, const Platform* platform,
                                     int jobs, bool progress) {
  std::vector<EntryResult> results(todo.size());
  std::vector<std::optional<Failure>> errors(todo.size());
  std::atomic<size_t> next{0}, done{0};
  std::atomic<bool> stop{false};
  std::mutex print_mutex;
  auto worker = [&] {
    for (size_t k; !stop && (k = next++) < todo.size();) {
      const SuiteEntry& e = suite.entries[todo[k]];
      try {
        if (e.kind == SuiteEntry::Kind::kFlight) {
          results[k] = replay_flight(e);
        } else {
          RunOutput out = simulate_run(e.options, registry, platform);
          results[k].json = Json::parse(out.json);
          results[k].run = std::move(out);
        }
      } catch (const Failure& f) {
        errors[k] = f;
        stop = true;
      } catch (const std::exception& ex) {
        errors[k] = Failure(ex.what(), kRunFailed);
        stop = true;
      }
      const size_t n = ++done;
      if (progress) {
        std::lock_guard lock(print_mutex);
        std::fprintf(stderr, "\r  suite %s: %zu / %zu done (%s %s)      ", suite.name.c_str(), n,
                     todo.size(), e.options.controller.c_str(), e.options.trajectory.c_str());
      }
    }
  };
  const int threads = std::max(1, std::min<int>(jobs, static_cast<int>(todo.size())));
  std::vector<std::thread> pool;
  for (int i = 1; i < threads; ++i) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (progress) std::fprintf(stderr, "\r%70s\r", "");
  for (size_t k = 0; k < todo.size(); ++k)
    if (errors[k]) {
      const SuiteEntry& e = suite.entries[todo[k]];
      throw Failure(suite.path + ": " + e.options.controller + " on " + e.options.trajectory +
                        ": " + errors[k]->what(),
                    errors[k]->code);
    }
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

Json read_json_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Failure(path + ": cannot open");
  try {
    return Json::parse(in);
  } catch (const Json::exception& e) {
    throw Failure(path + ": not a suite part written by --out (" + std::string(e.what()) + ")");
  }
}

// The merged result of part files, as one unsharded run prints it.
Json merge_parts(const std::vector<std::string>& paths) {
  Json header;
  size_t total = 0;
  std::map<size_t, Json> by_index;
  for (const auto& p : paths) {
    Json part = read_json_file(p);
    if (!part.is_object() || !part.contains("entries") || !part.contains("results"))
      throw Failure(p + ": not a suite part written by simulate --suite --out");
    Json h = part;
    h.erase("entries");
    h.erase("results");
    h.erase("shard");
    if (header.is_null()) {
      header = h;
      total = part["entries"].get<size_t>();
    } else if (h != header || part["entries"].get<size_t>() != total) {
      throw Failure(p + ": from another suite, platform or suite version than " + paths[0]);
    }
    for (auto& r : part["results"]) {
      const size_t i = r["index"].get<size_t>();
      if (by_index.count(i)) throw Failure(p + ": entry " + std::to_string(i) + " is in two parts");
      by_index[i] = r;
    }
  }
  std::string missing;
  for (size_t i = 0; i < total; ++i)
    if (!by_index.count(i)) missing += (missing.empty() ? "" : ", ") + std::to_string(i);
  if (!missing.empty())
    throw Failure("--merge: the parts lack entries " + missing + " of " + std::to_string(total) +
                  " (a shard missing?)");
  Json out = header;
  out["runs"] = Json::array();
  out["flights"] = Json::array();
  for (auto& [i, r] : by_index) {
    if (r.contains("run")) out["runs"].push_back(r["run"]);
    else out["flights"].push_back(r["flight"]);
  }
  return out;
}

void check_output(const std::string& path, const std::string& option,
                  const std::vector<std::string>& inputs) {
  if (path.empty()) return;
  std::error_code ec;
  const fs::path target = fs::weakly_canonical(path, ec);
  for (const auto& in : inputs) {
    std::error_code e2;
    if (fs::equivalent(path, in, e2))
      throw Failure(option + " " + path + ": is one of the inputs; refusing to overwrite it");
    (void)target;
  }
  if (fs::is_directory(path, ec)) throw Failure(option + " " + path + ": is a folder", kOutputFailed);
  const fs::path dir = fs::path(path).has_parent_path() ? fs::path(path).parent_path() : fs::path(".");
  if (!fs::is_directory(dir, ec) || access(dir.c_str(), W_OK) != 0)
    throw Failure(option + " " + path + ": folder " + dir.string() + " is not writable",
                  kOutputFailed);
}

}  // namespace

void run_suite_command(const SuiteCommand& c, const plugins::Registry* registry) {
  if (!c.merge.empty()) {
    if (!c.report.empty())
      throw Failure("--report needs the runs' time series: run the suite itself, not --merge");
    if (!c.out.empty() || !c.shard.empty())
      throw Failure("--merge prints the merged result; --out and --shard do not apply");
    const Json merged = merge_parts(c.merge);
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
  check_output(c.out, "--out", inputs);
  check_output(c.report, "--report", inputs);
  if (!c.out.empty() && !c.report.empty() && c.out == c.report)
    throw Failure("--out and --report name the same file");

  std::optional<Platform> platform;
  const std::string platform_spec = !c.platform.empty() ? c.platform : suite.platform;
  if (!platform_spec.empty() && platform_spec != "none") platform = load_platform(platform_spec);

  std::vector<size_t> todo;
  for (size_t i = 0; i < suite.entries.size(); ++i)
    if (shard.covers(i)) todo.push_back(i);
  const int jobs = c.jobs > 0 ? c.jobs : std::max(1u, std::thread::hardware_concurrency());
  spdlog::debug("suite {}: {} of {} entries on {} threads", suite.name, todo.size(),
                suite.entries.size(), jobs);
  auto results = run_entries(suite, todo, *registry, platform ? &*platform : nullptr, jobs, c.progress);

  Json header = suite_header(suite, platform ? platform->name : "");
  if (!c.out.empty()) {
    Json part = header;
    part["shard"] = std::to_string(shard.index) + "/" + std::to_string(shard.count);
    part["entries"] = suite.entries.size();
    part["results"] = Json::array();
    for (size_t k = 0; k < todo.size(); ++k) {
      Json r;
      r["index"] = todo[k];
      r[results[k].run ? "run" : "flight"] = results[k].json;
      part["results"].push_back(std::move(r));
    }
    write_file_atomically(c.out, part.dump() + "\n");
    if (!c.json) std::printf("%s: entries %zu of %zu (shard %s) written to %s\n", suite.name.c_str(),
                             todo.size(), suite.entries.size(), part["shard"].get<std::string>().c_str(),
                             c.out.c_str());
    return;
  }
  Json all = header;
  all["runs"] = Json::array();
  all["flights"] = Json::array();
  for (auto& r : results) all[r.run ? "runs" : "flights"].push_back(r.json);
  if (c.json) std::printf("%s\n", all.dump().c_str());
  else print_suite_tables(all);
  if (!c.report.empty()) {
    std::vector<ReportInput> inputs_for_report;
    for (auto& r : results)
      inputs_for_report.push_back({&r.json, r.run ? &r.run->log : &r.flight_aligned,
                                   r.run ? r.run->period_s : (r.flight ? r.flight->period_s : 0.0),
                                   !r.run});
    write_suite_report_file(all, inputs_for_report, suite.description, c.report);
  }
}

}  // namespace nrtrack::cli
