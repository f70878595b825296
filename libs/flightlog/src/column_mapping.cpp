// SPDX-License-Identifier: BSD-3-Clause
// column_mapping.cpp — load_column_mapping from YAML.
#include <nrtrack/flightlog/column_mapping.hpp>
#include <nrtrack/runlog/file_text.hpp>
#include <nrtrack/runlog/run_log.hpp>

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <utility>

namespace nrtrack::flightlog {

using runlog::LogError;

std::optional<double> unit_scale(const std::string& unit) {
  static const std::pair<const char*, double> kUnits[] = {
      {"", 1.0},      {"1", 1.0},       {"m", 1.0},          {"cm", 0.01},      {"mm", 0.001},
      {"rad", 1.0},   {"deg", std::numbers::pi / 180.0},     {"s", 1.0},        {"ms", 1e-3},
      {"us", 1e-6},   {"ns", 1e-9},     {"m/s", 1.0},        {"rad/s", 1.0},
      {"deg/s", std::numbers::pi / 180.0},                   {"N", 1.0},        {"N*m", 1.0},
      {"Nm", 1.0},    {"N.m", 1.0}};
  for (const auto& [name, scale] : kUnits)
    if (unit == name) return scale;
  return std::nullopt;
}

namespace {

class MappingParser {
 public:
  explicit MappingParser(std::string path) : path_(std::move(path)) {}

  ColumnMapping parse(const std::string& text) {
    YAML::Node root;
    try {
      root = YAML::Load(text);
    } catch (const YAML::Exception& e) {
      fail(e.mark, e.msg);
    }
    if (!root.IsMap()) fail(root.Mark(), "a column mapping is a YAML map (vehicle, time, states, ...)");
    ColumnMapping m;
    m.path = path_;
    try {
      for (const auto& entry : root) check_known_key(entry.first);
      m.vehicle = optional_text(root, "vehicle");
      m.controller = optional_text(root, "controller");
      m.platform = optional_text(root, "platform");
      m.frame = optional_text(root, "frame");
      if (m.frame.empty()) m.frame = "ned";
      if (m.frame != "ned" && m.frame != "enu") fail(root["frame"].Mark(), "frame must be ned or enu");
      m.metadata_column = optional_text(root, "metadata_column");
      m.time = column(required(root, "time"), "time");
      for (const auto& node : list(required(root, "states"), "states")) m.states.push_back(column(node, ""));
      if (root["inputs"])
        for (const auto& node : list(root["inputs"], "inputs")) m.inputs.push_back(column(node, ""));
      outputs(root, m);
      const YAML::Node ref = required(root, "reference");
      if (!ref.IsMap()) fail(ref.Mark(), "reference is a map with x, y, z and yaw");
      const char* axes[] = {"x", "y", "z", "yaw"};
      for (int i = 0; i < 4; ++i) {
        const YAML::Node node = required(ref, axes[i]);
        m.reference[i] = column(node, axes[i]);
        // A reference is in its state's unit unless its entry gives one: `x: px_sp` beside
        // `{name: x, column: px, unit: cm}` is centimetres too.
        if (node.IsScalar() || (!node["unit"] && !node["scale"])) {
          const MappedColumn& state = m.states[m.outputs[i]];
          m.reference[i].unit = state.unit;
          m.reference[i].scale = state.scale;
        }
      }
      if (root["compute"]) m.compute = column(root["compute"], "compute");
      if (root["reference_lead_s"]) {
        m.reference_lead_s = number(root["reference_lead_s"], "reference_lead_s");
        if (!(m.reference_lead_s >= 0) || !std::isfinite(m.reference_lead_s))
          fail(root["reference_lead_s"].Mark(), "key 'reference_lead_s': must be a finite time >= 0 in s "
                                                "(the logged reference is r(t + lead))");
      }
      if (root["period_s"]) {
        m.period_s = number(root["period_s"], "period_s");
        if (!(m.period_s > 0) || !std::isfinite(m.period_s))
          fail(root["period_s"].Mark(), "key 'period_s': must be a positive, finite time in s (or left out)");
      }
    } catch (const YAML::Exception& e) {
      fail(e.mark, e.msg);
    }
    return m;
  }

 private:
  [[noreturn]] void fail(const YAML::Mark& mark, const std::string& what) const {
    const std::string where = mark.is_null() ? "" : ": line " + std::to_string(mark.line + 1);
    throw LogError("column mapping '" + path_ + "'" + where + ": " + what);
  }

  void check_known_key(const YAML::Node& key) const {
    static const char* kKeys[] = {"vehicle", "controller", "platform", "frame", "time", "states",
                                  "outputs", "inputs", "reference", "reference_lead_s", "compute",
                                  "period_s", "metadata_column"};
    const std::string k = key.as<std::string>();
    for (const char* known : kKeys)
      if (k == known) return;
    fail(key.Mark(), "unknown key '" + k + "' (a typo would silently drop a column otherwise)");
  }

  YAML::Node required(const YAML::Node& map, const char* key) const {
    const YAML::Node node = map[key];
    if (!node) fail(map.Mark(), std::string("missing '") + key + "'");
    return node;
  }

  std::vector<YAML::Node> list(const YAML::Node& node, const char* what) const {
    if (!node.IsSequence()) fail(node.Mark(), std::string(what) + " must be a list");
    std::vector<YAML::Node> out;
    for (const auto& item : node) out.push_back(item);
    return out;
  }

  std::string optional_text(const YAML::Node& map, const char* key) const {
    const YAML::Node node = map[key];
    if (!node) return "";
    if (!node.IsScalar()) fail(node.Mark(), std::string(key) + " must be text");
    return node.as<std::string>();
  }

  // A number, never NaN (a NaN limit or scale would make every comparison false).
  double number(const YAML::Node& node, const char* key) const {
    double v = 0;
    try {
      v = node.as<double>();
    } catch (const YAML::Exception&) {
      fail(node.Mark(), std::string(key) + " must be a number");
    }
    if (std::isnan(v)) fail(node.Mark(), "key '" + std::string(key) + "': must be a number, not NaN");
    return v;
  }

  // A column: "name" or {column, name, unit, scale, lo, hi}.
  MappedColumn column(const YAML::Node& node, const std::string& default_name) const {
    MappedColumn c;
    c.name = default_name;
    if (node.IsScalar()) {
      c.column = node.as<std::string>();
      if (c.name.empty()) c.name = c.column;
      return c;
    }
    if (!node.IsMap()) fail(node.Mark(), "a column is a name or a map {column, unit, ...}");
    for (const auto& entry : node) {
      const std::string k = entry.first.as<std::string>();
      if (k != "column" && k != "name" && k != "unit" && k != "scale" && k != "lo" && k != "hi")
        fail(entry.first.Mark(), "unknown column key '" + k + "' (known: column, name, unit, scale, lo, hi)");
    }
    c.column = optional_text(node, "column");
    if (c.column.empty()) fail(node.Mark(), "a column entry needs 'column'");
    const std::string name = optional_text(node, "name");
    if (!name.empty()) c.name = name;
    if (c.name.empty()) c.name = c.column;
    c.unit = optional_text(node, "unit");
    const auto scale = unit_scale(c.unit);
    if (!scale)
      fail(node["unit"].Mark(), "unknown unit '" + c.unit +
                                    "' (known: m cm mm rad deg s ms us ns m/s rad/s deg/s N N*m; or give scale)");
    c.scale = *scale;
    if (node["scale"]) {
      c.scale = number(node["scale"], "scale");
      if (c.scale == 0 || !std::isfinite(c.scale))
        fail(node["scale"].Mark(), "key 'scale': must be a finite factor other than 0 (it multiplies "
                                   "every cell of '" + c.column + "')");
    }
    const double lo = node["lo"] ? number(node["lo"], "lo") : -std::numeric_limits<double>::infinity();
    const double hi = node["hi"] ? number(node["hi"], "hi") : std::numeric_limits<double>::infinity();
    if (lo > hi)
      fail(node["lo"].Mark(), "keys 'lo' and 'hi': lo " + node["lo"].Scalar() + " is above hi " +
                                  node["hi"].Scalar() + " for column '" + c.column + "'");
    // In SI units; a negative scale turns the interval over.
    c.lo = lo * c.scale;
    c.hi = hi * c.scale;
    if (c.scale < 0) std::swap(c.lo, c.hi);
    return c;
  }

  void outputs(const YAML::Node& root, ColumnMapping& m) const {
    std::vector<std::string> names = {"x", "y", "z", "yaw"};
    if (root["outputs"]) {
      names.clear();
      for (const auto& item : list(root["outputs"], "outputs")) names.push_back(item.as<std::string>());
      if (names.size() != 4) fail(root["outputs"].Mark(), "outputs names exactly 4 states: x, y, z, yaw");
    }
    for (int i = 0; i < 4; ++i) {
      int found = -1;
      for (size_t s = 0; s < m.states.size(); ++s)
        if (m.states[s].name == names[i] || (i == 3 && !root["outputs"] && m.states[s].name == "psi"))
          found = static_cast<int>(s);
      if (found < 0)
        fail(root["states"].Mark(), "no state named '" + names[i] + "' for output " + std::to_string(i + 1) +
                                        " (set 'outputs' to the state names of x, y, z, yaw)");
      m.outputs[i] = found;
    }
  }

  std::string path_;
};

}  // namespace

ColumnMapping load_column_mapping(const std::string& path) {
  std::string text;
  try {
    text = runlog::read_file_text(path, runlog::kMaxSettingsBytes);
  } catch (const LogError& e) {
    throw LogError("cannot read column mapping '" + path + "' (" + e.what() + ")");
  }
  return parse_column_mapping(path, text);
}

ColumnMapping parse_column_mapping(const std::string& path, const std::string& yaml_text) {
  return MappingParser(path).parse(yaml_text);
}

}  // namespace nrtrack::flightlog
