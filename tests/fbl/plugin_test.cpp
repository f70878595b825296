// SPDX-License-Identifier: BSD-3-Clause
// plugin_test.cpp — the built libnrtrack_fbl.so through the C ABI only: its descriptor, its
// schema against plugins/blimp/controllers/fbl.yaml (the paper's values), and one controller
// created from that file on the blimp, stepped, and destroyed.
#include "abi_param_values.hpp"
#include "in_process_vehicles.hpp"
#include "paper_trajectories.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <dlfcn.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

namespace nrtrack::fbl {
namespace {

const nrtrack_plugin* load_plugin() {
  static void* handle = dlopen(NRTRACK_FBL_PLUGIN, RTLD_NOW | RTLD_LOCAL);
  if (!handle) return nullptr;
  auto entry = reinterpret_cast<nrtrack_plugin_entry_fn>(dlsym(handle, NRTRACK_ENTRY_SYMBOL));
  return entry ? entry() : nullptr;
}

const nrtrack_param_spec* find_spec(const nrtrack_plugin& p, const std::string& key) {
  for (int i = 0; i < p.param_count; ++i)
    if (key == p.params[i].key) return &p.params[i];
  return nullptr;
}

TEST(FblPlugin, DescriptorNamesFblForTheBlimp) {
  const nrtrack_plugin* p = load_plugin();
  ASSERT_NE(p, nullptr) << dlerror();
  EXPECT_EQ(p->abi_version, NRTRACK_ABI_VERSION);
  EXPECT_EQ(p->kind, NRTRACK_KIND_CONTROLLER);
  EXPECT_STREQ(p->name, "fbl");
  EXPECT_STREQ(p->supported_vehicles, "blimp");
  EXPECT_NE(p->controller_vt, nullptr);
  for (int i = 0; i < p->param_count; ++i) {
    const auto& s = p->params[i];
    EXPECT_TRUE(s.count == 0 || s.default_count == s.count) << s.key;
    for (int k = 0; k < s.default_count; ++k) {
      EXPECT_GE(s.defaults[k], s.min) << s.key;
      EXPECT_LE(s.defaults[k], s.max) << s.key;
    }
  }
}

TEST(FblPlugin, PaperConfigFitsTheSchemaAndHasThePaperValues) {
  const nrtrack_plugin* p = load_plugin();
  ASSERT_NE(p, nullptr);
  std::ifstream in(NRTRACK_FBL_CONFIG);
  std::string first;
  std::getline(in, first);
  EXPECT_EQ(first, "plugin: fbl");
  const YAML::Node file = YAML::LoadFile(NRTRACK_FBL_CONFIG);
  for (const auto& kv : file) {
    const std::string key = kv.first.as<std::string>();
    if (key == "plugin") continue;
    const nrtrack_param_spec* s = find_spec(*p, key);
    ASSERT_NE(s, nullptr) << "unknown key " << key;
    const auto v = testing::yaml_param(kv.second, *s);
    if (s->count > 0) {
      EXPECT_EQ(static_cast<int>(v.size()), s->count) << key;
    }
    for (double x : v) {
      EXPECT_GE(x, s->min) << key;
      EXPECT_LE(x, s->max) << key;
    }
  }
  EXPECT_EQ(file.size(), static_cast<size_t>(p->param_count) + 1);  // every key written out
  EXPECT_EQ(file["rate_hz"].as<double>(), 40.0);
  EXPECT_EQ(file["k1"].as<std::vector<double>>(), (std::vector<double>{0.32, 0.32, 5.0, 0.3}));
  EXPECT_EQ(file["k2"].as<std::vector<double>>(), (std::vector<double>{0.32, 0.32, 5.0, 0.3}));
  EXPECT_FALSE(file["feedforward"].as<bool>());
  EXPECT_TRUE(file["cbf"].as<bool>());
  EXPECT_NEAR(file["roll_limit_rad"].as<double>(), 10.0 * M_PI / 180.0, 1e-6);
  EXPECT_NEAR(file["pitch_limit_rad"].as<double>(), 10.0 * M_PI / 180.0, 1e-6);
  EXPECT_EQ(file["cbf_gamma"].as<double>(), 10.0);
  EXPECT_FALSE(file["input_box"].as<bool>());
  EXPECT_FALSE(file["paper_roll_cbf"].as<bool>());
}

TEST(FblPlugin, RunsThroughTheCAbi) {
  const nrtrack_plugin* p = load_plugin();
  ASSERT_NE(p, nullptr);
  const testing::AbiParamValues params(*p, YAML::LoadFile(NRTRACK_FBL_CONFIG));
  testing::BlimpVehicle blimp;
  const nrtrack_vehicle_model model = blimp.handle();
  const nrtrack_controller_vtable& vt = *p->controller_vt;
  nrtrack_error err{};
  void* ctrl = vt.create(params.values.data(), &model, &err);
  ASSERT_NE(ctrl, nullptr) << err.message;
  EXPECT_DOUBLE_EQ(vt.period(ctrl), 0.025);

  testing::PaperTrajectory traj("circle_horz", {0.8, 0.0, -1.3});
  const nrtrack_reference ref = traj.as_reference();
  double x[12] = {}, u[4] = {};
  x[6] = 0.8;
  x[8] = -1.3;
  ASSERT_EQ(vt.reset(ctrl, 0.0, x, u, &err), 0) << err.message;
  ASSERT_EQ(vt.step(ctrl, 0.0, x, &ref, u, &err), 0) << err.message;
  for (double v : u) EXPECT_TRUE(std::isfinite(v));
  EXPECT_NE(u[1], 0.0);  // the circle starts moving in +y

  double lo[4], hi[4];
  vt.input_limits(ctrl, lo, hi);
  EXPECT_TRUE(std::isinf(lo[0]) && std::isinf(hi[3]));  // no box in the paper config
  nrtrack_counter counters[8];
  const int n = vt.counters(ctrl, counters, 8);
  EXPECT_GE(n, 3);
  EXPECT_STREQ(counters[1].name, "qp_relaxed");
  vt.destroy(ctrl);
}

TEST(FblPlugin, CreateOnTheQuadrotorFailsWithAMessage) {
  const nrtrack_plugin* p = load_plugin();
  ASSERT_NE(p, nullptr);
  const testing::AbiParamValues params(*p, YAML::Node());
  testing::QuadrotorVehicle quad;
  const nrtrack_vehicle_model model = quad.handle();
  nrtrack_error err{};
  EXPECT_EQ(p->controller_vt->create(params.values.data(), &model, &err), nullptr);
  EXPECT_NE(std::strstr(err.message, "relative degree"), nullptr) << err.message;
}

}  // namespace
}  // namespace nrtrack::fbl
