// SPDX-License-Identifier: BSD-3-Clause
// `nrtrack codegen` as a user meets it: help, clear refusals, the model-only output, and the
// generated folder building and running with its own Makefile and CMakeLists.txt.
#include "c_toolchain.hpp"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <filesystem>

namespace {

using namespace codegen_test;
namespace fs = std::filesystem;

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// Builds a generated folder with its own Makefile, warnings as errors, and runs its example.
// code != 0 means the build or the run failed; text says which and why.
CommandOutput make_and_run_example(const std::string& dir) {
  const auto built = run("make -s -C " + dir + " CC=" + c_compiler() +
                         " CFLAGS='-std=c99 -O2 -Wall -Wextra -Werror'");
  if (built.code != 0) return {built.code, "make failed:\n" + built.text};
  return run(dir + "/example");
}

const char* const kBlimpConfig = R"(plugin: nr
rate_hz: 30
lookahead_s: 1.2
predictor: rk4
predictor_step_s: 0.01
alpha: [30, 30, 30, 20]
rate_term: true
jacobian_regularization: 1.0e-4
cbf: true
cbf_lower: [-0.035, -0.035, -0.4, -0.001]
cbf_upper: [0.035, 0.035, 0.4, 0.001]
cbf_gamma: 1.0
cbf_switch: 0
)";

TEST(CodegenCli, HelpNamesOptionsUnitsAndDefaults) {
  const auto r = nrtrack("codegen --help");
  ASSERT_EQ(r.code, 0) << r.text;
  for (const char* part : {"--vehicle", "--controller", "--config", "--float", "--double",
                           "--prefix", "--out", "default", "units", "docs/codegen.md"})
    EXPECT_TRUE(contains(r.text, part)) << part << "\n" << r.text;
}

TEST(CodegenCli, UnknownVehicleListsTheAvailableOnes) {
  const auto r = nrtrack("codegen --vehicle zeppelin --out " + fresh_folder("cli_unknown"));
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(contains(r.text, "unknown vehicle 'zeppelin'")) << r.text;
  EXPECT_TRUE(contains(r.text, "blimp")) << r.text;
}

TEST(CodegenCli, VehicleWithoutEmitCIsRefused) {
  const std::string out = fresh_folder("cli_no_emit");
  const auto r = nrtrack(std::string("--plugin-dir ") + NRTRACK_CODEGEN_TEST_PLUGIN_DIR +
                         " codegen --vehicle no_emit_vehicle --out " + out);
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(contains(r.text, "vehicle 'no_emit_vehicle' cannot generate code")) << r.text;
  EXPECT_TRUE(contains(r.text, "no emit_c")) << r.text;
  EXPECT_TRUE(fs::is_empty(out));
}

TEST(CodegenCli, OutOfTreeVehicleGeneratesCodeWithoutCodeOfItsOwn) {
  const std::string dir = fresh_folder("cli_point_mass");
  const auto r = nrtrack(std::string("--plugin-dir ") + NRTRACK_CODEGEN_TEST_PLUGIN_DIR +
                         " codegen --vehicle point_mass --vehicle-set drag=0.25 --out " + dir);
  ASSERT_EQ(r.code, 0) << r.text;
  ASSERT_EQ(compile_objects(dir, {"point_mass_model.c"}, false), "");
  // xdot[4] = u[0] - drag x[4], with the overridden drag baked in.
  EXPECT_TRUE(contains(read_text(dir + "/point_mass_model.c"), "0.25")) << read_text(dir + "/point_mass_model.c");
  const auto ran = make_and_run_example(dir);
  ASSERT_EQ(ran.code, 0) << ran.text;
  EXPECT_TRUE(contains(ran.text, "non-zeros: A 6 of 49, B 4 of 28")) << ran.text;
}

TEST(CodegenCli, OnlyTheNrControllerIsGenerated) {
  const auto r = nrtrack("codegen --vehicle blimp --controller nmpc --out " + fresh_folder("cli_nmpc"));
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(contains(r.text, "nr controller only")) << r.text;
}

TEST(CodegenCli, PrefixMustStartACIdentifier) {
  const auto r = nrtrack("codegen --vehicle blimp --prefix 9lives --out " + fresh_folder("cli_prefix"));
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(contains(r.text, "not the start of a C identifier")) << r.text;
}

TEST(CodegenCli, FloatAndDoubleExcludeEachOther) {
  const auto r = nrtrack("codegen --vehicle blimp --float --double --out " + fresh_folder("cli_both"));
  EXPECT_NE(r.code, 0);
  EXPECT_TRUE(contains(r.text, "excludes")) << r.text;
}

TEST(CodegenCli, BadControllerValueNamesFileAndLine) {
  const std::string dir = fresh_folder("cli_bad_config");
  write_text(dir + "/nr.yaml", std::string(kBlimpConfig) + "cbf_gamma: [1, 2]\n");
  const auto r = nrtrack("codegen --vehicle blimp --config " + dir + "/nr.yaml --out " + dir + "/out");
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(contains(r.text, "nr.yaml")) << r.text;
  EXPECT_TRUE(contains(r.text, "cbf_gamma")) << r.text;
}

TEST(CodegenCli, ModelOnlyBuildsWithTheGeneratedCMakeLists) {
  const std::string dir = fresh_folder("cli_model_only");
  const auto r = nrtrack("codegen --vehicle quadrotor --float --prefix q_ --out " + dir);
  ASSERT_EQ(r.code, 0) << r.text;
  EXPECT_TRUE(contains(r.text, "q_model.c")) << r.text;
  for (const char* f : {"q_model.h", "q_model.c", "main.c", "CMakeLists.txt", "Makefile"})
    EXPECT_TRUE(fs::exists(dir + "/" + f)) << f;
  EXPECT_FALSE(fs::exists(dir + "/q_nr.c"));
  EXPECT_TRUE(contains(read_text(dir + "/q_model.h"), "typedef float q_real;"));
  EXPECT_TRUE(contains(read_text(dir + "/q_model.c"), "nrtrack_sincosf("));  // float, both at once
  EXPECT_TRUE(fs::exists(dir + "/nrtrack_sincos.h"));

  const auto built = run("cmake -S " + dir + " -B " + dir + "/build -DCMAKE_C_FLAGS='-Wall -Wextra -Werror' >/dev/null && cmake --build " + dir + "/build");
  ASSERT_EQ(built.code, 0) << built.text;
  const auto ran = run(dir + "/build/q_example");
  ASSERT_EQ(ran.code, 0) << ran.text;
  EXPECT_TRUE(contains(ran.text, "non-zeros: A 16 of 81, B 10 of 36")) << ran.text;
}

TEST(CodegenCli, ClosedLoopExampleBuildsWithTheMakefileAndRuns) {
  const std::string dir = fresh_folder("cli_example");
  write_text(dir + "/nr.yaml", kBlimpConfig);
  const std::string out = dir + "/out";
  // Twice into the same folder: files are replaced, and no temporary file is left behind.
  for (int i = 0; i < 2; ++i) {
    const auto r = nrtrack("codegen --vehicle blimp --config " + dir + "/nr.yaml --out " + out);
    ASSERT_EQ(r.code, 0) << r.text;
  }
  for (const auto& entry : fs::directory_iterator(out))
    EXPECT_FALSE(contains(entry.path().filename().string(), ".tmp-")) << entry.path();
  const auto ran = make_and_run_example(out);
  ASSERT_EQ(ran.code, 0) << ran.text;
  EXPECT_TRUE(contains(ran.text, "nr step:")) << ran.text;
}

// #21.9: one codegen at a time writes into a folder. While another holds the folder's lock, a
// run waits (2 s), then refuses with exit 3 naming the folder and writes nothing; two runs
// started together both succeed, one after the other, and leave one run's files, not a mix.
TEST(CodegenCli, OneCodegenAtATimeWritesIntoAFolder) {
  const std::string dir = fresh_folder("cli_lock");
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX), 0);  // as a codegen writing there holds it
  const auto held = nrtrack("codegen --vehicle quadrotor --out " + dir);
  ::close(fd);
  EXPECT_EQ(held.code, 3) << held.text;
  EXPECT_TRUE(contains(held.text, "--out " + dir + ": another nrtrack codegen is writing into this folder; "
                                  "nothing was written")) << held.text;
  EXPECT_TRUE(fs::is_empty(dir));

  for (int round = 0; round < 3; ++round) {
    const std::string bin = std::string(NRTRACK_BINARY_DIR) + "/bin/nrtrack codegen ";
    const std::string both = bin + "--vehicle quadrotor --controller nr --prefix a_ --out " + dir +
                             " > /dev/null & " + bin + "--vehicle blimp --prefix b_ --out " + dir +
                             " > /dev/null; first=$?; wait $!; echo \"codes $first $?\"";
    const auto r = run(both);
    EXPECT_TRUE(contains(r.text, "codes 0 0")) << r.text;
    // Whichever came last, its main.c and its Makefile: both name the same prefix.
    const std::string makefile = read_text(dir + "/Makefile"), main_c = read_text(dir + "/main.c");
    const std::string prefix = contains(makefile, "LIBRARY = a_model.c a_nr.c") ? "a_" : "b_";
    EXPECT_TRUE(contains(makefile, "LIBRARY = " + prefix + "model.c")) << makefile;
    EXPECT_TRUE(contains(main_c, "#include \"" + prefix)) << main_c;
    EXPECT_FALSE(contains(main_c, "#include \"" + std::string(prefix == "a_" ? "b_" : "a_"))) << main_c;
  }
}

}  // namespace
