// SPDX-License-Identifier: BSD-3-Clause
// step() must not allocate (abi.h). Every predictor and inverse path is stepped inside an
// allocation-counting window (tests/allocation_counter).
#include "allocation_counter.hpp"
#include "in_process_vehicle.hpp"
#include "nr_controller.hpp"
#include "paper_configs.hpp"
#include "test_reference.hpp"

#include <gtest/gtest.h>

namespace nrtrack::nr {
namespace {

using testing::Blimp;
using testing::Quadrotor;
using testing::TestReference;

template <class Vehicle>
long allocations_in_steps(const Vehicle& vehicle, const NrConfig& config, const double* x0,
                          int nx) {
  NrController controller(config, vehicle.vehicle());
  TestReference ref(4, testing::circle_horz(0.8, 0.1));
  const sdk::Reference reference(ref.c());
  double x[32], u[16];
  for (int i = 0; i < nx; ++i) x[i] = x0[i];
  controller.reset(0.0, x, nullptr);
  controller.step(0.0, x, reference, u);  // warm-up outside the window
  allocation_counter::Window window;
  for (int n = 1; n <= 20; ++n) {
    x[0] += 1e-3;
    controller.step(n * controller.period(), x, reference, u);
  }
  return window.close();
}

const double kBlimpState[12] = {0.01, -0.02, 0.0, 0.01, 0.0, -0.01, 0.7, 0.1, -1.3, 0.05, 0.02, 0.3};
const double kQuadState[9] = {0.1, 0.0, -0.7, 0.2, 0.0, 0.0, 0.02, -0.03, 0.1};

// Where the counter test's allocations escape to, so the compiler cannot elide them.
void* volatile g_sink = nullptr;

TEST(NoAllocation, CounterSeesEveryForm) {
  struct alignas(64) Wide {
    double v[8];
  };
  allocation_counter::Window window;
  auto* a = new double[3];
  g_sink = a;
  auto* b = new double(1.0);
  g_sink = b;
  auto* c = new Wide;  // the aligned form
  g_sink = c;
  const long n = window.close();
  delete[] a;
  delete b;
  delete c;
  EXPECT_EQ(n, 3);
}

TEST(NoAllocation, BlimpPaperConfig) {
  Blimp blimp;
  EXPECT_EQ(allocations_in_steps(blimp, testing::blimp_paper_config(), kBlimpState, 12), 0);
}

TEST(NoAllocation, BlimpFiniteDifferences) {
  Blimp blimp;
  NrConfig c = testing::blimp_paper_config();
  c.jacobian = JacobianMethod::kFiniteDifference;
  EXPECT_EQ(allocations_in_steps(blimp, c, kBlimpState, 12), 0);
}

TEST(NoAllocation, QuadrotorPaperConfig) {
  Quadrotor quad;
  EXPECT_EQ(allocations_in_steps(quad, testing::quadrotor_paper_config(), kQuadState, 9), 0);
}

TEST(NoAllocation, DampedPseudoInverse) {
  // A threshold of 1 sends every tick through the SVD path.
  Quadrotor quad;
  NrConfig c = testing::quadrotor_paper_config();
  c.singular_threshold = 1.0;
  EXPECT_EQ(allocations_in_steps(quad, c, kQuadState, 9), 0);
}

}  // namespace
}  // namespace nrtrack::nr
