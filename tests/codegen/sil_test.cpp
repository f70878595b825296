// SPDX-License-Identifier: BSD-3-Clause
// Software in the loop: the generated controller built as a plugin (`make plugin`) flies
// `nrtrack simulate` exactly like the C++ nr plugin with the same configuration: double to
// 1e-9 m of RMSE, float (single-precision arithmetic against double) to 1e-4 m.
#include "c_toolchain.hpp"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace codegen_test;

struct Flight {
  double rmse = NAN, clipped = NAN, ticks = 0;
};

Flight fly(const std::string& args) {
  const auto r = nrtrack(args + " --json");
  EXPECT_EQ(r.code, 0) << args << "\n" << r.text;
  // stderr is in the text too (a warning that the generated plugin has no config file).
  const auto begin = r.text.find('{'), end = r.text.rfind('}');
  const auto j = nlohmann::json::parse(
      begin == std::string::npos ? std::string() : r.text.substr(begin, end - begin + 1), nullptr, false);
  if (j.is_discarded() || !j.contains("metrics")) {
    ADD_FAILURE() << args << ": no JSON\n" << r.text;
    return {};
  }
  EXPECT_FALSE(j["diverged"].get<bool>()) << args;
  return {j["metrics"]["rmse_position_m"].get<double>(),
          j["metrics"]["rmse_position_clipped_m"].get<double>(),
          j["compute"]["samples"].get<double>()};
}

void expect_same_flight(const std::string& vehicle, const std::string& trajectory, bool single) {
  const std::string name = "sil_" + vehicle + (single ? "_float" : "_double");
  const std::string dir = fresh_folder(name) + "/gen";
  const std::string config = std::string(NRTRACK_CONFIG_DIR) + "/controllers/nr-" + vehicle + ".yaml";
  const auto generated = nrtrack("codegen --vehicle " + vehicle + " --config " + config +
                                 (single ? " --float" : "") + " --out " + dir);
  ASSERT_EQ(generated.code, 0) << generated.text;
  const auto built = run("make -s -C " + dir + " plugin CC=" + c_compiler());
  ASSERT_EQ(built.code, 0) << built.text;

  const std::string flight = " simulate --vehicle " + vehicle + " --trajectory " + trajectory + " --duration 20";
  const Flight cpp = fly(flight + " --controller nr --config " + config);
  const Flight gen = fly("--plugin-dir " + dir + flight + " --controller " + vehicle + "_nr");
  const double tol = single ? 1e-4 : 1e-9;
  EXPECT_EQ(gen.ticks, cpp.ticks);
  EXPECT_GT(cpp.rmse, 1e-4);  // a real flight, not a hover at the reference
  EXPECT_NEAR(gen.rmse, cpp.rmse, tol);
  EXPECT_NEAR(gen.clipped, cpp.clipped, tol);
  if (std::getenv("NRTRACK_CODEGEN_REPORT"))
    std::printf("sil %s %s: rmse %.10g m, C++ %.10g m\n", vehicle.c_str(), single ? "float" : "double",
                gen.rmse, cpp.rmse);
}

TEST(CodegenSoftwareInTheLoop, BlimpDouble) { expect_same_flight("blimp", "fig8_horz", false); }
TEST(CodegenSoftwareInTheLoop, BlimpFloat) { expect_same_flight("blimp", "fig8_horz", true); }
TEST(CodegenSoftwareInTheLoop, QuadrotorDouble) { expect_same_flight("quadrotor", "circle_horz", false); }
TEST(CodegenSoftwareInTheLoop, QuadrotorFloat) { expect_same_flight("quadrotor", "circle_horz", true); }

// The plugin describes itself as a controller for its own vehicle and refuses another.
TEST(CodegenSoftwareInTheLoop, PluginRefusesAnotherVehicle) {
  const std::string dir = fresh_folder("sil_refuse") + "/gen";
  ASSERT_EQ(nrtrack("codegen --vehicle quadrotor --controller nr --out " + dir).code, 0);
  ASSERT_EQ(run("make -s -C " + dir + " plugin CC=" + c_compiler()).code, 0);
  const auto listed = nrtrack("--plugin-dir " + dir + " plugins quadrotor_nr");
  EXPECT_EQ(listed.code, 0) << listed.text;
  EXPECT_NE(listed.text.find("quadrotor_nr"), std::string::npos) << listed.text;
  const auto r = nrtrack("--plugin-dir " + dir + " simulate --vehicle blimp --controller quadrotor_nr");
  EXPECT_NE(r.code, 0) << r.text;
}

}  // namespace
