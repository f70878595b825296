// SPDX-License-Identifier: BSD-3-Clause
// Parameters: schema defaults, the two paper config files, and create() failing with the key.
#include "in_process_vehicle.hpp"
#include "nr_controller.hpp"
#include "nr_schema.hpp"
#include "paper_configs.hpp"
#include "schema_values.hpp"
#include "test_reference.hpp"

#include <nrtrack/config/param_set.hpp>

#include <gtest/gtest.h>

#include <cstring>
#include <stdexcept>

namespace nrtrack::nr {
namespace {

using testing::Blimp;
using testing::Quadrotor;
using testing::SchemaValues;
using Adapter = sdk::ControllerAdapter<NrController>;

const nrtrack_plugin& plugin_descriptor() {
  Adapter::specs() = schema::kParams;
  Adapter::spec_count() = schema::kParamCount;
  static const nrtrack_plugin p{NRTRACK_ABI_VERSION,
                                static_cast<uint32_t>(sizeof(nrtrack_plugin)),
                                NRTRACK_KIND_CONTROLLER,
                                "nr",
                                "test",
                                "",
                                schema::kParams,
                                schema::kParamCount,
                                nullptr,
                                nullptr,
                                "*",
                                Adapter::vtable(),
                                nullptr,
                                0};
  return p;
}

NrConfig from_values(SchemaValues& v) {
  return config_from_params(sdk::Params(schema::kParams, schema::kParamCount, v.values()));
}

// Key by key through the parameter table, so a new key is compared without being listed here.
void expect_same(const NrConfig& a, const NrConfig& b) {
  for (int i = 0; i < schema::kParamCount; ++i)
    EXPECT_EQ(schema::kTable.values(i, a), schema::kTable.values(i, b)) << schema::kParams[i].key;
}

// The values a host would hand create() for `c`, as the table writes them.
SchemaValues values_of(const NrConfig& c) {
  SchemaValues v;
  for (int i = 0; i < schema::kParamCount; ++i)
    v.set(schema::kParams[i].key, schema::kTable.values(i, c));
  return v;
}

TEST(NrConfig, SchemaDefaultsReadBackAsTheStructDefaults) {
  SchemaValues v;
  expect_same(from_values(v), NrConfig{});
}

// Every key written and read back with values that differ from the defaults, choices by name.
TEST(NrConfig, EveryKeyReadsBackItsMember) {
  NrConfig c = testing::blimp_original_simulator_config();
  c.predictor = Integrator::kEuler;
  c.alpha_matrix = {1, 2, 3, 4};
  c.alpha_on = AlphaOn::kInputs;
  c.jacobian = JacobianMethod::kFiniteDifference;
  c.fd_step = 2e-5;
  c.singular_threshold = 3e-6;
  c.pinv_damping = 4e-6;
  c.cbf = false;
  c.cbf_switch = {0.1, 0.2, 0.3, 0.4};
  c.cbf_both_bounds = true;
  SchemaValues v = values_of(c);
  const NrConfig read = from_values(v);
  expect_same(read, c);
  EXPECT_EQ(read.predictor, Integrator::kEuler);
  EXPECT_EQ(read.rate_term_method, RateTermMethod::kSensitivity);
  EXPECT_EQ(read.jacobian, JacobianMethod::kFiniteDifference);
  EXPECT_EQ(read.alpha_on, AlphaOn::kInputs);
  EXPECT_EQ(read.initial_input, c.initial_input);
}

const nrtrack_param_spec& spec(const char* key) {
  for (const auto& s : schema::kParams)
    if (std::strcmp(s.key, key) == 0) return s;
  throw std::invalid_argument(key);
}

// What the table publishes for each kind of member: choices from the names with the default's
// index, flags 0..1, any-length vectors with their default values.
TEST(NrConfig, SchemaEntriesFollowTheMembers) {
  const nrtrack_param_spec& predictor = spec("predictor");
  EXPECT_EQ(predictor.type, NRTRACK_PARAM_CHOICE);
  EXPECT_STREQ(predictor.choices, "euler|rk4");
  EXPECT_EQ(predictor.max, 1.0);
  ASSERT_EQ(predictor.default_count, 1);
  EXPECT_EQ(predictor.defaults[0], 1.0);  // rk4
  EXPECT_STREQ(spec("rate_term_method").choices, "auto|end_state|sensitivity");
  EXPECT_EQ(spec("rate_term_method").max, 2.0);
  EXPECT_EQ(spec("cbf").type, NRTRACK_PARAM_BOOL);
  EXPECT_EQ(spec("cbf").defaults[0], 1.0);
  EXPECT_EQ(spec("cbf_gamma").count, 0);
  ASSERT_EQ(spec("cbf_gamma").default_count, 1);
  EXPECT_EQ(spec("cbf_gamma").defaults[0], 1.0);
  EXPECT_EQ(spec("alpha").default_count, 0);
  EXPECT_NE(spec("alpha").defaults, nullptr);
  EXPECT_STREQ(spec("rate_hz").unit, "Hz");
  EXPECT_EQ(spec("rate_hz").min, 1e-3);
  EXPECT_EQ(spec("rate_hz").defaults[0], 100.0);
}

TEST(NrConfig, SchemaKeysHaveUnitsAndHelp) {
  for (int i = 0; i < schema::kParamCount; ++i) {
    ASSERT_NE(schema::kParams[i].unit, nullptr) << schema::kParams[i].key;
    ASSERT_NE(schema::kParams[i].help, nullptr) << schema::kParams[i].key;
    EXPECT_GT(std::strlen(schema::kParams[i].help), 10u) << schema::kParams[i].key;
  }
}

NrConfig load_config_file(const std::string& name) {
  config::ParamSet set(plugin_descriptor());
  const auto file = config::ConfigFile::load(std::string(NRTRACK_CONFIG_DIR) +
                                             "/controllers/" + name);
  EXPECT_EQ(file.plugin(), "nr");
  set.apply(file);
  return config_from_params(
      sdk::Params(schema::kParams, schema::kParamCount, set.values()));
}

TEST(NrConfig, BlimpConfigFileIsThePaperConfig) {
  const NrConfig c = load_config_file("nr-blimp.yaml");
  expect_same(c, testing::blimp_paper_config());
  Blimp blimp;
  NrController controller(c, blimp.vehicle());
  EXPECT_EQ(controller.setup().horizon.steps, 120);
  EXPECT_DOUBLE_EQ(controller.period(), 0.025);
}

TEST(NrConfig, QuadrotorConfigFileIsThePaperConfig) {
  const NrConfig c = load_config_file("nr-quadrotor.yaml");
  expect_same(c, testing::quadrotor_paper_config());
  Quadrotor quad;
  NrController controller(c, quad.vehicle());
  EXPECT_EQ(controller.setup().horizon.steps, 8);
  EXPECT_NEAR(controller.setup().flow.cbf->switch_value(0), 13.75, 1e-12);
  EXPECT_EQ(controller.setup().flow.cbf->switch_value(1), 0.0);
}

TEST(NrConfig, BlimpOriginalConfigReproducesTheOriginalFirstTick) {
  NrConfig c = load_config_file("nr-blimp-original.yaml");
  EXPECT_TRUE(c.paper_lookahead_truncation);
  EXPECT_EQ(c.jacobian_regularization, 1e-4);
  EXPECT_EQ(c.initial_input, (std::vector<double>{0, 0, -1.4709, 0}));
  c.rate_hz = 1.0 / 0.033;  // the original simulator's dT
  Blimp blimp;
  NrController controller(c, blimp.vehicle());
  double x[12] = {};
  x[6] = 0.8;
  x[8] = -1.3;
  double u[4];
  testing::TestReference ref(4, testing::circle_horz(0.8, 0.0));
  controller.reset(0.0, x, nullptr);
  controller.step(0.0, x, sdk::Reference(ref.c()), u);
  const double u1[4] = {0.001155, -0.0388732, 0.0620456, 0.0};  // docs/original-code.md#first-blimp-tick
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(u[i], u1[i], 1e-7) << i;
}

TEST(NrConfig, QuadrotorOriginalConfigHasTheDeadThrustFloor) {
  const NrConfig c = load_config_file("nr-quadrotor-original.yaml");
  Quadrotor quad;
  NrController controller(c, quad.vehicle());
  EXPECT_EQ(controller.setup().flow.cbf->switch_value(0), 0.0);
  EXPECT_EQ(controller.setup().flow.inverse.singular_threshold, 0.0);
  EXPECT_EQ(controller.setup().horizon.steps, 8);
}

// create() through the C vtable, as the host calls it; returns the error (key empty = success).
nrtrack_error create_with(SchemaValues& v, const nrtrack_vehicle_model& model) {
  const nrtrack_controller_vtable* vt = plugin_descriptor().controller_vt;
  nrtrack_error err{};
  void* c = vt->create(v.values(), &model, &err);
  if (c) vt->destroy(c);
  else EXPECT_NE(err.message[0], '\0');
  return err;
}

SchemaValues valid_blimp_values() {
  SchemaValues v;
  v.set("alpha", {30, 30, 30, 20})
      .set("cbf_lower", {-0.035, -0.035, -0.4, -0.001})
      .set("cbf_upper", {0.035, 0.035, 0.4, 0.001});
  return v;
}

TEST(NrCreate, SucceedsWithValidValues) {
  Blimp blimp;
  SchemaValues v = valid_blimp_values();
  const nrtrack_error err = create_with(v, blimp.handle());
  EXPECT_STREQ(err.key, "");
  EXPECT_STREQ(err.message, "");
}

TEST(NrCreate, BadValuesNameTheKey) {
  Blimp blimp;
  struct Bad {
    const char* key;
    std::vector<double> value;
    const char* expected_key;
  };
  const Bad cases[] = {
      {"alpha", {30, 30, 30}, "alpha"},
      {"alpha", {}, "alpha"},
      {"cbf_lower", {-0.035, -0.035, 0.5, -0.001}, "cbf_lower"},  // lower > upper
      {"cbf_upper", {0.035, 0.035, 0.4}, "cbf_upper"},
      {"cbf_gamma", {1, 1}, "cbf_gamma"},
      {"cbf_switch", {0, 0, 0}, "cbf_switch"},
      {"initial_input", {0, 0}, "initial_input"},
      {"predictor_step_s", {2.0}, "predictor_step_s"},  // longer than the 0.8 s lookahead
  };
  for (const Bad& bad : cases) {
    SchemaValues v = valid_blimp_values();
    v.set(bad.key, bad.value);
    const nrtrack_error err = create_with(v, blimp.handle());
    EXPECT_STREQ(err.key, bad.expected_key) << bad.key << ": " << err.message;
  }
  SchemaValues no_bounds;
  no_bounds.set("alpha", {1.0});  // cbf is on by default and needs bounds
  EXPECT_STREQ(create_with(no_bounds, blimp.handle()).key, "cbf_lower");
}

TEST(NrCreate, SingleValuesApplyToEveryChannel) {
  Quadrotor quad;
  NrConfig c = testing::quadrotor_paper_config();
  c.alpha = {25.0};
  c.cbf_gamma = {2.0};
  NrController controller(c, quad.vehicle());
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(controller.setup().flow.alpha(i), 25.0);
    EXPECT_EQ(controller.setup().flow.cbf->gamma(i), 2.0);
  }
}

TEST(NrSetup, StepCountIsRoundedNotTruncated) {
  Quadrotor quad;
  NrConfig c = testing::quadrotor_paper_config();
  c.lookahead_s = 1.2;
  c.predictor_step_s = 0.05;  // 1.2 / 0.05 = 23.999999999999996
  EXPECT_EQ(NrController(c, quad.vehicle()).setup().horizon.steps, 24);
}

TEST(NrSetup, ReferenceIsSampledAtTheLookaheadOrTheTruncatedIndex) {
  Blimp blimp;
  NrConfig c = testing::blimp_paper_config();
  testing::TestReference ref(4, testing::circle_horz(0.8, 0.0));
  double x[12] = {}, u[4];
  x[6] = 0.8;
  x[8] = -1.3;
  {
    NrController controller(c, blimp.vehicle());
    controller.reset(2.0, x, nullptr);
    controller.step(2.0, x, sdk::Reference(ref.c()), u);
    EXPECT_NEAR(ref.last_time(), 3.2, 1e-12);
  }
  c.paper_lookahead_truncation = true;  // 40 Hz: int(1.2 / 0.025) = 47 ticks = 1.175 s
  NrController controller(c, blimp.vehicle());
  controller.reset(2.0, x, nullptr);
  controller.step(2.0, x, sdk::Reference(ref.c()), u);
  EXPECT_NEAR(ref.last_time(), 3.175, 1e-12);
}

TEST(NrReset, InitialInputThenHostInputThenEquilibrium) {
  Quadrotor quad;
  const double x[9] = {0.1, 0.2, -0.6, 0, 0, 0, 0, 0, 0.3};
  const double host_u0[4] = {15.0, 0.1, 0.0, 0.0};
  NrConfig c = testing::quadrotor_paper_config();
  {
    NrController controller(c, quad.vehicle());
    controller.reset(0.0, x, nullptr);
    EXPECT_NEAR(controller.held_input()(0), 1.5 * 9.806, 1e-12);  // hover thrust
    controller.reset(0.0, x, host_u0);
    EXPECT_EQ(controller.held_input()(0), 15.0);
    EXPECT_EQ(controller.held_input()(1), 0.1);
  }
  c.initial_input = {14.0, 0.0, 0.0, 0.0};
  NrController controller(c, quad.vehicle());
  controller.reset(0.0, x, host_u0);
  EXPECT_EQ(controller.held_input()(0), 14.0);
}

TEST(NrLimits, AreTheBarrierBoundsOrInfinite) {
  Quadrotor quad;
  NrConfig c = testing::quadrotor_paper_config();
  double lo[4], hi[4];
  NrController(c, quad.vehicle()).input_limits(lo, hi);
  EXPECT_EQ(lo[0], 0.5);
  EXPECT_EQ(hi[0], 27.0);
  EXPECT_EQ(hi[3], 0.8);
  c.cbf = false;
  NrController(c, quad.vehicle()).input_limits(lo, hi);
  EXPECT_TRUE(std::isinf(lo[0]) && lo[0] < 0);
  EXPECT_TRUE(std::isinf(hi[2]) && hi[2] > 0);
}

}  // namespace
}  // namespace nrtrack::nr
