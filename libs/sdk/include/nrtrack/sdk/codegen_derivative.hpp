// SPDX-License-Identifier: BSD-3-Clause
// nrtrack/sdk/codegen_derivative.hpp — exact partial derivatives of a traced model, as graph nodes.
//
// Forward-mode differentiation done symbolically: for one variable v, walking the trace in id
// order (a topological order) gives every node's derivative d(node)/dv from its operands'
// derivatives by the chain rule, each one a new node of the same graph. Because the graph folds
// and hash-conses as it grows (codegen_trace.hpp), derivatives of nodes that do not depend on v
// are the constant 0 without any work downstream, products with 1 disappear, and terms shared
// between the model and its Jacobian (cos(phi), 1/cos(theta), ...) are reused, not recomputed.
// The rules are those of nrtrack::Dual, so the generated Jacobian is the one the simulator uses.
#pragma once

#include <nrtrack/sdk/codegen_trace.hpp>

#include <vector>

namespace nrtrack::codegen {

// d(node)/d(variable) for every node id below `limit` (node ids of the original trace; the
// derivative nodes appended meanwhile are not themselves differentiated).
inline std::vector<int> derivatives_by(Graph& g, int variable, int limit) {
  std::vector<int> d(static_cast<std::size_t>(limit));
  const int zero = g.constant(0.0), one = g.constant(1.0);
  for (int id = 0; id < limit; ++id) {
    const Node n = g[id];  // a copy: g grows below
    if (n.op == Op::kConstant) {
      d[id] = zero;
      continue;
    }
    if (n.op == Op::kVariable) {
      d[id] = n.a == variable ? one : zero;
      continue;
    }
    const int da = d[n.a];
    const int db = n.b >= 0 ? d[n.b] : zero;
    if (da == zero && db == zero) {  // independent of the variable: no nodes at all
      d[id] = zero;
      continue;
    }
    auto mul = [&](int a, int b) { return g.apply(Op::kMul, a, b); };
    auto add = [&](int a, int b) { return g.apply(Op::kAdd, a, b); };
    auto sub = [&](int a, int b) { return g.apply(Op::kSub, a, b); };
    auto div = [&](int a, int b) { return g.apply(Op::kDiv, a, b); };
    switch (n.op) {
      case Op::kAdd: d[id] = add(da, db); break;
      case Op::kSub: d[id] = sub(da, db); break;
      case Op::kNeg: d[id] = g.apply(Op::kNeg, da); break;
      case Op::kMul: d[id] = add(mul(da, n.b), mul(n.a, db)); break;
      // (a/b)' = (a' - (a/b) b') / b: reuses the quotient node itself.
      case Op::kDiv: d[id] = div(sub(da, mul(id, db)), n.b); break;
      case Op::kSin: d[id] = mul(g.apply(Op::kCos, n.a), da); break;
      case Op::kCos: d[id] = mul(g.apply(Op::kNeg, g.apply(Op::kSin, n.a)), da); break;
      case Op::kTan: d[id] = mul(add(g.constant(1.0), g.apply(Op::kSquare, id)), da); break;
      case Op::kSqrt: d[id] = mul(div(g.constant(0.5), id), da); break;
      case Op::kExp: d[id] = mul(id, da); break;
      case Op::kLog: d[id] = div(da, n.a); break;
      case Op::kAtan2: {
        // atan2(y, x)' = (x y' - y x') / (x^2 + y^2)
        const int r2 = add(mul(n.b, n.b), mul(n.a, n.a));
        d[id] = div(sub(mul(n.b, da), mul(n.a, db)), r2);
        break;
      }
      case Op::kSquare: d[id] = mul(mul(g.constant(2.0), n.a), da); break;
      case Op::kConstant:
      case Op::kVariable: break;
    }
  }
  return d;
}

// The Jacobian of `outputs` with respect to variables 0 .. variables-1, as node ids in
// column-major order: entry (i, j) = d outputs[i] / d variable j is at [j * outputs.size() + i].
inline std::vector<int> jacobian_nodes(Graph& g, const std::vector<int>& outputs, int variables) {
  const int limit = g.size();
  const std::size_t m = outputs.size();
  std::vector<int> J(m * static_cast<std::size_t>(variables));
  for (int j = 0; j < variables; ++j) {
    const std::vector<int> d = derivatives_by(g, j, limit);
    for (std::size_t i = 0; i < m; ++i) J[static_cast<std::size_t>(j) * m + i] = d[outputs[i]];
  }
  return J;
}

}  // namespace nrtrack::codegen
