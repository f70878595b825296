// SPDX-License-Identifier: BSD-3-Clause
// nrtrack/plugin_loader/registry.hpp — find, open and check plugins; create instances.
//
// Search path, in order: the folders given on the command line (--plugin-dir),
// $NRTRACK_PLUGIN_PATH (':'-separated), the folder beside the running binary
// (<exe>/../lib/nrtrack/plugins and <exe>/plugins, so a build tree works uninstalled), and the
// install prefix's lib/nrtrack/plugins. The first plugin of a given name wins; later ones are
// reported as shadowed. A file that is not a plugin, has the wrong ABI version or lacks the
// entry symbol is skipped with a warning naming the file and the reason.
//
// Each plugin is loaded at the best instruction-set level it ships that the CPU supports: for
// <dir>/libX.so the first of <dir>/<level>/libX.so in the registry's preference (isa.hpp) that
// opens and passes the checks, else the file itself.
#pragma once

#include <nrtrack/abi.h>
#include <nrtrack/plugin_loader/isa.hpp>
#include <nrtrack/sdk/vehicle_model.hpp>

#include <memory>
#include <string>
#include <vector>

namespace nrtrack::plugins {

// A plugin refused its parameters (PluginError::key names the one), or one of its calls failed.
using PluginError = sdk::PluginError;

// A file the plugin carries inside itself (nrtrack_shipped_file), copied at load.
struct ShippedFile {
  std::string path;  // e.g. "controllers/nr.yaml"
  std::string text;
};

struct LoadedPlugin {
  const nrtrack_plugin* desc = nullptr;
  std::string path;  // the file loaded: the baseline one or <dir>/<level>/ beside it
  std::string isa = isa::kBaseline;  // the instruction-set level it was built for
  // The plugin's vtable (of its kind) in this host's layout: the bytes the plugin declared, zeros
  // for functions appended to the ABI after it was built. Use these, never desc's.
  std::shared_ptr<const nrtrack_vehicle_vtable> vehicle_vt;
  std::shared_ptr<const nrtrack_controller_vtable> controller_vt;
  bool supports(const std::string& vehicle) const;  // controllers only
  std::vector<ShippedFile> files;
  // The shipped file at `relative` ("trajectories/square.yaml"), or nullptr.
  const ShippedFile* shipped(const std::string& relative) const;
};

struct Skipped {
  std::string path;
  std::string reason;
};

class Registry {
 public:
  // Loads each plugin at the best level this CPU supports.
  Registry() : Registry(isa::preference("", isa::cpu_supports)) {}
  // Tries the levels in `isa_preference` (best first, ending with baseline; isa::preference()).
  explicit Registry(std::vector<std::string> isa_preference) : isa_preference_(std::move(isa_preference)) {}
  Registry(const Registry&) = delete;
  Registry& operator=(const Registry&) = delete;
  ~Registry();  // closes the libraries (after every instance is gone)

  static std::vector<std::string> search_path(const std::vector<std::string>& extra_dirs);

  // Opens every lib*.so in the given folders, in order.
  void load(const std::vector<std::string>& dirs);
  // Opens one file (at the best level beside it); returns false and records a Skipped entry when
  // it is refused.
  bool load_file(const std::string& path);

  const std::vector<LoadedPlugin>& plugins() const { return plugins_; }
  const std::vector<Skipped>& skipped() const { return skipped_; }
  std::vector<std::string> names(nrtrack_kind kind) const;
  // Throws PluginError "unknown controller 'x'; available: nr, nmpc, fbl".
  const LoadedPlugin& find(nrtrack_kind kind, const std::string& name) const;

 private:
  // The file's library and checked descriptor, or nullptr and why not.
  void* open_checked(const std::string& path, const nrtrack_plugin*& desc, std::string& problem);

  std::vector<std::string> isa_preference_;
  std::vector<LoadedPlugin> plugins_;
  std::vector<Skipped> skipped_;
  std::vector<void*> handles_;
};

}  // namespace nrtrack::plugins
