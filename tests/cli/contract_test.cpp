// contract_test.cpp — the CLI contract of the README, table-driven: every bad input exits with its
// code and one `error:` line free of control bytes, writes no output file, and leaves its inputs
// as they were; figures computed from nothing are null/n/a, never 0.
#include "run_command.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <vector>

namespace {

namespace fs = std::filesystem;

struct BadInput {
  const char* args;     // after the binary; {out} is the output path, {in} the input file
  int code;
  const char* message;  // part of the error line
};

size_t error_lines(const std::string& err) {
  size_t n = 0;
  for (size_t p = err.find("error: "); p != std::string::npos; p = err.find("error: ", p + 1)) ++n;
  return n;
}

bool has_control_bytes(const std::string& s) {
  for (unsigned char c : s)
    if ((c < 0x20 && c != '\n' && c != '\t') || c == 0x7F) return true;
  return false;
}

std::string expand(std::string s, const std::string& out, const std::string& in) {
  for (auto [key, value] : {std::pair<std::string, std::string>{"{out}", out}, {"{in}", in}})
    for (size_t p; (p = s.find(key)) != std::string::npos;) s.replace(p, key.size(), value);
  return s;
}

TEST(Contract, EveryBadInputExitsWithItsCodeAndOneCleanErrorLine) {
  const std::string in = scratch_path("contract_in.csv");
  write_text(in, "t,x,y,z,yaw\n0,0,0,-1,0\n5,1,0,-1,0\n");
  const std::vector<BadInput> cases = {
      // parse errors: exit 2, never CLI11's own codes
      {"simulate --speed abc", 2, "--speed"},
      {"simulate --bogus", 2, "--bogus"},
      {"nosuchcmd", 2, "unknown command 'nosuchcmd'"},
      {"tune", 2, "nrtrack tune: a command is required"},
      {"codegen --float --double --out {out}", 2, "--vehicle is required"},
      // tune options
      {"tune alpha --vehicle quadrotor --channel bogus --csv {out}", 2,
       "--channel 'bogus': expected all, a channel name (thrust, p, q, r)"},
      {"tune alpha --vehicle quadrotor --from 2 --to 1 --csv {out}", 2, "need 0 < --from < --to"},
      {"tune alpha --vehicle quadrotor --write {out}", 2, "--write goes with --optimize"},
      {"tune alpha --vehicle quadrotor --optimize --algorithm simplex --write {out}", 2,
       "--algorithm 'simplex'"},
      {"tune alpha --vehicle quadrotor --plot /nonexistent/dir/a.svg", 3, "is not writable"},
      // invalid numbers
      {"simulate --duration 0 --log {out}", 2, "--duration must be a positive, finite time"},
      {"simulate --duration -1 --log {out}", 2, "--duration"},
      {"simulate --duration inf --log {out}", 2, "--duration"},
      {"simulate --duration nan --log {out}", 2, "--duration"},
      {"simulate --plant-step 0 --log {out}", 2, "--plant-step"},
      {"simulate --gust nan --log {out}", 2, "--gust must be a finite force"},
      {"simulate --input-delay nan --log {out}", 2, "--input-delay"},
      {"simulate --speed 0 --log {out}", 2, "--speed"},
      // options that cannot act are refused, not ignored
      {"simulate --cushion 2 --log {out}", 2, "--cushion applies to the quadrotor trajectories"},
      {"simulate --vehicle quadrotor -t {in} --speed 2 --log {out}", 2, "--speed does not apply to a trajectory file"},
      // bounded work
      {"simulate --duration 1e9 --log {out}", 2, "shorten --duration"},
      {"simulate --plant-step 1e-9 --log {out}", 2, "lengthen --plant-step"},
      // files: never an input, never two outputs in one, unwritable is exit 3 before the work
      {"simulate --vehicle quadrotor -t {in} --log {in}", 2, "is one of the inputs"},
      {"simulate --log {out} --plot {out}", 2, "name the same file"},
      {"simulate --log /nonexistent/dir/run.csv", 3, "is not writable"},
      {"replay {in} --commands-csv {in} --controller nr", 2, "is one of the inputs"},
      // the right source named
      {"simulate --vehicle quadrotor --plant-set mass=-1 --log {out}", 2, "--plant-set: key 'mass'"},
      {"simulate --vehicle-set bogus=1 --log {out}", 2, "--vehicle-set: key 'bogus'"},
      // hostile bytes are escaped
      {"simulate -t \"$(printf 'bad\\033]0;title\\007.csv')\"", 2, "bad\\x1B]0;title\\x07.csv"},
  };
  for (const auto& c : cases) {
    const std::string out = scratch_path("contract_out.csv");
    fs::remove(out);
    const std::string before = slurp(in);
    const std::string args = expand(c.args, out, in);
    const auto r = nrtrack(args);
    EXPECT_EQ(r.code, c.code) << args << "\n" << r.err;
    EXPECT_EQ(error_lines(r.err), 1u) << args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << args << "\n" << r.err;
    EXPECT_FALSE(has_control_bytes(r.err)) << args;
    EXPECT_FALSE(fs::exists(out)) << args << ": an output appeared";
    EXPECT_EQ(slurp(in), before) << args << ": the input changed";
  }
}

TEST(Contract, HelpStillExitsZero) {
  for (const char* args : {"--help", "simulate --help", "tune alpha --help", "--version"}) {
    const auto r = nrtrack(args);
    EXPECT_EQ(r.code, 0) << args;
    EXPECT_EQ(r.err, "") << args;
  }
}

TEST(Contract, FiguresFromNothingAreNullNotZero) {
  // A log with only its header: no figure, exit 1.
  const std::string log = scratch_path("contract_header_only.log");
  write_text(log, slurp(std::string(NRTRACK_TEST_DATA_DIR) + "/blimp/official_NR_CH.log").substr(0, 600));
  std::string header = slurp(log);
  header = header.substr(0, header.find('\n') + 1);
  write_text(log, header);
  const auto r = nrtrack("replay " + log + " --json");
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_EQ(r.out.find("\"rmse_blimp\":0"), std::string::npos) << r.out;
  // A diverged run reports no tracking figures (its partial ones are no result).
  const auto d = nrtrack("simulate --vehicle quadrotor --set alpha=2000 --json");
  EXPECT_EQ(d.code, 1);
  EXPECT_NE(d.out.find("\"rmse_position_m\":null"), std::string::npos) << d.out;
  EXPECT_NE(d.out.find("\"reason\":\"the run stopped early"), std::string::npos) << d.out;
  // A run shorter than the cushion has no clipped figure, with the reason.
  const auto s = nrtrack("simulate --vehicle quadrotor --duration 2 --json");
  EXPECT_EQ(s.code, 0) << s.err;
  EXPECT_NE(s.out.find("\"rmse_position_clipped_m\":null"), std::string::npos) << s.out;
  EXPECT_NE(s.out.find("\"clipped_reason\":\"no row in the tracked window"), std::string::npos) << s.out;
  const auto table = nrtrack("simulate --vehicle quadrotor --duration 2");
  EXPECT_NE(table.out.find("n/a (no row in the tracked window"), std::string::npos) << table.out;
}

TEST(Contract, JsonIsValidUtf8WhateverTheNames) {
  const std::string traj = scratch_path("contract_\xff.csv");  // the run is named after the file
  write_text(traj, "t,x,y,z,yaw\n0,0,0,-1,0\n5,1,0,-1,0\n");
  const auto r = nrtrack("simulate --vehicle quadrotor -t '" + traj + "' --json");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out.find('\xff'), std::string::npos);
  EXPECT_NE(r.out.find("\xEF\xBF\xBD"), std::string::npos);  // U+FFFD in its place
}

}  // namespace

namespace {

TEST(Contract, WritingToADeviceWritesThroughItAndLeavesItADevice) {
  // Renaming a finished temporary over /dev/null would replace the device with a file.
  const auto s = nrtrack("simulate --vehicle quadrotor --duration 1 --log /dev/null --json");
  EXPECT_EQ(s.code, 0) << s.err;
  EXPECT_TRUE(std::filesystem::is_character_file("/dev/null"));
}

}  // namespace

namespace {

TEST(Contract, ALogRecordsItsOptionsAndRerunRepeatsItByteForByte) {
  // --latency 0 (a deterministic compute model) makes the log byte-identical from run to run.
  const std::string a = scratch_path("contract_rerun_a.csv"), b = scratch_path("contract_rerun_b.csv");
  ASSERT_EQ(nrtrack("simulate --vehicle quadrotor -t helix --duration 12 --noise 0.001 --seed 9 "
                    "--gust 0.05 --set alpha=20,20,20,10 --plant quadrotor_hw --latency 0 --log " + a).code, 0);
  const std::string log = slurp(a);
  for (const char* key : {"# option.noise: [\"0.001\"]", "# option.seed: [\"9\"]", "# option.gust: [\"0.05\"]",
                          "# option.set: [\"alpha=20,20,20,10\"]", "# option.plant: [\"quadrotor_hw\"]"})
    EXPECT_NE(log.find(key), std::string::npos) << key;
  ASSERT_EQ(nrtrack("simulate --rerun " + a + " --log " + b).code, 0);
  EXPECT_EQ(slurp(b), log);
  // Options given with --rerun apply on top.
  ASSERT_EQ(nrtrack("simulate --rerun " + a + " --seed 10 --log " + b).code, 0);
  EXPECT_NE(slurp(b), log);
  EXPECT_NE(slurp(b).find("# option.seed: [\"10\"]"), std::string::npos);
}

}  // namespace
