// step() must not allocate (abi.h). This binary's global operator new counts calls while a
// window is open; every predictor and inverse path is stepped inside one.
#include "in_process_vehicle.hpp"
#include "nr_controller.hpp"
#include "paper_configs.hpp"
#include "test_reference.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};

void* counted_allocation(std::size_t n, std::size_t alignment) {
  if (g_counting.load(std::memory_order_relaxed)) ++g_allocations;
  if (n == 0) n = 1;
  void* p = alignment > alignof(std::max_align_t)
                ? std::aligned_alloc(alignment, (n + alignment - 1) / alignment * alignment)
                : std::malloc(n);
  if (!p) throw std::bad_alloc();
  return p;
}
}  // namespace

void* operator new(std::size_t n) { return counted_allocation(n, 0); }
void* operator new[](std::size_t n) { return counted_allocation(n, 0); }
void* operator new(std::size_t n, std::align_val_t a) {
  return counted_allocation(n, static_cast<std::size_t>(a));
}
void* operator new[](std::size_t n, std::align_val_t a) {
  return counted_allocation(n, static_cast<std::size_t>(a));
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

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
  g_allocations = 0;
  g_counting = true;
  for (int n = 1; n <= 20; ++n) {
    x[0] += 1e-3;
    controller.step(n * controller.period(), x, reference, u);
  }
  g_counting = false;
  return g_allocations;
}

const double kBlimpState[12] = {0.01, -0.02, 0.0, 0.01, 0.0, -0.01, 0.7, 0.1, -1.3, 0.05, 0.02, 0.3};
const double kQuadState[9] = {0.1, 0.0, -0.7, 0.2, 0.0, 0.0, 0.02, -0.03, 0.1};

TEST(NoAllocation, CounterWorks) {
  g_allocations = 0;
  g_counting = true;
  auto* p = new double[3];
  g_counting = false;
  delete[] p;
  EXPECT_EQ(g_allocations, 1);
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
