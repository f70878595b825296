// SPDX-License-Identifier: BSD-3-Clause
// isa_cli_test.cpp — the instruction-set levels through the nrtrack binary: `plugins` shows the
// level each plugin loaded at, NRTRACK_ISA=baseline forces the portable files, a run records its
// levels in its log and --json, and `simulate --rerun` repeats a run byte for byte on each level.
#include "run_json.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <utility>
#include <vector>

namespace {

namespace fs = std::filesystem;

#define EXPECT_CONTAINS(haystack, needle) \
  EXPECT_NE((haystack).find(needle), std::string::npos) << "in: " << (haystack)

// The level nrtrack loads the blimp at when nothing is forced: this CPU's best one built.
std::string best_level() {
  for (const auto& p : json_of(nrtrack("plugins --json")))
    if (p["name"] == "blimp") return p["isa"].get<std::string>();
  ADD_FAILURE() << "no blimp plugin";
  return "";
}

TEST(IsaCli, PluginsShowTheLevelEachLoadedAndBaselineCanBeForced) {
  const auto forced = json_of(nrtrack("NRTRACK_ISA=baseline plugins --json"));
  ASSERT_TRUE(forced.is_array() && !forced.empty());
  for (const auto& p : forced) {
    EXPECT_EQ(p["isa"], NRTRACK_TOP_ISA) << p["name"];
    EXPECT_EQ(fs::path(p["path"].get<std::string>()).parent_path(), fs::path(NRTRACK_PLUGIN_DIR)) << p["path"];
  }
  const std::string best = best_level();
  for (const auto& p : json_of(nrtrack("plugins --json"))) {
    if (p["isa"] == NRTRACK_TOP_ISA) continue;
    EXPECT_EQ(fs::path(p["path"].get<std::string>()),
              fs::path(NRTRACK_PLUGIN_DIR) / p["isa"].get<std::string>() / fs::path(p["path"].get<std::string>()).filename());
  }
  const auto text = nrtrack("plugins blimp");
  ASSERT_EQ(text.code, 0) << text.err;
  EXPECT_CONTAINS(text.out, " " + best + " ");
  const auto bench = json_of(nrtrack("NRTRACK_ISA=baseline bench --vehicle quadrotor --controller nr --steps 20 --json"));
  ASSERT_EQ(bench.size(), 1u);
  EXPECT_EQ(bench[0]["isa"], (nlohmann::json{{"controller", NRTRACK_TOP_ISA}, {"vehicle", NRTRACK_TOP_ISA}}));
}

TEST(IsaCli, EachLevelRecordsItselfAndRerunsByteForByte) {
  const std::string best = best_level();
  // NRTRACK_ISA=baseline loads the files beside the levels, which say what they were built for;
  // the best level, when this build has levels, is the other run.
  std::vector<std::pair<std::string, std::string>> runs{{"baseline", NRTRACK_TOP_ISA}};  // forced, loaded
  if (best != NRTRACK_TOP_ISA) runs.emplace_back(best, best);
  for (const auto& [forced, level] : runs) {
    const std::string env = "NRTRACK_ISA=" + forced + " ";
    const std::string a = scratch_path("isa_rerun_" + level + "_a.csv"), b = scratch_path("isa_rerun_" + level + "_b.csv");
    const auto run = json_of(nrtrack(env + "simulate --vehicle quadrotor -t helix --duration 8 --noise 0.001 "
                                            "--seed 5 --latency 0 --json --log " + a));
    EXPECT_EQ(run["isa"], (nlohmann::json{{"vehicle", level}, {"plant", level}, {"controller", level}}));
    const std::string log = slurp(a);
    EXPECT_CONTAINS(log, "# isa: vehicle " + level + ", plant " + level + ", controller " + level + "\n");
    const auto again = nrtrack(env + "simulate --rerun " + a + " --log " + b);
    ASSERT_EQ(again.code, 0) << again.err;
    EXPECT_EQ(again.err.find("instruction-set levels"), std::string::npos) << again.err;
    EXPECT_EQ(slurp(b), log) << level;
  }
  if (best == NRTRACK_TOP_ISA) return;
  // Another level may differ in the last digits: a rerun there says so.
  const auto other = nrtrack("NRTRACK_ISA=baseline simulate --rerun " + scratch_path("isa_rerun_" + best + "_a.csv") +
                             " --log " + scratch_path("isa_rerun_other.csv"));
  ASSERT_EQ(other.code, 0) << other.err;
  EXPECT_CONTAINS(other.err, "the run was flown at instruction-set levels 'vehicle " + best + ", plant " + best +
                                 ", controller " + best + "', this one loads 'vehicle " + NRTRACK_TOP_ISA);
}

}  // namespace
