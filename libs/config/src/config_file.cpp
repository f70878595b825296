// SPDX-License-Identifier: BSD-3-Clause
// config_file.cpp — read a flat YAML map, remembering the line of every key.
#include <nrtrack/config/param_set.hpp>

#include <nrtrack/runlog/file_text.hpp>
#include <nrtrack/runlog/run_log.hpp>

#include <yaml-cpp/yaml.h>

#include <fstream>
#include <sstream>

namespace nrtrack::config {

namespace {

std::string at(const std::string& file, const YAML::Mark& mark) {
  return file + ":" + std::to_string(mark.line + 1);
}

}  // namespace

ConfigFile ConfigFile::load(const std::string& path) {
  if (!std::ifstream(path, std::ios::binary)) throw ConfigError(path + ": cannot open config file");
  std::string text;
  try {
    text = runlog::read_file_text(path, runlog::kMaxSettingsBytes);
  } catch (const runlog::LogError& e) {
    throw ConfigError(e.what());
  }
  return parse(text, path);
}

ConfigFile ConfigFile::parse(const std::string& text, const std::string& name) {
  ConfigFile cfg;
  cfg.path_ = name;
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(name + ":" + std::to_string(e.mark.line + 1) + ":" +
                      std::to_string(e.mark.column + 1) + ": " + e.msg);
  }
  if (root.IsNull()) return cfg;  // an empty file is an empty config
  if (!root.IsMap())
    throw ConfigError(at(name, root.Mark()) + ": expected a map of 'key: value' lines");
  for (const auto& kv : root) {
    // A key written as a list, a map or nothing ("[a]: 1", "? :") is not a parameter name;
    // as<std::string>() would throw YAML's own exception, which callers do not expect.
    if (!kv.first.IsScalar())
      throw ConfigError(at(name, kv.first.Mark().is_null() ? kv.second.Mark() : kv.first.Mark()) +
                        ": expected a parameter name before ':', found " +
                        (kv.first.IsNull() ? "nothing" : kv.first.IsMap() ? "a map" : "a list"));
    const std::string key = kv.first.Scalar();
    const YAML::Node& v = kv.second;
    Entry e;
    e.line = kv.first.Mark().line + 1;
    if (v.IsScalar()) {
      e.items.push_back(v.Scalar());
    } else if (v.IsSequence()) {
      e.sequence = true;
      for (const auto& item : v) {
        if (!item.IsScalar())
          throw ConfigError(at(name, item.Mark()) + ": key '" + key +
                            "': expected a list of numbers or names");
        e.items.push_back(item.Scalar());
      }
    } else if (v.IsNull()) {
      // `key:` with nothing after it: an explicitly empty value
      e.sequence = true;
    } else {
      throw ConfigError(at(name, kv.first.Mark()) + ": key '" + key +
                        "': nested maps are not supported; use flat keys");
    }
    if (cfg.entries_.count(key))
      throw ConfigError(at(name, kv.first.Mark()) + ": key '" + key + "' is given twice");
    cfg.entries_[key] = std::move(e);
  }
  return cfg;
}

std::string ConfigFile::plugin() const {
  auto it = entries_.find("plugin");
  return it == entries_.end() || it->second.items.empty() ? std::string() : it->second.items[0];
}

std::string ConfigFile::where(const std::string& key) const {
  auto it = entries_.find(key);
  return it == entries_.end() ? path_ : path_ + ":" + std::to_string(it->second.line);
}

}  // namespace nrtrack::config
