// SPDX-License-Identifier: BSD-3-Clause
// nrtrack/codegen/code_names.hpp — how the generated files spell their names and scalar type.
#pragma once

#include <nrtrack/codegen/generated_file.hpp>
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

// The prefix every probe generation uses (prefix_clash): no fixed name starts with it.
inline constexpr const char* kProbePrefix = "nrtrack_probe_";

// Why `prefix` cannot name the library, or "" if it can. The rule comes from a generation of
// the same request with kProbePrefix (`probe`): a name in it that does not start with the probe
// prefix (its macro form upper-cased) is fixed, the same whatever the prefix; the others are the
// prefix's. `prefix` clashes when a fixed file name starts with it (main.c with "main", "m" or
// "ma"; pil.c with "p": the file would pass for one of the library's), when it makes a fixed
// file's name, or when it makes an identifier the C files use as a fixed one ("nrtrack_sincos"
// + "f" is the sine helper nrtrack_sincosf; "i" + "f" is the keyword if). Comments and string
// literals do not count.
std::string prefix_clash(const GeneratedFiles& probe, const std::string& prefix);

}  // namespace nrtrack::codegen
