// SPDX-License-Identifier: BSD-3-Clause
// identify_test.cpp — `nrtrack identify` on synthetic flights: a blimp with known yaw gain,
// damping, command delay and net force, flown closed loop with measurement noise and held
// samples; the fit recovers each within its stated tolerance, and the twin of the flight on the
// identified vehicle flies it again.
#include "../cli/run_json.hpp"
#include "../replay/four_state_log.hpp"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

namespace {

using Json = nlohmann::json;

// Every `every`-th data row repeats the previous row's states (the logger held its sample), as
// 2.5-50 % of the paper's blimp rows do.
void hold_samples(const std::string& path, int every) {
  std::ifstream in(path);
  std::stringstream out;
  std::string line, previous;
  int row = 0;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line[0] == 't') {
      out << line << "\n";
      continue;
    }
    if (row > 0 && row % every == 0) {
      // Columns 1..12 (vx .. psi) from the previous row, the rest (t, commands, reference) its own.
      std::vector<std::string> a, b;
      std::stringstream sa(line), sb(previous);
      for (std::string c; std::getline(sa, c, ',');) a.push_back(c);
      for (std::string c; std::getline(sb, c, ',');) b.push_back(c);
      for (size_t i = 1; i <= 12 && i < a.size() && i < b.size(); ++i) a[i] = b[i];
      std::string joined;
      for (size_t i = 0; i < a.size(); ++i) joined += (i ? "," : "") + a[i];
      line = joined;
    }
    out << line << "\n";
    previous = line;
    ++row;
  }
  in.close();
  write_text(path, out.str());
}

// The synthetic blimp: the nominal model with the yaw channel changed.
const char* const kPlant =
    "plugin: blimp\n"
    "yaw_torque_gain: 2.0\n"
    "damping: [0.0125, 0.0125, 0.048, 0.000862, 0.000862, 0.0003]\n";

std::string synthetic_flight(const std::string& name) {
  const std::string plant = scratch_path("identify_plant.yaml"), log = scratch_path(name);
  write_text(plant, kPlant);
  const auto r = nrtrack("simulate -t circle_horz_spin --plant " + plant +
                         " --config nr-blimp-hardware --wind 0.003,0,0.02 --input-delay 75 "
                         "--noise 0.0005 --seed 2 --log " + log);
  EXPECT_EQ(r.code, 0) << r.err;
  hold_samples(log, 5);
  return log;
}

double quantity(const Json& fit, const std::string& name) {
  for (const auto& q : fit["quantities"])
    if (q["name"] == name) return q["fitted"].get<double>();
  ADD_FAILURE() << "no quantity " << name;
  return 0;
}

TEST(Identify, RecoversTheYawChannelDelayAndNetForceOfASyntheticFlight) {
  const std::string log = synthetic_flight("identify_synthetic.csv"), out = scratch_path("identify_fit.yaml");
  const Json fit = json_of(nrtrack("identify " + log + " --vehicle blimp --out " + out + " --json"));
  ASSERT_TRUE(fit.is_object());
  EXPECT_NEAR(quantity(fit, "yaw_torque_gain"), 2.0, 0.1);    // 5 %
  EXPECT_NEAR(quantity(fit, "damping[5]"), 3e-4, 0.6e-4);     // 20 %
  EXPECT_NEAR(quantity(fit, "delay"), 0.075, 0.0125);         // one sub-step
  EXPECT_NEAR(quantity(fit, "bias tau_z"), 0.0, 2e-5);        // 2 % of the bound
  const auto& force = fit["flights"][0]["force_n"];
  EXPECT_NEAR(force[0].get<double>(), 0.003, 0.001);
  EXPECT_NEAR(force[2].get<double>(), 0.02, 0.002);          // 10 %
  EXPECT_EQ(fit["flights"][0]["held_rows"].get<int>(), 1921 / 5);
  // The fit explains the yaw the nominal vehicle does not.
  EXPECT_LT(fit["residuals"]["fitted"]["yaw"].get<double>(), 0.5 * fit["residuals"]["nominal"]["yaw"].get<double>());

  // The file is a complete vehicle that simulate takes, with the fitted values.
  const auto sim = nrtrack("simulate -t circle_horz --plant " + out + " --duration 2 --json");
  EXPECT_EQ(sim.code, 0) << sim.err;
  const std::string text = slurp(out);
  EXPECT_NE(text.find("\nplugin: blimp\n"), std::string::npos);
  EXPECT_NE(text.find("\ninput_upper: ["), std::string::npos);

  // The twin on the identified vehicle, with its delay, flies the flight again.
  const Json twin = json_of(nrtrack("replay " + log + " --twin --json --twin-set plant=" + out +
                                    " --twin-set input-delay=" + std::to_string(quantity(fit, "delay") * 1e3) +
                                    " --twin-set noise=0.0005"));
  EXPECT_NEAR(twin["twin_ratio"]["rmse_blimp"].get<double>(), 1.0, 0.05);
}

TEST(Identify, RecoversTheQuadrotorsMassAndThrustLagFromItsFourStates) {
  // The hardware quadrotor's controller on a heavier vehicle whose thrust lags the command by a
  // first-order 0.1 s (the plant's input_lag), behind the twins' 50 ms delay (which the recipe
  // holds), measurement noise in the loop; logged as the paper's loggers do, x, y, z, yaw and the
  // commands. The mass comes back to 10 g, the lag to 10 %.
  const std::string full = scratch_path("identify_quadrotor_full.csv"), log = scratch_path("identify_quadrotor.csv");
  const auto sim = nrtrack("simulate --vehicle quadrotor_hw --plant quadrotor_hw --plant-set mass=2.1 "
                           "--plant-set input_lag=0.1,0,0,0 -t circle_horz --input-delay 50 --noise 0.0005 "
                           "--seed 4 --log " + full);
  ASSERT_EQ(sim.code, 0) << sim.err;
  write_four_state_log(full, log);
  const Json fit = json_of(nrtrack("identify " + log + " --json"));  // the vehicle from the log: quadrotor_hw
  ASSERT_TRUE(fit.is_object());
  EXPECT_EQ(fit["vehicle"], "quadrotor");
  EXPECT_NEAR(quantity(fit, "mass"), 2.1, 0.01);
  EXPECT_NEAR(quantity(fit, "input_lag[0]"), 0.1, 0.01);
  EXPECT_EQ(quantity(fit, "delay"), 0.05);  // held
  EXPECT_LT(fit["residuals"]["fitted"]["z"].get<double>(), 0.1 * fit["residuals"]["nominal"]["z"].get<double>());
  EXPECT_TRUE(fit["residuals"]["fitted"]["yaw"].is_null());  // not scored: the body rates are inputs
}

TEST(Identify, SameFlightsSameFit) {
  const std::string log = synthetic_flight("identify_repeat.csv");
  const auto a = nrtrack("identify " + log + " --json -j 1"), b = nrtrack("identify " + log + " --json -j 2");
  ASSERT_EQ(a.code, 0) << a.err;
  EXPECT_EQ(a.out, b.out);  // the threads change nothing
}

}  // namespace
