// SPDX-License-Identifier: BSD-3-Clause
// nrtrack/codegen/nr_code.hpp — the fixed-size NR controller in C: <prefix>nr.h and <prefix>nr.c.
//
// The algorithm is the nr plugin's (docs/nr.md): predict the outputs over the lookahead with the
// held input (Euler or RK4, a fixed number of steps), propagate their exact sensitivities
// S <- S + h (A S + B) stage by stage through the same integrator with the generated
// <prefix>jvp, add the optional rate term, solve for the Newton-Raphson direction (LU with
// partial pivoting; damped least squares through a one-sided Jacobi SVD when J is
// near-singular), wrap angle errors, filter with the integral CBF and update the held input.
// Every parameter is compiled in as static const data; the caller owns the only state.
#pragma once

#include <nrtrack/codegen/code_names.hpp>
#include <nrtrack/codegen/generated_file.hpp>
#include <nrtrack/codegen/nr_settings.hpp>

namespace nrtrack::codegen {

GeneratedFile nr_header(const NrSettings& settings, const CodeNames& names);
GeneratedFile nr_source(const NrSettings& settings, const CodeNames& names);

}  // namespace nrtrack::codegen
