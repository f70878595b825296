// SPDX-License-Identifier: BSD-3-Clause
// corruption_test.cpp — damaged files: fatal cases throw UlogError, the rest are recorded with
// their offsets and reading goes on. The random cases exist for ASan/UBSan runs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>

#include "nrtrack/ulog/ulog.hpp"
#include "test_log_writer.hpp"

namespace nrtrack::ulog {
namespace {

using test::Payload;
using test::TestLogWriter;

const std::string kSmallLog = std::string(NRTRACK_TEST_DATA_DIR) + "/ulog/sample_log_small.ulg";

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("nrtrack_ulog_test_" + name)).string();
}

void write_file(const std::string& path, const std::vector<uint8_t>& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()),
            static_cast<std::streamsize>(bytes.size()));
}

// Parses `bytes` and returns the UlogError it must throw.
UlogError fatal_error_of(const std::vector<uint8_t>& bytes, const std::string& name) {
  try {
    load_log(bytes, name);
  } catch (const UlogError& e) {
    return e;
  }
  ADD_FAILURE() << "no UlogError for " << name;
  return UlogError(name, 0, ErrorKind::BadMagic, "none");
}

// Offsets of every message and of data messages, from a clean parse.
class MessageOffsets : public DataHandler {
 public:
  void on_format(const FormatMessage& m) override { all.push_back(m.offset); }
  void on_info(const InfoMessage& m) override { all.push_back(m.offset); }
  void on_multi_info(const MultiInfoMessage& m) override { all.push_back(m.offset); }
  void on_parameter(const ParameterMessage& m) override { all.push_back(m.offset); }
  void on_add_subscription(const AddSubscriptionMessage& m) override { all.push_back(m.offset); }
  void on_data(const DataMessage& m) override {
    all.push_back(m.offset);
    data.push_back(m.offset);
  }
  void on_logged_string(const LoggedStringMessage& m) override { all.push_back(m.offset); }
  void on_dropout(const DropoutMessage& m) override { all.push_back(m.offset); }
  void on_sync(const SyncMessage& m) override {
    all.push_back(m.offset);
    syncs.push_back(m.offset);
  }
  std::vector<uint64_t> all, data, syncs;
};

size_t total_samples(const LogContainer& log) {
  size_t n = 0;
  for (const auto& t : log.topics()) n += t.samples;
  return n;
}

// A small synthetic log: one topic, a sync every 10 samples.
struct SyncedLog {
  std::vector<uint8_t> bytes;
  std::vector<size_t> data_offsets, sync_offsets;
};

SyncedLog synced_log(int samples) {
  TestLogWriter w;
  w.flag_bits();
  w.format("pos_s:uint64_t timestamp;float x;float y;");
  w.add_subscription(0, 1, "pos_s");
  SyncedLog log;
  for (int i = 0; i < samples; ++i) {
    if (i % 10 == 0) log.sync_offsets.push_back(w.sync());
    const float v = static_cast<float>(i);
    log.data_offsets.push_back(w.data(1, Payload().add(uint64_t(1000 + i)).add(v).add(-v).bytes()));
  }
  w.logging('6', 5000, "done");
  log.bytes = w.bytes();
  return log;
}

TEST(FatalErrors, BadMagicNamesFileAndOffset) {
  std::vector<uint8_t> bytes = read_file_bytes(kSmallLog);
  bytes[3] = 'X';
  const std::string path = temp_path("bad_magic.ulg");
  write_file(path, bytes);
  try {
    load_log(path);
    FAIL() << "no exception";
  } catch (const UlogError& e) {
    EXPECT_EQ(e.kind(), ErrorKind::BadMagic);
    EXPECT_EQ(e.offset(), 0u);
    EXPECT_EQ(e.source(), path);
    EXPECT_NE(std::string(e.what()).find(path + ": byte 0: "), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

TEST(FatalErrors, ZeroLengthFile) {
  const std::string path = temp_path("empty.ulg");
  write_file(path, {});
  try {
    load_log(path);
    FAIL() << "no exception";
  } catch (const UlogError& e) {
    EXPECT_EQ(e.kind(), ErrorKind::TruncatedHeader);
    EXPECT_NE(std::string(e.what()).find(path + ": byte 0: file is empty"), std::string::npos)
        << e.what();
  }
  std::filesystem::remove(path);
}

TEST(FatalErrors, MissingFile) {
  try {
    load_log(temp_path("does_not_exist.ulg"));
    FAIL() << "no exception";
  } catch (const UlogError& e) {
    EXPECT_EQ(e.kind(), ErrorKind::CannotOpen);
  }
}

TEST(FatalErrors, TruncatedHeaderAndFlagBits) {
  const std::vector<uint8_t> full = read_file_bytes(kSmallLog);
  for (size_t n : {1, 7, 15}) {
    const UlogError e = fatal_error_of({full.begin(), full.begin() + n}, "cut");
    EXPECT_EQ(e.kind(), ErrorKind::TruncatedHeader) << n;
    EXPECT_EQ(e.offset(), 0u);
  }
  // The flag-bits message (at byte 16) cut short by the end of the file.
  const UlogError e = fatal_error_of({full.begin(), full.begin() + 30}, "cut.ulg");
  EXPECT_EQ(e.kind(), ErrorKind::TruncatedHeader);
  EXPECT_EQ(e.offset(), 16u);
  EXPECT_NE(std::string(e.what()).find("cut.ulg: byte 16: "), std::string::npos) << e.what();

  // A flag-bits message too short to hold its fields.
  TestLogWriter w;
  w.message('B', std::vector<uint8_t>(10, 0));
  EXPECT_EQ(fatal_error_of(w.bytes(), "short flags").kind(), ErrorKind::TruncatedHeader);
}

TEST(FatalErrors, UnknownIncompatibleFlag) {
  TestLogWriter w;
  w.flag_bits({}, {0, 1});
  w.format("a:uint64_t timestamp;");
  const UlogError e = fatal_error_of(w.bytes(), "flags");
  EXPECT_EQ(e.kind(), ErrorKind::UnsupportedIncompatFlags);
  EXPECT_EQ(e.offset(), 16u);
}

TEST(FatalErrors, HandlerHearsOfTheFatalErrorFirst) {
  LogContainer log;
  std::vector<uint8_t> bytes(20, 0);
  EXPECT_THROW(Reader(log, "zeros").parse(bytes), UlogError);
  ASSERT_EQ(log.errors().size(), 1u);
  EXPECT_TRUE(log.errors()[0].fatal());
  EXPECT_EQ(log.errors()[0].kind, ErrorKind::BadMagic);
}

TEST(Recovery, HeaderOnlyFileIsEmptyButValid) {
  TestLogWriter w;
  const LogContainer log = load_log(w.bytes());
  EXPECT_TRUE(log.errors().empty());
  EXPECT_TRUE(log.topics().empty());
}

TEST(Recovery, NewerVersionIsReadWithAWarning) {
  TestLogWriter w(0, 2);
  w.info_string("sys_name", "x");
  const LogContainer log = load_log(w.bytes());
  ASSERT_EQ(log.errors().size(), 1u);
  EXPECT_EQ(log.errors()[0].kind, ErrorKind::UnknownVersion);
  EXPECT_EQ(log.info_strings().at("sys_name"), "x");
}

TEST(Recovery, TruncatedLastMessage) {
  const std::vector<uint8_t> full = read_file_bytes(kSmallLog);
  MessageOffsets offsets;
  Reader(offsets).parse(full);
  const LogContainer clean = load_log(full);
  const uint64_t last = offsets.all.back();

  for (uint64_t cut : {last + 2, last + 5}) {  // inside the header, inside the payload
    const LogContainer log =
        load_log(std::vector<uint8_t>(full.begin(), full.begin() + cut), "cut");
    ASSERT_EQ(log.errors().size(), 1u) << cut;
    EXPECT_EQ(log.errors()[0].kind, ErrorKind::TruncatedMessage);
    EXPECT_EQ(log.errors()[0].offset, last);
    EXPECT_EQ(log.errors()[0].resume_offset, cut);
    const size_t lost = total_samples(clean) - total_samples(log);
    EXPECT_LE(lost, 1u);
  }
}

TEST(Recovery, CorruptSizeInTheMiddleOfASampleLog) {
  std::vector<uint8_t> bytes = read_file_bytes(kSmallLog);
  MessageOffsets offsets;
  Reader(offsets).parse(bytes);
  const LogContainer clean = load_log(bytes);
  const uint64_t victim = offsets.data[offsets.data.size() / 2];
  bytes[victim] = static_cast<uint8_t>(bytes[victim] + 7);  // msg_size low byte

  const LogContainer log = load_log(bytes, "corrupt");
  ASSERT_FALSE(log.errors().empty());
  EXPECT_EQ(log.errors()[0].offset, victim);
  EXPECT_EQ(log.errors()[0].kind, ErrorKind::DataSizeMismatch);
  // Reading went on: the later strings and almost all samples are there.
  EXPECT_EQ(log.logged_messages().size(), clean.logged_messages().size());
  const size_t lost = total_samples(clean) - total_samples(log);
  EXPECT_GE(lost, 1u);
  EXPECT_LT(lost, total_samples(clean) / 100);
  EXPECT_EQ(log.last_timestamp(), clean.last_timestamp());
}

TEST(Recovery, SizePastTheEndResyncsOnTheNextSync) {
  SyncedLog s = synced_log(40);
  const size_t victim = s.data_offsets[13];
  s.bytes[victim] = 0xff;
  s.bytes[victim + 1] = 0xff;  // 65535: runs past the end of the file
  const LogContainer log = load_log(s.bytes);
  ASSERT_EQ(log.errors().size(), 1u);
  const ParseError& e = log.errors()[0];
  EXPECT_EQ(e.kind, ErrorKind::TruncatedMessage);
  EXPECT_EQ(e.offset, victim);
  EXPECT_EQ(e.resume_offset, s.data_offsets[14]);  // the next message header, found by scanning
  EXPECT_EQ(log.topic("pos_s")->size(), 39u);
  EXPECT_EQ(log.logged_messages().size(), 1u);
}

TEST(Recovery, GarbageResyncsAtSyncMagic) {
  SyncedLog s = synced_log(40);
  // Overwrite samples 12..15 with bytes that never form a message header.
  const size_t from = s.data_offsets[12];
  const size_t to = s.data_offsets[16];
  for (size_t i = from; i < to; ++i) s.bytes[i] = 0;
  const LogContainer log = load_log(s.bytes);
  ASSERT_EQ(log.errors().size(), 1u);
  EXPECT_EQ(log.errors()[0].kind, ErrorKind::CorruptHeader);
  EXPECT_EQ(log.errors()[0].offset, from);
  // Zeros up to sample 16, which follows a sync; the header scan finds sample 16 first.
  EXPECT_EQ(log.errors()[0].resume_offset, to);
  EXPECT_EQ(log.topic("pos_s")->size(), 36u);
}

TEST(Recovery, ResyncsOnTheSyncMagicAlone) {
  SyncedLog s = synced_log(40);
  // Damage the types of samples 21..29 and of the sync before sample 30: only its magic is left.
  for (int i : {21, 22, 23, 24, 25, 26, 27, 28, 29}) s.bytes[s.data_offsets[i] + 2] = 0x01;
  s.bytes[s.sync_offsets[3] + 2] = 0x01;
  const LogContainer log = load_log(s.bytes);
  ASSERT_FALSE(log.errors().empty());
  EXPECT_EQ(log.errors()[0].offset, s.data_offsets[21]);
  EXPECT_EQ(log.errors()[0].resume_offset, s.sync_offsets[3] + 3 + 8);
  EXPECT_EQ(log.topic("pos_s")->size(), 31u);
}

TEST(Recovery, UnknownTypeIsSkipped) {
  TestLogWriter w;
  w.format("a_s:uint64_t timestamp;");
  w.add_subscription(0, 1, "a_s");
  w.data(1, Payload().add(uint64_t{1}).bytes());
  const size_t unknown = w.message('Z', std::vector<uint8_t>(20, 0x33));
  w.data(1, Payload().add(uint64_t{2}).bytes());
  const LogContainer log = load_log(w.bytes());
  ASSERT_EQ(log.errors().size(), 1u);
  EXPECT_EQ(log.errors()[0].kind, ErrorKind::UnknownMessageType);
  EXPECT_EQ(log.errors()[0].offset, unknown);
  EXPECT_EQ(log.topic("a_s")->size(), 2u);
}

TEST(Recovery, BadMessagesWithIntactFramingAreSkippedOneByOne) {
  TestLogWriter w;
  w.format("a_s:uint64_t timestamp;");
  const size_t bad_key = w.message('I', Payload().add(uint8_t{200}).text("char[1] k").bytes());
  const size_t bad_value = w.info("int32_t", "short", Payload().add(uint16_t{1}).bytes());
  const size_t bad_format = w.format("no colon");
  w.add_subscription(0, 1, "a_s");
  const size_t missing = w.add_subscription(0, 2, "missing_s");
  const size_t orphan = w.data(9, Payload().add(uint64_t{1}).bytes());
  w.data(2, Payload().add(uint64_t{1}).bytes());  // dropped silently: its format failed once
  const size_t short_data = w.data(1, Payload().add(uint32_t{1}).bytes());
  w.data(1, Payload().add(uint64_t{5}).bytes());
  const size_t bad_log = w.message('L', Payload().add(uint8_t{'6'}).bytes());
  w.logging('6', 7, "fine");
  const LogContainer log = load_log(w.bytes());
  std::vector<std::pair<uint64_t, ErrorKind>> got;
  for (const auto& e : log.errors()) got.emplace_back(e.offset, e.kind);
  EXPECT_EQ(got,
            (std::vector<std::pair<uint64_t, ErrorKind>>{{bad_key, ErrorKind::MalformedMessage},
                                                         {bad_value, ErrorKind::MalformedMessage},
                                                         {bad_format, ErrorKind::MalformedMessage},
                                                         {missing, ErrorKind::UnresolvedFormat},
                                                         {orphan, ErrorKind::UnknownSubscription},
                                                         {short_data, ErrorKind::DataSizeMismatch},
                                                         {bad_log, ErrorKind::MalformedMessage}}));
  EXPECT_EQ(log.topic("a_s")->timestamps(), std::vector<uint64_t>{5});
  ASSERT_EQ(log.logged_messages().size(), 1u);
  EXPECT_EQ(log.logged_messages()[0].text, "fine");
  EXPECT_EQ(log.dropped_samples(), 2u);
}

// Parses and then touches every stored byte through the public API, so the sanitizers see
// any bad offset. Only UlogError may escape.
void parse_and_touch(const std::vector<uint8_t>& bytes) {
  try {
    const LogContainer log = load_log(bytes, "fuzz");
    for (const auto& t : log.subscriptions()) {
      for (const FlatField& f : t->fields()) (void)t->column(f.path);
      (void)t->timestamps();
    }
    for (const auto& [k, v] : log.info()) (void)v.to_string();
    for (const auto& [k, lists] : log.multi_info())
      for (const auto& list : lists)
        for (const auto& v : list) (void)v.to_string();
    (void)log.dropout_stats();
    EXPECT_LE(log.errors().size(), LogContainer::kMaxStoredErrors);
  } catch (const UlogError&) {
  }
}

// Seeds per fuzz test: the default keeps the suite quick; NRTRACK_ULOG_FUZZ_SEEDS=N runs more.
uint32_t fuzz_seeds(uint32_t fallback) {
  const char* env = std::getenv("NRTRACK_ULOG_FUZZ_SEEDS");
  return env ? static_cast<uint32_t>(std::strtoul(env, nullptr, 10)) : fallback;
}

void flip_bits_in_sample(const std::string& path, uint32_t seeds) {
  const std::vector<uint8_t> clean = read_file_bytes(path);
  for (uint32_t seed = 0; seed < seeds; ++seed) {
    std::mt19937 rng(seed);
    std::vector<uint8_t> bytes = clean;
    const int flips = 1 + static_cast<int>(rng() % 64);
    // A quarter of the seeds hit the file header (fatal paths), a quarter the definitions
    // (formats, info, parameters), the rest anywhere.
    const size_t range = seed % 4 == 0   ? 64
                         : seed % 4 == 1 ? std::min<size_t>(100'000, bytes.size())
                                         : bytes.size();
    for (int i = 0; i < flips; ++i) bytes[rng() % range] ^= static_cast<uint8_t>(1u << (rng() % 8));
    if (seed % 3 == 0) bytes.resize(rng() % bytes.size());
    SCOPED_TRACE(path + " seed " + std::to_string(seed));
    parse_and_touch(bytes);
  }
}

TEST(Fuzz, RandomByteFlipsOnTheSampleLogs) {
  flip_bits_in_sample(kSmallLog, fuzz_seeds(60));
  flip_bits_in_sample(std::string(NRTRACK_TEST_DATA_DIR) + "/ulog/sample_appended_multiple.ulg",
                      fuzz_seeds(40));
}

TEST(Fuzz, RandomBytesOnSyntheticLogs) {
  const SyncedLog base = synced_log(30);
  for (uint32_t seed = 0; seed < fuzz_seeds(3000); ++seed) {
    std::mt19937 rng(seed);
    std::vector<uint8_t> bytes = base.bytes;
    const int edits = 1 + static_cast<int>(rng() % 16);
    for (int i = 0; i < edits; ++i) {
      const size_t at = rng() % bytes.size();
      switch (rng() % 4) {
        case 0:
          bytes[at] = static_cast<uint8_t>(rng());
          break;
        case 1:
          bytes.insert(bytes.begin() + static_cast<std::ptrdiff_t>(at),
                       static_cast<uint8_t>(rng()));
          break;
        case 2:
          bytes.erase(bytes.begin() + static_cast<std::ptrdiff_t>(at));
          break;
        case 3:
          bytes[at] ^= 0x80;
          break;
      }
      if (bytes.size() < 20) break;
    }
    SCOPED_TRACE("seed " + std::to_string(seed));
    parse_and_touch(bytes);
  }
}

TEST(Fuzz, ValidHeaderThenNoise) {
  for (uint32_t seed = 0; seed < fuzz_seeds(200); ++seed) {
    std::mt19937 rng(seed);
    TestLogWriter w;
    w.format("a_s:uint64_t timestamp;float[3] v;");
    w.add_subscription(0, 1, "a_s");
    const size_t noise = 1 + rng() % 5000;
    for (size_t i = 0; i < noise; ++i) {
      // Noise biased toward bytes that look like message types and small sizes.
      const uint32_t r = rng();
      w.bytes().push_back(r % 3 == 0 ? static_cast<uint8_t>("DLASFIMPQROCB"[r % 13])
                                     : static_cast<uint8_t>(r >> 8));
    }
    parse_and_touch(w.bytes());
  }
}

}  // namespace
}  // namespace nrtrack::ulog
