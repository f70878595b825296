// SPDX-License-Identifier: BSD-3-Clause
// `codegen --target cortex-m4|aarch64`: the folder's own Makefile builds the self-test with the
// cross compiler and runs it under QEMU (`make test`), and `make size` reports the sections and
// the deepest stack. Each test is skipped, naming the Debian package, where a tool is missing.
#include "c_toolchain.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

namespace {

using namespace codegen_test;

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

const std::vector<std::pair<std::string, std::string>> kCortexM4Tools = {
    {"arm-none-eabi-gcc", "gcc-arm-none-eabi"},
    {"qemu-system-arm", "qemu-system-arm"}};
const std::vector<std::pair<std::string, std::string>> kAarch64Tools = {
    {"aarch64-linux-gnu-gcc", "gcc-aarch64-linux-gnu"}, {"qemu-aarch64", "qemu-user"}};

// newlib (and its semihosting library) comes in its own package, next to the compiler.
std::string missing_newlib() {
  const auto r = run("arm-none-eabi-gcc -print-file-name=librdimon.a");
  return r.text.find('/') == std::string::npos ? "needs librdimon.a (Debian package libnewlib-arm-none-eabi)" : "";
}

// The static aarch64 build links the cross C library, which is only a Recommends of the compiler.
std::string missing_aarch64_libc() {
  const auto r = run("aarch64-linux-gnu-gcc -print-file-name=libc.a");
  return r.text.find('/') == std::string::npos ? "needs libc.a for aarch64 (Debian package libc6-dev-arm64-cross)" : "";
}

std::string generate(const std::string& name, const std::string& args) {
  const std::string dir = fresh_folder(name) + "/gen";
  const auto r = nrtrack("codegen " + args + " --out " + dir);
  EXPECT_EQ(r.code, 0) << r.text;
  return dir;
}

// The response table of the self-test: the numbers of the lines that start with a time, up to
// its "nr step" summary.
std::vector<double> response(const std::string& text) {
  std::vector<double> out;
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line) && line.find("nr step") == std::string::npos) {
    std::istringstream words(line);
    double t = 0;
    if (!(words >> t)) continue;
    out.push_back(t);
    for (double v; words >> v;) out.push_back(v);
  }
  return out;
}

// The same program on the host, for the cross targets to agree with.
std::vector<double> host_response(const std::string& name, const std::string& args) {
  const std::string dir = generate(name + "_host", args);
  const auto r = run("make -s -C " + dir + " test CC=" + c_compiler());
  EXPECT_EQ(r.code, 0) << r.text;
  return response(r.text);
}

void expect_same_response(const std::vector<double>& target, const std::vector<double>& host) {
  ASSERT_EQ(target.size(), host.size());
  ASSERT_GT(target.size(), 10u);
  // Printed to 4 significant digits; the targets' libm may differ from the host's in the last
  // bit of a sinf, nothing more.
  for (size_t i = 0; i < host.size(); ++i)
    EXPECT_NEAR(target[i], host[i], 2e-3 * std::max(1.0, std::abs(host[i]))) << "entry " << i;
}

TEST(CodegenTargets, CortexM4SelfTestRunsUnderQemuAndReportsSizes) {
  if (const auto why = missing_tool(kCortexM4Tools); !why.empty()) GTEST_SKIP() << why;
  if (const auto why = missing_newlib(); !why.empty()) GTEST_SKIP() << why;
  const std::string args = "--vehicle quadrotor --controller nr --float";
  const std::string dir = generate("target_m4", args + " --target cortex-m4");
  const std::string makefile = read_text(dir + "/Makefile");
  EXPECT_TRUE(contains(makefile, "-mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16")) << makefile;
  EXPECT_TRUE(contains(makefile, "qemu-system-arm -M mps2-an386")) << makefile;

  const auto r = run("make -s -C " + dir + " test size WARNINGS='" + strict_warnings(true) + "'");
  ASSERT_EQ(r.code, 0) << r.text;
  EXPECT_TRUE(contains(r.text, "self-test passed")) << r.text;
  // The step's share of the period at the stated clock (168 MHz), and no warning at this cost.
  EXPECT_TRUE(contains(r.text, "% of the 0.01 s period at 1.68e+08 instructions per second")) << r.text;
  EXPECT_FALSE(contains(r.text, "WARNING")) << r.text;
  // QEMU has no DWT: the count is instructions (SysTick under -icount), and a step is thousands.
  const double per_step = number_after(r.text, "nr step: ");
  EXPECT_TRUE(contains(r.text, " instructions on average")) << r.text;
  EXPECT_GT(per_step, 2000) << r.text;
  EXPECT_LT(per_step, 50000) << r.text;
  const double stack = number_after(r.text, "stack quadrotor_nr_step ");
  EXPECT_GE(stack, 2 * 9 * 5 * 4.0) << r.text;  // z and k of the Euler prediction, in float
  EXPECT_TRUE(contains(r.text, "size/quadrotor_nr.o")) << r.text;
  if (std::getenv("NRTRACK_CODEGEN_REPORT"))
    std::printf("cortex-m4 quadrotor float: %g instructions per step, stack %g bytes\n", per_step, stack);

  // Float really float: the objects call none of the soft-float double routines.
  const auto symbols = run("arm-none-eabi-nm " + dir + "/size/quadrotor_nr.o " + dir + "/size/quadrotor_model.o");
  EXPECT_FALSE(contains(symbols.text, "__aeabi_d")) << symbols.text;

  expect_same_response(response(r.text), host_response("target_m4", args));

  // #21.12: at a clock where the step (about 7,700 instructions) outlasts the 10 ms period, a
  // WARNING says so; the counts under -icount are exact, so this is no timing.
  const auto slow = run("make -s -B -C " + dir + " test OPT='-O2 -DQUADROTOR_COUNT_HZ=5e5'");
  EXPECT_EQ(slow.code, 0) << slow.text;
  EXPECT_TRUE(contains(slow.text, "WARNING: the step takes ")) << slow.text;
  EXPECT_TRUE(contains(slow.text, "times its period")) << slow.text;
}

// #21.12: the step's worst case, driven by the self-test's extreme states (values up to 1e6,
// angles up to 1e30 rad, NaN and infinite inputs) under QEMU's exact counts, stays near its
// in-flight cost: the blimp's was 6 times it (660,920 against 94,800 instructions: newlib's
// sinf past 8192 rad), the quadrotor's 21 times (166,120 against 7,720: the SVD's every sweep
// for a NaN J).
TEST(CodegenTargets, CortexM4WorstCaseStaysNearTheFlightCost) {
  if (const auto why = missing_tool(kCortexM4Tools); !why.empty()) GTEST_SKIP() << why;
  if (const auto why = missing_newlib(); !why.empty()) GTEST_SKIP() << why;
  struct Case { const char* args; double factor; };
  for (const Case c : {Case{"--vehicle blimp --set predictor_step_s=0.1", 1.3},
                       Case{"--vehicle quadrotor", 1.6}}) {
    const std::string name = std::string("target_m4_worst_") + (contains(c.args, "blimp") ? "blimp" : "quad");
    const std::string dir = generate(name, std::string(c.args) + " --controller nr --float --target cortex-m4");
    const auto r = run("make -s -C " + dir + " test");
    ASSERT_EQ(r.code, 0) << r.text;
    const double flight = number_after(r.text, "instructions on average, ");  // the "at most" figure
    const double worst = number_after(r.text, "nr step: worst case ");
    ASSERT_GT(flight, 1000) << r.text;
    EXPECT_LE(worst, c.factor * flight) << c.args << "\n" << r.text;
    EXPECT_TRUE(contains(r.text, "over 34 extreme states")) << r.text;
    if (std::getenv("NRTRACK_CODEGEN_REPORT"))
      std::printf("cortex-m4 %s: %g instructions at most in flight, %g worst case\n", c.args, flight, worst);
  }
}

// #21.13: the library, the self-test and pil.c build for the Cortex-M4 without one warning
// under the strict set as errors, at -O2 and -O3, for both vehicles in float and the blimp in
// double too (the blimp's nr.c gave four -Waggressive-loop-optimizations).
TEST(CodegenTargets, CortexM4BuildsWithoutAWarning) {
  if (const auto why = missing_tool(kCortexM4Tools); !why.empty()) GTEST_SKIP() << why;
  if (const auto why = missing_newlib(); !why.empty()) GTEST_SKIP() << why;
  for (const char* args :
       {"--vehicle blimp --float", "--vehicle quadrotor --float", "--vehicle blimp --double"}) {
    const bool single = contains(args, "--float");
    const std::string dir = generate(std::string("target_m4_strict") + (single ? "_f" : "_d") + args[10],
                                     std::string(args) + " --controller nr --target cortex-m4");
    for (const char* opt : {"-O2", "-O3"}) {
      const auto r = run("make -s -B -C " + dir + " example.elf pil.elf OPT=" + opt + " WARNINGS='" +
                         strict_warnings(single) + "'");
      EXPECT_EQ(r.code, 0) << args << " " << opt << "\n" << r.text;
      EXPECT_FALSE(contains(r.text, "warning")) << args << " " << opt << "\n" << r.text;
    }
  }
}

TEST(CodegenTargets, Aarch64SelfTestRunsUnderQemuUser) {
  if (const auto why = missing_tool(kAarch64Tools); !why.empty()) GTEST_SKIP() << why;
  if (const auto why = missing_aarch64_libc(); !why.empty()) GTEST_SKIP() << why;
  const std::string args = "--vehicle blimp --controller nr --set predictor_step_s=0.1";
  const std::string dir = generate("target_aarch64", args + " --target aarch64");
  const auto r = run("make -s -C " + dir + " test size WARNINGS='" + strict_warnings(false) + "'");
  ASSERT_EQ(r.code, 0) << r.text;
  EXPECT_TRUE(contains(r.text, "self-test passed")) << r.text;
  // Static: no program interpreter, so qemu-aarch64 needs no Arm sysroot.
  EXPECT_FALSE(contains(run("aarch64-linux-gnu-readelf -l " + dir + "/example").text, "INTERP"));
  EXPECT_GT(number_after(r.text, "stack blimp_nr_step "), 0) << r.text;
  expect_same_response(response(r.text), host_response("target_aarch64", args));
}

TEST(CodegenTargets, UnknownTargetIsRefused) {
  const auto r = nrtrack("codegen --vehicle blimp --target avr --out " + fresh_folder("target_bad"));
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(contains(r.text, "unknown target (host, cortex-m4 or aarch64)")) << r.text;
}

}  // namespace
