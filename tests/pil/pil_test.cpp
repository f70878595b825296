// SPDX-License-Identifier: BSD-3-Clause
// `nrtrack simulate --pil COMMAND`: the generated pil program flies as the nr plugin does (host,
// double: the same commands every tick; Cortex-M4 under QEMU, float), the counts become compute
// time with --mcu-hz, and a process for another vehicle, one that dies or one that writes
// garbage fails with one clean error line (docs/simulate.md).
#include "c_toolchain.hpp"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>

namespace {

using namespace codegen_test;
using Json = nlohmann::json;

// The JSON object of a `simulate --json` run (stderr is in the text too).
Json summary(const CommandOutput& r) {
  const auto begin = r.text.find('{'), end = r.text.rfind('}');
  if (begin == std::string::npos || end == std::string::npos) return {};
  return Json::parse(r.text.substr(begin, end - begin + 1), nullptr, false);
}

Json fly(const std::string& args) {
  const auto r = nrtrack("simulate " + args + " --json");
  EXPECT_EQ(r.code, 0) << args << "\n" << r.text;
  const Json j = summary(r);
  if (j.is_discarded() || !j.contains("metrics")) {
    ADD_FAILURE() << args << ": no JSON\n" << r.text;
    return Json::object({{"metrics", {{"rmse_position_m", NAN}}}, {"compute", Json::object()}});
  }
  EXPECT_FALSE(j["diverged"].get<bool>()) << args;
  return j;
}

double rmse(const Json& j) { return j["metrics"]["rmse_position_m"].get<double>(); }

// A stand-in PIL program for the quadrotor: a fixed hover command and a fixed count per step.
// Arguments: COUNT [NX] [MODE] [FILE]; MODE die ends it after 5 steps (status 3), garbage answers
// the 6th step with a line holding an escape sequence, nan with a NaN command and rc 0, mute
// never says hello, orphan leaves a sleeping child behind (its pid in FILE), clamp answers every
// step with rc 16 (clamped into the limits: a success).
std::string fake_pil() {
  const std::string path = fresh_folder("pil_fake") + "/fake_pil.sh";
  write_text(path, R"(#!/bin/sh
count=$1; nx=${2:-9}; mode=${3:-ok}; n=0
if [ "$mode" = mute ]; then sleep 30; fi
if [ "$mode" = orphan ]; then sleep 300 & echo $! > "$4"; fi
echo "NRTRACK-PIL 1 fake $nx 4 4 0.01 0 0 cycles"
while read -r cmd rest; do
  case $cmd in
    R) echo "R 0" ;;
    S) n=$((n + 1))
       if [ "$mode" = die ] && [ $n -gt 5 ]; then exit 3; fi
       if [ "$mode" = garbage ] && [ $n -gt 5 ]; then printf 'U 0 oops \033[31mred\n'; continue; fi
       if [ "$mode" = nan ] && [ $n -gt 5 ]; then echo "U 0 $count 14.715 nan 0 0"; continue; fi
       if [ "$mode" = clamp ]; then echo "U 16 $count 14.715 0 0 0"; continue; fi
       echo "U 0 $count 14.715 0 0 0" ;;
  esac
done
)");
  run("chmod +x " + path);
  return path;
}

const std::string kQuadFlight = "--vehicle quadrotor --trajectory circle_horz";

TEST(ProcessorInTheLoop, HostDoubleFliesExactlyLikeTheNrPlugin) {
  const std::string dir = fresh_folder("pil_host") + "/gen";
  const auto generated = nrtrack("codegen --vehicle quadrotor --controller nr --target host --out " + dir);
  ASSERT_EQ(generated.code, 0) << generated.text;
  const auto built = run("make -s -C " + dir + " pil CC=" + c_compiler());
  ASSERT_EQ(built.code, 0) << built.text;

  const Json cpp = fly(kQuadFlight + " --controller nr");
  const Json pil = fly(kQuadFlight + " --pil " + dir + "/pil");
  EXPECT_GT(rmse(cpp), 1e-4);  // a real flight, not a hover at the reference
  // The same state and reference reach the same double arithmetic every tick.
  EXPECT_NEAR(rmse(pil), rmse(cpp), 1e-9);
  EXPECT_NEAR(pil["metrics"]["rmse_position_clipped_m"].get<double>(),
              cpp["metrics"]["rmse_position_clipped_m"].get<double>(), 1e-9);
  EXPECT_EQ(pil["controller"], "quadrotor_nr");
  EXPECT_EQ(pil["period_s"].get<double>(), cpp["period_s"].get<double>());
  const auto& counts = pil["compute"]["pil"];
  EXPECT_EQ(counts["unit"], "ns");
  EXPECT_EQ(counts["samples"], pil["compute"]["samples"]);
  EXPECT_GT(counts["median"].get<double>(), 0);
  EXPECT_GE(counts["max"].get<double>(), counts["median"].get<double>());
  EXPECT_TRUE(counts["mcu_hz"].is_null());
  // Without --mcu-hz the loop is instantaneous as by default; the times are the round trip's.
  EXPECT_EQ(pil["compute"]["source"], "measured");
  EXPECT_EQ(pil["compute"]["deadline_misses"], 0);
  if (std::getenv("NRTRACK_CODEGEN_REPORT"))
    std::printf("pil host: rmse %.12g m, nr plugin %.12g m; round trip median %.1f us, step %g ns\n",
                rmse(pil), rmse(cpp), pil["compute"]["median_us"].get<double>(),
                counts["median"].get<double>());
}

TEST(ProcessorInTheLoop, McuHzMakesTheCountsTheComputeTime) {
  const std::string fake = fake_pil();
  const std::string flight = kQuadFlight + " --duration 1";
  // 2500 cycles at 1 MHz: 2.5 ms a step, inside the 10 ms period.
  const Json fits = fly(flight + " --pil '" + fake + " 2500' --mcu-hz 1e6");
  EXPECT_EQ(fits["compute"]["source"], "emulated");
  EXPECT_DOUBLE_EQ(fits["compute"]["mean_us"].get<double>(), 2500.0);
  EXPECT_DOUBLE_EQ(fits["compute"]["max_us"].get<double>(), 2500.0);
  EXPECT_EQ(fits["compute"]["samples"], 101);  // ticks 0, 0.01, ..., 1 s
  EXPECT_EQ(fits["compute"]["deadline_misses"], 0);
  EXPECT_EQ(fits["compute"]["pil"]["median"], 2500);
  EXPECT_EQ(fits["compute"]["pil"]["unit"], "cycles");
  EXPECT_EQ(fits["compute"]["pil"]["mcu_hz"], 1e6);
  // 15000 cycles: 15 ms, so every step overruns into the next tick, which is missed.
  const Json overruns = fly(flight + " --pil '" + fake + " 15000' --mcu-hz 1e6");
  EXPECT_DOUBLE_EQ(overruns["compute"]["mean_us"].get<double>(), 15000.0);
  EXPECT_EQ(overruns["compute"]["samples"], 51);
  EXPECT_EQ(overruns["compute"]["deadline_misses"], 50);
  // Without --mcu-hz the counts are reported and the loop stays instantaneous.
  const Json plain = fly(flight + " --pil '" + fake + " 15000'");
  EXPECT_EQ(plain["compute"]["deadline_misses"], 0);
  EXPECT_EQ(plain["compute"]["pil"]["max"], 15000);
  EXPECT_TRUE(plain["compute"]["pil"]["mcu_hz"].is_null());
}

// One line of output, an error line.
void expect_one_error_line(const CommandOutput& r, const std::string& part) {
  EXPECT_EQ(std::count(r.text.begin(), r.text.end(), '\n'), 1) << r.text;
  EXPECT_EQ(r.text.rfind("error: ", 0), 0u) << r.text;
  EXPECT_NE(r.text.find(part), std::string::npos) << r.text;
}

TEST(ProcessorInTheLoop, AProcessForAnotherVehicleIsBadInput) {
  const auto r = nrtrack("simulate " + kQuadFlight + " --pil '" + fake_pil() + " 100 12'");
  EXPECT_EQ(r.code, 2) << r.text;
  expect_one_error_line(r, "is for 12 states, 4 inputs and 4 outputs; vehicle 'quadrotor' has 9, 4 and 4");
}

TEST(ProcessorInTheLoop, OptionsThatCannotActAreRefused) {
  const std::string pil = " --pil '" + fake_pil() + " 100'";
  for (const std::string extra : {" --controller nr", " --set alpha=1", " --config nr-quadrotor",
                                  " --latency 1 --mcu-hz 1e6", " --mcu-hz 0", " --pil-timeout -1"}) {
    const auto r = nrtrack("simulate " + kQuadFlight + pil + extra);
    EXPECT_EQ(r.code, 2) << extra << "\n" << r.text;
    EXPECT_EQ(r.text.rfind("error: ", 0), 0u) << extra << "\n" << r.text;
  }
  for (const std::string alone : {" --mcu-hz 1e6", " --pil-timeout 3"}) {
    const auto r = nrtrack("simulate " + kQuadFlight + alone);
    EXPECT_EQ(r.code, 2) << alone << "\n" << r.text;
    expect_one_error_line(r, "goes with --pil");
  }
}

TEST(ProcessorInTheLoop, AProcessThatDiesFailsTheRun) {
  const auto r = nrtrack("simulate " + kQuadFlight + " --pil '" + fake_pil() + " 100 9 die'");
  EXPECT_EQ(r.code, 1) << r.text;
  EXPECT_NE(r.text.find("error: controller failed at t = 0.05"), std::string::npos) << r.text;
  // Whichever nrtrack meets first, the ended output or the closed input (a busy machine decides),
  // the message says where and how the process ended.
  EXPECT_TRUE(r.text.find("pil process: its output ended after line 7 (it exited with status 3)") != std::string::npos ||
              r.text.find("pil process: it stopped reading its input after line 7 (it exited with status 3)") != std::string::npos)
      << r.text;
}

TEST(ProcessorInTheLoop, AProcessThatStopsReadingFailsTheRunWithoutASignal) {
  // It answers the reset and closes its input and output: the first step meets a closed socket
  // (EPIPE, or the reply never comes); nrtrack must report it, not die of SIGPIPE.
  const auto r = nrtrack("simulate " + kQuadFlight + " --pil \"echo 'NRTRACK-PIL 1 quiet 9 4 4 0.01 0 0 ns'; "
                         "read line; echo 'R 0'; exec 0<&- 1>&-; sleep 1\"");
  EXPECT_EQ(r.code, 1) << r.text;  // -1 would be a death by signal
  EXPECT_NE(r.text.find("error: controller failed at t = 0.000000 s: pil process: "), std::string::npos) << r.text;
}

TEST(ProcessorInTheLoop, GarbageFailsTheRunWithTheLineEscaped) {
  const auto r = nrtrack("simulate " + kQuadFlight + " --pil '" + fake_pil() + " 100 9 garbage'");
  EXPECT_EQ(r.code, 1) << r.text;
  EXPECT_NE(r.text.find("line 8: expected 'U rc count' and 4 inputs (the reply to a step), got "
                        "'U 0 oops \\x1B[31mred'"), std::string::npos) << r.text;
  EXPECT_EQ(r.text.find('\x1b'), std::string::npos) << "the escape reached the terminal";
}

// #21.9: a NaN command with rc 0 is the PIL program's failure, not a diverging plant.
TEST(ProcessorInTheLoop, ANonFiniteCommandIsTheProcessesFailure) {
  const auto r = nrtrack("simulate " + kQuadFlight + " --pil '" + fake_pil() + " 100 9 nan'");
  EXPECT_EQ(r.code, 1) << r.text;
  EXPECT_NE(r.text.find("error: controller failed at t = 0.05"), std::string::npos) << r.text;
  EXPECT_NE(r.text.find("pil process: line 8: the PIL process sent a non-finite command (u[1] in "
                        "'U 0 100 14.715 nan 0 0')"), std::string::npos) << r.text;
  EXPECT_EQ(r.text.find("diverge"), std::string::npos) << r.text;
}

// #21.11: a step clamped into its limits (rc 16) is a success, counted as the nr plugin counts it.
TEST(ProcessorInTheLoop, AClampedStepIsASuccessAndCounted) {
  const Json j = fly(kQuadFlight + " --duration 1 --pil '" + fake_pil() + " 100 9 clamp'");
  EXPECT_EQ(j["events"]["clamped"], j["compute"]["pil"]["samples"]) << j.dump();
  EXPECT_GT(j["events"]["clamped"].get<double>(), 50);
}

// #21.9: whatever the PIL command left running ends with the run, a successful one too.
TEST(ProcessorInTheLoop, TheProcessGroupEndsWithASuccessfulRun) {
  const std::string pid_file = fresh_folder("pil_orphan") + "/child.pid";
  const auto r = nrtrack("simulate " + kQuadFlight + " --duration 1 --pil '" + fake_pil() + " 100 9 orphan " +
                         pid_file + "'");
  ASSERT_EQ(r.code, 0) << r.text;
  const std::string pid = read_text(pid_file).substr(0, read_text(pid_file).find('\n'));
  ASSERT_FALSE(pid.empty());
  // Killed before nrtrack returned: gone, or a zombie its new parent has not reaped yet. SIGKILL
  // is sent before nrtrack returns, but a loaded kernel may take a moment to finish the exit: wait
  // up to 2 s for it (a child that outlived the run would still be sleeping then).
  auto ended = [&](std::string& stat) {
    stat = read_text("/proc/" + pid + "/stat");
    const auto state = stat.find(") ");
    return stat.empty() || (state != std::string::npos && stat[state + 2] == 'Z');
  };
  std::string stat;
  for (int i = 0; i < 100 && !ended(stat); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  EXPECT_TRUE(ended(stat)) << "the PIL's child " << pid << " outlived the run: " << stat;
}

TEST(ProcessorInTheLoop, SilenceTimesOutAndEndsTheProcess) {
  const auto start = std::chrono::steady_clock::now();
  const auto r = nrtrack("simulate " + kQuadFlight + " --pil '" + fake_pil() + " 100 9 mute' --pil-timeout 0.2");
  EXPECT_EQ(r.code, 1) << r.text;
  expect_one_error_line(r, "no line 1 within 0.2 s");
  // The sleeping child was killed, not waited for (its sleep is 30 s).
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 25.0);
}

TEST(ProcessorInTheLoop, NotAPilProgramFailsAtItsFirstLine) {
  const auto r = nrtrack("simulate " + kQuadFlight + " --pil 'echo hello; cat'");
  EXPECT_EQ(r.code, 1) << r.text;
  expect_one_error_line(r, "line 1: expected the hello");
}

// The generated step on QEMU's Cortex-M4 board, counted in instructions, flies like the C++
// controller; at 168 MHz its steps fit the period.
TEST(ProcessorInTheLoop, CortexM4UnderQemuTracksLikeTheNrPlugin) {
  if (const auto why = missing_tool({{"arm-none-eabi-gcc", "gcc-arm-none-eabi"}, {"qemu-system-arm", "qemu-system-arm"}});
      !why.empty())
    GTEST_SKIP() << why;
  if (run("arm-none-eabi-gcc -print-file-name=librdimon.a").text.find('/') == std::string::npos)
    GTEST_SKIP() << "needs librdimon.a (Debian package libnewlib-arm-none-eabi)";
  const std::string dir = fresh_folder("pil_m4") + "/gen";
  const auto generated = nrtrack("codegen --vehicle quadrotor --controller nr --float --target cortex-m4 --out " + dir);
  ASSERT_EQ(generated.code, 0) << generated.text;
  const auto built = run("make -s -C " + dir + " test size pil.elf");
  ASSERT_EQ(built.code, 0) << built.text;

  // 3 s from the start of the circle (no hover cushion), so the controller has work.
  const std::string flight = kQuadFlight + " --cushion 0 --duration 3";
  const Json m4 = fly(flight + " --pil 'make -s -C " + dir + " run-pil' --mcu-hz 168e6");
  // The C++ controller with the same compute time (each command acts at the plant step after it).
  const double step_ms = m4["compute"]["mean_us"].get<double>() * 1e-3;
  const Json cpp = fly(flight + " --controller nr --latency " + std::to_string(step_ms));
  EXPECT_GT(rmse(cpp), 1e-3);
  // Single precision against double, as in software in the loop (measured 6e-9 m apart).
  EXPECT_NEAR(rmse(m4), rmse(cpp), 1e-4);
  const auto& counts = m4["compute"]["pil"];
  EXPECT_EQ(counts["unit"], "instructions");
  EXPECT_GT(counts["median"].get<double>(), 1000);
  EXPECT_LT(counts["max"].get<double>(), 168e6 * 0.01);  // within the period at 168 MHz
  EXPECT_NEAR(m4["compute"]["mean_us"].get<double>(), counts["mean"].get<double>() / 168.0, 0.01);
  EXPECT_EQ(m4["compute"]["deadline_misses"], 0);
  if (std::getenv("NRTRACK_CODEGEN_REPORT"))
    std::printf("pil cortex-m4: rmse %.9g m, nr plugin %.9g m; %g instructions median, %g max\n",
                rmse(m4), rmse(cpp), counts["median"].get<double>(), counts["max"].get<double>());
}

TEST(ProcessorInTheLoop, AProcessWhosePeriodOutlastsTheRunIsRefused) {
  // #21.6: a hello with PERIOD_S 1e9 left a run without one command: every RMSE was 0.
  const std::string path = fresh_folder("pil_long_period") + "/slow_pil.sh";
  write_text(path, "#!/bin/sh\necho 'NRTRACK-PIL 1 slow 9 4 4 1e9 0 0 cycles'\nwhile read -r c rest; do echo 'R 0'; done\n");
  run("chmod +x " + path);
  const auto r = nrtrack("simulate " + kQuadFlight + " --pil " + path);
  EXPECT_EQ(r.code, 2) << r.text;
  expect_one_error_line(r, "is shorter than one control period");
}

}  // namespace
