// SPDX-License-Identifier: BSD-3-Clause
// param_set.cpp — validate values against a plugin's parameter schema.
#include <nrtrack/config/param_set.hpp>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <sstream>

namespace nrtrack::config {

namespace {

std::vector<std::string> split_choices(const char* choices) {
  std::vector<std::string> out;
  if (!choices) return out;
  std::stringstream s(choices);
  std::string item;
  while (std::getline(s, item, '|')) out.push_back(item);
  return out;
}

std::string trim(std::string s) {
  const auto b = s.find_first_not_of(" \t");
  const auto e = s.find_last_not_of(" \t");
  return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

bool parse_double(const std::string& text, double& out) {
  const std::string t = trim(text);
  if (t.empty()) return false;
  // YAML spellings of infinity.
  if (t == ".inf" || t == "inf" || t == "+.inf") { out = INFINITY; return true; }
  if (t == "-.inf" || t == "-inf") { out = -INFINITY; return true; }
  const char* b = t.data();
  const char* e = b + t.size();
  if (*b == '+') ++b;
  auto [p, ec] = std::from_chars(b, e, out);
  return ec == std::errc() && p == e && std::isfinite(out);
}

std::string format_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

// Shortest text that reads back as the same double: a written config reproduces a run exactly.
std::string exact_number(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

}  // namespace

ParamSet::ParamSet(const nrtrack_plugin& plugin) : plugin_(&plugin) {
  storage_.resize(plugin.param_count);
  origins_.assign(plugin.param_count, "default");
  for (int i = 0; i < plugin.param_count; ++i) {
    const auto& s = plugin.params[i];
    storage_[i].assign(s.defaults, s.defaults + s.default_count);
  }
  rebuild_views();
}

void ParamSet::rebuild_views() {
  values_.resize(storage_.size());
  for (size_t i = 0; i < storage_.size(); ++i)
    values_[i] = {storage_[i].data(), static_cast<int>(storage_[i].size())};
}

void ParamSet::assign(int index, const Entry& entry, const std::string& where) {
  const auto& s = plugin_->params[index];
  const std::string prefix = where + ": key '" + s.key + "': ";
  const int n = static_cast<int>(entry.items.size());
  if (s.count > 0 && n != s.count)
    throw ConfigError(prefix + "expected " + std::to_string(s.count) +
                      (s.count == 1 ? " value" : " values") + ", got " + std::to_string(n));
  if (s.count == 0 && n == 0 && s.default_count > 0)
    throw ConfigError(prefix + "expected at least one value");
  std::vector<double> vals;
  vals.reserve(n);
  const auto choices = split_choices(s.choices);
  for (int i = 0; i < n; ++i) {
    const std::string item = trim(entry.items[i]);
    const std::string elem = n > 1 ? "element " + std::to_string(i + 1) + " " : "";
    double v = 0;
    switch (s.type) {
      case NRTRACK_PARAM_BOOL:
        if (item == "true" || item == "True" || item == "yes" || item == "on" || item == "1") v = 1;
        else if (item == "false" || item == "False" || item == "no" || item == "off" || item == "0") v = 0;
        else throw ConfigError(prefix + elem + "expected true or false, got '" + item + "'");
        break;
      case NRTRACK_PARAM_CHOICE: {
        int found = -1;
        for (size_t c = 0; c < choices.size(); ++c)
          if (choices[c] == item) found = static_cast<int>(c);
        if (found < 0)
          throw ConfigError(prefix + elem + "expected one of " + s.choices + ", got '" + item + "'");
        v = found;
        break;
      }
      case NRTRACK_PARAM_INT:
      case NRTRACK_PARAM_REAL:
        if (!parse_double(item, v))
          throw ConfigError(prefix + elem + "expected a number, got '" + item + "'");
        if (s.type == NRTRACK_PARAM_INT && v != std::floor(v))
          throw ConfigError(prefix + elem + "expected an integer, got '" + item + "'");
        if (v < s.min || v > s.max)
          throw ConfigError(prefix + elem + "value " + item + " is outside [" +
                            format_number(s.min) + ", " + format_number(s.max) + "]" +
                            (s.unit && *s.unit ? std::string(" ") + s.unit : ""));
        break;
    }
    vals.push_back(v);
  }
  storage_[index] = std::move(vals);
  origins_[index] = where;
  rebuild_views();
}

void ParamSet::apply(const ConfigFile& file) {
  for (const auto& [key, entry] : file.entries()) {
    if (key == "plugin" || key == "description") continue;
    int index = -1;
    for (int i = 0; i < plugin_->param_count; ++i)
      if (key == plugin_->params[i].key) index = i;
    const std::string where = file.path() + ":" + std::to_string(entry.line);
    if (index < 0) {
      std::string known;
      for (int i = 0; i < plugin_->param_count; ++i)
        known += (i ? ", " : "") + std::string(plugin_->params[i].key);
      throw ConfigError(where + ": key '" + key + "': unknown parameter of plugin '" +
                        plugin_->name + "'; known: " + known);
    }
    assign(index, entry, where);
  }
}

void ParamSet::set(const std::string& assignment, const std::string& origin) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos)
    throw ConfigError(origin + ": expected key=value, got '" + assignment + "'");
  const std::string key = trim(assignment.substr(0, eq));
  std::string value = trim(assignment.substr(eq + 1));
  if (value.size() >= 2 && value.front() == '[' && value.back() == ']')
    value = value.substr(1, value.size() - 2);
  Entry e;
  std::stringstream s(value);
  std::string item;
  while (std::getline(s, item, ',')) e.items.push_back(trim(item));
  e.sequence = e.items.size() != 1;
  for (int i = 0; i < plugin_->param_count; ++i)
    if (key == plugin_->params[i].key) return assign(i, e, origin);
  std::string known;
  for (int i = 0; i < plugin_->param_count; ++i)
    known += (i ? ", " : "") + std::string(plugin_->params[i].key);
  throw ConfigError(origin + ": key '" + key + "': unknown parameter of plugin '" +
                    plugin_->name + "'; known: " + known);
}

std::string ParamSet::origin(const std::string& key) const {
  for (int i = 0; i < plugin_->param_count; ++i)
    if (key == plugin_->params[i].key) return origins_[i];
  return "default";
}

std::vector<double> ParamSet::get(const std::string& key) const {
  for (int i = 0; i < plugin_->param_count; ++i)
    if (key == plugin_->params[i].key) return storage_[i];
  return {};
}

std::string ParamSet::to_yaml() const {
  std::string out = "plugin: " + std::string(plugin_->name) + "\n";
  for (int i = 0; i < plugin_->param_count; ++i) {
    const auto& s = plugin_->params[i];
    const auto choices = split_choices(s.choices);
    auto one = [&](double v) -> std::string {
      if (s.type == NRTRACK_PARAM_BOOL) return v != 0 ? "true" : "false";
      if (s.type == NRTRACK_PARAM_CHOICE) {
        const auto c = static_cast<size_t>(v);
        return c < choices.size() ? choices[c] : exact_number(v);
      }
      return exact_number(v);
    };
    out += s.key;
    out += ": ";
    const auto& v = storage_[i];
    if (s.count == 1 && v.size() == 1) {
      out += one(v[0]);
    } else {
      out += "[";
      for (size_t k = 0; k < v.size(); ++k) out += (k ? ", " : "") + one(v[k]);
      out += "]";
    }
    out += "\n";
  }
  return out;
}

}  // namespace nrtrack::config
