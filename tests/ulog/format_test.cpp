// SPDX-License-Identifier: BSD-3-Clause
// format_test.cpp — format text, flattening (nesting, arrays, padding) and value printing.
#include "nrtrack/ulog/format.hpp"

#include <gtest/gtest.h>

#include <limits>

#include "nrtrack/ulog/value.hpp"

namespace nrtrack::ulog {
namespace {

FormatMap formats_of(std::initializer_list<std::string_view> texts) {
  FormatMap formats;
  for (std::string_view text : texts) {
    auto f = parse_format(text);
    EXPECT_TRUE(f.has_value()) << text;
    if (f) formats.emplace(f->name, *f);
  }
  return formats;
}

TEST(Format, ParsesFieldsArraysAndNestedTypes) {
  const auto f =
      parse_format("sensor_s:uint64_t timestamp;float[3] xyz;vec_s v;uint8_t[5] _padding0;");
  ASSERT_TRUE(f);
  EXPECT_EQ(f->name, "sensor_s");
  ASSERT_EQ(f->fields.size(), 4u);
  EXPECT_EQ(f->fields[0].basic, BasicType::UInt64);
  EXPECT_EQ(f->fields[1].array_size, 3u);
  EXPECT_TRUE(f->fields[1].is_array);
  EXPECT_FALSE(f->fields[2].basic.has_value());
  EXPECT_EQ(f->fields[2].type_name, "vec_s");
  EXPECT_TRUE(f->fields[3].is_padding());
}

TEST(Format, RejectsMalformedText) {
  std::string why;
  EXPECT_FALSE(parse_format("no colon here", &why));
  EXPECT_FALSE(parse_format(":float x;", &why));
  EXPECT_FALSE(parse_format("a:float;", &why));
  EXPECT_FALSE(parse_format("a:float[x] y;", &why));
  EXPECT_FALSE(parse_format("a:float[3 y;", &why));
  EXPECT_FALSE(why.empty());
  EXPECT_TRUE(parse_format("empty:"));
}

TEST(Format, FlattensNestedArraysWithPyulogNames) {
  const FormatMap formats = formats_of({
      "vec_s:float x;float y;",
      "esc_s:uint16_t rpm;uint8_t[2] _padding0;",
      "top_s:uint64_t timestamp;vec_s v;esc_s[2] esc;float[1] single;int8_t[3] _padding0;",
  });
  std::string why;
  const auto layout = flatten_format("top_s", formats, &why);
  ASSERT_TRUE(layout) << why;
  std::vector<std::string> paths;
  for (const auto& f : layout->fields) paths.push_back(f.path);
  // Nested padding stays (it is inside the struct); only the trailing one is dropped.
  EXPECT_EQ(paths,
            (std::vector<std::string>{"timestamp", "v.x", "v.y", "esc[0].rpm",
                                      "esc[0]._padding0[0]", "esc[0]._padding0[1]", "esc[1].rpm",
                                      "esc[1]._padding0[0]", "esc[1]._padding0[1]", "single"}));
  EXPECT_EQ(layout->fields[3].offset, 16u);
  EXPECT_EQ(layout->fields[6].offset, 20u);
  EXPECT_EQ(layout->fields[9].offset, 24u);
  EXPECT_EQ(layout->size, 28u);
  EXPECT_EQ(layout->full_size, 31u);
}

TEST(Format, RefusesMissingCyclicAndOversizedFormats) {
  std::string why;
  EXPECT_FALSE(flatten_format("a_s", formats_of({"a_s:b_s x;"}), &why));
  EXPECT_NE(why.find("b_s"), std::string::npos);
  EXPECT_FALSE(flatten_format("a_s", formats_of({"a_s:b_s x;", "b_s:a_s y;"}), &why));
  EXPECT_FALSE(flatten_format("a_s", formats_of({"a_s:a_s[2] self;"}), &why));
  EXPECT_FALSE(
      flatten_format("big_s", formats_of({"big_s:mid_s[1000] m;", "mid_s:double[1000] d;"}), &why));
  EXPECT_FALSE(flatten_format("nope", FormatMap{}, &why));
}

TEST(Format, RefusesDeepNesting) {
  FormatMap formats;
  for (int i = 0; i < 100; ++i) {
    const std::string name = std::string("t").append(std::to_string(i));
    const std::string text = name + std::string(":t").append(std::to_string(i + 1)) + " x;";
    formats.emplace(name, *parse_format(text));
  }
  formats.emplace("t100", *parse_format("t100:uint8_t leaf;"));
  std::string why;
  EXPECT_FALSE(flatten_format("t0", formats, &why));
  EXPECT_TRUE(flatten_format("t90", formats, &why)) << why;
}

TEST(TypeSpec, ParsesScalarsAndArrays) {
  auto s = parse_type_spec("char[40]");
  ASSERT_TRUE(s);
  EXPECT_EQ(s->basic, BasicType::Char);
  EXPECT_EQ(s->count, 40u);
  EXPECT_TRUE(parse_type_spec("char[0]"));
  EXPECT_FALSE(parse_type_spec("float[]"));
  EXPECT_FALSE(parse_type_spec("float[70000]"));
  EXPECT_FALSE(parse_type_spec("[3]"));
  EXPECT_FALSE(parse_type_spec(""));
  EXPECT_EQ(basic_type_size(BasicType::Double), 8u);
}

TEST(Value, PrintsLikePython) {
  EXPECT_EQ(python_float_repr(0.5), "0.5");
  EXPECT_EQ(python_float_repr(100.0), "100.0");
  EXPECT_EQ(python_float_repr(1e16), "1e+16");
  EXPECT_EQ(python_float_repr(1.5e16), "1.5e+16");
  EXPECT_EQ(python_float_repr(1e15), "1000000000000000.0");
  EXPECT_EQ(python_float_repr(0.0001), "0.0001");
  EXPECT_EQ(python_float_repr(0.00001), "1e-05");
  EXPECT_EQ(python_float_repr(-2.5e-7), "-2.5e-07");
  EXPECT_EQ(python_float_repr(-0.0), "-0.0");
  EXPECT_EQ(python_float_repr(static_cast<double>(0.1f)), "0.10000000149011612");
  EXPECT_EQ(python_float_repr(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_EQ(python_float_repr(1e300), "1e+300");
}

TEST(Value, DecodesTypedBytes) {
  const uint8_t i32[4] = {0xfe, 0xff, 0xff, 0xff};
  const Value v("int32_t", i32);
  EXPECT_EQ(v.as_int64(), -2);
  EXPECT_EQ(v.to_string(), "-2");
  const uint8_t text[3] = {'P', 'X', '4'};
  EXPECT_EQ(Value("char[3]", text).to_string(), "PX4");
  const uint8_t arr[3] = {1, 2, 3};
  const Value a("uint8_t[3]", arr);
  EXPECT_EQ(a.to_string(), "[1, 2, 3]");
  EXPECT_EQ(a.as_double(2), 3.0);
  EXPECT_THROW(a.as_double(3), std::out_of_range);
  const uint8_t b[1] = {1};
  EXPECT_EQ(Value("bool", b).to_string(), "True");
  EXPECT_THROW(Value("custom_s", b).as_double(), std::out_of_range);
}

}  // namespace
}  // namespace nrtrack::ulog
