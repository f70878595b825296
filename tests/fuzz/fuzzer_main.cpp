// SPDX-License-Identifier: BSD-3-Clause
// fuzzer_main.cpp — the libFuzzer entry point of one target, picked at build time by its name
// (NRTRACK_FUZZ_TARGET, one executable fuzz_<name> per target; see targets.cpp).
#include "inputs.hpp"

#include <cstdio>
#include <cstdlib>

namespace {
const nrtrack::fuzz::Target* target = nullptr;
}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  target = nrtrack::fuzz::find_target(NRTRACK_FUZZ_TARGET);
  if (!target) {
    std::fprintf(stderr, "fuzzer_main: no fuzz target named '%s' in targets.cpp\n", NRTRACK_FUZZ_TARGET);
    std::abort();
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  target->run({data, size});
  return 0;
}
