// SPDX-License-Identifier: BSD-3-Clause
// yaml_file.cpp — see yaml_file.hpp.
#include "yaml_file.hpp"

#include "terminal_text.hpp"

#include <nrtrack/config/param_set.hpp>
#include <nrtrack/runlog/file_text.hpp>
#include <nrtrack/runlog/run_log.hpp>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace nrtrack::cli {

namespace fs = std::filesystem;

std::string YamlFile::where(const YAML::Node& node) const {
  const auto mark = node.Mark();
  return mark.line >= 0 ? path + ":" + std::to_string(mark.line + 1) : path;
}

void YamlFile::fail(const YAML::Node& node, const std::string& key,
                    const std::string& message) const {
  throw Failure(where(node) + ": key '" + key + "': " + message);
}

std::string YamlFile::text(const YAML::Node& node, const std::string& key) const {
  if (!node.IsScalar()) fail(node, key, "expected a single value");
  std::string s = node.Scalar();
  if (s.ends_with('\n')) s.pop_back();  // a block scalar's final line break
  // Names, labels and notes are printed in tables: one line of text, no terminal controls.
  if (const auto bad = first_control_character(s))
    fail(node, key, "control character " + *bad + " in the text (expected one line of plain text)");
  return s;
}

std::string YamlFile::key(const YAML::Node& key_node) const {
  if (!key_node.IsScalar()) throw Failure(where(key_node) + ": a key must be a plain name");
  return key_node.Scalar();
}

double YamlFile::number(const YAML::Node& node, const std::string& key) const {
  const std::string s = text(node, key);
  double v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v))
    fail(node, key, "expected a finite number, got '" + s + "'");
  return v;
}

bool YamlFile::flag(const YAML::Node& node, const std::string& key) const {
  const std::string s = text(node, key);
  if (s == "true") return true;
  if (s == "false") return false;
  fail(node, key, "expected true or false, got '" + s + "'");
}

std::vector<std::string> YamlFile::list(const YAML::Node& node, const std::string& key) const {
  std::vector<std::string> out;
  if (node.IsScalar()) {
    out.push_back(text(node, key));
  } else if (node.IsSequence()) {
    for (const auto& item : node) out.push_back(text(item, key));
  } else {
    fail(node, key, "expected a value or a list of values");
  }
  return out;
}

void YamlFile::only_keys(const YAML::Node& node, const std::vector<std::string>& known,
                         const std::string& what) const {
  for (const auto& kv : node) {
    const std::string k = key(kv.first);
    bool found = false;
    for (const auto& n : known) found = found || n == k;
    if (found) continue;
    std::string names;
    for (const auto& n : known) names += (names.empty() ? "" : ", ") + n;
    fail(kv.first, k, "unknown key in " + what + " (known: " + names + ")");
  }
}

YamlFile load_yaml_map(const std::string& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw Failure(path + ": is a folder, not a YAML file");
  const std::string text = runlog::read_file_text(path, runlog::kMaxSettingsBytes);
  YamlFile f{path, {}};
  try {
    f.root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw Failure(path + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  if (!f.root.IsMap()) throw Failure(path + ": expected a map of 'key: value' lines");
  return f;
}

std::string find_installed(const std::string& folder, const std::string& name) {
  for (const auto& dir : config::config_search_path()) {
    std::error_code ec;
    const fs::path p = fs::path(dir) / folder / (name + ".yaml");
    if (fs::is_regular_file(p, ec)) return p.string();
  }
  return "";
}

}  // namespace nrtrack::cli
