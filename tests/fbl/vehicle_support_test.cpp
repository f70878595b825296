// SPDX-License-Identifier: BSD-3-Clause
// vehicle_support_test.cpp — which vehicles FblController accepts: the blimp, and not the
// quadrotor (yaw rate driven directly by the body-rate input), with a message saying why.
#include "fbl_controller.hpp"
#include "in_process_vehicles.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace nrtrack::fbl {
namespace {

TEST(FblVehicleSupport, AcceptsTheBlimp) {
  testing::BlimpVehicle blimp;
  FblController ctrl(FblConfig{}, blimp.vehicle());
  EXPECT_DOUBLE_EQ(ctrl.period(), 0.025);
}

TEST(FblVehicleSupport, RefusesTheQuadrotorClearly) {
  testing::QuadrotorVehicle quad;
  try {
    FblController ctrl(FblConfig{}, quad.vehicle());
    FAIL() << "the quadrotor was accepted";
  } catch (const std::invalid_argument& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("relative degree 1"), std::string::npos) << msg;
    EXPECT_NE(msg.find("'psi'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("quadrotor"), std::string::npos) << msg;
  }
  FblConfig plain;
  plain.cbf = false;  // not a barrier problem: the outputs themselves do not fit
  EXPECT_THROW(FblController(plain, quad.vehicle()), std::invalid_argument);
}

TEST(FblVehicleSupport, RefusesAnEmptyInputBox) {
  testing::BlimpVehicle blimp;
  FblConfig c;
  c.input_box = true;
  c.input_lower[2] = 1.0;
  c.input_upper[2] = -1.0;
  try {
    FblController ctrl(c, blimp.vehicle());
    FAIL() << "an empty box was accepted";
  } catch (const sdk::ParamError& e) {
    EXPECT_EQ(e.key, "input_lower");
  }
}

}  // namespace
}  // namespace nrtrack::fbl
