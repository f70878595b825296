// SPDX-License-Identifier: BSD-3-Clause
// isa_test.cpp — the loader runs each plugin at the best instruction-set level the CPU supports,
// NRTRACK_ISA's level caps that choice, and a level the CPU lacks is refused, never executed.
#include <nrtrack/plugin_loader/isa.hpp>
#include <nrtrack/plugin_loader/registry.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace {

namespace fs = std::filesystem;
namespace isa = nrtrack::plugins::isa;
using nrtrack::plugins::Registry;
using Levels = std::vector<std::string>;

// A CPU that runs the levels up to `top` (levels() order) and nothing above.
isa::Supports cpu_up_to(const std::string& top) {
  return [top](const std::string& level) {
    const auto& known = isa::levels();
    const auto l = std::find(known.begin(), known.end(), level), t = std::find(known.begin(), known.end(), top);
    return level == isa::kBaseline || (l != known.end() && t != known.end() && l <= t);
  };
}

std::string error_of(const std::string& forced, const isa::Supports& cpu) {
  try {
    isa::preference(forced, cpu);
  } catch (const isa::IsaError& e) {
    EXPECT_EQ(e.value, forced);
    return e.what();
  }
  return "no error";
}

TEST(Isa, BaselineAloneWhenForcedOrWhenTheCpuHasNoLevel) {
  EXPECT_EQ(isa::preference("baseline", isa::cpu_supports), Levels{"baseline"});
  EXPECT_EQ(isa::preference("", [](const std::string& l) { return l == isa::kBaseline; }), Levels{"baseline"});
  EXPECT_TRUE(isa::cpu_supports("baseline"));
}

TEST(Isa, LevelsAreNestedOnThisCpu) {
  // Each level includes those before it, so the CPU's supported levels are a prefix.
  bool below = true;
  for (const auto& level : isa::levels()) {
    if (!below) {
      EXPECT_FALSE(isa::cpu_supports(level)) << level << " without the level below it";
    }
    below = below && isa::cpu_supports(level);
  }
  EXPECT_FALSE(isa::cpu_supports("x86-64-v9"));
}

#if defined(__x86_64__)
TEST(Isa, TheBestSupportedLevelComesFirstAndAForcedOneCapsTheChoice) {
  EXPECT_EQ(isa::preference("", cpu_up_to("x86-64-v3")), (Levels{"x86-64-v3", "x86-64-v2", "baseline"}));
  EXPECT_EQ(isa::preference("", cpu_up_to("x86-64-v4")),
            (Levels{"x86-64-v4", "x86-64-v3", "x86-64-v2", "baseline"}));
  EXPECT_EQ(isa::preference("x86-64-v3", cpu_up_to("x86-64-v4")), (Levels{"x86-64-v3", "x86-64-v2", "baseline"}));
  EXPECT_EQ(isa::preference("x86-64-v2", cpu_up_to("x86-64-v4")), (Levels{"x86-64-v2", "baseline"}));
}

TEST(Isa, AForcedLevelTheCpuLacksIsRefusedNotRun) {
  EXPECT_EQ(error_of("x86-64-v4", cpu_up_to("x86-64-v2")),
            "this CPU lacks x86-64-v4's instructions; it runs baseline, x86-64-v2");
  EXPECT_EQ(error_of("x86-64-v3", cpu_up_to("baseline")), "this CPU lacks x86-64-v3's instructions; it runs baseline");
}

TEST(Isa, AnUnknownLevelIsRefusedNamingTheKnownOnes) {
  const std::string known = "no instruction-set level of this x86-64 build; give one of baseline, x86-64-v2, "
                            "x86-64-v3, x86-64-v4";
  EXPECT_EQ(error_of("x86-64-v9", isa::cpu_supports), known);
  EXPECT_EQ(error_of("cortex-a72", isa::cpu_supports), known);  // another architecture's
  EXPECT_EQ(error_of("X86-64-V3", isa::cpu_supports), known);
}
#endif

// The level the loader should pick for `file` in `dir`: the first of this CPU's preference that
// was built, else baseline.
std::string best_built(const std::string& dir, const std::string& file) {
  for (const auto& level : isa::preference("", isa::cpu_supports))
    if (level == isa::kBaseline || fs::exists(fs::path(dir) / level / file)) return level;
  return isa::kBaseline;
}

TEST(Isa, TheRegistryLoadsTheBestBuiltLevelThisCpuRuns) {
  Registry r;
  r.load({NRTRACK_PLUGIN_DIR});
  for (const char* name : {"blimp", "quadrotor"}) {
    const auto& p = r.find(NRTRACK_KIND_VEHICLE, name);
    const std::string file = std::string("libnrtrack_") + name + ".so";
    const std::string level = best_built(NRTRACK_PLUGIN_DIR, file);
    EXPECT_EQ(p.isa, level == isa::kBaseline ? NRTRACK_TOP_ISA : level) << name;
    const fs::path expected = level == isa::kBaseline ? fs::path(NRTRACK_PLUGIN_DIR) / file
                                                      : fs::path(NRTRACK_PLUGIN_DIR) / level / file;
    EXPECT_EQ(fs::path(p.path), expected) << name;
  }
#if defined(__x86_64__)
  // This build makes levels (NRTRACK_ISA_LEVELS): a CPU with AVX2 must not get the baseline.
  if (isa::cpu_supports("x86-64-v3") && fs::exists(fs::path(NRTRACK_PLUGIN_DIR) / "x86-64-v3")) {
    EXPECT_NE(r.find(NRTRACK_KIND_VEHICLE, "blimp").isa, "baseline");
  }
#endif
}

TEST(Isa, ForcedBaselineLoadsTheFilesBesideTheLevelsWhichSayWhatTheyWereBuiltFor) {
  Registry r(isa::preference("baseline", isa::cpu_supports));
  r.load({NRTRACK_PLUGIN_DIR, NRTRACK_DOUBLE_PLUGIN_DIR});
  ASSERT_FALSE(r.plugins().empty());
  for (const auto& p : r.plugins()) {
    const bool own = fs::path(p.path).parent_path() == fs::path(NRTRACK_PLUGIN_DIR);
    // nrtrack_add_plugin's files name their build ("native" with NRTRACK_NATIVE_ARCH); the test
    // doubles, built without it, are taken as baseline.
    EXPECT_EQ(p.isa, own ? NRTRACK_TOP_ISA : "baseline") << p.desc->name;
    if (!own) {
      EXPECT_EQ(fs::path(p.path).parent_path(), fs::path(NRTRACK_DOUBLE_PLUGIN_DIR)) << p.path;
    }
  }
}

TEST(Isa, ABrokenLevelBuildIsReportedAndTheNextOneLoaded) {
  const fs::path dir = fs::path(NRTRACK_BINARY_DIR) / "tests" / "isa_broken_level";
  fs::remove_all(dir);
  fs::create_directories(dir / "x86-64-v3");
  fs::copy_file(fs::path(NRTRACK_PLUGIN_DIR) / "libnrtrack_blimp.so", dir / "libnrtrack_blimp.so");
  std::ofstream(dir / "x86-64-v3" / "libnrtrack_blimp.so") << "not a library\n";
  // The folder name is all the registry looks at: this runs on any CPU.
  Registry r(Levels{"x86-64-v3", "baseline"});
  r.load({dir.string()});
  const auto& blimp = r.find(NRTRACK_KIND_VEHICLE, "blimp");
  EXPECT_EQ(blimp.isa, NRTRACK_TOP_ISA);
  EXPECT_EQ(fs::path(blimp.path), dir / "libnrtrack_blimp.so");
  ASSERT_EQ(r.skipped().size(), 1u);
  EXPECT_EQ(fs::path(r.skipped()[0].path), dir / "x86-64-v3" / "libnrtrack_blimp.so");
  EXPECT_NE(r.skipped()[0].reason.find("cannot open"), std::string::npos) << r.skipped()[0].reason;
  EXPECT_NE(r.skipped()[0].reason.find("(trying the next level)"), std::string::npos) << r.skipped()[0].reason;
}

}  // namespace
