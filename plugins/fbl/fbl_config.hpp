// SPDX-License-Identifier: BSD-3-Clause
// fbl_config.hpp — the fbl controller's settings as typed values, read once from the validated
// parameters (fbl_schema.hpp) so step() never looks anything up by name.
#pragma once

#include <nrtrack/sdk/params.hpp>

#include <array>

namespace nrtrack::fbl {

inline constexpr int kOutputs = 4;  // sigma = [x, y, z, psi]; also the input count (B is square)

// The member initializers are the parameters' only defaults (the schema, fbl_schema.hpp, takes
// them from FblConfig{}): the paper's CtrlCBF values except `feedforward`.
struct FblConfig {
  double rate_hz = 40.0;
  std::array<double, kOutputs> k1{0.32, 0.32, 5.0, 0.3};
  std::array<double, kOutputs> k2{0.32, 0.32, 5.0, 0.3};
  bool feedforward = true;
  bool cbf = true;
  double roll_limit = 0.174533;   // rad
  double pitch_limit = 0.174533;  // rad
  double cbf_gamma = 10.0;        // 1/s, both orders
  bool input_box = false;
  std::array<double, kOutputs> input_lower{-0.035, -0.035, -0.2, -0.001};
  std::array<double, kOutputs> input_upper{0.035, 0.035, 0.2, 0.001};
  double slack_weight = 1e6;
  bool paper_roll_cbf = false;
};

// Reads every key of kFblParams (through the table); throws sdk::ParamError naming the key when a combination is
// invalid (an empty input box).
FblConfig read_config(const sdk::Params& params);

// The same checks for a config built in code (tests, benchmarks).
void check_config(const FblConfig& config);

}  // namespace nrtrack::fbl
