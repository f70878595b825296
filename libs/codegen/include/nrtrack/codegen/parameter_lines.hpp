// SPDX-License-Identifier: BSD-3-Clause
// nrtrack/codegen/parameter_lines.hpp — a plugin's parameter values as text for the generated
// headers, so the files say which vehicle and controller settings they were generated from.
#pragma once

#include <nrtrack/codegen/generated_file.hpp>
#include <nrtrack/config/param_set.hpp>

#include <string>
#include <vector>

namespace nrtrack::codegen {

// "mass = 1.5 kg", "alpha = [30, 30, 30, 20] 1/s", "predictor = rk4": one line per schema
// entry, in schema order, numbers spelled exactly, choices by name.
std::vector<std::string> parameter_lines(const config::ParamSet& params);

// `header` with a comment listing `lines` inserted before its include guard (or at its top):
// how the host records the vehicle parameters in the model header the plugin wrote.
GeneratedFile with_parameter_comment(GeneratedFile header, const std::string& title,
                                     const std::vector<std::string>& lines);

}  // namespace nrtrack::codegen
