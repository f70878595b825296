// SPDX-License-Identifier: BSD-3-Clause
// platform.cpp — platform files (see platform.hpp, docs/platforms.md).
#include "platform.hpp"

#include "option_numbers.hpp"
#include "resolve.hpp"
#include "yaml_file.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace nrtrack::cli {

namespace {

ComputeEntry read_entry(const YamlFile& f, const YAML::Node& node,
                        const std::optional<double>& default_power) {
  if (!node.IsMap()) throw Failure(f.where(node) + ": a compute entry is a map (controller: ..., model: ...)");
  f.only_keys(node, {"controller", "vehicle", "trajectory", "model", "fixed_ms", "mean_ms", "std_ms",
                     "cpu_scale", "architecture", "delay_compensation", "power_w"},
              "a compute entry");
  ComputeEntry e;
  e.where = f.where(node);
  e.power_w = default_power;
  auto& l = e.latency;
  std::string model = "none";
  for (const auto& kv : node) {
    const std::string k = f.key(kv.first);
    const YAML::Node& v = kv.second;
    if (k == "controller") e.controller = f.text(v, k);
    else if (k == "vehicle") e.vehicle = f.text(v, k);
    else if (k == "trajectory") e.trajectory = f.text(v, k);
    else if (k == "model") model = f.text(v, k);
    else if (k == "architecture") {
      const std::string a = f.text(v, k);
      if (a == "blocking") l.architecture = sim::Latency::Architecture::kBlocking;
      else if (a == "decoupled") l.architecture = sim::Latency::Architecture::kDecoupled;
      else f.fail(v, k, "expected blocking or decoupled, got '" + a + "'");
    } else if (k == "delay_compensation") {
      l.delay_compensation = f.flag(v, k);
    } else if (k == "power_w") {
      const double p = f.number(v, k);
      if (p < 0) f.fail(v, k, "power must be >= 0 W");
      e.power_w = p;
    } else if (k == "cpu_scale") {
      const double x = f.number(v, k);
      if (!(x > 0)) f.fail(v, k, "must be positive");
      l.cpu_scale = x;
    } else {
      // fixed_ms, mean_ms, std_ms: a bare number is ms, as the key says; "0.84 ms" or "840us" too.
      const double ms = parse_quantity(f.text(v, k), TimeUnit::kMilliseconds, f.where(v) + ": key '" + k + "'");
      // A controller step of an hour is no platform; beyond it the emulated clock loses meaning.
      if (!(ms >= 0 && ms <= 3.6e6)) f.fail(v, k, "must be a compute time from 0 to 1 h (3.6e6 ms)");
      const double s = ms * 1e-3;
      if (k == "fixed_ms") l.fixed_s = s;
      else if (k == "mean_ms") l.mean_s = s;
      else l.std_s = s;
    }
  }
  const YAML::Node model_node = node["model"] ? node["model"] : node;
  if (model == "none") l.mode = sim::Latency::Mode::kNone;
  else if (model == "fixed") l.mode = sim::Latency::Mode::kFixed;
  else if (model == "measured") l.mode = sim::Latency::Mode::kMeasured;
  else if (model == "lognormal") l.mode = sim::Latency::Mode::kLognormal;
  else f.fail(model_node, "model", "expected none, fixed, measured or lognormal, got '" + model + "'");
  if (l.mode == sim::Latency::Mode::kLognormal && !(l.mean_s > 0))
    f.fail(model_node, "mean_ms", "the lognormal model needs mean_ms > 0 (and std_ms)");
  if (l.mode == sim::Latency::Mode::kFixed && !node["fixed_ms"])
    f.fail(model_node, "fixed_ms", "the fixed model needs fixed_ms");
  if (l.delay_compensation && l.architecture != sim::Latency::Architecture::kDecoupled)
    f.fail(node["delay_compensation"], "delay_compensation", "goes with architecture: decoupled");
  return e;
}

}  // namespace

std::optional<ComputeEntry> Platform::find(const std::string& controller, const std::string& vehicle,
                                           const std::string& trajectory) const {
  auto covers = [&](const ComputeEntry& e, bool any_trajectory) {
    return (e.controller.empty() || e.controller == controller) && (e.vehicle.empty() || e.vehicle == vehicle) &&
           (any_trajectory || e.trajectory.empty() || e.trajectory == trajectory);
  };
  for (const auto& e : entries)
    if (covers(e, false)) return e;
  std::vector<const ComputeEntry*> own;
  for (const auto& e : entries)
    if (covers(e, true)) own.push_back(&e);
  if (own.empty()) return std::nullopt;
  const sim::Latency& first = own[0]->latency;
  double sum = 0, sum_sq = 0;
  for (const ComputeEntry* e : own) {
    const sim::Latency& l = e->latency;
    if (l.mode != first.mode || l.architecture != first.architecture ||
        l.delay_compensation != first.delay_compensation || e->power_w != own[0]->power_w ||
        (l.mode != sim::Latency::Mode::kLognormal && l.mode != sim::Latency::Mode::kFixed) ||
        (l.mode == sim::Latency::Mode::kFixed && l.fixed_s != first.fixed_s))
      throw Failure(path + ": no compute entry for trajectory '" + trajectory + "', and the entries of controller '" +
                    controller + "' on '" + vehicle + "' differ (" + own[0]->where + ", " + e->where +
                    "), so they cannot stand in for it: add an entry for it");
    sum += l.mean_s;
    sum_sq += l.std_s * l.std_s + l.mean_s * l.mean_s;
  }
  ComputeEntry pooled = *own[0];
  pooled.trajectory = trajectory;
  pooled.where = path + ": the " + std::to_string(own.size()) + " entries of '" + controller + "' on '" +
                 vehicle + "', pooled";
  if (first.mode == sim::Latency::Mode::kLognormal) {
    const double n = static_cast<double>(own.size()), mean = sum / n;
    pooled.latency.mean_s = mean;
    pooled.latency.std_s = std::sqrt(std::max(0.0, sum_sq / n - mean * mean));  // the mixture's spread
  }
  return pooled;
}

Platform load_platform(const std::string& spec) {
  const bool is_file = spec.find('/') != std::string::npos || spec.ends_with(".yaml") ||
                       spec.ends_with(".yml");
  const std::string path = is_file ? spec : find_installed("platforms", spec);
  if (path.empty())
    throw Failure("--platform '" + spec + "': no such installed platform (configs/platforms/) "
                  "and not a YAML file");
  const YamlFile f = load_yaml_map(path);
  f.only_keys(f.root, {"name", "description", "power_w", "compute"}, "a platform file");
  Platform p;
  p.path = path;
  p.name = f.root["name"] ? f.text(f.root["name"], "name") : spec;
  if (f.root["description"]) p.description = f.text(f.root["description"], "description");
  std::optional<double> power;
  if (const auto n = f.root["power_w"]) {
    power = f.number(n, "power_w");
    if (*power < 0) f.fail(n, "power_w", "power must be >= 0 W");
  }
  const YAML::Node list = f.root["compute"];
  if (!list || !list.IsSequence() || list.size() == 0)
    throw Failure(f.where(list ? list : f.root) + ": key 'compute': expected a list of compute "
                  "entries (controller, vehicle, model, ...)");
  for (const auto& item : list) p.entries.push_back(read_entry(f, item, power));
  return p;
}

std::string describe(const sim::Latency& l) {
  char buf[160];
  switch (l.mode) {
    case sim::Latency::Mode::kNone: std::snprintf(buf, sizeof buf, "instantaneous"); break;
    case sim::Latency::Mode::kFixed: std::snprintf(buf, sizeof buf, "fixed %.4g ms", l.fixed_s * 1e3); break;
    case sim::Latency::Mode::kMeasured:
      std::snprintf(buf, sizeof buf, "measured here x %.4g", l.cpu_scale);
      break;
    case sim::Latency::Mode::kLognormal:
      std::snprintf(buf, sizeof buf, "lognormal %.4g +- %.4g ms", l.mean_s * 1e3, l.std_s * 1e3);
      break;
    case sim::Latency::Mode::kReported: std::snprintf(buf, sizeof buf, "reported by the controller"); break;
  }
  std::string s = buf;
  if (l.mode != sim::Latency::Mode::kNone)
    s += l.architecture == sim::Latency::Architecture::kDecoupled
             ? (l.delay_compensation ? ", decoupled with delay compensation" : ", decoupled")
             : ", blocking";
  return s;
}

}  // namespace nrtrack::cli
