// SPDX-License-Identifier: BSD-3-Clause
// isa.cpp — this CPU's instruction-set levels (cpuid and XCR0 on x86-64, HWCAP on aarch64) and
// the order in which the loader tries a plugin's builds (nrtrack/plugin_loader/isa.hpp).
#include <nrtrack/plugin_loader/isa.hpp>

#include <algorithm>
#include <cstdint>
#include <cstdlib>

#if defined(__x86_64__)
#include <cpuid.h>
#elif defined(__aarch64__)
#include <asm/hwcap.h>
#include <sys/auxv.h>
#endif

namespace nrtrack::plugins::isa {

namespace {

#if defined(__x86_64__)
// The x86-64 psABI's levels (the features -march=x86-64-vN may use), each with the register
// state the OS must save (XCR0) for its vectors to be usable at all.
struct Cpu {
  unsigned l1_ecx = 0, l1_edx = 0, l7_ebx = 0, ext_ecx = 0;
  uint64_t xcr0 = 0;
};

Cpu read_cpu() {
  Cpu c;
  unsigned a, b, ecx, edx;
  if (__get_cpuid(1, &a, &b, &ecx, &edx)) {
    c.l1_ecx = ecx;
    c.l1_edx = edx;
  }
  if (__get_cpuid_count(7, 0, &a, &b, &ecx, &edx)) c.l7_ebx = b;
  if (__get_cpuid(0x80000001, &a, &b, &ecx, &edx)) c.ext_ecx = ecx;
  if (c.l1_ecx & (1u << 27)) {  // OSXSAVE: XGETBV may be executed
    unsigned lo, hi;
    __asm__ volatile("xgetbv" : "=a"(lo), "=d"(hi) : "c"(0));
    c.xcr0 = (uint64_t{hi} << 32) | lo;
  }
  return c;
}

bool all(unsigned word, std::initializer_list<int> bits) {
  return std::all_of(bits.begin(), bits.end(), [word](int b) { return (word >> b) & 1u; });
}

bool x86_supports(int level) {
  static const Cpu c = read_cpu();
  // v2: CMPXCHG16B, LAHF/SAHF, POPCNT, SSE3, SSE4.1, SSE4.2, SSSE3.
  const bool v2 = all(c.l1_ecx, {0, 9, 13, 19, 20, 23}) && all(c.ext_ecx, {0});
  // v3: AVX, AVX2, BMI1, BMI2, F16C, FMA, LZCNT, MOVBE, OSXSAVE, with the SSE and AVX state saved.
  const bool v3 = v2 && all(c.l1_ecx, {12, 22, 27, 28, 29}) && all(c.l7_ebx, {3, 5, 8}) &&
                  all(c.ext_ecx, {5}) && (c.xcr0 & 0x6) == 0x6;
  // v4: AVX512F, AVX512DQ, AVX512CD, AVX512BW, AVX512VL, with the opmask and ZMM state saved.
  const bool v4 = v3 && all(c.l7_ebx, {16, 17, 28, 30, 31}) && (c.xcr0 & 0xe0) == 0xe0;
  return level == 2 ? v2 : level == 3 ? v3 : level == 4 ? v4 : false;
}
#endif

std::string names_text(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

}  // namespace

const char* architecture() {
#if defined(__x86_64__)
  return "x86-64";
#elif defined(__aarch64__)
  return "aarch64";
#else
  return "other";
#endif
}

const std::vector<std::string>& levels() {
#if defined(__x86_64__)
  static const std::vector<std::string> known{"x86-64-v2", "x86-64-v3", "x86-64-v4"};
#elif defined(__aarch64__)
  static const std::vector<std::string> known{"cortex-a72"};
#else
  static const std::vector<std::string> known;
#endif
  return known;
}

bool cpu_supports(const std::string& level) {
  if (level == kBaseline) return true;
#if defined(__x86_64__)
  if (level == "x86-64-v2") return x86_supports(2);
  if (level == "x86-64-v3") return x86_supports(3);
  if (level == "x86-64-v4") return x86_supports(4);
#elif defined(__aarch64__)
  // -mcpu=cortex-a72 is armv8-a with the CRC32 instructions, tuned for the A72 (Raspberry Pi 4).
  if (level == "cortex-a72") return (getauxval(AT_HWCAP) & HWCAP_CRC32) != 0;
#endif
  return false;
}

std::vector<std::string> preference(const std::string& forced, const Supports& supports) {
  const auto& known = levels();
  auto top = known.end();
  if (!forced.empty() && forced != kBaseline) {
    top = std::find(known.begin(), known.end(), forced);
    if (top == known.end())
      throw IsaError(forced, std::string("no instruction-set level of this ") + architecture() +
                                 " build; give one of " + kBaseline + (known.empty() ? "" : ", ") +
                                 names_text(known));
    if (!supports(forced)) {
      std::vector<std::string> usable{kBaseline};
      std::copy_if(known.begin(), top, std::back_inserter(usable), supports);
      throw IsaError(forced, "this CPU lacks " + forced + "'s instructions; it runs " + names_text(usable));
    }
    ++top;
  } else if (forced == kBaseline) {
    top = known.begin();
  }
  std::vector<std::string> out;
  for (auto it = top; it != known.begin();) {
    --it;
    if (supports(*it)) out.push_back(*it);
  }
  out.push_back(kBaseline);
  return out;
}

std::vector<std::string> preference_from_environment() {
  const char* forced = std::getenv("NRTRACK_ISA");
  return preference(forced ? forced : "", cpu_supports);
}

}  // namespace nrtrack::plugins::isa
