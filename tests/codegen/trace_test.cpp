// SPDX-License-Identifier: BSD-3-Clause
// The traced graph of each model evaluates to f<double>, and its symbolic Jacobian to the SDK
// adapter's Dual-based one, on random states; and the graph is simplified as promised.
#include <blimp_model.hpp>
#include <quadrotor_model.hpp>
#include <nrtrack/sdk/vehicle.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace {

using nrtrack::codegen::Graph;
using nrtrack::codegen::jacobian_nodes;
using nrtrack::codegen::ModelTrace;
using nrtrack::codegen::Op;
using nrtrack::codegen::Sym;
using nrtrack::codegen::trace_model;

template <class Model>
void check_trace_against_model(const Model& m, double angle_span) {
  using Adapter = nrtrack::sdk::VehicleAdapter<Model>;
  constexpr int nx = Model::nx, nu = Model::nu;
  ModelTrace t = trace_model(m);
  const std::vector<int> J = jacobian_nodes(t.graph, t.f, nx + nu);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> small(-2.0, 2.0), angle(-angle_span, angle_span);
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<double> v(nx + nu);
    for (int i = 0; i < nx + nu; ++i) v[i] = small(rng);
    for (int i = nx - 3; i < nx; ++i) v[i] = angle(rng);  // Euler angles are the last states
    const double* x = v.data();
    const double* u = v.data() + nx;
    const std::vector<double> values = t.graph.evaluate(v.data());

    std::vector<double> f(nx), xdot(nx), A(nx * nx), B(nx * nu);
    m.f(x, u, f.data());
    for (int i = 0; i < nx; ++i)
      EXPECT_NEAR(values[t.f[i]], f[i], 1e-14 * (1 + std::abs(f[i]))) << "xdot " << i;

    Adapter::jacobian(const_cast<Model*>(&m), x, u, xdot.data(), A.data(), B.data());
    for (int j = 0; j < nx + nu; ++j)
      for (int i = 0; i < nx; ++i) {
        const double dual = j < nx ? A[j * nx + i] : B[(j - nx) * nx + i];
        EXPECT_NEAR(values[J[j * nx + i]], dual, 1e-13 * (1 + std::abs(dual)))
            << "d xdot " << i << " / d v" << j;
      }
  }
}

TEST(Trace, BlimpGraphEqualsTheModelAndItsDualJacobian) {
  check_trace_against_model(nrtrack::vehicles::BlimpModel(), 1.4);
}

TEST(Trace, QuadrotorGraphEqualsTheModelAndItsDualJacobian) {
  check_trace_against_model(nrtrack::vehicles::QuadrotorModel(), 1.4);
}

TEST(Trace, ConfiguredParametersAreBakedIn) {
  nrtrack::vehicles::QuadrotorParams p;
  p.mass = 1.75;
  const nrtrack::vehicles::QuadrotorModel configured(p), standard;
  ModelTrace t = trace_model(configured);
  std::vector<double> v(13, 0.0);
  v[9] = 20.0;  // thrust
  const auto values = t.graph.evaluate(v.data());
  double xdot[9], standard_xdot[9];
  configured.f(v.data(), v.data() + 9, xdot);
  standard.f(v.data(), v.data() + 9, standard_xdot);
  EXPECT_EQ(values[t.f[5]], xdot[5]);  // the vertical acceleration g - F/m
  EXPECT_NE(values[t.f[5]], standard_xdot[5]);
}

TEST(Trace, ConstantsFoldWithoutAGraph) {
  const Sym a(2.0), b(3.0);
  const Sym c = a * b + sin(Sym(0.0));
  EXPECT_TRUE(c.is_constant());
  EXPECT_EQ(c.constant_value(), 6.0);
}

TEST(Trace, IdentitiesAndZerosVanish) {
  Graph g;
  const Sym x = Sym::variable(g, 0), y = Sym::variable(g, 1);
  EXPECT_EQ((x * 1.0).node_in(g), x.node_in(g));
  EXPECT_EQ((1.0 * x).node_in(g), x.node_in(g));
  EXPECT_EQ((x + 0.0).node_in(g), x.node_in(g));
  EXPECT_EQ((x - 0.0).node_in(g), x.node_in(g));
  EXPECT_EQ((x / 1.0).node_in(g), x.node_in(g));
  EXPECT_EQ((-(-x)).node_in(g), x.node_in(g));
  EXPECT_TRUE(g.is_constant((x * 0.0).node_in(g), 0.0));
  EXPECT_TRUE(g.is_constant((0.0 * y).node_in(g), 0.0));
  EXPECT_TRUE(g.is_constant((0.0 / y).node_in(g), 0.0));
  EXPECT_TRUE(g.is_constant((x - x).node_in(g), 0.0));
  // x + (-y) is x - y, and signs move out of products: (-x) * y is -(x * y).
  EXPECT_EQ((x + (-y)).node_in(g), (x - y).node_in(g));
  EXPECT_EQ(((-x) * y).node_in(g), (-(x * y)).node_in(g));
  EXPECT_EQ((x * -2.0).node_in(g), (-(x * 2.0)).node_in(g));
}

TEST(Trace, CommonSubexpressionsShareNodes) {
  Graph g;
  const Sym x = Sym::variable(g, 0), y = Sym::variable(g, 1);
  const int before = g.size();
  Sym s1, c1, s2, c2;
  sincos(x, s1, c1);
  sincos(x, s2, c2);
  EXPECT_EQ(s1.node_in(g), s2.node_in(g));
  EXPECT_EQ(c1.node_in(g), c2.node_in(g));
  EXPECT_EQ((x * y).node_in(g), (y * x).node_in(g));
  EXPECT_EQ((x + y).node_in(g), (y + x).node_in(g));
  EXPECT_EQ(g.size(), before + 4);  // sin, cos, x*y, x+y
}

TEST(Trace, StructuralZerosLeaveTheJacobian) {
  // The blimp's mass matrix couples only a few channels: far from every entry of df/du is
  // non-zero, and the kinematic rows do not depend on the inputs at all.
  ModelTrace t = trace_model(nrtrack::vehicles::BlimpModel());
  const auto J = jacobian_nodes(t.graph, t.f, t.nx + t.nu);
  int b_nonzeros = 0;
  for (int j = t.nx; j < t.nx + t.nu; ++j)
    for (int i = 0; i < t.nx; ++i) {
      const bool zero = t.graph.is_constant(J[j * t.nx + i], 0.0);
      b_nonzeros += zero ? 0 : 1;
      if (i >= 6) {
        EXPECT_TRUE(zero) << "kinematic row " << i << " depends on u" << (j - t.nx);
      }
    }
  EXPECT_LE(b_nonzeros, 10);
  EXPECT_GT(b_nonzeros, 0);
}

}  // namespace
