// SPDX-License-Identifier: BSD-3-Clause
// sample_logs_test.cpp — the pyulog sample logs read exactly as pyulog's own tools print them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "nrtrack/ulog/ulog.hpp"
#include "pyulog_printout.hpp"

namespace nrtrack::ulog {
namespace {

const std::string kDir = std::string(NRTRACK_TEST_DATA_DIR) + "/ulog/";

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string describe(const std::vector<ParseError>& errors) {
  std::string out;
  for (const auto& e : errors)
    out +=
        std::to_string(e.offset) + ": " + std::string(to_string(e.kind)) + ": " + e.detail + "\n";
  return out;
}

TEST(SampleLogs, AppendedMultipleInfoMatchesPyulogPrintout) {
  const LogContainer log = load_log(kDir + "sample_appended_multiple.ulg");
  EXPECT_TRUE(log.errors().empty()) << describe(log.errors());
  EXPECT_EQ(test::pyulog_info_text(log), read_text(kDir + "sample_appended_multiple_info.txt"));
}

TEST(SampleLogs, AppendedMultipleMessagesMatchPyulogPrintout) {
  const LogContainer log = load_log(kDir + "sample_appended_multiple.ulg");
  EXPECT_EQ(test::pyulog_messages_text(log),
            read_text(kDir + "sample_appended_multiple_messages.txt"));
  ASSERT_EQ(log.logged_messages().size(), 1u);
  EXPECT_EQ(log.logged_messages()[0].level, '4');
  EXPECT_EQ(log.logged_messages()[0].level_name(), "WARNING");
}

TEST(SampleLogs, SmallLogMessagesMatchPyulogPrintout) {
  const LogContainer log = load_log(kDir + "sample_log_small.ulg");
  EXPECT_TRUE(log.errors().empty()) << describe(log.errors());
  EXPECT_EQ(test::pyulog_messages_text(log), read_text(kDir + "sample_log_small_messages.txt"));
  ASSERT_EQ(log.logged_messages().size(), 3u);
  for (const auto& m : log.logged_messages()) {
    EXPECT_EQ(m.level_name(), "INFO");
    EXPECT_FALSE(m.tagged);
  }
  EXPECT_EQ(log.logged_messages()[0].text, "[commander] Takeoff detected");
  EXPECT_EQ(log.logged_messages()[0].timestamp_us / 1'000'000, 22u);
  EXPECT_EQ(log.logged_messages()[2].timestamp_us / 1'000'000, 25u);
}

// Records where each multi-info message sat in the file.
class MultiInfoOffsets : public DataHandler {
 public:
  void on_flag_bits(const FlagBits& f) override { flags = f; }
  void on_multi_info(const MultiInfoMessage& m) override {
    offsets.push_back(m.offset);
    sizes.push_back(m.entry.value.size());
  }
  FlagBits flags;
  std::vector<uint64_t> offsets;
  std::vector<size_t> sizes;
};

TEST(SampleLogs, AppendedSectionsContributeTheirData) {
  MultiInfoOffsets handler;
  const ParseSummary summary = read_file(kDir + "sample_appended_multiple.ulg", handler);
  EXPECT_EQ(summary.errors, 0u);
  EXPECT_EQ(summary.appended_sections, 3u);
  ASSERT_TRUE(handler.flags.has_appended_data());
  const auto& appended = handler.flags.appended_offsets;
  // One hardfault dump per appended section, each starting right at its offset.
  ASSERT_EQ(handler.offsets.size(), 3u);
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(handler.offsets[i], appended[i]);
    EXPECT_EQ(handler.sizes[i], 17424u);
  }
  const LogContainer log = load_log(kDir + "sample_appended_multiple.ulg");
  const auto& dumps = log.multi_info().at("hardfault_plain");
  ASSERT_EQ(dumps.size(), 3u);
  for (const auto& dump : dumps) {
    ASSERT_EQ(dump.size(), 1u);
    EXPECT_TRUE(dump[0].is_string());
    EXPECT_EQ(dump[0].type_name(), "char[17424]");
    EXPECT_TRUE(dump[0].as_string().starts_with("[hardfault_log] --"));
  }
}

TEST(SampleLogs, TypedInfoValues) {
  const LogContainer log = load_log(kDir + "sample_appended_multiple.ulg");
  const Value& release = log.info().at("ver_sw_release");
  EXPECT_EQ(release.basic_type(), BasicType::UInt32);
  EXPECT_EQ(release.as_uint64(), 17170432u);
  const Value& utc = log.info().at("time_ref_utc");
  EXPECT_EQ(utc.basic_type(), BasicType::Int32);
  EXPECT_EQ(utc.as_int64(), 0);
  EXPECT_TRUE(log.info().at("sys_name").is_string());
  EXPECT_EQ(log.info_strings().at("sys_name"), "PX4");
  EXPECT_EQ(log.info_strings().at("ver_hw"), "PX4FMU_V4PRO");
}

TEST(SampleLogs, SmallLogTopicsDecode) {
  const LogContainer log = load_log(kDir + "sample_log_small.ulg");
  EXPECT_EQ(log.sync_count(), 12u);
  const DropoutStats dropouts = log.dropout_stats();
  EXPECT_EQ(dropouts.count, 1u);
  EXPECT_GT(dropouts.total_ms, 0u);
  EXPECT_FALSE(log.initial_parameters().empty());
  EXPECT_FALSE(log.topics().empty());

  // Every topic's timestamps lie inside the log and never go backwards.
  for (const TopicSummary& summary : log.topics()) {
    const Topic* topic = log.topic(summary.name, summary.multi_id);
    ASSERT_NE(topic, nullptr);
    const std::vector<uint64_t> t = topic->timestamps();
    ASSERT_EQ(t.size(), summary.samples) << summary.name;
    for (size_t i = 1; i < t.size(); ++i) EXPECT_LE(t[i - 1], t[i]) << summary.name;
    EXPECT_LE(t.back(), log.last_timestamp());
  }

  // Attitude quaternions come out unit length: offsets and float decoding are right.
  const Topic* attitude = log.topic("vehicle_attitude");
  ASSERT_NE(attitude, nullptr);
  ASSERT_GT(attitude->size(), 10u);
  const auto q = attitude->columns({"q[0]", "q[1]", "q[2]", "q[3]"});
  for (size_t i = 0; i < attitude->size(); ++i) {
    const double norm =
        std::sqrt(q[0][i] * q[0][i] + q[1][i] * q[1][i] + q[2][i] * q[2][i] + q[3][i] * q[3][i]);
    EXPECT_NEAR(norm, 1.0, 1e-5);
  }
  const std::vector<double> ts = attitude->column("timestamp");
  EXPECT_DOUBLE_EQ(ts.front(), static_cast<double>(attitude->timestamps().front()));
}

TEST(SampleLogs, FileAndMemoryLoadsAgreeAndSurviveAMove) {
  // load_log(path) keeps the file and points into it; load_log(bytes) copies the samples.
  LogContainer from_file = load_log(kDir + "sample_log_small.ulg");
  std::vector<uint8_t> bytes = read_file_bytes(kDir + "sample_log_small.ulg");
  const LogContainer from_memory = load_log(bytes);
  std::fill(bytes.begin(), bytes.end(), uint8_t{0});  // the copy must not depend on the buffer
  const LogContainer moved = std::move(from_file);
  ASSERT_EQ(moved.topics().size(), from_memory.topics().size());
  for (const TopicSummary& t : moved.topics()) {
    const Topic& a = *moved.topic(t.name, t.multi_id);
    const Topic& b = *from_memory.topic(t.name, t.multi_id);
    ASSERT_EQ(a.size(), b.size());
    for (size_t i = 0; i < a.size(); ++i)
      ASSERT_TRUE(std::equal(a.raw(i).begin(), a.raw(i).end(), b.raw(i).begin())) << t.name;
  }
}

}  // namespace
}  // namespace nrtrack::ulog
