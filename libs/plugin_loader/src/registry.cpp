// SPDX-License-Identifier: BSD-3-Clause
// registry.cpp — dlopen-based plugin discovery with ABI checks.
#include <nrtrack/plugin_loader/registry.hpp>

#include <dlfcn.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>

namespace nrtrack::plugins {

namespace fs = std::filesystem;

namespace {

std::string executable_dir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string() : exe.parent_path().string();
}

const char* kind_name(nrtrack_kind kind) {
  return kind == NRTRACK_KIND_VEHICLE ? "vehicle" : "controller";
}

bool valid_name(const char* name) {
  if (!name || !*name) return false;
  for (const char* c = name; *c; ++c)
    if (!((*c >= 'a' && *c <= 'z') || (*c >= '0' && *c <= '9') || *c == '_')) return false;
  return true;
}

// Sizes beyond these are a corrupt descriptor, not a vehicle: every host buffer is sized by them
// (nx = 10^6 made `model eval` allocate nx^2 doubles).
constexpr int kMaxStates = 1024;
constexpr int kMaxInputs = 1024;

// A table of n names given, none of them NULL.
bool names_complete(const char* const* names, int n) {
  if (!names) return false;
  for (int i = 0; i < n; ++i)
    if (!names[i]) return false;
  return true;
}

// Checks a descriptor's shape before anything else trusts it.
std::string descriptor_problem(const nrtrack_plugin* d) {
  if (!d) return "the entry point returned no descriptor";
  if (d->abi_version != NRTRACK_ABI_VERSION)
    return "ABI version " + std::to_string(d->abi_version) + ", this nrtrack needs " +
           std::to_string(NRTRACK_ABI_VERSION);
  if (d->struct_size < NRTRACK_PLUGIN_MIN_SIZE) return "descriptor is too small for this ABI";
  if (!valid_name(d->name)) return "invalid plugin name (expected [a-z0-9_]+)";
  if (!d->version) return "the descriptor has no version string (NULL)";
  if (d->param_count < 0 || (d->param_count > 0 && !d->params)) return "bad parameter table";
  if (d->kind == NRTRACK_KIND_VEHICLE) {
    const auto* v = d->vehicle;
    const auto* vt = d->vehicle_vt;
    if (vt && !NRTRACK_HAS_FIELD(vt->struct_size, nrtrack_vehicle_vtable, equilibrium))
      return "vehicle vtable of " + std::to_string(vt->struct_size) +
             " bytes is too small for this ABI";
    if (!v || !vt || !vt->create || !vt->destroy || !vt->f || !vt->jvp || !vt->jacobian ||
        !vt->equilibrium)
      return "vehicle descriptor lacks a required function";
    if (v->nx <= 0 || v->nu <= 0 || !v->state_names || !v->input_names || !v->output_state ||
        !v->output_is_angle)
      return "vehicle description is incomplete (sizes, state and input names, output map)";
    if (v->nx > kMaxStates || v->nu > kMaxInputs)
      return "vehicle claims nx = " + std::to_string(v->nx) + " states and nu = " + std::to_string(v->nu) +
             " inputs; nrtrack takes at most " + std::to_string(kMaxStates) + " and " +
             std::to_string(kMaxInputs);
    if (!names_complete(v->state_names, v->nx) || !names_complete(v->input_names, v->nu) ||
        (v->state_units && !names_complete(v->state_units, v->nx)) ||
        (v->input_units && !names_complete(v->input_units, v->nu)))
      return "vehicle description has a NULL state or input name or unit";
    if (v->ny != NRTRACK_NY)
      return "vehicle has ny = " + std::to_string(v->ny) + " outputs; nrtrack tracks exactly " +
             std::to_string(NRTRACK_NY) + " (NRTRACK_NY: x, y, z, yaw)";
    for (int i = 0; i < v->ny; ++i)
      if (v->output_state[i] < 0 || v->output_state[i] >= v->nx)
        return "output index out of range";
  } else if (d->kind == NRTRACK_KIND_CONTROLLER) {
    const auto* vt = d->controller_vt;
    if (vt && !NRTRACK_HAS_FIELD(vt->struct_size, nrtrack_controller_vtable, counters))
      return "controller vtable of " + std::to_string(vt->struct_size) +
             " bytes is too small for this ABI";
    if (!vt || !vt->create || !vt->destroy || !vt->period || !vt->reset || !vt->step ||
        !vt->input_limits || !vt->counters)
      return "controller descriptor lacks a required function";
    if (!d->supported_vehicles) return "controller does not say which vehicles it supports";
  } else {
    return "unknown plugin kind " + std::to_string(static_cast<int>(d->kind));
  }
  return {};
}

// The first struct_size bytes of a plugin's table, zero beyond: fields the plugin's ABI headers
// did not have yet read as NULL. (A larger table from a newer plugin is cut to what we know.)
template <class Table>
std::shared_ptr<const Table> host_copy(const Table* t) {
  if (!t) return nullptr;
  auto copy = std::make_shared<Table>();  // value-initialised: every function NULL
  std::memcpy(copy.get(), t, std::min<size_t>(t->struct_size, sizeof(Table)));
  copy->struct_size = sizeof(Table);
  return copy;
}

// The descriptor's shipped files, or why they cannot be read. Bounded so that a corrupt table
// (a garbage count or length) is refused rather than read out of bounds for long.
std::string read_shipped_files(const nrtrack_plugin* d, std::vector<ShippedFile>& out) {
  if (!NRTRACK_HAS_FIELD(d->struct_size, nrtrack_plugin, file_count) || d->file_count == 0)
    return "";
  constexpr int kMaxFiles = 1024;
  constexpr size_t kMaxBytes = size_t{16} << 20;
  if (d->file_count < 0 || d->file_count > kMaxFiles || !d->files)
    return "its shipped-file table is malformed (count " + std::to_string(d->file_count) + ")";
  for (int i = 0; i < d->file_count; ++i) {
    const nrtrack_shipped_file& f = d->files[i];
    if (!f.path || !*f.path || (!f.text && f.length > 0) || f.length > kMaxBytes)
      return "shipped file " + std::to_string(i) + " is malformed";
    out.push_back({f.path, std::string(f.text ? f.text : "", f.length)});
  }
  return "";
}

// Optional in a plugin: a string naming what the file was compiled for ("baseline", "native",
// "x86-64-v4"), which nrtrack_add_plugin writes (cmake/NrtrackPlugin.cmake, _nrtrack_isa_source).
constexpr const char* kIsaSymbol = "nrtrack_plugin_isa";

// What a file beside the levels was compiled for: what it says ("native" from a -march=native
// build), else baseline.
std::string built_for(void* handle) {
  const auto* text = static_cast<const char*>(dlsym(handle, kIsaSymbol));
  if (!text) return isa::kBaseline;
  const std::string isa(text, strnlen(text, 32));
  const bool plain = !isa.empty() && isa.size() < 32 &&
                     isa.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789-_") == std::string::npos;
  return plain ? isa : isa::kBaseline;
}

}  // namespace

const ShippedFile* LoadedPlugin::shipped(const std::string& relative) const {
  for (const auto& f : files)
    if (f.path == relative) return &f;
  return nullptr;
}

bool LoadedPlugin::supports(const std::string& vehicle) const {
  if (!desc || !desc->supported_vehicles) return false;
  std::stringstream list(desc->supported_vehicles);
  std::string item;
  while (std::getline(list, item, ',')) {
    item.erase(0, item.find_first_not_of(' '));
    item.erase(item.find_last_not_of(' ') + 1);
    if (item == "*" || item == vehicle) return true;
  }
  return false;
}

Registry::~Registry() {
  for (auto it = handles_.rbegin(); it != handles_.rend(); ++it) dlclose(*it);
}

std::vector<std::string> Registry::search_path(const std::vector<std::string>& extra_dirs) {
  std::vector<std::string> dirs(extra_dirs.begin(), extra_dirs.end());
  if (const char* env = std::getenv("NRTRACK_PLUGIN_PATH")) {
    std::stringstream list(env);
    std::string item;
    while (std::getline(list, item, ':'))
      if (!item.empty()) dirs.push_back(item);
  }
  const std::string exe = executable_dir();
  if (!exe.empty()) {
    dirs.push_back((fs::path(exe) / ".." / "lib" / "nrtrack" / "plugins").lexically_normal());
    dirs.push_back((fs::path(exe) / "plugins").string());
  }
  dirs.push_back(NRTRACK_INSTALL_PLUGIN_DIR);
  // The same folder reached twice (build tree == install prefix) is searched once.
  std::vector<std::string> unique;
  for (auto& d : dirs) {
    std::error_code ec;
    const auto canon = fs::weakly_canonical(d, ec).string();
    const auto& key = ec ? d : canon;
    if (std::find(unique.begin(), unique.end(), key) == unique.end()) unique.push_back(key);
  }
  return unique;
}

void Registry::load(const std::vector<std::string>& dirs) {
  for (const auto& dir : dirs) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) {
      spdlog::debug("plugin folder {} does not exist", dir);
      continue;
    }
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(dir, ec)) {
      const auto name = entry.path().filename().string();
      if (entry.is_regular_file() && name.rfind("lib", 0) == 0 && entry.path().extension() == ".so")
        files.push_back(entry.path());
    }
    std::sort(files.begin(), files.end());
    for (const auto& f : files) load_file(f.string());
  }
}

void* Registry::open_checked(const std::string& path, const nrtrack_plugin*& desc, std::string& problem) {
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* e = dlerror();
    problem = std::string("cannot open: ") + (e ? e : "unknown error");
    return nullptr;
  }
  dlerror();
  void* sym = dlsym(handle, NRTRACK_ENTRY_SYMBOL);
  if (!sym) {
    dlclose(handle);
    problem = std::string("no '") + NRTRACK_ENTRY_SYMBOL + "' symbol (not an nrtrack plugin)";
    return nullptr;
  }
  desc = reinterpret_cast<nrtrack_plugin_entry_fn>(sym)();
  if (problem = descriptor_problem(desc); !problem.empty()) {
    dlclose(handle);
    return nullptr;
  }
  return handle;
}

bool Registry::load_file(const std::string& path) {
  auto refuse = [&](const std::string& file, const std::string& reason) {
    spdlog::warn("skipping plugin {}: {}", file, reason);
    skipped_.push_back({file, reason});
    return false;
  };
  // The best level's build that loads; a broken one is reported and the next level tried.
  const fs::path baseline(path);
  std::string loaded_path = path, level = isa::kBaseline, problem;
  const nrtrack_plugin* desc = nullptr;
  void* handle = nullptr;
  for (const auto& l : isa_preference_) {
    if (l == isa::kBaseline) break;
    const fs::path candidate = baseline.parent_path() / l / baseline.filename();
    std::error_code ec;
    if (!fs::is_regular_file(candidate, ec)) continue;
    if ((handle = open_checked(candidate.string(), desc, problem))) {
      loaded_path = candidate.string();
      level = l;
      break;
    }
    refuse(candidate.string(), problem + " (trying the next level)");
  }
  if (!handle) {
    if (!(handle = open_checked(path, desc, problem))) return refuse(path, problem);
    level = built_for(handle);
  }
  for (const auto& p : plugins_) {
    if (p.desc->kind == desc->kind && std::strcmp(p.desc->name, desc->name) == 0) {
      spdlog::debug("{} plugin '{}' at {} is shadowed by {}", kind_name(desc->kind), desc->name,
                    loaded_path, p.path);
      dlclose(handle);
      return false;
    }
  }
  LoadedPlugin loaded{desc, loaded_path, level, nullptr, nullptr, {}};
  if (auto problem = read_shipped_files(desc, loaded.files); !problem.empty()) {
    dlclose(handle);
    return refuse(loaded_path, problem);
  }
  handles_.push_back(handle);
  if (desc->kind == NRTRACK_KIND_VEHICLE) loaded.vehicle_vt = host_copy(desc->vehicle_vt);
  else loaded.controller_vt = host_copy(desc->controller_vt);
  plugins_.push_back(std::move(loaded));
  spdlog::debug("loaded {} plugin '{}' {} ({}) from {}", kind_name(desc->kind), desc->name,
                desc->version, level, loaded_path);
  return true;
}

std::vector<std::string> Registry::names(nrtrack_kind kind) const {
  std::vector<std::string> out;
  for (const auto& p : plugins_)
    if (p.desc->kind == kind) out.emplace_back(p.desc->name);
  std::sort(out.begin(), out.end());
  return out;
}

const LoadedPlugin& Registry::find(nrtrack_kind kind, const std::string& name) const {
  for (const auto& p : plugins_)
    if (p.desc->kind == kind && name == p.desc->name) return p;
  std::string known;
  for (const auto& n : names(kind)) known += (known.empty() ? "" : ", ") + n;
  throw PluginError("unknown " + std::string(kind_name(kind)) + " '" + name + "'; available: " +
                    (known.empty() ? "none (no plugins found; see --plugin-dir)" : known));
}

}  // namespace nrtrack::plugins
