// SPDX-License-Identifier: BSD-3-Clause
// round_trip_test.cpp — every message type written by the test writer and read back.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "nrtrack/ulog/ulog.hpp"
#include "test_log_writer.hpp"

namespace nrtrack::ulog {
namespace {

using test::Payload;
using test::TestLogWriter;

constexpr uint64_t kStart = 1'000'000;

std::vector<uint8_t> sample_s(uint64_t t, float base, bool with_padding) {
  Payload p;
  p.add(t);
  for (int i = 0; i < 4; ++i) p.add(base + static_cast<float>(i));   // q[4]
  p.add(base * 10).add(base * 20).add(base * 30);                    // accel
  for (int i = 0; i < 6; ++i) p.add(-base - static_cast<float>(i));  // pair[2]
  p.add(static_cast<int16_t>(-40)).add(static_cast<uint8_t>(0xA5)).add(static_cast<uint8_t>(1));
  p.text("abc");
  if (with_padding) p.zeros(5);
  return p.bytes();
}

std::vector<uint8_t> all_s(uint64_t t) {
  Payload p;
  p.add(t)
      .add(static_cast<int8_t>(-8))
      .add(static_cast<uint8_t>(200))
      .add(static_cast<int16_t>(-16000));
  p.add(static_cast<uint16_t>(60000)).add(static_cast<int32_t>(-2'000'000'000)).add(4'000'000'000u);
  p.add(static_cast<int64_t>(-(int64_t{1} << 40))).add(static_cast<uint64_t>(1) << 50);
  p.add(1.5f).add(-2.25).add(static_cast<uint8_t>(1)).add('z');
  return p.bytes();
}

// A log that uses every message type once or more.
std::vector<uint8_t> full_log() {
  TestLogWriter w(kStart);
  w.flag_bits({1, 0, 0, 0, 0, 0, 0, 0});
  w.format("vec3_s:float x;float y;float z;");
  w.format(
      "sample_s:uint64_t timestamp;float[4] q;vec3_s accel;vec3_s[2] pair;int16_t temp;"
      "uint8_t flags;bool ok;char[3] tag;uint8_t[5] _padding0;");
  w.format(
      "all_s:uint64_t timestamp;int8_t a;uint8_t b;int16_t c;uint16_t d;int32_t e;uint32_t f;"
      "int64_t g;uint64_t h;float i;double j;bool k;char l;");
  w.info_string("sys_name", "nrtrack");
  w.info("int32_t", "ver_data", Payload().add(int32_t{7}).bytes());
  w.info("uint64_t", "big", Payload().add((uint64_t{1} << 60) + 3).bytes());
  w.info("float", "ratio", Payload().add(0.25f).bytes());
  w.info("double[2]", "pair", Payload().add(1.0).add(-0.5).bytes());
  w.multi_info(false, "char[5]", "notes", Payload().text("hello").bytes());
  w.multi_info(true, "char[6]", "notes", Payload().text(" world").bytes());
  w.multi_info(false, "char[3]", "notes", Payload().text("two").bytes());
  w.parameter_int32("SYS_AUTOSTART", 4001);
  w.parameter_float("MC_ROLL_P", 6.5f);
  w.parameter_default(0b11, "MC_ROLL_P", 7.0f);
  w.parameter_default(0b10, "MC_PITCH_P", 5.0f);
  w.add_subscription(0, 1, "sample_s");
  w.add_subscription(1, 2, "sample_s");
  w.add_subscription(0, 3, "all_s");
  w.logging('6', kStart + 10, "armed");
  for (int i = 0; i < 5; ++i) {
    const uint64_t t = kStart + 1000 * static_cast<uint64_t>(i + 1);
    w.data(1, sample_s(t, static_cast<float>(i), i % 2 == 0));  // trailing padding on and off
    w.data(2, sample_s(t + 1, 100.0f + static_cast<float>(i), false));
    if (i == 2) w.sync();
  }
  w.data(3, all_s(kStart + 9000));
  w.tagged_logging('3', 42, kStart + 9500, "tagged error");
  w.dropout(15);
  w.dropout(30);
  w.parameter_float("MC_ROLL_P", 8.0f);
  w.info_string("late_info", "after data");
  w.remove_subscription(2);
  return w.bytes();
}

TEST(RoundTrip, TopicsAndFields) {
  const LogContainer log = load_log(full_log());
  EXPECT_TRUE(log.errors().empty()) << log.errors()[0].detail;
  EXPECT_TRUE(log.header_complete());
  EXPECT_EQ(log.start_timestamp(), kStart);
  EXPECT_EQ(log.last_timestamp(), kStart + 9000);
  EXPECT_TRUE(log.flag_bits().has_default_parameters());

  const auto topics = log.topics();
  ASSERT_EQ(topics.size(), 3u);
  EXPECT_EQ(topics[0].name, "all_s");
  EXPECT_EQ(topics[1].name, "sample_s");
  EXPECT_EQ(topics[1].multi_id, 0);
  EXPECT_EQ(topics[2].multi_id, 1);
  EXPECT_EQ(topics[1].message_size, 67u);
  EXPECT_EQ(topics[1].samples, 5u);

  const Topic& s = *log.topic("sample_s", 0);
  EXPECT_EQ(s.full_size(), 72u);
  EXPECT_EQ(s.format().fields.size(), 9u);
  EXPECT_EQ(s.raw(0).size(), 67u);
  const auto cols = s.columns(
      {"timestamp", "q[0]", "q[3]", "accel.z", "pair[1].y", "temp", "flags", "ok", "tag[2]"});
  for (size_t i = 0; i < 5; ++i) {
    const double base = static_cast<double>(i);
    EXPECT_EQ(cols[0][i], static_cast<double>(kStart + 1000 * (i + 1)));
    EXPECT_EQ(cols[1][i], base);
    EXPECT_EQ(cols[2][i], base + 3);
    EXPECT_FLOAT_EQ(cols[3][i], static_cast<float>(base) * 30);
    EXPECT_EQ(cols[4][i], -base - 4);
    EXPECT_EQ(cols[5][i], -40);
    EXPECT_EQ(cols[6][i], 0xA5);
    EXPECT_EQ(cols[7][i], 1);
    EXPECT_EQ(cols[8][i], 'c');
  }
  EXPECT_EQ(log.topic("sample_s", 1)->value(4, "q[0]"), 104.0);
  EXPECT_EQ(log.topic("sample_s", 1)->timestamps()[0], kStart + 1001);
  EXPECT_EQ(log.topic("sample_s", 2), nullptr);
  EXPECT_EQ(log.topic_by_msg_id(3)->name(), "all_s");
  EXPECT_EQ(log.topic_by_msg_id(2), nullptr);  // removed at the end
  EXPECT_THROW(s.column("nope"), std::out_of_range);
  EXPECT_THROW(s.raw(5), std::out_of_range);

  const Topic& a = *log.topic("all_s");
  const char* names[] = {"a", "b", "c", "d", "e", "f", "g", "h", "i", "j", "k", "l"};
  const double expected[] = {
      -8, 200, -16000, 60000, -2e9, 4e9, -1099511627776.0, 1125899906842624.0, 1.5, -2.25, 1, 'z'};
  for (size_t i = 0; i < 12; ++i) EXPECT_EQ(a.value(0, names[i]), expected[i]) << names[i];
  EXPECT_EQ(a.message_size(), 8u + 1 + 1 + 2 + 2 + 4 + 4 + 8 + 8 + 4 + 8 + 1 + 1);
}

TEST(RoundTrip, InfoParametersAndEvents) {
  const LogContainer log = load_log(full_log());
  const auto info = log.info_strings();
  EXPECT_EQ(info.at("sys_name"), "nrtrack");
  EXPECT_EQ(info.at("ver_data"), "7");
  EXPECT_EQ(info.at("big"), std::to_string((uint64_t{1} << 60) + 3));
  EXPECT_EQ(log.info().at("big").as_uint64(), (uint64_t{1} << 60) + 3);
  EXPECT_EQ(info.at("ratio"), "0.25");
  EXPECT_EQ(info.at("pair"), "[1.0, -0.5]");
  EXPECT_EQ(info.at("late_info"), "after data");

  const auto& notes = log.multi_info().at("notes");
  ASSERT_EQ(notes.size(), 2u);
  ASSERT_EQ(notes[0].size(), 2u);
  EXPECT_EQ(notes[0][0].as_string() + notes[0][1].as_string(), "hello world");
  EXPECT_EQ(notes[1][0].as_string(), "two");

  EXPECT_EQ(log.initial_parameters().at("SYS_AUTOSTART").as_int64(), 4001);
  EXPECT_EQ(log.initial_parameters().at("MC_ROLL_P").as_double(), 6.5);
  ASSERT_EQ(log.changed_parameters().size(), 1u);
  EXPECT_EQ(log.changed_parameters()[0].name, "MC_ROLL_P");
  EXPECT_EQ(log.changed_parameters()[0].value.as_double(), 8.0);
  EXPECT_EQ(log.changed_parameters()[0].timestamp_us, kStart + 9000);
  EXPECT_EQ(log.default_parameters(0).size(), 1u);
  EXPECT_EQ(log.default_parameters(1).size(), 2u);
  EXPECT_EQ(log.default_parameters(1).at("MC_PITCH_P").as_double(), 5.0);
  EXPECT_TRUE(log.default_parameters(5).empty());

  ASSERT_EQ(log.logged_messages().size(), 2u);
  const LoggedMessage& plain = log.logged_messages()[0];
  EXPECT_FALSE(plain.tagged);
  EXPECT_EQ(plain.level_name(), "INFO");
  EXPECT_EQ(plain.timestamp_us, kStart + 10);
  EXPECT_EQ(plain.text, "armed");
  const LoggedMessage& tagged = log.logged_messages()[1];
  EXPECT_TRUE(tagged.tagged);
  EXPECT_EQ(tagged.tag, 42);
  EXPECT_EQ(tagged.level_name(), "ERROR");
  EXPECT_EQ(tagged.text, "tagged error");

  const DropoutStats d = log.dropout_stats();
  EXPECT_EQ(d.count, 2u);
  EXPECT_EQ(d.total_ms, 45u);
  EXPECT_EQ(d.max_ms, 30);
  EXPECT_DOUBLE_EQ(d.mean_ms, 22.5);
  EXPECT_EQ(log.dropouts()[0].timestamp_us, kStart + 9000);
  EXPECT_EQ(log.sync_count(), 1u);
}

// Writes down the callbacks as letters, to check their order.
class CallbackTrace : public DataHandler {
 public:
  std::string trace;
  void on_file_header(const FileHeader&) override { trace += 'H'; }
  void on_flag_bits(const FlagBits&) override { trace += 'B'; }
  void on_format(const FormatMessage& m) override {
    trace += 'F';
    EXPECT_EQ(m.text.substr(0, m.format.name.size()), m.format.name);
  }
  void on_info(const InfoMessage&) override { trace += 'I'; }
  void on_multi_info(const MultiInfoMessage&) override { trace += 'M'; }
  void on_parameter(const ParameterMessage&) override { trace += 'P'; }
  void on_parameter_default(const ParameterDefaultMessage&) override { trace += 'Q'; }
  void on_header_complete() override { trace += '|'; }
  void on_add_subscription(const AddSubscriptionMessage&) override { trace += 'A'; }
  void on_remove_subscription(const RemoveSubscriptionMessage&) override { trace += 'R'; }
  void on_data(const DataMessage&) override { trace += 'D'; }
  void on_logged_string(const LoggedStringMessage& m) override { trace += m.tagged ? 'C' : 'L'; }
  void on_dropout(const DropoutMessage&) override { trace += 'O'; }
  void on_sync(const SyncMessage&) override { trace += 'S'; }
  void on_error(const ParseError&) override { trace += '!'; }
};

TEST(RoundTrip, StreamingCallbacksComeInFileOrder) {
  CallbackTrace trace;
  const std::vector<uint8_t> file = full_log();
  const ParseSummary summary = Reader(trace, "trace").parse(file);
  EXPECT_EQ(trace.trace, "HBFFFIIIIIMMMPPQQ|AAALDDDDDDSDDDDDCOOPIR");
  EXPECT_EQ(summary.messages, trace.trace.size() - 2);  // less the file header and '|'
  EXPECT_EQ(summary.errors, 0u);
  EXPECT_EQ(summary.file_bytes, file.size());
}

TEST(RoundTrip, FormatWithoutFields) {
  // A struct of only padding keeps zero bytes per sample; its samples still count.
  TestLogWriter w;
  w.format("empty_s:uint8_t[4] _padding0;");
  w.add_subscription(0, 1, "empty_s");
  w.data(1, {});
  w.data(1, {0, 0, 0, 0});
  const LogContainer log = load_log(w.bytes());
  EXPECT_TRUE(log.errors().empty());
  const Topic& t = *log.topic("empty_s");
  EXPECT_EQ(t.size(), 2u);
  EXPECT_EQ(t.message_size(), 0u);
  EXPECT_TRUE(t.raw(1).empty());
  EXPECT_TRUE(t.timestamps().empty());
}

TEST(RoundTrip, HeaderCompletesWithoutDataSection) {
  TestLogWriter w;
  w.info_string("sys_name", "x");
  CallbackTrace trace;
  Reader(trace).parse(w.bytes());
  EXPECT_EQ(trace.trace, "HI|");
}

TEST(RoundTrip, AppendedSectionsSkipTheCutMessage) {
  TestLogWriter w;
  const size_t flags = w.flag_bits({}, {1});
  w.format("t_s:uint64_t timestamp;float v;");
  w.add_subscription(0, 7, "t_s");
  w.data(7, Payload().add(uint64_t{10}).add(1.0f).bytes());
  // The logger died while writing this message: only part of it reached the file.
  const size_t cut = w.data(7, Payload().add(uint64_t{20}).add(2.0f).bytes());
  w.bytes().resize(cut + 5);
  const size_t appended = w.size();
  w.multi_info(false, "char[4]", "dump", Payload().text("boom").bytes());
  w.data(7, Payload().add(uint64_t{30}).add(3.0f).bytes());
  // Patch the appended offset into the flag bits (payload: compat 8, incompat 8, offsets).
  const uint64_t offset = appended;
  std::memcpy(w.bytes().data() + flags + 3 + 16, &offset, 8);

  const LogContainer log = load_log(w.bytes());
  const Topic* t = log.topic("t_s");
  ASSERT_NE(t, nullptr);
  EXPECT_EQ(t->timestamps(), (std::vector<uint64_t>{10, 30}));
  EXPECT_EQ(log.multi_info().at("dump")[0][0].as_string(), "boom");
  ASSERT_EQ(log.errors().size(), 1u);
  EXPECT_EQ(log.errors()[0].kind, ErrorKind::TruncatedMessage);
  EXPECT_EQ(log.errors()[0].offset, cut);
  EXPECT_EQ(log.errors()[0].resume_offset, appended);
}

}  // namespace
}  // namespace nrtrack::ulog
