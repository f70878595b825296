// SPDX-License-Identifier: BSD-3-Clause
// The CLI end to end: plugin listing, model evaluation and every kind of bad input failing
// cleanly with a message and a non-zero exit.
#include "run_command.hpp"

#include <gtest/gtest.h>

namespace {

#define EXPECT_CONTAINS(haystack, needle) \
  EXPECT_NE((haystack).find(needle), std::string::npos) << "in: " << (haystack)

TEST(Cli, HelpExplainsTheCommands) {
  const auto r = nrtrack("--help");
  EXPECT_EQ(r.code, 0);
  for (const char* c : {"simulate", "bench", "plugins", "model"}) EXPECT_CONTAINS(r.out, c);
  const auto s = nrtrack("simulate --help");
  EXPECT_EQ(s.code, 0);
  EXPECT_CONTAINS(s.out, "--latency");
  EXPECT_CONTAINS(s.out, "ms");
  EXPECT_CONTAINS(s.out, "--seed");
}

TEST(Cli, PluginsJsonListsNameKindVersionPath) {
  const auto r = nrtrack("plugins --json");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_CONTAINS(r.out, "\"name\":\"blimp\",\"kind\":\"vehicle\",\"version\":\"1.0.0\",\"path\":\"");
  EXPECT_CONTAINS(r.out, "\"name\":\"quadrotor\",\"kind\":\"vehicle\"");
  EXPECT_EQ(r.out.front(), '[');
}

TEST(Cli, PluginsByNameShowOnlyThoseAndRefuseUnknownNames) {
  const auto r = nrtrack("plugins --params nr");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_CONTAINS(r.out, "rate_term_method");
  EXPECT_EQ(r.out.find("blimp    "), std::string::npos) << r.out;  // no other plugin's row
  EXPECT_EQ(r.out.find("Vehicles:"), std::string::npos) << r.out;
  const auto bad = nrtrack("plugins zeppelin");
  EXPECT_EQ(bad.code, 2);
  EXPECT_CONTAINS(bad.err, "unknown plugin 'zeppelin'; available: blimp, fbl, nmpc, nr, quadrotor");
}

TEST(Cli, PluginDirMustExist) {
  const auto r = nrtrack("--plugin-dir /nonexistent/plugins plugins");
  EXPECT_EQ(r.code, 2);
  EXPECT_CONTAINS(r.err, "/nonexistent/plugins: not a folder");
}

TEST(Cli, ModelEvalJson) {
  const auto r = nrtrack("model eval --vehicle blimp --u 0,0,-1.4709,0 --json");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_CONTAINS(r.out, "{\"xdot\":[0,0,-8.19899");
  EXPECT_CONTAINS(r.out, "\"dfdx\":[[");
  // d(vx')/d(fx) = M^-1(1,1) + M^-1(1,5) l = 6.05542358 - 6.16575555 * 0.245 (thrust lever)
  EXPECT_CONTAINS(r.out, "\"dfdu\":[[4.544813");
}

TEST(Cli, ModelEvalOnAnInstalledConfigName) {
  // quadrotor_hw is a config (mass 1.75) of the quadrotor plugin: hover thrust balances gravity.
  const auto r = nrtrack("model eval --vehicle quadrotor_hw --u 17.1605,0,0,0 --json");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_CONTAINS(r.out, "{\"xdot\":[0,0,0,-0,-0,0,0,0,0]");
}

TEST(Cli, WrongVectorLength) {
  const auto r = nrtrack("model eval --vehicle blimp --x 1,2,3");
  EXPECT_EQ(r.code, 2);
  EXPECT_CONTAINS(r.err, "--x: expected 12 comma-separated values, got 3");
  const auto n = nrtrack("model eval --vehicle blimp --u 1,x,3,4");
  EXPECT_EQ(n.code, 2);
  EXPECT_CONTAINS(n.err, "--u: 'x' is not a number");
}

TEST(Cli, UnknownVehicleListsTheKnownOnes) {
  const auto r = nrtrack("model eval --vehicle zeppelin");
  EXPECT_EQ(r.code, 2);
  EXPECT_CONTAINS(r.err, "unknown vehicle 'zeppelin'; available: blimp");
  EXPECT_CONTAINS(r.err, "quadrotor");
}

TEST(Cli, MalformedVehicleYamlNamesFileLineAndKey) {
  const auto path = scratch_path("bad_vehicle.yaml");
  write_text(path, "plugin: quadrotor\n\nmass: [1.5, 2]\n");
  const auto r = nrtrack("model eval --vehicle " + path);
  EXPECT_EQ(r.code, 2);
  EXPECT_CONTAINS(r.err, path + ":3: key 'mass': expected 1 value, got 2");
  write_text(path, "plugin: quadrotor\nmass: 1.5\n  g: 9\n");
  const auto s = nrtrack("model eval --vehicle " + path);
  EXPECT_EQ(s.code, 2);
  EXPECT_CONTAINS(s.err, path + ":");
  write_text(path, "plugin: quadrotor\nmas: 1.5\n");
  const auto u = nrtrack("model eval --vehicle " + path);
  EXPECT_EQ(u.code, 2);
  EXPECT_CONTAINS(u.err, path + ":2: key 'mas': unknown parameter of plugin 'quadrotor'; known: mass, g");
  write_text(path, "mass: 1.5\n");
  const auto p = nrtrack("model eval --vehicle " + path);
  EXPECT_EQ(p.code, 2);
  EXPECT_CONTAINS(p.err, "missing 'plugin: <vehicle>'");
}

TEST(Cli, UnknownSubcommandOrOption) {
  EXPECT_NE(nrtrack("fly").code, 0);
  EXPECT_NE(nrtrack("simulate --no-such-option").code, 0);
}

}  // namespace
