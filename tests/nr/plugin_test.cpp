// SPDX-License-Identifier: BSD-3-Clause
// The built libnrtrack_nr.so through dlopen, as the host sees it: descriptor, schema, and one
// tick on an in-process quadrotor.
#include "in_process_vehicle.hpp"
#include "schema_values.hpp"
#include "test_reference.hpp"

#include <gtest/gtest.h>

#include <dlfcn.h>

#include <cmath>
#include <cstring>

namespace nrtrack::nr {
namespace {

class NrPlugin : public ::testing::Test {
 protected:
  void SetUp() override {
    handle_ = dlopen(NRTRACK_NR_PLUGIN, RTLD_NOW | RTLD_LOCAL);
    ASSERT_NE(handle_, nullptr) << dlerror();
    auto entry = reinterpret_cast<nrtrack_plugin_entry_fn>(dlsym(handle_, NRTRACK_ENTRY_SYMBOL));
    ASSERT_NE(entry, nullptr);
    plugin_ = entry();
  }
  void TearDown() override {
    if (handle_) dlclose(handle_);
  }
  void* handle_ = nullptr;
  const nrtrack_plugin* plugin_ = nullptr;
};

TEST_F(NrPlugin, Descriptor) {
  EXPECT_EQ(plugin_->abi_version, NRTRACK_ABI_VERSION);
  EXPECT_EQ(plugin_->kind, NRTRACK_KIND_CONTROLLER);
  EXPECT_STREQ(plugin_->name, "nr");
  EXPECT_STREQ(plugin_->supported_vehicles, "*");
  ASSERT_EQ(plugin_->param_count, schema::kParamCount);
  for (int i = 0; i < plugin_->param_count; ++i)
    EXPECT_STREQ(plugin_->params[i].key, schema::kParams[i].key);
}

TEST_F(NrPlugin, CreateResetStepThroughTheVtable) {
  testing::Quadrotor quad;
  const nrtrack_vehicle_model model = quad.handle();
  testing::SchemaValues v;
  v.set("alpha", {20, 30, 30, 30})
      .set("alpha_on", {1})
      .set("predictor", {0})
      .set("predictor_step_s", {0.1})
      .set("cbf_lower", {0.5, -0.8, -0.8, -0.8})
      .set("cbf_upper", {27, 0.8, 0.8, 0.8});
  const nrtrack_controller_vtable* vt = plugin_->controller_vt;
  nrtrack_error err{};
  void* c = vt->create(v.values(), &model, &err);
  ASSERT_NE(c, nullptr) << err.key << ": " << err.message;
  EXPECT_DOUBLE_EQ(vt->period(c), 0.01);
  const double x[9] = {0, 0, -0.6, 0, 0, 0, 0, 0, 0};
  const double u0[4] = {1.5 * 9.806, 0, 0, 0};
  ASSERT_EQ(vt->reset(c, 0.0, x, u0, &err), 0);
  testing::TestReference ref(4, testing::fixed_point(0.0, 0.0, -0.7, 0.0));
  double u[4];
  ASSERT_EQ(vt->step(c, 0.0, x, &ref.c(), u, &err), 0) << err.message;
  EXPECT_GT(u[0], u0[0]);  // 0.1 m below the target: more thrust
  nrtrack_counter counters[4];
  EXPECT_EQ(vt->counters(c, counters, 4), 4);
  EXPECT_EQ(counters[0].value, 1.0);
  vt->destroy(c);

  v.set("alpha", {1, 2});
  EXPECT_EQ(vt->create(v.values(), &model, &err), nullptr);
  EXPECT_STREQ(err.key, "alpha");
}

}  // namespace
}  // namespace nrtrack::nr
