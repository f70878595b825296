// SPDX-License-Identifier: BSD-3-Clause
// YAML configs are checked against a plugin's schema; every error names file, line and key.
#include <nrtrack/config/param_set.hpp>
#include <nrtrack/plugin_loader/registry.hpp>

#include <gtest/gtest.h>

namespace {

using nrtrack::config::ConfigError;
using nrtrack::config::ConfigFile;
using nrtrack::config::ParamSet;

const nrtrack_plugin& blimp_plugin() {
  static nrtrack::plugins::Registry r;
  static bool loaded = (r.load({NRTRACK_PLUGIN_DIR}), true);
  (void)loaded;
  return *r.find(NRTRACK_KIND_VEHICLE, "blimp").desc;
}

std::string error_of(const std::string& yaml) {
  try {
    ParamSet p(blimp_plugin());
    p.apply(ConfigFile::parse(yaml, "cfg.yaml"));
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(Config, DefaultsComeFromTheSchema) {
  ParamSet p(blimp_plugin());
  EXPECT_EQ(p.get("m_rb"), std::vector<double>{0.1249});
  EXPECT_EQ(p.get("damping").size(), 6u);
  EXPECT_EQ(p.origin("m_rb"), "default");
}

TEST(Config, AppliesValuesAndRemembersTheirLine) {
  ParamSet p(blimp_plugin());
  p.apply(ConfigFile::parse("plugin: blimp\n# comment\nm_rb: 0.2\nr_z: 0.04\n", "cfg.yaml"));
  EXPECT_EQ(p.get("m_rb"), std::vector<double>{0.2});
  EXPECT_EQ(p.origin("m_rb"), "cfg.yaml:3");
  EXPECT_EQ(p.origin("r_z"), "cfg.yaml:4");
  p.set("r_z=0.07");
  EXPECT_EQ(p.get("r_z"), std::vector<double>{0.07});
  EXPECT_EQ(p.origin("r_z"), "--set");
}

TEST(Config, SyntaxErrorNamesFileAndLine) {
  const auto e = error_of("m_rb: 0.2\nr_z: [0.1, 0.2\n");
  EXPECT_EQ(e.rfind("cfg.yaml:", 0), 0u) << e;
  EXPECT_NE(e.find("cfg.yaml:3"), std::string::npos) << e;
}

TEST(Config, UnknownKeyIsNamedWithItsLine) {
  const auto e = error_of("m_rb: 0.2\nmass: 3\n");
  EXPECT_NE(e.find("cfg.yaml:2: key 'mass': unknown parameter of plugin 'blimp'; known: m_rb"),
            std::string::npos) << e;
}

TEST(Config, WrongCountNonNumberAndRange) {
  EXPECT_NE(error_of("\ndamping: [1, 2, 3]\n").find("cfg.yaml:2: key 'damping': expected 6 values, got 3"),
            std::string::npos);
  EXPECT_NE(error_of("m_rb: heavy\n").find("cfg.yaml:1: key 'm_rb': expected a number, got 'heavy'"),
            std::string::npos);
  EXPECT_NE(error_of("m_rb: -1\n").find("cfg.yaml:1: key 'm_rb': value -1 is outside"),
            std::string::npos);
  EXPECT_NE(error_of("m_rb: nan\n").find("expected a number"), std::string::npos);
  EXPECT_NE(error_of("m_rb: {a: 1}\n").find("nested maps are not supported"), std::string::npos);
  EXPECT_NE(error_of("m_rb: 1\nm_rb: 2\n").find("given twice"), std::string::npos);
  EXPECT_NE(error_of("- 1\n- 2\n").find("expected a map"), std::string::npos);
}

TEST(Config, EmptyFileIsEmptyConfig) { EXPECT_EQ(error_of(""), ""); }

TEST(Config, MissingFileIsNamed) {
  try {
    ConfigFile::load("/nonexistent/x.yaml");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/x.yaml: cannot open"), std::string::npos);
  }
}

TEST(Config, RoundTripThroughYaml) {
  ParamSet p(blimp_plugin());
  p.set("damping=1,2,3,4,5,6");
  ParamSet q(blimp_plugin());
  q.apply(ConfigFile::parse(p.to_yaml(), "dump.yaml"));
  EXPECT_EQ(q.get("damping"), (std::vector<double>{1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(q.get("m_rb"), p.get("m_rb"));
}

}  // namespace
