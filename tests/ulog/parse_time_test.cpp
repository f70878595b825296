// SPDX-License-Identifier: BSD-3-Clause
// parse_time_test.cpp — parse time of the sample log and of a synthetic 4 MB log.
//
// Prints the median of several runs (docs/ulog.md quotes them from a Release build). Nothing
// here asserts a time: timings are reported, correctness is what passes or fails.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>

#include "nrtrack/ulog/ulog.hpp"
#include "test_log_writer.hpp"

namespace nrtrack::ulog {
namespace {

#if defined(NDEBUG) && !defined(__SANITIZE_ADDRESS__) && !defined(__OPTIMIZE_SIZE__)
constexpr bool kTimed = true;
#else
constexpr bool kTimed = false;
#endif
// Enough runs for a stable median where it is asserted; a few elsewhere (sanitizer builds are
// 100x slower and only need the code paths).
constexpr int kRuns = kTimed ? 31 : 3;

template <class F>
double median_ms(int runs, F&& f) {
  std::vector<double> ms;
  for (int i = 0; i < runs; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    ms.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(ms.begin(), ms.end());
  return ms[ms.size() / 2];
}

// About 4 MB: a dozen topics of 4..59 floats each, round robin, a sync every 100 samples.
std::vector<uint8_t> synthetic_log() {
  test::TestLogWriter w;
  w.flag_bits();
  for (int t = 0; t < 12; ++t) {
    std::string format = "topic" + std::to_string(t) + "_s:uint64_t timestamp;";
    format +=
        "float[" + std::to_string(4 + 5 * t) + "] values;uint8_t status;uint8_t[3] _padding0;";
    w.format(format);
  }
  for (int t = 0; t < 12; ++t)
    w.add_subscription(0, static_cast<uint16_t>(t), "topic" + std::to_string(t) + "_s");
  uint64_t now = 0;
  for (int i = 0; w.size() < (size_t{4} << 20); ++i) {
    const int t = i % 12;
    test::Payload p;
    p.add(now += 250);
    for (int k = 0; k < 4 + 5 * t; ++k) p.add(static_cast<float>(i + k));
    p.add(static_cast<uint8_t>(i));
    w.data(static_cast<uint16_t>(t), p.bytes());
    if (i % 100 == 0) w.sync();
  }
  return w.bytes();
}

// `path` (optional) also times load_log(path): file read included, samples not copied.
void time_parse(const std::string& label, const std::vector<uint8_t>& bytes,
                const std::string& path = {}) {
  DataHandler ignore_all;
  const double framing = median_ms(kRuns, [&] { Reader(ignore_all).parse(bytes); });
  const double from_memory = median_ms(kRuns, [&] { (void)load_log(bytes); });
  const double from_file = path.empty() ? 0.0 : median_ms(kRuns, [&] { (void)load_log(path); });
  std::printf(
      "[ parse time ] %s (%.2f MB), median of %d: reader alone %.2f ms, "
      "load_log(bytes) %.2f ms",
      label.c_str(), static_cast<double>(bytes.size()) / 1e6, kRuns, framing, from_memory);
  if (!path.empty()) std::printf(", load_log(path) %.2f ms", from_file);
  std::printf("\n");
  ::testing::Test::RecordProperty(label + "_ms", std::to_string(from_memory));
}

TEST(ParseTime, SampleLog) {
  const std::string path = std::string(NRTRACK_TEST_DATA_DIR) + "/ulog/sample_log_small.ulg";
  time_parse("sample_log_small.ulg", read_file_bytes(path), path);
}

TEST(ParseTime, SyntheticFourMegabyteLog) {
  const std::vector<uint8_t> bytes = synthetic_log();
  const LogContainer log = load_log(bytes);
  ASSERT_TRUE(log.errors().empty());
  ASSERT_EQ(log.topics().size(), 12u);
  time_parse("synthetic 4 MB", bytes);
}

}  // namespace
}  // namespace nrtrack::ulog
