// nrtrack/codegen/code_names.hpp — how the generated files spell their names and scalar type.
#pragma once

#include <nrtrack/sdk/codegen_c_text.hpp>

#include <string>

namespace nrtrack::codegen {

// Everything generated for one prefix shares these, so the model and the controller link.
struct CodeNames {
  std::string prefix;  // "blimp_": blimp_f(), blimp_nr_step(), blimp_model.h
  std::string macro;   // "BLIMP_": BLIMP_NX, BLIMP_NR_PERIOD_S
  std::string real;    // "blimp_real": the scalar typedef of <prefix>model.h
  CPrecision precision;

  // Throws CodegenError when `prefix` cannot start a C identifier.
  static CodeNames make(const std::string& prefix, bool single_precision);
};

}  // namespace nrtrack::codegen
