// SPDX-License-Identifier: BSD-3-Clause
// What a firmware engineer asks of the generated C before putting it on a flight controller:
// it refuses -ffast-math, refuses a non-finite state, computes float in float, keeps every
// internal name to its prefix (two controllers in one unity build), records where its numbers
// came from, is written like any other file (0666 & ~umask), is the same bytes on any machine,
// and has a measured stack.
#include "c_toolchain.hpp"

#include <gtest/gtest.h>

#include <sys/stat.h>

#include <algorithm>
#include <filesystem>

namespace {

using namespace codegen_test;
namespace fs = std::filesystem;

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// `nrtrack codegen ARGS --out DIR` in a fresh folder; returns DIR.
std::string generate(const std::string& name, const std::string& args) {
  const std::string dir = fresh_folder(name) + "/gen";
  const auto r = nrtrack("codegen " + args + " --out " + dir);
  EXPECT_EQ(r.code, 0) << r.text;
  return dir;
}

TEST(CodegenFirmware, FastMathIsRefusedAtCompileTime) {
  const std::string dir = generate("fw_fast_math", "--vehicle quadrotor --controller nr --float");
  for (const char* flag : {"-ffast-math", "-ffinite-math-only"}) {
    const auto r = run(c_compiler() + " -std=c99 -O2 " + flag + " -c " + dir +
                       "/quadrotor_nr.c -o " + dir + "/fast.o");
    EXPECT_NE(r.code, 0) << flag;
    EXPECT_TRUE(contains(r.text, "must not be compiled with -ffast-math")) << flag << "\n" << r.text;
  }
  // Without the flag it compiles (the guard is not always on).
  EXPECT_EQ(compile_objects(dir, {"quadrotor_nr.c"}, true), "");
}

TEST(CodegenFirmware, NonFiniteStateIsRefusedWithAStatusAndNothingChanges) {
  const std::string dir = generate("fw_bad_state", "--vehicle quadrotor --controller nr");
  write_text(dir + "/check.c", R"(#include "quadrotor_nr.h"
#include <math.h>
#include <stdio.h>
#include <string.h>
int main(void) {
  quadrotor_real x[QUADROTOR_NX] = {0, 0, -1, 0, 0, 0, 0, 0, 0}, r[4] = {0.5, 0, -1, 0}, u[4];
  quadrotor_nr_state s, before;
  int i, rc_nan, rc_inf, rc_ok;
  quadrotor_nr_reset(&s, NULL);
  quadrotor_nr_step(&s, x, r, NULL, u);
  before = s;
  x[3] = NAN;
  rc_nan = quadrotor_nr_step(&s, x, r, NULL, u);
  x[3] = -INFINITY;
  rc_inf = quadrotor_nr_step(&s, x, r, NULL, u);
  printf("rc %d %d\nunchanged %d\n", rc_nan, rc_inf, memcmp(&s, &before, sizeof s) == 0);
  x[3] = 0;
  rc_ok = quadrotor_nr_step(&s, x, r, NULL, u);
  printf("ok %d\nticks %lu\n", rc_ok, s.ticks);
  for (i = 0; i < 4; ++i) if (!isfinite(u[i])) return 1;
  return 0;
}
)");
  const auto ran = build_and_run(dir, "check.c", {"quadrotor_model.c", "quadrotor_nr.c"}, dir);
  ASSERT_EQ(ran.code, 0) << ran.text;
  const auto out = parse_named_numbers(ran.text);
  // QUADROTOR_NR_BAD_STATE is 2 (quadrotor_nr.h).
  EXPECT_EQ(out.at("rc"), (std::vector<double>{2, 2}));
  EXPECT_EQ(out.at("unchanged"), std::vector<double>{1});
  EXPECT_EQ(out.at("ok"), std::vector<double>{0});
  EXPECT_EQ(out.at("ticks"), std::vector<double>{2});  // the refused steps did not count
  EXPECT_TRUE(contains(read_text(dir + "/quadrotor_nr.h"), "#define QUADROTOR_NR_BAD_STATE 2"));
}

// One copy of the algorithm: the generated controller's nr_core.h/.c are the files the nr plugin
// is compiled from, byte for byte, and <prefix>nr.c only instantiates them.
TEST(CodegenFirmware, TheAlgorithmIsThePluginsOwnCore) {
  const std::string dir = generate("fw_core", "--vehicle blimp --controller nr --float");
  for (const char* name : {"nr_core.h", "nr_core.c"}) {
    // After the stamp's comment lines (licence, generator), the plugin's file byte for byte.
    const std::string copy = read_text(dir + "/" + name);
    const std::string source = read_text(std::string(NRTRACK_SOURCE_DIR) + "/plugins/nr/core/" + name);
    ASSERT_GE(copy.size(), source.size()) << name;
    const std::string stamp = copy.substr(0, copy.size() - source.size());
    EXPECT_EQ(copy.substr(stamp.size()), source) << name;
    EXPECT_TRUE(stamp.starts_with("/* ") && stamp.ends_with(" */\n") &&
                std::count(stamp.begin(), stamp.end(), '\n') <= 2)
        << name << ": " << stamp;
  }
  const std::string nr = read_text(dir + "/blimp_nr.c");
  EXPECT_TRUE(contains(nr, "#include \"nr_core.c\""));
  for (const char* algorithm : {"lu_inverse", "damped_least_squares", "stage[", "remainder"})
    EXPECT_FALSE(contains(nr, algorithm)) << algorithm << " is the core's, not blimp_nr.c's";
}

TEST(CodegenFirmware, FloatModeHasNoDoubleConstants) {
  const std::string dir = generate("fw_float", "--vehicle blimp --controller nr --float");
  const std::string h = read_text(dir + "/blimp_nr.h");
  EXPECT_TRUE(contains(h, "#define BLIMP_NR_PERIOD_S 0.025f")) << h;
  EXPECT_TRUE(contains(h, "#define BLIMP_NR_REFERENCE_LEAD_S 1.2f")) << h;
  // A firmware's own float arithmetic with the macros, and every generated program: nothing is
  // promoted to double behind the programmer's back.
  write_text(dir + "/use.c", "#include \"blimp_nr.h\"\nfloat next_tick(float t) { return t + "
                             "BLIMP_NR_PERIOD_S + BLIMP_NR_REFERENCE_LEAD_S; }\n");
  EXPECT_EQ(compile_objects(dir, {"use.c", "blimp_model.c", "blimp_nr.c", "main.c", "pil.c"}, true), "");
}

TEST(CodegenFirmware, TwoControllersShareOneUnityBuild) {
  const std::string blimp = generate("fw_unity_blimp", "--vehicle blimp --controller nr --float");
  const std::string quad = generate("fw_unity_quad", "--vehicle quadrotor --controller nr --float");
  const std::string left = generate("fw_unity_left", "--vehicle quadrotor --controller nr --prefix left_");
  const std::string dir = fresh_folder("fw_unity");
  std::string unity;
  for (const auto& [folder, p] : {std::pair{blimp, "blimp_"}, {quad, "quadrotor_"}, {left, "left_"}})
    unity += "#include \"" + folder + "/" + p + "model.c\"\n#include \"" + folder + "/" + p + "nr.c\"\n";
  write_text(dir + "/unity.c", unity);
  EXPECT_EQ(compile_objects(dir, {"unity.c"}, true), "");
  EXPECT_EQ(writable_data(dir + "/unity.c.o"), std::vector<std::string>{});
}

TEST(CodegenFirmware, HeadersRecordTheParametersUsed) {
  const std::string dir =
      generate("fw_params", "--vehicle quadrotor --vehicle-set mass=1.6 --controller nr --set alpha=10");
  const std::string model = read_text(dir + "/quadrotor_model.h"), nr = read_text(dir + "/quadrotor_nr.h");
  for (const auto* text : {&model, &nr}) {
    EXPECT_TRUE(contains(*text, " *   mass = 1.6 kg\n")) << *text;
    EXPECT_TRUE(contains(*text, " *   g = 9.806 m/s^2\n")) << *text;
  }
  EXPECT_TRUE(contains(model, "quadrotor.yaml with --vehicle-set mass=1.6")) << model;
  EXPECT_TRUE(contains(nr, "from nr-quadrotor.yaml with --set alpha=10")) << nr;
  EXPECT_TRUE(contains(nr, " *   alpha = 10.0 1/s\n")) << nr;
  EXPECT_TRUE(contains(nr, " *   predictor = euler\n")) << nr;
  // Per-input constants say their units.
  EXPECT_TRUE(contains(read_text(dir + "/quadrotor_nr.c"), "bounds per input, N, rad/s, rad/s, rad/s"));
}

TEST(CodegenFirmware, FilesFollowTheUmask) {
  for (const auto& [mask, mode] : {std::pair{"022", 0644}, {"027", 0640}}) {
    const std::string dir = fresh_folder(std::string("fw_umask_") + mask) + "/gen";
    const auto r = run(std::string("umask ") + mask + " && " + NRTRACK_BINARY_DIR +
                       "/bin/nrtrack codegen --vehicle quadrotor --controller nr --out " + dir);
    ASSERT_EQ(r.code, 0) << r.text;
    for (const auto& entry : fs::recursive_directory_iterator(dir)) {
      if (!entry.is_regular_file()) continue;
      struct stat st {};
      ASSERT_EQ(stat(entry.path().c_str(), &st), 0);
      EXPECT_EQ(st.st_mode & 0777, static_cast<unsigned>(mode)) << entry.path() << " umask " << mask;
    }
  }
}

TEST(CodegenFirmware, SameInputGivesTheSameBytesWherever) {
  const std::string a = fresh_folder("fw_bytes_a"), b = fresh_folder("fw_bytes_b") + "/deeper/still";
  fs::create_directories(b);
  const std::string config = read_text(std::string(NRTRACK_SOURCE_DIR) + "/plugins/blimp/controllers/nr.yaml");
  write_text(a + "/mine.yaml", config);
  write_text(b + "/mine.yaml", config);
  for (const auto& d : {a, b}) {
    const auto r = nrtrack("codegen --vehicle blimp --config " + d + "/mine.yaml --out " + d + "/gen");
    ASSERT_EQ(r.code, 0) << r.text;
  }
  int files = 0;
  for (const auto& entry : fs::recursive_directory_iterator(a + "/gen")) {
    if (!entry.is_regular_file()) continue;
    const auto relative = fs::relative(entry.path(), a + "/gen");
    const std::string text = read_text(entry.path().string());
    EXPECT_EQ(text, read_text((fs::path(b) / "gen" / relative).string())) << relative;
    EXPECT_FALSE(contains(text, NRTRACK_BINARY_DIR)) << relative << " names a machine path";
    EXPECT_FALSE(contains(text, NRTRACK_SOURCE_DIR)) << relative << " names a machine path";
    ++files;
  }
  EXPECT_GE(files, 10);
  EXPECT_TRUE(contains(read_text(a + "/gen/blimp_nr.h"), "from mine.yaml."));
}

// The stack a step needs, as gcc reports it (-fstack-usage along the deepest call path), not an
// estimate: at least the prediction's work arrays, and for these vehicles under 4 KB in float.
// The host double build allows 8 KB: there jvp's four-directions-at-a-time block (for the
// vector unit) keeps the Jacobian's entries live across two loops, and they spill (5.7 KB
// measured for the blimp).
TEST(CodegenFirmware, StackIsMeasuredByMakeSize) {
  struct Case { const char* vehicle; const char* precision; double arrays; };
  // Euler: z and k, NX x (1 + NU) reals each; RK4 with the end-state rate term: z, k, stage,
  // sum and the end state's f.
  for (const Case c : {Case{"quadrotor", "--double", 2 * 9 * 5 * 8.0}, Case{"quadrotor", "--float", 2 * 9 * 5 * 4.0},
                       Case{"blimp", "--double", (4 * 5 + 1) * 12 * 8.0}, Case{"blimp", "--float", (4 * 5 + 1) * 12 * 4.0}}) {
    const std::string dir = generate(std::string("fw_stack_") + c.vehicle + c.precision,
                                     std::string("--vehicle ") + c.vehicle + " --controller nr " + c.precision);
    const auto r = run("make -s -C " + dir + " size CC=" + c_compiler());
    ASSERT_EQ(r.code, 0) << r.text;
    const double stack = number_after(r.text, std::string("stack ") + c.vehicle + "_nr_step ");
    EXPECT_GE(stack, c.arrays) << r.text;
    EXPECT_LE(stack, std::string(c.precision) == "--float" ? 4096 : 8192) << r.text;
    EXPECT_TRUE(contains(r.text, c.vehicle + std::string("_nr_step > ") + c.vehicle + "_jvp")) << r.text;
    EXPECT_TRUE(contains(r.text, "size/" + std::string(c.vehicle) + "_nr.o")) << r.text;
    if (std::getenv("NRTRACK_CODEGEN_REPORT"))
      std::printf("stack %s %s: %g bytes\n", c.vehicle, c.precision, stack);
  }
}

// #21.10: the counters wrap (SysTick 24 bits, DWT 32), and a cost is their difference modulo
// the width: a reading pair across the wrap gives the small true count, not 2^64 - something.
TEST(CodegenFirmware, CountDifferencesWrapAtTheCounterWidth) {
  const std::string dir =
      generate("fw_wrap", "--vehicle quadrotor --controller nr --float --target cortex-m4");
  // The Cortex-M4 header's arithmetic on the host: its registers are only named, never read.
  write_text(dir + "/wrap.c", R"(#include "quadrotor_counter.h"
#include <stdio.h>
int main(void) {
  quadrotor_count_by_dwt = 1;
  printf("dwt %llu %llu\n", quadrotor_count_elapsed(0xFFFFFFF0u, 0x10u), quadrotor_count_elapsed(5, 12));
  quadrotor_count_by_dwt = 0;
  printf("systick %llu\n", quadrotor_count_elapsed(0xFFFFF0u, 0x10u));
  (void)quadrotor_count_init;
  (void)quadrotor_count_now;
  (void)quadrotor_count_unit;
  return 0;
}
)");
  const auto ran = build_and_run(dir, "wrap.c", {}, dir);
  ASSERT_EQ(ran.code, 0) << ran.text;
  const auto out = parse_named_numbers(ran.text);
  EXPECT_EQ(out.at("dwt"), (std::vector<double>{32, 7}));
  EXPECT_EQ(out.at("systick"), std::vector<double>{32 * 40});  // 32 ticks of 40 instructions
  // Every difference the programs take goes through it.
  for (const char* program : {"main.c", "pil.c"}) {
    const std::string text = read_text(dir + "/" + program);
    EXPECT_TRUE(contains(text, "quadrotor_count_elapsed(")) << program;
    EXPECT_FALSE(contains(text, "count_now() - ")) << program;
  }
}

// #21.10: `make test` fails on an absurd count (the wrapped 18446744073039393456 of issue #21)
// instead of printing it "at most" and passing. (A step slower than its period gets a WARNING:
// CodegenTargets.CortexM4SelfTestRunsUnderQemuAndReportsSizes, where counts are exact.)
TEST(CodegenFirmware, MakeTestFailsOnAnAbsurdCount) {
  const std::string dir = generate("fw_absurd", "--vehicle quadrotor --controller nr");
  const auto fine = run("make -s -C " + dir + " test CC=" + c_compiler());
  ASSERT_EQ(fine.code, 0) << fine.text;
  EXPECT_TRUE(contains(fine.text, "% of the 0.01 s period at 1e+09 ns per second")) << fine.text;
  EXPECT_FALSE(contains(fine.text, "WARNING")) << fine.text;
  // A counter that wraps in 64 bits, as the old difference did.
  std::string counter = read_text(dir + "/quadrotor_counter.h");
  const std::string honest = "return end - begin; }";
  ASSERT_TRUE(contains(counter, honest)) << counter;
  counter.replace(counter.find(honest), honest.size(),
                  "(void)end; (void)begin; return 18446744073039393456ull; }");
  write_text(dir + "/quadrotor_counter.h", counter);
  const auto wrapped = run("make -s -B -C " + dir + " test CC=" + c_compiler());
  EXPECT_NE(wrapped.code, 0) << wrapped.text;
  EXPECT_TRUE(contains(wrapped.text, "FAILED: a step counted 18446744073039393456 ns, over 1000 periods"))
      << wrapped.text;
}

// #21.11: the generated step clamps into the limits (QUADROTOR_NR_CLAMPED, a success), refuses a
// non-finite reference (QUADROTOR_NR_BAD_REFERENCE) and a non-finite u0 at reset
// (QUADROTOR_NR_BAD_INPUT, the equilibrium input taken instead); input_clamp=false flies the
// paper's unclamped flow.
TEST(CodegenFirmware, CommandsStayWithinTheirLimits) {
  const char* const program = R"(#include "quadrotor_nr.h"
#include <math.h>
#include <stdio.h>
#include <string.h>
static void show(const char* name, int rc, const quadrotor_real* u) {
  printf("%s %d %.9g %.9g %.9g %.9g\n", name, rc, (double)u[0], (double)u[1], (double)u[2], (double)u[3]);
}
int main(void) {
  quadrotor_real x[QUADROTOR_NX] = {0}, r[4] = {0, 0, 0, 0}, u[4], bad[4] = {NAN, 0, 0, 0};
  quadrotor_nr_state s, before;
  int rc;
  rc = quadrotor_nr_reset(&s, bad);
  show("reset_nan", rc, s.u);
  r[2] = 100; /* issue #21: thrust -92.4 N */
  show("far_up", quadrotor_nr_step(&s, x, r, NULL, u), u);
  quadrotor_nr_reset(&s, NULL);
  r[2] = 0;
  r[0] = 1e30; /* issue #21: q = -5.5e29 */
  show("far_x", quadrotor_nr_step(&s, x, r, NULL, u), u);
  quadrotor_nr_reset(&s, NULL);
  r[0] = 0.5;
  x[6] = 1.5707963267948966; /* phi = pi/2, issue #21: p = -1.5 rad/s */
  show("side_on", quadrotor_nr_step(&s, x, r, NULL, u), u);
  printf("clamped %lu\n", s.clamped);
  before = s;
  r[1] = NAN;
  rc = quadrotor_nr_step(&s, x, r, NULL, u);
  printf("bad_reference %d %d\n", rc, memcmp(&s, &before, sizeof s) == 0);
  return 0;
}
)";
  const std::string dir = generate("fw_limits", "--vehicle quadrotor --controller nr");
  write_text(dir + "/limits.c", program);
  const auto ran = build_and_run(dir, "limits.c", {"quadrotor_model.c", "quadrotor_nr.c"}, dir);
  ASSERT_EQ(ran.code, 0) << ran.text;
  const auto out = parse_named_numbers(ran.text);
  const std::vector<double> lower = {0.5, -0.8, -0.8, -0.8}, upper = {27, 0.8, 0.8, 0.8};  // nr.yaml's
  EXPECT_EQ(out.at("reset_nan")[0], 5) << ran.text;
  EXPECT_GT(out.at("reset_nan")[1], 10) << ran.text;  // the hover thrust instead
  for (const char* name : {"far_up", "far_x", "side_on"}) {
    const auto& v = out.at(name);
    EXPECT_EQ(v[0], 16) << name << "\n" << ran.text;  // QUADROTOR_NR_CLAMPED
    for (int j = 0; j < 4; ++j) {
      EXPECT_GE(v[1 + j], lower[j]) << name << " input " << j;
      EXPECT_LE(v[1 + j], upper[j]) << name << " input " << j;
    }
  }
  EXPECT_EQ(out.at("clamped"), std::vector<double>{1});  // counted since the last reset
  EXPECT_EQ(out.at("bad_reference"), (std::vector<double>{4, 1}));
  const std::string header = read_text(dir + "/quadrotor_nr.h");
  EXPECT_TRUE(contains(header, "#define QUADROTOR_NR_CLAMPED 16")) << header;
  EXPECT_TRUE(contains(header, "#define QUADROTOR_NR_BAD_REFERENCE 4")) << header;

  const std::string paper =
      generate("fw_limits_off", "--vehicle quadrotor --controller nr --set input_clamp=false");
  write_text(paper + "/limits.c", program);
  const auto unclamped = build_and_run(paper, "limits.c", {"quadrotor_model.c", "quadrotor_nr.c"}, paper);
  ASSERT_EQ(unclamped.code, 0) << unclamped.text;
  const auto far_up = parse_named_numbers(unclamped.text).at("far_up");
  EXPECT_EQ(far_up[0], 0) << unclamped.text;
  EXPECT_LT(far_up[1], 0.5) << unclamped.text;  // the paper's flow: a thrust below the floor
}

// #21.13: which files are the library is written down (the Makefile's LIBRARY_FILES, compiled:
// LIBRARY), nr_core.c compiled on its own says what to do instead, and the Makefile turns
// errno off for the math functions.
TEST(CodegenFirmware, TheLibraryIsNamedAndNrCoreCIsNotCompiledAlone) {
  const std::string dir =
      generate("fw_library", "--vehicle quadrotor --controller nr --float --target cortex-m4");
  const std::string makefile = read_text(dir + "/Makefile");
  EXPECT_TRUE(contains(makefile, "\nLIBRARY = quadrotor_model.c quadrotor_nr.c\n")) << makefile;
  EXPECT_TRUE(contains(makefile, "\nLIBRARY_FILES = quadrotor_model.h quadrotor_model.c nrtrack_sincos.h "
                                 "quadrotor_nr.h quadrotor_nr.c nr_core.h nr_core.c\n")) << makefile;
  EXPECT_TRUE(contains(makefile, "main.c, pil.c, startup.c are the self-test harness")) << makefile;
  EXPECT_TRUE(contains(makefile, " -fno-math-errno ")) << makefile;
  const auto alone = run(c_compiler() + " -std=c99 -c " + dir + "/nr_core.c -o " + dir + "/alone.o");
  EXPECT_NE(alone.code, 0);
  EXPECT_TRUE(contains(alone.text, "nr_core.c is not compiled on its own")) << alone.text;
  EXPECT_FALSE(contains(alone.text, "NR_CORE_API")) << alone.text;  // the old, cryptic first error
}

// #21.13: every generated file says its licence and the nrtrack that wrote it, and no date (the
// bytes stay reproducible: SameInputGivesTheSameBytesWherever).
TEST(CodegenFirmware, EveryFileCarriesTheLicenceAndTheGeneratorVersion) {
  const std::string version = nrtrack("--version").text;  // "nrtrack 0.1.0\n"
  ASSERT_TRUE(version.starts_with("nrtrack ")) << version;
  const std::string stamp = "Generated by " + version.substr(0, version.find('\n'));
  for (const char* target : {"host", "cortex-m4"}) {
    const std::string dir = generate(std::string("fw_stamp_") + target,
                                     std::string("--vehicle blimp --controller nr --target ") + target);
    int files = 0;
    for (const auto& entry : fs::recursive_directory_iterator(dir)) {
      if (!entry.is_regular_file() || entry.path().filename() == ".nrtrack-codegen") continue;
      const std::string head = read_text(entry.path().string()).substr(0, 300);
      EXPECT_TRUE(contains(head, "SPDX-License-Identifier: BSD-3-Clause")) << entry.path();
      EXPECT_TRUE(contains(head, stamp)) << entry.path() << "\n" << head;
      ++files;
    }
    EXPECT_GE(files, 10) << target;
  }
}

// #21.13: clang's static analyzer finds nothing in the generated C (it found pil.c reading
// numbers a short reset line never gave).
TEST(CodegenFirmware, ClangsAnalyzerFindsNothing) {
  if (const auto why = missing_tool({{"clang", "clang"}}); !why.empty()) GTEST_SKIP() << why;
  for (const char* precision : {"--float", "--double"}) {
    const std::string dir = generate(std::string("fw_analyze") + precision,
                                     std::string("--vehicle blimp --controller nr ") + precision);
    const auto r = run("cd " + dir + " && clang --analyze -Xclang -analyzer-output=text -std=c99 -I. "
                       "blimp_model.c blimp_nr.c main.c pil.c blimp_nr_plugin.c");
    EXPECT_EQ(r.code, 0) << r.text;
    EXPECT_FALSE(contains(r.text, "warning")) << precision << "\n" << r.text;
  }
}

}  // namespace
