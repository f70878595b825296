// SPDX-License-Identifier: BSD-3-Clause
// nrtrack/codegen/model_code.hpp — a vehicle's model as C files, from its plugin's emit_c.
//
// The plugin does the tracing, differentiation and printing (its model type only exists inside
// the plugin); the host only asks for the text and writes it out. A plugin built on the SDK's
// vehicle adapter returns a bundle of <prefix>model.h and <prefix>model.c (see
// nrtrack/sdk/codegen_c_model.hpp).
#pragma once

#include <nrtrack/abi.h>
#include <nrtrack/codegen/code_names.hpp>
#include <nrtrack/codegen/generated_file.hpp>

#include <string>

namespace nrtrack::codegen {

// Throws CodegenError when the plugin has no emit_c or reports a failure. `vehicle_name` is
// only used in messages.
GeneratedFiles model_code(const nrtrack_vehicle_model& vehicle, const std::string& vehicle_name,
                          const CodeNames& names);

// Splits emit_c output at `//@nrtrack-file <name>` lines. Text before the first marker (all of
// it, for a plugin that writes plain C) goes to `unnamed`.
GeneratedFiles split_bundle(const std::string& text, const std::string& unnamed);

}  // namespace nrtrack::codegen
