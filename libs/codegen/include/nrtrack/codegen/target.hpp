// SPDX-License-Identifier: BSD-3-Clause
// nrtrack/codegen/target.hpp — the machines a generated folder builds for, and the tools each
// needs: the host (cc), a Cortex-M4F on QEMU's mps2-an386 board (bare metal, semihosting) and
// 64-bit Arm Linux (static, run by qemu-aarch64).
#pragma once

#include <string>

namespace nrtrack::codegen {

enum class Target { kHost, kCortexM4, kAarch64 };

struct Toolchain {
  std::string compiler;   // CC of the generated Makefile
  std::string size_tool;  // reports .text/.data/.bss
  std::string arch_flags; // -mcpu=... for the cross targets
  std::string link_flags; // after the objects
  std::string run;        // prefix that runs a built program (QEMU), empty on the host
  std::string executable_suffix;  // ".elf" for the bare-metal images
  std::string packages;   // the Debian packages that provide the tools, for messages
};

// "host", "cortex-m4", "aarch64"; throws CodegenError listing them otherwise.
Target parse_target(const std::string& name);
const char* target_name(Target target);
Toolchain toolchain(Target target);

}  // namespace nrtrack::codegen
