// step_allocation_test.cpp — step() must not allocate (the ABI's rule for a control tick):
// counts operator new calls around steps, with the barriers binding and the QP relaxing.
#include "fbl_controller.hpp"
#include "in_process_vehicles.hpp"
#include "paper_trajectories.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

namespace {
std::atomic<bool> counting{false};
std::atomic<long> allocations{0};
}  // namespace

// Replaces the global allocation functions of this test binary only. GCC 12 flags the
// malloc/free pairing of a replaced operator new/delete wherever it inlines them; the pairing is
// the standard way to replace them, so that warning is silenced here.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif
void* operator new(std::size_t n) {
  if (counting) ++allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace nrtrack::fbl {
namespace {

TEST(FblStep, DoesNotAllocate) {
  testing::BlimpVehicle blimp;
  FblConfig c;
  c.roll_limit = c.pitch_limit = 0.03;
  c.input_box = true;
  FblController ctrl(c, blimp.vehicle());
  testing::PaperTrajectory traj("fig8_horz", {0.8, 0.0, -1.3});
  const nrtrack_reference ref = traj.as_reference();
  double x[12] = {0.05, -0.04, 0.02, 0.3, -0.2, 0.1, 0.3, 0.2, -1.0, 0.029, -0.029, 0.4};
  double u[4] = {0, 0, 0, 0};
  ctrl.reset(0.0, x, u);
  counting = true;
  for (int k = 0; k < 200; ++k) {
    x[9] = (k % 2 ? 1 : -1) * 0.0299;  // near the roll limit, rolling outwards
    ctrl.step(0.025 * k, x, sdk::Reference(ref), u);
  }
  counting = false;
  EXPECT_EQ(allocations.load(), 0);
  nrtrack_counter counters[4];
  ctrl.counters(counters, 4);
  EXPECT_GT(counters[0].value, 0);  // the barrier QP was exercised
}

}  // namespace
}  // namespace nrtrack::fbl
