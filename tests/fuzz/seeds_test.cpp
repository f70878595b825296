// SPDX-License-Identifier: BSD-3-Clause
// seeds_test.cpp — the hand-written seeds (seeds/<target>/) are valid inputs: a seed its reader
// refuses only ever tests the first error path, so a format change must update them.
#include "fuzz_files.hpp"
#include "inputs.hpp"
#include "schemas.hpp"
#include "shard_inputs.hpp"

#include <nrtrack/config/param_set.hpp>
#include <nrtrack/flightlog/column_mapping.hpp>
#include <nrtrack/flightlog/readers.hpp>
#include <nrtrack/flightlog/ulog_flight.hpp>
#include <nrtrack/trajectory/trajectory.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

namespace nrtrack::fuzz {
namespace {

std::vector<std::filesystem::path> seeds(const std::string& target) {
  std::vector<std::filesystem::path> out;
  for (const auto& e : std::filesystem::directory_iterator(testing::fuzz_file("seeds", target, "")))
    out.push_back(e.path());
  return out;
}

Bytes bytes_of(const std::string& s) { return {reinterpret_cast<const uint8_t*>(s.data()), s.size()}; }

TEST(FuzzSeeds, FlightLogsAreRead) {
  for (const auto& path : seeds("flightlog"))
    EXPECT_NO_THROW(flightlog::parse_flight_log(path.string(), testing::file_bytes(path))) << path;
}

TEST(FuzzSeeds, MappedCsvsAreRead) {
  for (const auto& path : seeds("mapped_csv")) {
    const auto [mapping, csv] = split_input(bytes_of(testing::file_bytes(path)));
    EXPECT_NO_THROW(flightlog::read_mapped_csv("log.csv", csv, flightlog::parse_column_mapping(path.string(), mapping)))
        << path;
  }
}

TEST(FuzzSeeds, ULogsAreReadWithoutDamage) {
  for (const auto& path : seeds("ulog")) {
    const flightlog::FlightLog log = flightlog::read_ulog_flight(path.string(), testing::file_bytes(path), {});
    EXPECT_TRUE(log.no_reference.empty()) << path;
  }
}

TEST(FuzzSeeds, ConfigsAndTheirSetsApplyToTheirPlugin) {
  for (const auto& path : seeds("config")) {
    const auto [yaml, assignments] = split_input(bytes_of(testing::file_bytes(path)));
    const config::ConfigFile file = config::ConfigFile::parse(yaml, path.string());
    const nrtrack_plugin* plugin = nullptr;
    for (const nrtrack_plugin* p : config_schemas())
      if (file.plugin() == p->name) plugin = p;
    ASSERT_NE(plugin, nullptr) << path << ": names no plugin of schemas.hpp";
    config::ParamSet params(*plugin);
    EXPECT_NO_THROW(params.apply(file)) << path;
    std::istringstream lines(assignments);
    for (std::string line; std::getline(lines, line);) EXPECT_NO_THROW(params.set(line)) << path << ": " << line;
  }
}

TEST(FuzzSeeds, TrajectoriesAreRead) {
  for (const auto& path : seeds("trajectory"))
    EXPECT_NO_THROW(trajectory::parse_file(path.string(), testing::file_bytes(path))) << path;
}

// Each shard seed is a whole job (its parts merge), so the fuzzer starts past every check.
TEST(FuzzSeeds, ShardPartsMerge) {
  for (const auto& [target, kind] : {std::pair{"suite_shard", cli::ShardKind::kSuite},
                                     std::pair{"tune_shard", cli::ShardKind::kTune}})
    for (const auto& path : seeds(target))
      EXPECT_NO_THROW(cli::merge_shard_texts(shard_parts(bytes_of(testing::file_bytes(path))), kind)) << path;
}

}  // namespace
}  // namespace nrtrack::fuzz
