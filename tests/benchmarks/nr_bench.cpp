// SPDX-License-Identifier: BSD-3-Clause
// nr_bench.cpp — what one NR tick costs, and where: the vehicle model (f and jvp through the C
// vtable, as the controller calls it), the Jacobian inverse and whole steps on the paper configs.
#include "in_process_vehicle.hpp"
#include "jacobian_inverse.hpp"
#include "nr_controller.hpp"
#include "paper_configs.hpp"
#include "test_reference.hpp"

#include <benchmark/benchmark.h>

#include <array>

namespace nrtrack::nr {
namespace {

using testing::Blimp;
using testing::Quadrotor;

const double kBlimpState[12] = {0.01, -0.02, 0.005, 0.01, 0.004, -0.01,
                                0.7,  0.1,   -1.3,  0.05, 0.02,  0.3};
const double kBlimpInput[4] = {0.01, -0.02, 0.05, 0.0002};
const double kQuadState[9] = {0.1, -0.2, -0.7, 0.3, -0.1, 0.05, 0.05, -0.04, 0.3};
const double kQuadInput[4] = {15.5, 0.1, -0.2, 0.3};

template <class V>
void model_f(benchmark::State& state, const double* x0, const double* u) {
  V v;
  const sdk::Vehicle vehicle = v.vehicle();
  std::array<double, 32> x{}, xdot{};
  std::copy(x0, x0 + vehicle.nx(), x.begin());
  for (auto _ : state) {
    vehicle.f(x.data(), u, xdot.data());
    benchmark::DoNotOptimize(xdot);
    x[0] += 1e-12;  // a fresh input each time
  }
}

// jvp with k = state.range(0) tangents: 4 for J alone, 5 with the blimp's rate direction.
template <class V>
void model_jvp(benchmark::State& state, const double* x0, const double* u) {
  V v;
  const sdk::Vehicle vehicle = v.vehicle();
  const int k = static_cast<int>(state.range(0));
  std::array<double, 32> x{}, xdot{};
  std::array<double, 32 * 16> dx{}, dxdot{};
  std::array<double, 16 * 16> du{};
  std::copy(x0, x0 + vehicle.nx(), x.begin());
  for (int j = 0; j < k; ++j) {
    for (int i = 0; i < vehicle.nx(); ++i) dx[j * vehicle.nx() + i] = 1e-3 * (i + j);
    if (j < vehicle.nu()) du[j * vehicle.nu() + j] = 1.0;
  }
  for (auto _ : state) {
    vehicle.jvp(x.data(), u, k, dx.data(), du.data(), xdot.data(), dxdot.data());
    benchmark::DoNotOptimize(dxdot);
    x[0] += 1e-12;
  }
}

void BM_BlimpF(benchmark::State& s) { model_f<Blimp>(s, kBlimpState, kBlimpInput); }
void BM_BlimpJvp(benchmark::State& s) { model_jvp<Blimp>(s, kBlimpState, kBlimpInput); }
void BM_QuadrotorF(benchmark::State& s) { model_f<Quadrotor>(s, kQuadState, kQuadInput); }
void BM_QuadrotorJvp(benchmark::State& s) { model_jvp<Quadrotor>(s, kQuadState, kQuadInput); }
BENCHMARK(BM_BlimpF);
BENCHMARK(BM_BlimpJvp)->Arg(4)->Arg(5)->Arg(16);
BENCHMARK(BM_QuadrotorF);
BENCHMARK(BM_QuadrotorJvp)->Arg(4)->Arg(5);

void BM_JacobianInverse4x4(benchmark::State& state) {
  JacobianInverse inverse({});
  ChannelMatrix J(4, 4);
  J << 0.009969, -0.209529, -0.537173, -0.021191, 0.017251, 0.536498, -0.203476, 0.020424,
      -0.185459, 0.047370, -0.065269, 0.000806, 0.0, -0.063309, 0.046493, 0.810449;
  ChannelVector b(4), phi(4);
  b << 0.1, -0.2, 0.05, 0.3;
  for (auto _ : state) {
    benchmark::DoNotOptimize(inverse.apply(J, b, phi));
    benchmark::DoNotOptimize(phi);
    J(0, 0) += 1e-15;
  }
}
BENCHMARK(BM_JacobianInverse4x4);

// Whole ticks: the controller steps from a fixed state (so every tick does the same work) with
// the reference a circle.
template <class V>
void nr_step(benchmark::State& state, const NrConfig& config, const double* x0) {
  V v;
  NrController controller(config, v.vehicle());
  testing::TestReference ref(4, testing::circle_horz(0.8, 0.1));
  const sdk::Reference reference(ref.c());
  std::array<double, 32> x{};
  std::array<double, 16> u{};
  std::copy(x0, x0 + v.vehicle().nx(), x.begin());
  controller.reset(0.0, x.data(), nullptr);
  double t = 0.0;
  for (auto _ : state) {
    controller.step(t, x.data(), reference, u.data());
    benchmark::DoNotOptimize(u);
    t += controller.period();
    if (t > 10.0) {  // keep the held input near the start: same work on every tick
      state.PauseTiming();
      controller.reset(0.0, x.data(), nullptr);
      t = 0.0;
      state.ResumeTiming();
    }
  }
}

void BM_NrStepBlimpPaper(benchmark::State& s) {  // RK4 120 x 0.01 s + rate term (end state)
  nr_step<Blimp>(s, testing::blimp_paper_config(), kBlimpState);
}
void BM_NrStepBlimpPaperRateBySensitivity(benchmark::State& s) {  // the rate as a 5th tangent
  NrConfig c = testing::blimp_paper_config();
  c.rate_term_method = RateTermMethod::kSensitivity;
  nr_step<Blimp>(s, c, kBlimpState);
}
void BM_NrStepBlimpRk4Coarse(benchmark::State& s) {  // RK4 12 x 0.1 s + rate term
  NrConfig c = testing::blimp_paper_config();
  c.predictor_step_s = 0.1;
  nr_step<Blimp>(s, c, kBlimpState);
}
void BM_NrStepBlimpFiniteDifference(benchmark::State& s) {
  NrConfig c = testing::blimp_paper_config();
  c.jacobian = JacobianMethod::kFiniteDifference;
  nr_step<Blimp>(s, c, kBlimpState);
}
void BM_NrStepQuadrotorPaper(benchmark::State& s) {  // Euler 8 x 0.1 s
  nr_step<Quadrotor>(s, testing::quadrotor_paper_config(), kQuadState);
}
void BM_NrStepQuadrotorRk4(benchmark::State& s) {  // RK4 16 x 0.05 s
  NrConfig c = testing::quadrotor_paper_config();
  c.predictor = Integrator::kRk4;
  c.predictor_step_s = 0.05;
  nr_step<Quadrotor>(s, c, kQuadState);
}
BENCHMARK(BM_NrStepBlimpPaper)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_NrStepBlimpPaperRateBySensitivity)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_NrStepBlimpRk4Coarse)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_NrStepBlimpFiniteDifference)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_NrStepQuadrotorPaper)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_NrStepQuadrotorRk4)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace nrtrack::nr
