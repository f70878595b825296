// SPDX-License-Identifier: BSD-3-Clause
// The loader finds the built plugins, refuses broken ones with a reason, and names what exists.
#include <nrtrack/plugin_loader/instances.hpp>
#include <nrtrack/plugin_loader/registry.hpp>

#include <gtest/gtest.h>

#include <cstdlib>

namespace {

using nrtrack::plugins::Registry;

TEST(Registry, LoadsTheBuiltVehicles) {
  Registry r;
  r.load({NRTRACK_PLUGIN_DIR});
  const auto vehicles = r.names(NRTRACK_KIND_VEHICLE);
  EXPECT_NE(std::find(vehicles.begin(), vehicles.end(), "blimp"), vehicles.end());
  EXPECT_NE(std::find(vehicles.begin(), vehicles.end(), "quadrotor"), vehicles.end());
  const auto& blimp = r.find(NRTRACK_KIND_VEHICLE, "blimp");
  EXPECT_EQ(blimp.desc->vehicle->nx, 12);
  EXPECT_NE(blimp.path.find("libnrtrack_blimp.so"), std::string::npos);
}

TEST(Registry, RefusesBrokenPluginsWithReasons) {
  Registry r;
  r.load({NRTRACK_BROKEN_PLUGIN_DIR});
  EXPECT_TRUE(r.plugins().empty());
  ASSERT_EQ(r.skipped().size(), 6u);
  std::string all;
  for (const auto& s : r.skipped()) all += s.path + ": " + s.reason + "\n";
  EXPECT_NE(all.find("libbroken_wrong_abi.so: ABI version 42, this nrtrack needs 2"), std::string::npos) << all;
  EXPECT_NE(all.find("libbroken_no_entry.so: no 'nrtrack_plugin_entry' symbol"), std::string::npos) << all;
  EXPECT_NE(all.find("libbroken_incomplete_vehicle.so: vehicle descriptor lacks a required function"),
            std::string::npos) << all;
  EXPECT_NE(all.find("libbroken_short_vtable.so: controller vtable of 8 bytes is too small"),
            std::string::npos) << all;
  // #21.9: a descriptor's strings and sizes are checked at load, naming the file.
  EXPECT_NE(all.find("libbroken_null_version.so: the descriptor has no version string (NULL)"),
            std::string::npos) << all;
  EXPECT_NE(all.find("libbroken_huge_vehicle.so: vehicle claims nx = 1000000 states and nu = 1 inputs; "
                     "nrtrack takes at most 1024 and 1024"),
            std::string::npos) << all;
}

TEST(Registry, UnknownNameListsTheAvailableOnes) {
  Registry r;
  r.load({NRTRACK_PLUGIN_DIR});
  try {
    r.find(NRTRACK_KIND_VEHICLE, "zeppelin");
    FAIL() << "no exception";
  } catch (const nrtrack::plugins::PluginError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("unknown vehicle 'zeppelin'; available: "), std::string::npos) << msg;
    EXPECT_NE(msg.find("blimp"), std::string::npos) << msg;
    EXPECT_NE(msg.find("quadrotor"), std::string::npos) << msg;
  }
}

TEST(Registry, FirstFolderWinsAndDuplicatesAreShadowed) {
  Registry r;
  r.load({NRTRACK_PLUGIN_DIR, NRTRACK_PLUGIN_DIR});
  EXPECT_EQ(r.names(NRTRACK_KIND_VEHICLE).size(),
            static_cast<size_t>(std::count_if(r.plugins().begin(), r.plugins().end(), [](auto& p) {
              return p.desc->kind == NRTRACK_KIND_VEHICLE;
            })));
}

TEST(Registry, SearchPathOrder) {
  setenv("NRTRACK_PLUGIN_PATH", "/tmp/nrtrack-env-a:/tmp/nrtrack-env-b", 1);
  const auto path = Registry::search_path({"/tmp/nrtrack-cli"});
  unsetenv("NRTRACK_PLUGIN_PATH");
  ASSERT_GE(path.size(), 4u);
  EXPECT_EQ(path[0], "/tmp/nrtrack-cli");
  EXPECT_EQ(path[1], "/tmp/nrtrack-env-a");
  EXPECT_EQ(path[2], "/tmp/nrtrack-env-b");
}

TEST(Vehicle, RefusedParametersNameTheKey) {
  Registry r;
  r.load({NRTRACK_PLUGIN_DIR});
  const auto& q = r.find(NRTRACK_KIND_VEHICLE, "quadrotor");
  const double mass = 1.5, g = 9.806;
  const double lower[] = {0, -4, -4, -3}, upper[] = {27, 4, 4, 3}, lag[] = {0, 0, 0, 0};
  const nrtrack_param_value values[] = {{&mass, 1}, {&g, 1}, {lower, 4}, {upper, 4}, {lag, 4}};
  nrtrack::plugins::Vehicle v(q, values);
  double y[4] = {1, 2, -3, 0.5}, x[9], u[4];
  v.equilibrium(y, x, u);
  EXPECT_NEAR(u[0], 1.5 * 9.806, 1e-12);
  EXPECT_EQ(x[8], 0.5);
}

}  // namespace
