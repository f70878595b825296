// SPDX-License-Identifier: BSD-3-Clause
// fbl_schema.hpp — the fbl controller's parameter schema (what `nrtrack plugins --params fbl`
// prints and what configs/controllers/fbl-*.yaml may set): each key bound once to its FblConfig
// member, whose initializer (fbl_config.hpp) is the key's default.
//
// Defaults are the paper's CtrlCBF values (docs/original-code.md#blimp-fbl) except `feedforward`, which
// is on by default because it is the textbook law (and the one the paper's equation states);
// plugins/blimp/controllers/fbl.yaml turns it off to match the code the paper ran.
#pragma once

#include "fbl_config.hpp"

#include <nrtrack/sdk/param_table.hpp>

namespace nrtrack::fbl::schema {

using sdk::field;
using sdk::flag;
using C = FblConfig;

// clang-format off
inline const sdk::ParamTable kTable{{
    field(&C::rate_hz, "rate_hz", 0.1, 1e5, "Hz",
          "control rate (the paper's hardware runs: 40 Hz)"),
    field(&C::k1, "k1", 0.0, 1e6, "1/s^2",
          "position gains of q = -k1 e - k2 edot (+ rddot), per output [x y z psi]"),
    field(&C::k2, "k2", 0.0, 1e6, "1/s",
          "rate gains of q = -k1 e - k2 edot (+ rddot), per output [x y z psi]"),
    flag(&C::feedforward, "feedforward",
         "add the reference acceleration rddot to q (the paper's code leaves it out)"),
    flag(&C::cbf, "cbf", "filter the FBL input through the roll/pitch high-order CBF QP"),
    field(&C::roll_limit, "roll_limit_rad", 1e-6, 1.5, "rad",
          "|phi| limit of the roll barrier (paper: 10 deg)"),
    field(&C::pitch_limit, "pitch_limit_rad", 1e-6, 1.5, "rad",
          "|theta| limit of the pitch barrier (paper: 10 deg)"),
    field(&C::cbf_gamma, "cbf_gamma", 1e-6, 1e6, "1/s",
          "linear class-K gain of both HOCBF orders, psi1 = hdot + g h, psi1dot + g psi1 >= 0"),
    flag(&C::input_box, "input_box",
         "add input_lower <= u <= input_upper as hard QP rows (the paper has none)"),
    field(&C::input_lower, "input_lower", -1e9, 1e9, "vehicle input units",
          "lower input bound per input, used when input_box is on"),
    field(&C::input_upper, "input_upper", -1e9, 1e9, "vehicle input units",
          "upper input bound per input, used when input_box is on"),
    field(&C::slack_weight, "slack_weight", 1e-6, 1e12, "",
          "weight rho of rho |s|^2 on barrier-row slack, used only when the exact QP is "
          "infeasible"),
    flag(&C::paper_roll_cbf, "paper_roll_cbf",
         "reproduce the original's wrong roll term L_f psi1 := psi1 "
         "(docs/original-code.md#fbl-roll-term); for comparisons only"),
}};
// clang-format on

}  // namespace nrtrack::fbl::schema

namespace nrtrack::fbl {
inline const auto& kFblParams = schema::kTable.specs();
inline constexpr int kFblParamCount = decltype(schema::kTable)::size();
}  // namespace nrtrack::fbl
