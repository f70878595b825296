// SPDX-License-Identifier: BSD-3-Clause
// target.cpp — see target.hpp.
#include <nrtrack/codegen/generated_file.hpp>
#include <nrtrack/codegen/target.hpp>

namespace nrtrack::codegen {

Target parse_target(const std::string& name) {
  if (name == "host") return Target::kHost;
  if (name == "cortex-m4") return Target::kCortexM4;
  if (name == "aarch64") return Target::kAarch64;
  throw CodegenError("--target " + name + ": unknown target (host, cortex-m4 or aarch64)");
}

const char* target_name(Target target) {
  switch (target) {
    case Target::kCortexM4: return "cortex-m4";
    case Target::kAarch64: return "aarch64";
    case Target::kHost: break;
  }
  return "host";
}

Toolchain toolchain(Target target) {
  Toolchain t;
  switch (target) {
    case Target::kCortexM4:
      t.compiler = "arm-none-eabi-gcc";
      t.size_tool = "arm-none-eabi-size";
      // The Cortex-M4F's single-precision FPU; doubles are emulated in software there.
      t.arch_flags = "-mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16";
      // newlib's semihosting library (rdimon) for printf and exit; our own startup code, so
      // -nostartfiles, and the board's memory map.
      t.link_flags = "--specs=rdimon.specs -nostartfiles -T mps2_an386.ld";
      // -icount shift=0: one instruction per nanosecond of virtual time, so the board's timer
      // counts instructions (see the counter header).
      // Semihosting console on QEMU's stdio (-nographic), so a program's stdin and stdout are
      // QEMU's: how `make test` prints and `make run-pil` talks to nrtrack.
      t.run = "qemu-system-arm -M mps2-an386 -nographic -monitor none -serial none "
              "-semihosting-config enable=on,target=native -icount shift=0 -kernel";
      t.executable_suffix = ".elf";
      t.packages = "gcc-arm-none-eabi, libnewlib-arm-none-eabi, qemu-system-arm";
      break;
    case Target::kAarch64:
      t.compiler = "aarch64-linux-gnu-gcc";
      t.size_tool = "aarch64-linux-gnu-size";
      t.link_flags = "-static";  // qemu-aarch64 then needs no Arm sysroot
      t.run = "qemu-aarch64";
      t.packages = "gcc-aarch64-linux-gnu, qemu-user";
      break;
    case Target::kHost:
      t.compiler = "cc";
      t.size_tool = "size";
      t.packages = "gcc";
      break;
  }
  return t;
}

}  // namespace nrtrack::codegen
