// SPDX-License-Identifier: BSD-3-Clause
// nrtrack/plugin_loader/isa.hpp — instruction-set levels: which build of a plugin this CPU runs.
//
// Beside its baseline file <dir>/libnrtrack_<name>.so a plugin may ship builds for higher levels
// of its architecture, <dir>/<level>/libnrtrack_<name>.so (NRTRACK_ISA_LEVELS in
// cmake/NrtrackPlugin.cmake; docs/plugins.md, "Instruction-set levels"). The loader takes the
// best one this CPU supports; $NRTRACK_ISA names a level to stop at instead, as if the CPU went
// no further ("baseline": the portable files only).
#pragma once

#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace nrtrack::plugins::isa {

inline constexpr const char* kBaseline = "baseline";

// This architecture's name ("x86-64", "aarch64", or "other").
const char* architecture();
// This architecture's levels above baseline, lowest first; each level includes those before it
// (x86-64: x86-64-v2, x86-64-v3, x86-64-v4; aarch64: cortex-a72; elsewhere none).
const std::vector<std::string>& levels();
// Whether this CPU, and the OS for the vector registers' state, can run code built for `level`
// (one of levels(), or baseline).
bool cpu_supports(const std::string& level);

// $NRTRACK_ISA is no level of this architecture, or one this CPU lacks. `value` is the
// variable's text as given (may hold anything: print it escaped); what() says what is wrong.
struct IsaError : std::runtime_error {
  IsaError(std::string given, const std::string& problem) : std::runtime_error(problem), value(std::move(given)) {}
  std::string value;
};

using Supports = std::function<bool(const std::string& level)>;

// The levels to try for each plugin, best first, ending with baseline: those `supports` accepts,
// up to `forced` when it is not empty. Throws IsaError when `forced` is not baseline or one of
// levels(), or when `supports` refuses it.
std::vector<std::string> preference(const std::string& forced, const Supports& supports);
// preference() for this CPU and $NRTRACK_ISA (unset or empty: no level forced).
std::vector<std::string> preference_from_environment();

}  // namespace nrtrack::plugins::isa
