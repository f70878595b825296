// SPDX-License-Identifier: BSD-3-Clause
// Every call into a plugin is checked: a failing or throwing plugin function becomes a
// PluginError naming the plugin and the function, never a silent result or an exception
// unwinding through the C ABI.
#include <nrtrack/plugin_loader/instances.hpp>
#include <nrtrack/plugin_loader/registry.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace {

using namespace nrtrack::plugins;

// The message of the PluginError `fn` throws ("" when it throws none).
template <class Fn>
std::string plugin_error(Fn&& fn) {
  try {
    fn();
  } catch (const PluginError& e) {
    return e.what();
  }
  return "";
}

class CallChecks : public ::testing::Test {
 protected:
  void SetUp() override { registry_.load({NRTRACK_DOUBLE_PLUGIN_DIR, NRTRACK_PLUGIN_DIR}); }
  const LoadedPlugin& vehicle_plugin(const char* name) {
    return registry_.find(NRTRACK_KIND_VEHICLE, name);
  }
  // The failing_vehicle double with its `fail` choice set (index into its choices).
  Vehicle failing(double fail) {
    fail_ = fail;
    const nrtrack_param_value values[] = {{&fail_, 1}};
    return Vehicle(vehicle_plugin("failing_vehicle"), values);
  }
  Controller throwing(double throw_in, const Vehicle& v) {
    throw_in_ = throw_in;
    const nrtrack_param_value values[] = {{&throw_in_, 1}};
    return Controller(registry_.find(NRTRACK_KIND_CONTROLLER, "throwing_controller"), values, v);
  }

  Registry registry_;
  double fail_ = 0, throw_in_ = 0;
  double x_[4] = {1, 2, 3, 0.5}, u_[4] = {0.1, 0.2, 0.3, 0.4}, xdot_[4]{};
};

enum Fail { kNone, kF, kJvp, kEquilibrium, kFExt, kInputLimits };  // the double's choices

TEST_F(CallChecks, AWorkingVehicleAnswersThroughTheSameCalls) {
  const Vehicle v = failing(kNone);
  v.f(x_, u_, xdot_);
  EXPECT_EQ(xdot_[2], 0.3);
  double lo[4], hi[4];
  EXPECT_TRUE(v.input_limits(lo, hi));
  EXPECT_EQ(lo[0], -1.0);
  EXPECT_EQ(hi[3], 1.0);
}

TEST_F(CallChecks, AThrowingFIsAnErrorNamingThePluginAndTheFunction) {
  const Vehicle v = failing(kF);
  EXPECT_EQ(plugin_error([&] { v.f(x_, u_, xdot_); }),
            "vehicle 'failing_vehicle': f failed (returned 1)");
  // The exception stopped at the plugin's boundary: the raw call returns non-zero.
  EXPECT_EQ(v.model().vt->f(v.model().self, x_, u_, xdot_), 1);
  const double fw[3] = {0, 0, 0};
  const Vehicle w = failing(kFExt);
  EXPECT_EQ(plugin_error([&] { w.f_ext(x_, u_, fw, xdot_); }),
            "vehicle 'failing_vehicle': f_ext failed (returned 1)");
  w.f(x_, u_, xdot_);  // without the force, f works
  EXPECT_EQ(xdot_[1], 0.2);
}

TEST_F(CallChecks, AFailingJvpIsAnErrorAndSoIsTheJacobianBuiltOnIt) {
  const Vehicle v = failing(kJvp);
  double dx[4 * 2]{}, du[4 * 2]{}, dxdot[4 * 2];
  EXPECT_EQ(plugin_error([&] { v.jvp(x_, u_, 2, dx, du, xdot_, dxdot); }),
            "vehicle 'failing_vehicle': jvp with k = 2 tangent directions failed (returned 1; "
            "1 <= k <= 16)");
  double A[16], B[16];
  EXPECT_EQ(plugin_error([&] { v.jacobian(x_, u_, xdot_, A, B); }),
            "vehicle 'failing_vehicle': jacobian failed (returned 1)");
  v.f(x_, u_, xdot_);  // f<double> itself still works
  EXPECT_EQ(xdot_[0], 0.1);
}

TEST_F(CallChecks, EquilibriumAndInputLimitsThatThrowAreErrorsNotCrashes) {
  const Vehicle e = failing(kEquilibrium);
  double y[4] = {0, 0, 0, 0}, x[4], u[4];
  EXPECT_EQ(plugin_error([&] { e.equilibrium(y, x, u); }),
            "vehicle 'failing_vehicle': equilibrium failed (returned 1)");
  const Vehicle l = failing(kInputLimits);
  double lo[4], hi[4];
  EXPECT_EQ(plugin_error([&] { l.input_limits(lo, hi); }),
            "vehicle 'failing_vehicle': input_limits failed (returned 1)");
  EXPECT_EQ(l.model().vt->input_limits(l.model().self, lo, hi), 1);
}

TEST_F(CallChecks, TooManyTangentDirectionsAreRefusedByARealPlugin) {
  const auto& blimp = vehicle_plugin("blimp");
  // The blimp's defaults, as the host's ParamSet would hand them.
  std::vector<nrtrack_param_value> values;
  for (int i = 0; i < blimp.desc->param_count; ++i)
    values.push_back({blimp.desc->params[i].defaults, blimp.desc->params[i].default_count});
  const Vehicle v(blimp, values.data());
  const int k = NRTRACK_MAX_TANGENTS + 1;
  std::vector<double> x(12, 0.0), u(4, 0.0), dx(12 * k, 0.0), du(4 * k, 0.0), xdot(12),
      dxdot(12 * k);
  EXPECT_EQ(plugin_error([&] {
              v.jvp(x.data(), u.data(), k, dx.data(), du.data(), xdot.data(), dxdot.data());
            }),
            "vehicle 'blimp': jvp with k = 17 tangent directions failed (returned 1; 1 <= k <= 16)");
  EXPECT_EQ(plugin_error([&] {
              v.jvp(x.data(), u.data(), 0, dx.data(), du.data(), xdot.data(), dxdot.data());
            }).find("jvp with k = 0"),
            std::string("vehicle 'blimp': ").size());
  // Within range the same call succeeds.
  EXPECT_EQ(plugin_error([&] {
              v.jvp(x.data(), u.data(), k - 1, dx.data(), du.data(), xdot.data(), dxdot.data());
            }),
            "");
}

TEST_F(CallChecks, AVehicleWithoutWindSupportSaysSo) {
  const auto& blimp = vehicle_plugin("blimp");
  // A copy of the blimp's table without f_ext, as from a plugin that provides none.
  nrtrack_vehicle_vtable no_wind = *blimp.vehicle_vt;
  no_wind.f_ext = nullptr;
  std::vector<nrtrack_param_value> values;
  for (int i = 0; i < blimp.desc->param_count; ++i)
    values.push_back({blimp.desc->params[i].defaults, blimp.desc->params[i].default_count});
  const Vehicle owner(blimp, values.data());
  const nrtrack::sdk::Vehicle v({owner.model().info, &no_wind, owner.model().self}, "blimp");
  EXPECT_FALSE(v.has_f_ext());
  EXPECT_TRUE(owner.has_f_ext());
  std::vector<double> x(12, 0.0), u(4, 0.0), xdot(12);
  const double fw[3] = {0, 0, 0};
  EXPECT_EQ(plugin_error([&] { v.f_ext(x.data(), u.data(), fw, xdot.data()); }),
            "vehicle 'blimp' does not support wind forces: its plugin provides no f_ext");
}

enum Throw { kNothing, kPeriod, kControllerLimits, kCounters };  // the controller double's

TEST_F(CallChecks, ControllerFunctionsWithoutAnErrorSlotStillReportThrows) {
  const Vehicle v = failing(kNone);
  const Controller fine = throwing(kNothing, v);
  EXPECT_EQ(fine.period(), 0.1);
  ASSERT_EQ(fine.counters().size(), 1u);
  EXPECT_STREQ(fine.counters()[0].name, "ticks");

  EXPECT_EQ(plugin_error([&] { throwing(kPeriod, v).period(); }),
            "controller 'throwing_controller': period gave nan s");
  double lo[4], hi[4];
  EXPECT_EQ(plugin_error([&] { throwing(kControllerLimits, v).input_limits(lo, hi); }),
            "controller 'throwing_controller': input_limits failed (returned 1)");
  EXPECT_EQ(plugin_error([&] { throwing(kCounters, v).counters(); }),
            "controller 'throwing_controller': counters failed (returned -1)");
}

TEST_F(CallChecks, AVehicleMovedFromNoLongerOwnsItsInstance) {
  Vehicle a = failing(kNone);
  Vehicle b = std::move(a);
  b.f(x_, u_, xdot_);
  EXPECT_EQ(xdot_[1], 0.2);
  EXPECT_EQ(b.name(), "failing_vehicle");
  Vehicle c = failing(kF);
  c = std::move(b);  // destroys c's own instance, takes b's
  c.f(x_, u_, xdot_);
  EXPECT_EQ(xdot_[3], 0.4);
}

}  // namespace
