// SPDX-License-Identifier: BSD-3-Clause
// config_search.cpp — where the installed (or build-tree) configs live.
#include <nrtrack/config/param_set.hpp>

#include <cstdlib>
#include <filesystem>
#include <sstream>

namespace nrtrack::config {

namespace fs = std::filesystem;

std::vector<std::string> config_search_path() {
  std::vector<std::string> dirs;
  if (const char* env = std::getenv("NRTRACK_CONFIG_PATH")) {
    std::stringstream list(env);
    std::string item;
    while (std::getline(list, item, ':'))
      if (!item.empty()) dirs.push_back(item);
  }
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec)
    dirs.push_back((exe.parent_path() / ".." / "share" / "nrtrack" / "configs").lexically_normal());
  dirs.push_back(NRTRACK_INSTALL_CONFIG_DIR);
  return dirs;
}

std::optional<std::string> find_config(nrtrack_kind kind, const std::string& name,
                                       const std::string& vehicle) {
  std::vector<std::string> candidates;
  if (kind == NRTRACK_KIND_CONTROLLER) {
    if (!vehicle.empty()) candidates.push_back("controllers/" + name + "-" + vehicle + ".yaml");
    candidates.push_back("controllers/" + name + ".yaml");
  } else {
    candidates.push_back("vehicles/" + name + ".yaml");
  }
  for (const auto& dir : config_search_path())
    for (const auto& c : candidates) {
      std::error_code ec;
      const fs::path p = fs::path(dir) / c;
      if (fs::is_regular_file(p, ec)) return p.string();
    }
  return std::nullopt;
}

}  // namespace nrtrack::config
