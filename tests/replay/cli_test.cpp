// SPDX-License-Identifier: BSD-3-Clause
// cli_test.cpp — `nrtrack replay` end to end: the built binary on the shipped logs and on
// damaged copies, checking exit codes, the table, the JSON and the files it writes.
#include "temp_files.hpp"

#include <nrtrack/runlog/run_log.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <sys/wait.h>

namespace nrtrack {
namespace {

using testing::data_file;
using testing::slurp;
using testing::TempDir;

const std::string kBinary = std::string(NRTRACK_BINARY_DIR) + "/bin/nrtrack";

struct CommandResult {
  int code = -1;
  std::string out, err;
};

// Runs `nrtrack <args>` with stdout and stderr captured to files.
CommandResult nrtrack(const std::string& args) {
  static TempDir dir;
  const std::string out = dir.file("stdout"), err = dir.file("stderr");
  const std::string command = "'" + kBinary + "' " + args + " >'" + out + "' 2>'" + err + "'";
  const int status = std::system(command.c_str());
  CommandResult r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

std::string quoted(const std::string& path) { return "'" + path + "'"; }

void expect_contains(const std::string& text, const std::string& part) {
  EXPECT_NE(text.find(part), std::string::npos) << "expected '" << part << "' in:\n" << text;
}

// Braces and brackets outside strings balance, and the text is one object: a cheap check that
// the JSON is well formed without a JSON library.
bool balanced_json_object(const std::string& s) {
  int depth = 0;
  bool in_string = false, escaped = false;
  for (char c : s) {
    if (in_string) {
      if (escaped) escaped = false;
      else if (c == '\\') escaped = true;
      else if (c == '"') in_string = false;
      continue;
    }
    if (c == '"') in_string = true;
    else if (c == '{' || c == '[') ++depth;
    else if (c == '}' || c == ']') --depth;
    if (depth < 0) return false;
  }
  return depth == 0 && !s.empty() && s.front() == '{';
}

class ReplayCli : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::filesystem::exists(kBinary)) GTEST_SKIP() << "binary not built: " << kBinary;
  }
};

TEST_F(ReplayCli, BlimpTablePrintsThePapersRmse) {
  const CommandResult r = nrtrack("replay " + quoted(data_file("blimp/official_NR_CH.log")));
  ASSERT_EQ(r.code, 0) << r.err;
  expect_contains(r.out, "RMSE                  0.07866");
  expect_contains(r.out, "format blimp-csv, vehicle blimp, controller nr, platform hardware");
  expect_contains(r.out, "compute time       68.491 +- 10.684 ms");
}

TEST_F(ReplayCli, BlimpJson) {
  const CommandResult r = nrtrack("replay --json " + quoted(data_file("blimp/official_NMPC_CH.log")));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(balanced_json_object(r.out)) << r.out;
  for (const char* key : {"\"log\":", "\"format\":\"blimp-csv\"", "\"vehicle\":\"blimp\"", "\"rows\":1313",
                          "\"duration_s\":", "\"metadata\":{", "\"metrics\":{\"available\":true",
                          "\"compute\":{", "\"paper\":{\"rule\":\"docs/replay.md#blimp-rmse-rule\"",
                          "\"rmse_blimp\":0.1407537128", "\"compute_mean_ms\":58.66512493",
                          "\"compute_std_ms\":15.6649647"})
    expect_contains(r.out, key);
}

TEST_F(ReplayCli, QuadJsonHasBothPaperFigures) {
  const CommandResult r = nrtrack("replay --json " + quoted(data_file("quad/nr_comp_0_quad_CH.log")));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(balanced_json_object(r.out));
  expect_contains(r.out, "\"rmse_quad_clipped\":0.1790241998");
  expect_contains(r.out, "\"rmse_quad_with_transients\":0.1782845334");
  expect_contains(r.out, "\"compute_mean_ms\":3.782263931");
  expect_contains(r.out, "\"reference_lead_s\":0.8");
}

TEST_F(ReplayCli, UlogWithoutSetpointsSaysSo) {
  const CommandResult r = nrtrack("replay --json " + quoted(data_file("ulog/sample_appended_multiple.ulg")));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(balanced_json_object(r.out));
  expect_contains(r.out, "\"format\":\"ulog\"");
  expect_contains(r.out, "\"rows\":95");
  expect_contains(r.out, "\"metrics\":{\"available\":false,\"reason\":\"the log has no position setpoint samples");
  const CommandResult table = nrtrack("replay " + quoted(data_file("ulog/sample_log_small.ulg")));
  ASSERT_EQ(table.code, 0) << table.err;
  // Its only setpoint topic holds no usable local position setpoint.
  expect_contains(table.out, "not available: the log's position_setpoint_triplet (1 sample) gives no local "
                             "position setpoint during the logged flight");
}

TEST_F(ReplayCli, UlogTopics) {
  const CommandResult r = nrtrack("replay --topics --json " + quoted(data_file("ulog/sample_appended_multiple.ulg")));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(balanced_json_object(r.out));
  expect_contains(r.out, "{\"name\":\"vehicle_local_position\",\"multi_id\":0,\"count\":95}");
  expect_contains(r.out, "{\"name\":\"actuator_outputs\",\"multi_id\":1,\"count\":96}");
  expect_contains(r.out, "\"info\":{");
  expect_contains(r.out, "\"ver_hw\":\"PX4FMU_V4PRO\"");
  expect_contains(r.out, "\"dropouts\":{\"count\":0");
  const CommandResult table = nrtrack("replay --topics " + quoted(data_file("ulog/sample_log_small.ulg")));
  ASSERT_EQ(table.code, 0) << table.err;
  expect_contains(table.out, "vehicle_local_position");
  // A CSV has no topics.
  const CommandResult csv = nrtrack("replay --topics " + quoted(data_file("quad/mpc_CH.log")));
  EXPECT_EQ(csv.code, 2);
  expect_contains(csv.err, "--topics lists the topics of a PX4 ULog");
}

TEST_F(ReplayCli, PlotsForEveryKindOfLog) {
  TempDir dir;
  for (const std::string& log : {data_file("blimp/official_NR_CH.log"), data_file("quad/mpc_CH.log"),
                                 data_file("ulog/sample_log_small.ulg")}) {
    for (const char* ext : {".svg", ".html"}) {
      const std::string out = dir.file(std::filesystem::path(log).stem().string() + ext);
      const CommandResult r = nrtrack("replay --plot " + quoted(out) + " " + quoted(log));
      ASSERT_EQ(r.code, 0) << log << ": " << r.err;
      const std::string text = slurp(out);
      if (std::string(ext) == ".svg") {
        EXPECT_EQ(text.rfind("<svg xmlns=\"http://www.w3.org/2000/svg\"", 0), 0u);
        EXPECT_NE(text.find("</svg>"), std::string::npos);
      } else {
        EXPECT_EQ(text.rfind("<!DOCTYPE html>", 0), 0u);
        EXPECT_EQ(text.find("<script"), std::string::npos);  // nothing to fetch or run
        EXPECT_NE(text.find("<svg"), std::string::npos);
      }
      EXPECT_EQ(text.find("nan"), std::string::npos) << "non-finite coordinates in " << out;
    }
  }
}

TEST_F(ReplayCli, PlotToAnUnwritableFolderIsAnOutputFailure) {
  const CommandResult r = nrtrack("replay --plot /nonexistent/folder/x.svg " + quoted(data_file("quad/mpc_CH.log")));
  EXPECT_EQ(r.code, 3);
  expect_contains(r.err, "/nonexistent/folder/x.svg");
}

TEST_F(ReplayCli, OwnLogRoundTrip) {
  TempDir dir;
  runlog::RunLog log;
  log.metadata = {{"vehicle", "blimp"}, {"controller", "nr"}, {"period_s", "0.025"}};
  log.state_names = {"vx", "vy", "vz", "wx", "wy", "wz", "x", "y", "z", "phi", "theta", "psi"};
  log.input_names = {"fx", "fy", "fz", "tau_z"};
  log.output_state = {6, 7, 8, 11};
  log.input_lo = {-0.035, -0.035, -0.4, -0.001};
  log.input_hi = {0.035, 0.035, 0.4, 0.001};
  // x is off by 0.1 m on every row, everything else on the reference: combined RMSE 0.1.
  for (int r = 0; r < 40; ++r) {
    log.t.push_back(0.025 * r);
    std::vector<double> x(12, 0.0);
    x[6] = 0.9;
    x[8] = -1.3;
    log.x.insert(log.x.end(), x.begin(), x.end());
    log.u.insert(log.u.end(), {0, 0, 0, 0});
    log.ref.insert(log.ref.end(), {0.8, 0, -1.3, 0});
    log.solve_ns.push_back(1000 * (r + 1));
    log.flags.push_back(runlog::kControllerTick);
  }
  runlog::write_csv(log, dir.file("run.csv"));
  const CommandResult r = nrtrack("replay --json " + quoted(dir.file("run.csv")));
  ASSERT_EQ(r.code, 0) << r.err;
  expect_contains(r.out, "\"format\":\"nrtrack\"");
  expect_contains(r.out, "\"rows\":40");
  expect_contains(r.out, "\"rmse_combined\":0.1");
  expect_contains(r.out, "\"rmse_blimp\":0.1");
  // Rows 5..40 hold 5..40 us: mean 22.5 us = 0.0225 ms.
  expect_contains(r.out, "\"compute_mean_ms\":0.0225");
}

// --- damaged logs: exit code 2 and a message naming the file and the spot

TEST_F(ReplayCli, BadCsvLogs) {
  TempDir dir;
  const std::string text = slurp(data_file("quad/mpc_CH.log"));
  const size_t line3 = text.find('\n', text.find('\n') + 1) + 1;  // start of data row 2
  const size_t cell2 = text.find(',', line3) + 1, cell3 = text.find(',', cell2);   // its 'x' cell
  struct Case {
    std::string name, content, expected;
  };
  const std::vector<Case> cases = {
      {"empty.log", "", "empty file"},
      {"cut.log", text.substr(0, line3 + 40), "line 3 (data row 2): truncated last row"},
      {"cell.log", text.substr(0, cell2) + "oops" + text.substr(cell3),
       "line 3 (data row 2), column 2 'x': expected a number, found 'oops'"},
      {"column.log", "time,x,y,z,yaw,throttle,roll_rate,pitch_rate,yaw_rate,x_ref,y_ref,z_ref,mpc_time\n1,2,3,4,5,6,7,8,9,10,11,12,13\n",
       "missing required column 'yaw_ref'"},
      {"binary.log", std::string("\x01\x02\x00\x03", 4), "binary data"},
  };
  for (const Case& c : cases) {
    const std::string path = dir.write(c.name, c.content);
    const CommandResult r = nrtrack("replay " + quoted(path));
    EXPECT_EQ(r.code, 2) << c.name << ": " << r.out;
    expect_contains(r.err, path);
    expect_contains(r.err, c.expected);
    EXPECT_TRUE(r.out.empty()) << c.name;
  }
  const CommandResult missing = nrtrack("replay /no/such/log.csv");
  EXPECT_EQ(missing.code, 2);
  expect_contains(missing.err, "/no/such/log.csv");
}

// Message boundaries of a ULog file image: the 16-byte header, then [size u16][type u8][payload].
std::vector<size_t> message_offsets(const std::string& bytes) {
  std::vector<size_t> offsets;
  size_t pos = 16;
  while (pos + 3 <= bytes.size()) {
    offsets.push_back(pos);
    const size_t size = static_cast<uint8_t>(bytes[pos]) | (static_cast<size_t>(static_cast<uint8_t>(bytes[pos + 1])) << 8);
    pos += 3 + size;
  }
  return offsets;
}

TEST_F(ReplayCli, BadULogs) {
  TempDir dir;
  const std::string good = slurp(data_file("ulog/sample_log_small.ulg"));
  const std::vector<size_t> offsets = message_offsets(good);
  ASSERT_GT(offsets.size(), 100u);

  std::string magic = good;
  magic[5] = 0x7f;
  const std::string magic_path = dir.write("magic.ulg", magic);
  CommandResult r = nrtrack("replay " + quoted(magic_path));
  EXPECT_EQ(r.code, 2);
  expect_contains(r.err, magic_path + ": byte 4: bad ULog magic");

  // A data-section message whose size field claims 65535 bytes.
  std::string corrupt = good;
  const size_t victim = offsets[offsets.size() / 2];
  corrupt[victim] = static_cast<char>(0xff);
  corrupt[victim + 1] = static_cast<char>(0xff);
  const std::string corrupt_path = dir.write("size.ulg", corrupt);
  r = nrtrack("replay " + quoted(corrupt_path));
  EXPECT_EQ(r.code, 2);
  expect_contains(r.err, corrupt_path + ": byte ");
  expect_contains(r.err, "--allow-damaged");
  // With --allow-damaged the readable part is replayed.
  r = nrtrack("replay --allow-damaged --json " + quoted(corrupt_path));
  EXPECT_EQ(r.code, 0) << r.err;
  expect_contains(r.out, "\"warnings\":[\"byte ");

  // The file cut inside a message header.
  const std::string cut_path = dir.write("cut.ulg", good.substr(0, offsets[offsets.size() * 2 / 3] + 2));
  r = nrtrack("replay " + quoted(cut_path));
  EXPECT_EQ(r.code, 2);
  expect_contains(r.err, cut_path + ": byte ");

  // A header cut short is fatal even with --allow-damaged.
  const std::string header_path = dir.write("header.ulg", good.substr(0, 10));
  r = nrtrack("replay --allow-damaged " + quoted(header_path));
  EXPECT_EQ(r.code, 2);
  expect_contains(r.err, header_path);
}

// --- model fit and counterfactual: need the vehicle and controller plugins of this build

bool plugins_built() {
  return std::filesystem::exists(std::string(NRTRACK_PLUGIN_DIR) + "/libnrtrack_blimp.so") &&
         std::filesystem::exists(std::string(NRTRACK_PLUGIN_DIR) + "/libnrtrack_nr.so");
}

TEST_F(ReplayCli, ModelFitOnTheBlimp) {
  if (!plugins_built()) GTEST_SKIP() << "plugins not built";
  const CommandResult r = nrtrack("replay --json --model-fit --fit-stride 10 " + quoted(data_file("blimp/official_NR_CH.log")));
  ASSERT_EQ(r.code, 0) << r.err;
  expect_contains(r.out, "\"model_fit\":{\"available\":true,\"vehicle\":\"blimp\",\"lookahead_s\":1.2");
  expect_contains(r.out, "\"outputs\":{\"x\":{\"mean\":");
}

TEST_F(ReplayCli, ModelFitNeedsTheFullState) {
  if (!plugins_built()) GTEST_SKIP() << "plugins not built";
  const CommandResult r = nrtrack("replay --model-fit " + quoted(data_file("quad/mpc_CH.log")));
  ASSERT_EQ(r.code, 0) << r.err;
  expect_contains(r.out, "not available: the log holds 4 state values per row (x, y, z, yaw)");
}

TEST_F(ReplayCli, CounterfactualNrOnTheNmpcFlight) {
  if (!plugins_built()) GTEST_SKIP() << "plugins not built";
  TempDir dir;
  const std::string csv = dir.file("commands.csv");
  const CommandResult r = nrtrack("replay --json --controller nr --commands-csv " + quoted(csv) + " " +
                        quoted(data_file("blimp/official_NMPC_CH.log")));
  ASSERT_EQ(r.code, 0) << r.err;
  expect_contains(r.out, "\"counterfactual\":{\"controller\":\"nr\"");
  expect_contains(r.out, "\"inputs\":{\"fx\":{\"logged_mean\":");
  const std::string commands = slurp(csv);
  EXPECT_EQ(commands.rfind("t,logged_fx,logged_fy,logged_fz,logged_tauz,nr_fx,nr_fy,nr_fz,nr_tauz,step_us\n", 0), 0u);
  EXPECT_EQ(std::count(commands.begin(), commands.end(), '\n'), 1314);
}

// The mapping example of docs/replay.md, taken from the page itself so the two cannot drift: a
// log in centimetres whose reference (plain column names, so in its states' units) is 1 cm off
// in x reads as 0.0100 m of position RMSE.
TEST_F(ReplayCli, TheDocsMappingExampleReadsAsDocumented) {
  const std::string page = slurp(std::string(NRTRACK_SOURCE_DIR) + "/docs/replay.md");
  const size_t section = page.find("### Column mapping (`mapped-csv`)");
  ASSERT_NE(section, std::string::npos);
  const size_t begin = page.find("```yaml\n", section) + 8, end = page.find("```", begin);
  ASSERT_LT(begin, end);
  const std::string mapping = page.substr(begin, end - begin);
  ASSERT_NE(mapping.find("unit: cm"), std::string::npos) << mapping;
  TempDir dir;
  std::string csv = "t_us,px,py,pz,heading,T,px_sp,py_sp,pz_sp,heading_sp,solve_ms,notes\n";
  for (int k = 0; k <= 100; ++k) {
    const int east = 100 + k;  // cm
    csv += std::to_string(k * 10000) + "," + std::to_string(east) + ",200,150,90,10," +
           std::to_string(east + 1) + ",200,150,90,1.5,ok\n";
  }
  const std::string log = dir.write("flight.csv", csv), map = dir.write("mapping.yaml", mapping);
  const auto r = nrtrack("replay " + quoted(log) + " --mapping " + quoted(map) + " --json");
  ASSERT_EQ(r.code, 0) << r.err;
  expect_contains(r.out, "\"format\":\"mapped-csv\"");
  const size_t at = r.out.find("\"rmse_position_m\":");
  ASSERT_NE(at, std::string::npos) << r.out;
  EXPECT_NEAR(std::stod(r.out.substr(at + 18)), 0.0100, 1e-9) << r.out;
  const size_t yaw = r.out.find("\"rmse_yaw_rad\":");
  ASSERT_NE(yaw, std::string::npos);
  EXPECT_NEAR(std::stod(r.out.substr(yaw + 15)), 0.0, 1e-12) << r.out;
}

}  // namespace
}  // namespace nrtrack
