// fbl_schema.hpp — the fbl controller's parameter schema (what `nrtrack plugins --params fbl`
// prints and what configs/controllers/fbl-*.yaml may set).
//
// Defaults are the paper's CtrlCBF values (docs/original-code.md#blimp-fbl) except `feedforward`, which
// is on by default because it is the textbook law (and the one the paper's equation states);
// plugins/blimp/controllers/fbl.yaml turns it off to match the code the paper ran.
#pragma once

#include <nrtrack/abi.h>

#include <cmath>

namespace nrtrack::fbl {

inline constexpr double kDefaultRate[] = {40.0};
inline constexpr double kDefaultK1[] = {0.32, 0.32, 5.0, 0.3};
inline constexpr double kDefaultK2[] = {0.32, 0.32, 5.0, 0.3};
inline constexpr double kOn[] = {1.0};
inline constexpr double kOff[] = {0.0};
inline constexpr double kDefaultAngleLimit[] = {0.174533};  // 10 deg
inline constexpr double kDefaultGamma[] = {10.0};
// The NMPC's actuator bounds (docs/original-code.md#blimp-actuator-limits): used only when input_box is on.
inline constexpr double kDefaultInputLower[] = {-0.035, -0.035, -0.2, -0.001};
inline constexpr double kDefaultInputUpper[] = {0.035, 0.035, 0.2, 0.001};
inline constexpr double kDefaultSlackWeight[] = {1e6};

inline constexpr nrtrack_param_spec kFblParams[] = {
    {"rate_hz", NRTRACK_PARAM_REAL, 1, kDefaultRate, 1, 0.1, 1e5, nullptr, "Hz",
     "control rate (the paper's hardware runs: 40 Hz)"},
    {"k1", NRTRACK_PARAM_REAL, 4, kDefaultK1, 4, 0.0, 1e6, nullptr, "1/s^2",
     "position gains of q = -k1 e - k2 edot (+ rddot), per output [x y z psi]"},
    {"k2", NRTRACK_PARAM_REAL, 4, kDefaultK2, 4, 0.0, 1e6, nullptr, "1/s",
     "rate gains of q = -k1 e - k2 edot (+ rddot), per output [x y z psi]"},
    {"feedforward", NRTRACK_PARAM_BOOL, 1, kOn, 1, 0.0, 1.0, nullptr, "",
     "add the reference acceleration rddot to q (the paper's code leaves it out)"},
    {"cbf", NRTRACK_PARAM_BOOL, 1, kOn, 1, 0.0, 1.0, nullptr, "",
     "filter the FBL input through the roll/pitch high-order CBF QP"},
    {"roll_limit_rad", NRTRACK_PARAM_REAL, 1, kDefaultAngleLimit, 1, 1e-6, 1.5, nullptr, "rad",
     "|phi| limit of the roll barrier (paper: 10 deg)"},
    {"pitch_limit_rad", NRTRACK_PARAM_REAL, 1, kDefaultAngleLimit, 1, 1e-6, 1.5, nullptr, "rad",
     "|theta| limit of the pitch barrier (paper: 10 deg)"},
    {"cbf_gamma", NRTRACK_PARAM_REAL, 1, kDefaultGamma, 1, 1e-6, 1e6, nullptr, "1/s",
     "linear class-K gain of both HOCBF orders, psi1 = hdot + g h, psi1dot + g psi1 >= 0"},
    {"input_box", NRTRACK_PARAM_BOOL, 1, kOff, 1, 0.0, 1.0, nullptr, "",
     "add input_lower <= u <= input_upper as hard QP rows (the paper has none)"},
    {"input_lower", NRTRACK_PARAM_REAL, 4, kDefaultInputLower, 4, -1e9, 1e9, nullptr,
     "vehicle input units", "lower input bound per input, used when input_box is on"},
    {"input_upper", NRTRACK_PARAM_REAL, 4, kDefaultInputUpper, 4, -1e9, 1e9, nullptr,
     "vehicle input units", "upper input bound per input, used when input_box is on"},
    {"slack_weight", NRTRACK_PARAM_REAL, 1, kDefaultSlackWeight, 1, 1e-6, 1e12, nullptr, "",
     "weight rho of rho |s|^2 on barrier-row slack, used only when the exact QP is infeasible"},
    {"paper_roll_cbf", NRTRACK_PARAM_BOOL, 1, kOff, 1, 0.0, 1.0, nullptr, "",
     "reproduce the original's wrong roll term L_f psi1 := psi1 (docs/original-code.md#fbl-roll-term); "
     "for comparisons only"},
};
inline constexpr int kFblParamCount = static_cast<int>(sizeof(kFblParams) / sizeof(kFblParams[0]));

}  // namespace nrtrack::fbl
