// SPDX-License-Identifier: BSD-3-Clause
// regression_test.cpp — every file under regressions/<target>/ (inputs a fuzzer crashed on) and
// seeds/<target>/ (the hand-written seeds), run through its target's input function: the same
// code the fuzzer ran, so a fixed crash that comes back fails here, in every build, clang or
// not. One test per file, named after it.
#include "fuzz_files.hpp"
#include "inputs.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

namespace nrtrack::fuzz {
namespace {

namespace fs = std::filesystem;

struct InputFile {
  std::string kind;  // "regressions" or "seeds"
  const Target* target;
  fs::path path;
};

std::vector<InputFile> input_files() {
  std::vector<InputFile> out;
  for (const char* kind : {"regressions", "seeds"})
    for (const Target& target : targets()) {
      const fs::path dir = testing::fuzz_file(kind, target.name, "");
      if (!fs::is_directory(dir)) continue;
      std::vector<fs::path> files;
      for (const auto& entry : fs::directory_iterator(dir))
        if (entry.is_regular_file()) files.push_back(entry.path());
      std::sort(files.begin(), files.end());
      for (const auto& f : files) out.push_back({kind, &target, f});
    }
  return out;
}

// What ctest shows next to the test: the file, not the struct's bytes.
void PrintTo(const InputFile& f, std::ostream* os) { *os << f.path.string(); }

std::string test_name(const ::testing::TestParamInfo<InputFile>& info) {
  std::string name = info.param.kind + "_" + info.param.target->name + "_" + info.param.path.filename().string();
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return name;
}

class FuzzInput : public ::testing::TestWithParam<InputFile> {};

TEST_P(FuzzInput, RunsCleanly) {
  const std::string bytes = testing::file_bytes(GetParam().path);
  EXPECT_NO_THROW(GetParam().target->run(Bytes(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size())))
      << GetParam().path;
}

INSTANTIATE_TEST_SUITE_P(Files, FuzzInput, ::testing::ValuesIn(input_files()), test_name);
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(FuzzInput);

TEST(FuzzInputs, SplitAtTheSeparatorLine) {
  const auto bytes = [](std::string_view s) {
    return Bytes(reinterpret_cast<const uint8_t*>(s.data()), s.size());
  };
  EXPECT_EQ(split_input(bytes("a: 1\n#--8<--\nx,y\n")), std::make_pair(std::string("a: 1\n"), std::string("x,y\n")));
  EXPECT_EQ(split_input(bytes("a: 1\n#--8<--")), std::make_pair(std::string("a: 1\n"), std::string()));
  EXPECT_EQ(split_input(bytes("#--8<--\nx")), std::make_pair(std::string(), std::string("x")));
  EXPECT_EQ(split_input(bytes("a #--8<--\n")), std::make_pair(std::string("a #--8<--\n"), std::string()));
}

}  // namespace
}  // namespace nrtrack::fuzz
