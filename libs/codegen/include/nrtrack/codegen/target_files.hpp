// SPDX-License-Identifier: BSD-3-Clause
// nrtrack/codegen/target_files.hpp — the files that make a generated folder build, run and
// measure itself on one target: the step counter, the bare-metal start-up and memory map of the
// Cortex-M4 board, and the stack-depth report of `make size`.
#pragma once

#include <nrtrack/codegen/code_names.hpp>
#include <nrtrack/codegen/generated_file.hpp>
#include <nrtrack/codegen/target.hpp>

namespace nrtrack::codegen {

// <prefix>counter.h: <prefix>count_init/now/unit. Hosted targets count nanoseconds
// (CLOCK_MONOTONIC). The Cortex-M4 counts core cycles with the DWT where it exists and, where
// it reads zero (QEMU does not model it), instructions from the SysTick under QEMU -icount.
GeneratedFile counter_header(Target target, const CodeNames& names);

// startup.c (vector table, reset handler: .data/.bss, the FPU, semihosting, main) and
// mps2_an386.ld (QEMU's mps2-an386: 4 MB code at 0, 4 MB data at 0x20000000).
GeneratedFiles bare_metal_files(const CodeNames& names);

// stack_usage.awk: the deepest stack below each entry point, from gcc -fcallgraph-info=su.
GeneratedFile stack_usage_script();

}  // namespace nrtrack::codegen
