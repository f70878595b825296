// SPDX-License-Identifier: BSD-3-Clause
// cmd_plugins.cpp — `nrtrack plugins`: what was found on the search path, the instruction-set
// level each was loaded at, and each plugin's parameters.
#include "subcommand.hpp"
#include <nrtrack/run/json_writer.hpp>
#include <nrtrack/run/resolve.hpp>

#include <algorithm>
#include <cstdio>
#include <iostream>

namespace nrtrack::cli {
namespace {

struct PluginsOptions {
  bool json = false;
  bool params = false;
  std::vector<std::string> names;  // empty: all
};

std::string kind_text(nrtrack_kind k) { return k == NRTRACK_KIND_VEHICLE ? "vehicle" : "controller"; }

std::string defaults_text(const nrtrack_param_spec& s) {
  std::string out;
  std::vector<std::string> choices;
  if (s.choices) {
    std::string c = s.choices;
    size_t start = 0;
    while (true) {
      const auto bar = c.find('|', start);
      choices.push_back(c.substr(start, bar - start));
      if (bar == std::string::npos) break;
      start = bar + 1;
    }
  }
  for (int i = 0; i < s.default_count; ++i) {
    char buf[32];
    const double v = s.defaults[i];
    if (s.type == NRTRACK_PARAM_BOOL) std::snprintf(buf, sizeof buf, "%s", v != 0 ? "true" : "false");
    else if (s.type == NRTRACK_PARAM_CHOICE && v >= 0 && v < choices.size())
      std::snprintf(buf, sizeof buf, "%s", choices[static_cast<size_t>(v)].c_str());
    else std::snprintf(buf, sizeof buf, "%g", v);
    out += (i ? ", " : "") + std::string(buf);
  }
  return s.default_count > 1 ? "[" + out + "]" : out;
}

// The loaded plugins named on the command line (all if none); an unknown name is an error that
// lists the known ones.
std::vector<const plugins::LoadedPlugin*> selected(const plugins::Registry& r,
                                                   const std::vector<std::string>& names) {
  std::vector<const plugins::LoadedPlugin*> out;
  for (const auto& p : r.plugins())
    if (names.empty() || std::find(names.begin(), names.end(), p.desc->name) != names.end())
      out.push_back(&p);
  for (const auto& n : names) {
    const bool found = std::any_of(out.begin(), out.end(),
                                   [&](const plugins::LoadedPlugin* p) { return n == p->desc->name; });
    if (found) continue;
    std::string known;
    for (const auto& p : r.plugins()) known += (known.empty() ? "" : ", ") + std::string(p.desc->name);
    throw Failure("unknown plugin '" + n + "'; available: " + (known.empty() ? "none" : known));
  }
  return out;
}

void run(const PluginsOptions& o, const Globals& g) {
  auto registry = open_registry(g);
  const auto shown = selected(*registry, o.names);
  if (o.json) {
    JsonWriter j;
    j.begin_array();
    for (const auto* plugin : shown) {
      const auto& p = *plugin;
      j.begin_object()
          .field("name", p.desc->name)
          .field("kind", kind_text(p.desc->kind))
          .field("version", p.desc->version)
          .field("path", p.path)
          .field("isa", p.isa)
          .field("description", p.desc->description ? p.desc->description : "");
      if (p.desc->kind == NRTRACK_KIND_CONTROLLER)
        j.field("supported_vehicles", p.desc->supported_vehicles);
      else
        j.field("nx", p.desc->vehicle->nx).field("nu", p.desc->vehicle->nu);
      j.key("params").begin_array();
      for (int i = 0; i < p.desc->param_count; ++i) {
        const auto& s = p.desc->params[i];
        j.begin_object().field("key", s.key).field("unit", s.unit ? s.unit : "")
            .field("count", s.count).field("help", s.help ? s.help : "");
        j.key("default").begin_array();
        for (int k = 0; k < s.default_count; ++k) j.value(s.defaults[k]);
        j.end_array().end_object();
      }
      j.end_array();
      j.key("files").begin_array();
      for (const auto& f : p.files) j.value(f.path);
      j.end_array().end_object();
    }
    j.end_array();
    std::cout << j.str() << "\n";
    return;
  }
  if (registry->plugins().empty()) {
    std::cout << "No plugins found. Searched:\n";
    for (const auto& d : plugins::Registry::search_path(g.plugin_dirs)) std::cout << "  " << d << "\n";
  }
  for (nrtrack_kind kind : {NRTRACK_KIND_VEHICLE, NRTRACK_KIND_CONTROLLER}) {
    bool header = false;
    for (const auto* plugin : shown) {
      const auto& p = *plugin;
      if (p.desc->kind != kind) continue;
      if (!header) {
        std::printf("%s:\n", kind == NRTRACK_KIND_VEHICLE ? "Vehicles" : "Controllers");
        header = true;
      }
      std::string extra = kind == NRTRACK_KIND_CONTROLLER
                              ? std::string("vehicles: ") + p.desc->supported_vehicles
                              : "nx " + std::to_string(p.desc->vehicle->nx) + ", nu " +
                                    std::to_string(p.desc->vehicle->nu);
      std::printf("  %-12s %-8s %-26s %-10s %s\n", p.desc->name, p.desc->version, extra.c_str(),
                  p.isa.c_str(), p.path.c_str());
      if (p.desc->description) std::printf("  %-12s %s\n", "", p.desc->description);
      if (!p.files.empty()) {
        std::string files;
        for (const auto& f : p.files) files += (files.empty() ? "" : ", ") + f.path;
        std::printf("  %-12s ships %s\n", "", files.c_str());
      }
      if (o.params) {
        for (int i = 0; i < p.desc->param_count; ++i) {
          const auto& s = p.desc->params[i];
          std::printf("      %-28s %-10s default %s\n", s.key, s.unit && *s.unit ? s.unit : "-",
                      defaults_text(s).c_str());
          if (s.help && *s.help) std::printf("      %-28s %s\n", "", s.help);
        }
      }
    }
  }
  for (const auto& s : registry->skipped()) std::printf("Skipped %s: %s\n", s.path.c_str(), s.reason.c_str());
}

const Registration reg{"plugins", 50, [](CLI::App& parent, Globals& g) {
  auto o = std::make_shared<PluginsOptions>();
  auto* cmd = parent.add_subcommand("plugins", "List the vehicle and controller plugins found on the search path");
  cmd->add_flag("--json", o->json, "Print a JSON array of {name, kind, version, path, isa, params, ...}");
  cmd->add_flag("--params", o->params, "Also list every plugin's parameters with units and defaults");
  cmd->add_option("names", o->names, "Only these plugins, e.g. `nrtrack plugins --params nr`");
  cmd->callback([o, &g] { run(*o, g); });
}};

}  // namespace
}  // namespace nrtrack::cli
