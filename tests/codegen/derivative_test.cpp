// SPDX-License-Identifier: BSD-3-Clause
// Symbolic derivatives of every operation a model may use equal nrtrack::Dual's.
#include <nrtrack/dual.hpp>
#include <nrtrack/sdk/codegen_derivative.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace {

using nrtrack::Dual;
using nrtrack::codegen::Graph;
using nrtrack::codegen::Sym;

// Every supported operation, in the way models call them (unqualified, after using std::...).
template <class S>
std::vector<S> every_operation(const S& a, const S& b) {
  using std::atan2;
  using std::cos;
  using std::exp;
  using std::log;
  using std::sin;
  using std::sqrt;
  using std::tan;
  using nrtrack::square;
  S s, c;
  sincos(a, s, c);
  S acc(0.0);
  acc += a;
  acc -= 0.5 * b;
  acc *= 1.5;
  acc /= b;
  return {a + b,       a - b,        a * b,         a / b,          -a,
          2.0 - a,     1.0 / b,      b / 4.0,       sin(a),         cos(b),
          s * c,       tan(a),       sqrt(b),       exp(a),         log(b),
          atan2(a, b), square(a),    acc,           sqrt(square(a) + square(b)) * exp(-a)};
}

TEST(Derivative, EveryOperationMatchesDualNumbers) {
  Graph g;
  const Sym a = Sym::variable(g, 0), b = Sym::variable(g, 1);
  std::vector<int> outputs;
  for (const Sym& s : every_operation(a, b)) outputs.push_back(s.node_in(g));
  const std::vector<int> J = nrtrack::codegen::jacobian_nodes(g, outputs, 2);

  for (const auto& point : std::vector<std::vector<double>>{{0.3, 1.7}, {-1.1, 0.4}, {2.0, 3.0}}) {
    const auto values = g.evaluate(point.data());
    Dual<2> da(point[0]), db(point[1]);
    da.d[0] = 1.0;
    db.d[1] = 1.0;
    const auto dual = every_operation(da, db);
    const size_t m = outputs.size();
    for (size_t i = 0; i < m; ++i) {
      EXPECT_NEAR(values[outputs[i]], dual[i].v, 1e-14 * (1 + std::abs(dual[i].v))) << "op " << i;
      for (int j = 0; j < 2; ++j)
        EXPECT_NEAR(values[J[j * m + i]], dual[i].d[j], 1e-13 * (1 + std::abs(dual[i].d[j])))
            << "op " << i << " d/dv" << j;
    }
  }
}

TEST(Derivative, IndependentNodesHaveTheZeroDerivative) {
  Graph g;
  const Sym a = Sym::variable(g, 0), b = Sym::variable(g, 1);
  const int out = (sin(a) * 3.0).node_in(g);
  const int before = g.size();
  const auto d = nrtrack::codegen::derivatives_by(g, 1, before);
  EXPECT_TRUE(g.is_constant(d[out], 0.0));
  (void)b;
}

}  // namespace
