// SPDX-License-Identifier: BSD-3-Clause
// The speed changes in nrtrack/dual.hpp (libs/autodiff) that the nr controller relies on: the
// SIMD lane storage for every N, and the inline sin/cos.
#include <nrtrack/dual.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace nrtrack {
namespace {

TEST(DualSincos, MatchesLibmToTwoUlp) {
  std::mt19937 g(1);
  std::uniform_real_distribution<double> wide(-1e4, 1e4), narrow(-4.0, 4.0);
  double worst = 0.0;
  auto check = [&](double a) {
    double s, c;
    dual_sincos(a, s, c);
    worst = std::max({worst, std::fabs(s - std::sin(a)), std::fabs(c - std::cos(a))});
  };
  for (int i = 0; i < 200000; ++i) check(i % 2 ? wide(g) : narrow(g));
  for (int k = -1000; k <= 1000; ++k) {  // around multiples of pi/4, where quadrants switch
    const double a = k * 0.78539816339744830962;
    check(a);
    check(std::nextafter(a, 1e9));
    check(std::nextafter(a, -1e9));
  }
  EXPECT_LT(worst, 4.5e-16);
}

TEST(DualSincos, LargeAndNonFiniteArgumentsFallBackToLibm) {
  for (double a : {1e5, -3e7, 1e300}) {
    double s, c;
    dual_sincos(a, s, c);
    EXPECT_EQ(s, std::sin(a));
    EXPECT_EQ(c, std::cos(a));
  }
  double s, c;
  dual_sincos(std::numeric_limits<double>::quiet_NaN(), s, c);
  EXPECT_TRUE(std::isnan(s) && std::isnan(c));
}

// Every operation of Dual<N> against the chain rule lane by lane, for lane layouts 1, 2, 3
// (2 + 1), 4, 5 (4 + 1), 7 (4 + 2 + 1) and 16.
template <int N>
void expect_lanes_follow_the_chain_rule() {
  std::mt19937 g(N);
  std::uniform_real_distribution<double> u(0.2, 1.5);
  Dual<N> a(u(g)), b(u(g));
  double da[N], db[N];
  for (int i = 0; i < N; ++i) {
    da[i] = u(g) - 0.8;
    db[i] = u(g) - 0.8;
    a.d[i] = da[i];
    b.d[i] = db[i];
  }
  Dual<N> s, c;
  sincos(a, s, c);
  const Dual<N> r = (a * b - 2.0 * b) / (a + 1.0) + s * c - atan2(a, b) + sqrt(b) * exp(a) +
                    log(b) - tan(a) + square(b) - 3.0 / b + (-a);
  const double av = a.v, bv = b.v;
  auto value = [](double x, double y) {
    return (x * y - 2 * y) / (x + 1) + std::sin(x) * std::cos(x) - std::atan2(x, y) +
           std::sqrt(y) * std::exp(x) + std::log(y) - std::tan(x) + y * y - 3 / y - x;
  };
  const double h = 1e-6;
  const double dfx = (value(av + h, bv) - value(av - h, bv)) / (2 * h);
  const double dfy = (value(av, bv + h) - value(av, bv - h)) / (2 * h);
  EXPECT_NEAR(r.v, value(av, bv), 1e-13);
  for (int i = 0; i < N; ++i) EXPECT_NEAR(r.d[i], dfx * da[i] + dfy * db[i], 1e-7) << N << " " << i;
}

TEST(DualLanes, EveryLayoutFollowsTheChainRule) {
  expect_lanes_follow_the_chain_rule<1>();
  expect_lanes_follow_the_chain_rule<2>();
  expect_lanes_follow_the_chain_rule<3>();
  expect_lanes_follow_the_chain_rule<4>();
  expect_lanes_follow_the_chain_rule<5>();
  expect_lanes_follow_the_chain_rule<7>();
  expect_lanes_follow_the_chain_rule<16>();
}

TEST(DualLanes, ConstantsHaveZeroTangentsAndLanesAreIndependent) {
  const Dual<5> k(2.5);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(k.d[i], 0.0);
  Dual<5> x(1.0);
  x.d[4] = 1.0;  // the scalar tail lane
  const Dual<5> y = x * x * x;
  for (int i = 0; i < 4; ++i) EXPECT_EQ(y.d[i], 0.0);
  EXPECT_DOUBLE_EQ(y.d[4], 3.0);
}

// load_duals / store_duals against the lane-by-lane definition, for lane layouts with and without
// full 4-lane heads and row counts with and without a remainder.
template <int N>
void expect_seed_blocks_round_trip(int n) {
  std::mt19937 g(17 * N + n);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> values(n), tangents(n * N);
  for (double& v : values) v = u(g);
  for (double& t : tangents) t = u(g);
  std::vector<Dual<N>> duals(n);
  load_duals(duals.data(), n, values.data(), tangents.data());
  for (int i = 0; i < n; ++i) {
    ASSERT_EQ(duals[i].v, values[i]);
    for (int j = 0; j < N; ++j) ASSERT_EQ(duals[i].d[j], tangents[j * n + i]) << N << " " << n;
  }
  for (auto& d : duals) d = d * 2.0;
  std::vector<double> v2(n), t2(n * N);
  store_duals(duals.data(), n, v2.data(), t2.data());
  for (int i = 0; i < n; ++i) ASSERT_EQ(v2[i], 2.0 * values[i]);
  for (int k = 0; k < n * N; ++k) ASSERT_EQ(t2[k], 2.0 * tangents[k]) << N << " " << n;
  store_duals(duals.data(), n, nullptr, t2.data());  // values are optional
  load_duals(duals.data(), n, values.data(), nullptr);  // no tangents: zero
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < N; ++j) ASSERT_EQ(duals[i].d[j], 0.0);
}

TEST(DualLanes, SeedBlocksRoundTrip) {
  for (int n : {1, 3, 4, 9, 12, 13}) {
    expect_seed_blocks_round_trip<1>(n);
    expect_seed_blocks_round_trip<2>(n);
    expect_seed_blocks_round_trip<3>(n);
    expect_seed_blocks_round_trip<4>(n);
    expect_seed_blocks_round_trip<5>(n);
    expect_seed_blocks_round_trip<7>(n);
    expect_seed_blocks_round_trip<8>(n);
    expect_seed_blocks_round_trip<16>(n);
  }
}

}  // namespace
}  // namespace nrtrack
