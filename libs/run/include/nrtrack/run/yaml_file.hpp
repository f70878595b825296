// SPDX-License-Identifier: BSD-3-Clause
// yaml_file.hpp — the nested YAML files of the CLI (suites, platforms): loading with file:line
// errors, and typed reads that name the key and line of a bad value.
#pragma once

#include "failure.hpp"

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

namespace nrtrack::cli {

struct YamlFile {
  std::string path;
  YAML::Node root;

  // "path:line" of a node.
  std::string where(const YAML::Node& node) const;
  // Throws Failure "path:line: key 'key': message".
  [[noreturn]] void fail(const YAML::Node& node, const std::string& key,
                         const std::string& message) const;

  std::string text(const YAML::Node& node, const std::string& key) const;
  // A map key as text; a key that is not a plain name ("? :", "[a]: 1") fails with file:line.
  std::string key(const YAML::Node& key_node) const;
  double number(const YAML::Node& node, const std::string& key) const;
  bool flag(const YAML::Node& node, const std::string& key) const;
  // A scalar or a list of scalars, as strings.
  std::vector<std::string> list(const YAML::Node& node, const std::string& key) const;
  // Fails on any key of map `node` that is not in `known`, listing those.
  void only_keys(const YAML::Node& node, const std::vector<std::string>& known,
                 const std::string& what) const;
};

// Reads a YAML file whose top level is a map. Throws Failure (exit 2) naming the file.
YamlFile load_yaml_map(const std::string& path);

// An installed file configs/<folder>/<name>.yaml (e.g. "suites", "paper-blimp"), or "" if none.
std::string find_installed(const std::string& folder, const std::string& name);

}  // namespace nrtrack::cli
