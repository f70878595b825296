// SPDX-License-Identifier: BSD-3-Clause
// sdk::ParamTable and Params::choice_as: the schema a table publishes, the config it reads back,
// and a choice whose names and enum values disagree failing loudly.
#include <nrtrack/sdk/param_table.hpp>

#include <gtest/gtest.h>

#include <array>
#include <cstring>
#include <vector>

namespace nrtrack::sdk {
namespace {

enum class Mode { kSlow, kFast, kOff };

struct Config {
  double rate_hz = 40.0;
  int steps = 13;
  bool wrap = true;
  Mode mode = Mode::kFast;
  std::vector<double> gains{1.0};
  std::array<double, 2> box{-1.0, 2.0};
};

const double kLimits[] = {3.0, 4.0};

const ParamTable kTable{{
    field(&Config::rate_hz, "rate_hz", 0.1, 1e5, "Hz", "control rate"),
    field(&Config::steps, "steps", 1, 100, "", "horizon steps"),
    flag(&Config::wrap, "wrap", "wrap angles"),
    // Deliberately not in enum order: the value is read by name.
    choice(&Config::mode, "mode",
           {{"off", Mode::kOff}, {"fast", Mode::kFast}, {"slow", Mode::kSlow}}, "what to do"),
    field(&Config::gains, "gains", 0.0, 1e6, "1/s", "one per output"),
    field(&Config::box, "box", -10.0, 10.0, "N", "input box"),
    unbound<Config>(
        {"limits", NRTRACK_PARAM_REAL, 2, kLimits, 2, 0.0, 9.0, nullptr, "m", "read elsewhere"}),
}};

// The host's values for `c`: what the table writes, as nrtrack_param_value views.
struct Values {
  explicit Values(const Config& c) {
    for (int i = 0; i < kTable.size(); ++i) storage.push_back(kTable.values(i, c));
    for (const auto& v : storage) views.push_back({v.data(), static_cast<int>(v.size())});
  }
  Params params() const { return Params(kTable.specs(), kTable.size(), views.data()); }
  std::vector<std::vector<double>> storage;
  std::vector<nrtrack_param_value> views;
};

TEST(ParamTable, PublishesTheSchemaWithTheStructDefaults) {
  const auto& s = kTable.specs();
  ASSERT_EQ(sizeof(s) / sizeof(s[0]), 7u);
  EXPECT_STREQ(s[0].key, "rate_hz");
  EXPECT_EQ(s[0].type, NRTRACK_PARAM_REAL);
  EXPECT_EQ(s[0].count, 1);
  EXPECT_EQ(s[0].defaults[0], 40.0);
  EXPECT_EQ(s[0].max, 1e5);
  EXPECT_STREQ(s[0].unit, "Hz");
  EXPECT_STREQ(s[0].help, "control rate");
  EXPECT_EQ(s[1].type, NRTRACK_PARAM_INT);
  EXPECT_EQ(s[1].defaults[0], 13.0);
  EXPECT_EQ(s[2].type, NRTRACK_PARAM_BOOL);
  EXPECT_EQ(s[2].max, 1.0);
  EXPECT_EQ(s[3].type, NRTRACK_PARAM_CHOICE);
  EXPECT_STREQ(s[3].choices, "off|fast|slow");
  EXPECT_EQ(s[3].max, 2.0);
  EXPECT_EQ(s[3].defaults[0], 1.0);  // fast
  EXPECT_EQ(s[4].count, 0);
  EXPECT_EQ(s[4].default_count, 1);
  EXPECT_EQ(s[5].count, 2);
  EXPECT_EQ(s[5].defaults[1], 2.0);
  EXPECT_EQ(s[6].default_count, 2);
  EXPECT_EQ(s[6].defaults[1], 4.0);
  EXPECT_STREQ(s[6].unit, "m");
}

TEST(ParamTable, ReadsBackEveryMember) {
  Config c;
  c.rate_hz = 25.0;
  c.steps = 7;
  c.wrap = false;
  c.mode = Mode::kSlow;
  c.gains = {3.0, 4.0, 5.0};
  c.box = {-0.5, 0.5};
  const Values v(c);
  EXPECT_EQ(v.storage[3], std::vector<double>{2.0});  // "slow" is the third name
  const Config read = kTable.read(v.params());
  EXPECT_EQ(read.rate_hz, 25.0);
  EXPECT_EQ(read.steps, 7);
  EXPECT_FALSE(read.wrap);
  EXPECT_EQ(read.mode, Mode::kSlow);
  EXPECT_EQ(read.gains, c.gains);
  EXPECT_EQ(read.box, c.box);
}

// A schema with its choices in another order than the enum, read by name.
const double kSecond[] = {1.0};
const nrtrack_param_spec kSpecs[] = {
    {"mode", NRTRACK_PARAM_CHOICE, 1, kSecond, 1, 0, 2, "off|slow|fast", "", "help"}};

Mode read_mode(double index, std::initializer_list<Choice<Mode>> names) {
  const double value[] = {index};
  const nrtrack_param_value values[] = {{value, 1}};
  return Params(kSpecs, 1, values).choice_as<Mode>("mode", names);
}

TEST(ChoiceAs, ReadsByNameWhateverTheOrder) {
  const std::initializer_list<Choice<Mode>> names = {
      {"slow", Mode::kSlow}, {"fast", Mode::kFast}, {"off", Mode::kOff}};
  EXPECT_EQ(read_mode(0, names), Mode::kOff);
  EXPECT_EQ(read_mode(1, names), Mode::kSlow);
  EXPECT_EQ(read_mode(2, names), Mode::kFast);
}

TEST(ChoiceAs, FailsWhenASchemaChoiceHasNoValue) {
  try {
    read_mode(1, {{"slow", Mode::kSlow}, {"fast", Mode::kFast}});  // "off" missing, not chosen
    FAIL() << "no error";
  } catch (const ParamError& e) {
    EXPECT_EQ(e.key, "mode");
    EXPECT_NE(std::strstr(e.what(), "'off'"), nullptr) << e.what();
  }
}

TEST(ChoiceAs, FailsWhenTheCodeNamesAChoiceTheSchemaLacks) {
  EXPECT_THROW(read_mode(0, {{"off", Mode::kOff}, {"slow", Mode::kSlow}, {"fast", Mode::kFast},
                             {"turbo", Mode::kFast}}),
               ParamError);
}

}  // namespace
}  // namespace nrtrack::sdk
