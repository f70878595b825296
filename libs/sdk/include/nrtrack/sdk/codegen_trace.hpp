// SPDX-License-Identifier: BSD-3-Clause
// nrtrack/sdk/codegen_trace.hpp — a scalar that records what a model computes, for generating C.
//
// Instantiating a model's `f<S>` with S = Sym does not compute numbers: every operation on a
// Sym appends a node to an expression graph (a DAG), so one call of f leaves the whole vector
// field as a graph whose leaves are the variables x_i, u_j and constants. That graph is then
// differentiated (codegen_derivative.hpp) and printed as C (codegen_c_model.hpp), so generated
// code comes from the very lines that simulate the vehicle, never from a second copy of them.
//
// The graph stays small because it is simplified while it is built:
//  - hash-consing: asking twice for the same operation on the same operands returns the same
//    node, which is common-subexpression elimination for free (sin(psi) is computed once);
//  - constant folding: constant-constant operations are evaluated at trace time (in double,
//    exactly as f<double> would), and x*0 -> 0, x*1 -> x, x+0 -> x, x-x -> 0, -(-x) -> x ...,
//    so the model's structural zeros (sparse mass matrices, zero added inertia) vanish.
// Folding x*0 to 0 differs from IEEE arithmetic only when x is infinite or NaN; a model is
// meant to be finite where it is evaluated.
//
// A Sym that never touched a variable is a plain constant and carries no graph, so models can
// build Sym(0.0), Sym arrays and constant sub-expressions freely. Like nrtrack::Dual, the math
// functions are hidden friends found by argument-dependent lookup: model code calls them
// unqualified (`using std::sin;` then `sin(a)`, `sincos(a, s, c)`).
//
// Header-only and C++17, because every vehicle plugin (including out-of-tree ones) instantiates
// its model with Sym inside its own translation unit.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <unordered_map>
#include <utility>
#include <vector>

namespace nrtrack::codegen {

enum class Op : std::uint8_t {
  kConstant,
  kVariable,
  kAdd,
  kSub,
  kMul,
  kDiv,
  kNeg,
  kSin,
  kCos,
  kTan,
  kSqrt,
  kExp,
  kLog,
  kAtan2,
  kSquare,
};

inline bool is_unary(Op op) { return op >= Op::kNeg && op != Op::kAtan2; }

// One operation of the trace. Operands are ids of earlier nodes, so ids are a topological order.
struct Node {
  Op op = Op::kConstant;
  int a = -1;          // first operand; for kVariable the variable's index
  int b = -1;          // second operand of binary operations
  double value = 0.0;  // kConstant only
};

// What an operation gives in double: the single definition used both for folding constants
// during the trace and for evaluating a graph, so both agree with f<double> to the bit.
inline double evaluate_op(Op op, double a, double b) {
  switch (op) {
    case Op::kAdd: return a + b;
    case Op::kSub: return a - b;
    case Op::kMul: return a * b;
    case Op::kDiv: return a / b;
    case Op::kNeg: return -a;
    case Op::kSin: return std::sin(a);
    case Op::kCos: return std::cos(a);
    case Op::kTan: return std::tan(a);
    case Op::kSqrt: return std::sqrt(a);
    case Op::kExp: return std::exp(a);
    case Op::kLog: return std::log(a);
    case Op::kAtan2: return std::atan2(a, b);
    case Op::kSquare: return a * a;
    case Op::kConstant:
    case Op::kVariable: break;
  }
  throw std::logic_error("evaluate_op: not an operation");
}

// The expression DAG of one trace, hash-consed and folded as nodes are added.
class Graph {
 public:
  int size() const { return static_cast<int>(nodes_.size()); }
  const Node& operator[](int id) const { return nodes_[static_cast<std::size_t>(id)]; }

  int constant(double v) {
    Node n;
    n.value = v == 0.0 ? 0.0 : v;  // one zero: -0.0 and 0.0 share a node
    return intern(n);
  }
  int variable(int index) {
    Node n;
    n.op = Op::kVariable;
    n.a = index;
    return intern(n);
  }

  bool is_constant(int id) const { return (*this)[id].op == Op::kConstant; }
  bool is_constant(int id, double v) const { return is_constant(id) && (*this)[id].value == v; }

  // The node for `op` applied to a (and b), simplified. Unary operations ignore b.
  int apply(Op op, int a, int b = -1) {
    if (is_unary(op)) return apply_unary(op, a);
    return apply_binary(op, a, b);
  }

  // The value of every node for the given variable values (indexed like variable()).
  std::vector<double> evaluate(const double* variables) const {
    std::vector<double> v(nodes_.size());
    for (std::size_t i = 0; i < nodes_.size(); ++i) {
      const Node& n = nodes_[i];
      if (n.op == Op::kConstant) v[i] = n.value;
      else if (n.op == Op::kVariable) v[i] = variables[n.a];
      else v[i] = evaluate_op(n.op, v[n.a], n.b >= 0 ? v[n.b] : 0.0);
    }
    return v;
  }

 private:
  int apply_unary(Op op, int a) {
    const Node& na = (*this)[a];
    if (na.op == Op::kConstant) return constant(evaluate_op(op, na.value, 0.0));
    if (op == Op::kNeg && na.op == Op::kNeg) return na.a;  // -(-x) = x
    Node n;
    n.op = op;
    n.a = a;
    return intern(n);
  }

  int apply_binary(Op op, int a, int b) {
    if (is_constant(a) && is_constant(b))
      return constant(evaluate_op(op, (*this)[a].value, (*this)[b].value));
    if (op == Op::kMul || op == Op::kDiv) {
      if (const int pulled = pull_sign_out(op, a, b); pulled >= 0) return pulled;
    }
    switch (op) {
      case Op::kAdd:
        if (is_constant(a, 0.0)) return b;
        if (is_constant(b, 0.0)) return a;
        // a + (-b) is a - b exactly in IEEE arithmetic, and reads better.
        if ((*this)[b].op == Op::kNeg) return apply_binary(Op::kSub, a, (*this)[b].a);
        if ((*this)[a].op == Op::kNeg) return apply_binary(Op::kSub, b, (*this)[a].a);
        break;
      case Op::kSub:
        if (is_constant(b, 0.0)) return a;
        if (is_constant(a, 0.0)) return apply_unary(Op::kNeg, b);
        if (a == b) return constant(0.0);
        if ((*this)[b].op == Op::kNeg) return apply_binary(Op::kAdd, a, (*this)[b].a);
        if ((*this)[a].op == Op::kNeg)  // (-a) - b = -(a + b)
          return apply_unary(Op::kNeg, apply_binary(Op::kAdd, (*this)[a].a, b));
        break;
      case Op::kMul:  // signs are already outside (pull_sign_out)
        if (is_constant(a, 0.0) || is_constant(b, 0.0)) return constant(0.0);
        if (is_constant(a, 1.0)) return b;
        if (is_constant(b, 1.0)) return a;
        break;
      case Op::kDiv:
        if (is_constant(a, 0.0)) return constant(0.0);
        if (is_constant(b, 1.0)) return a;
        break;
      default:
        break;
    }
    // Commutative operations in one operand order, so a*b and b*a share a node.
    if ((op == Op::kAdd || op == Op::kMul) && b < a) std::swap(a, b);
    Node n;
    n.op = op;
    n.a = a;
    n.b = b;
    return intern(n);
  }

  // (-a) * b = -(a * b) and a / (-c) = -(a / c) exactly in IEEE arithmetic. Moving every sign
  // outwards lets the neighbouring + and - absorb it and lets x*c and x*(-c) share a node.
  // Returns -1 when neither operand carries a sign.
  int pull_sign_out(Op op, int a, int b) {
    bool negative = false;
    auto strip = [&](int& id) {
      const Node& n = (*this)[id];
      if (n.op == Op::kNeg) {
        id = n.a;
        negative = !negative;
        return true;
      }
      if (n.op == Op::kConstant && n.value < 0.0) {
        id = constant(-n.value);
        negative = !negative;
        return true;
      }
      return false;
    };
    const bool stripped_a = strip(a);
    const bool stripped_b = strip(b);
    if (!stripped_a && !stripped_b) return -1;
    const int magnitude = apply_binary(op, a, b);
    return negative ? apply_unary(Op::kNeg, magnitude) : magnitude;
  }

  struct Key {
    Op op;
    int a, b;
    std::uint64_t bits;
    bool operator==(const Key& o) const {
      return op == o.op && a == o.a && b == o.b && bits == o.bits;
    }
  };
  struct KeyHash {
    std::size_t operator()(const Key& k) const {
      std::uint64_t h = static_cast<std::uint64_t>(k.op);
      for (std::uint64_t part : {static_cast<std::uint64_t>(static_cast<std::uint32_t>(k.a)),
                                 static_cast<std::uint64_t>(static_cast<std::uint32_t>(k.b)),
                                 k.bits})
        h = (h ^ part) * 0x100000001b3ull + (h >> 29);
      return static_cast<std::size_t>(h);
    }
  };

  int intern(const Node& n) {
    Key k{n.op, n.a, n.b, 0};
    std::memcpy(&k.bits, &n.value, sizeof k.bits);
    const auto found = index_.find(k);
    if (found != index_.end()) return found->second;
    const int id = size();
    nodes_.push_back(n);
    index_.emplace(k, id);
    return id;
  }

  std::vector<Node> nodes_;
  std::unordered_map<Key, int, KeyHash> index_;
};

// The tracing scalar. Either a constant (no graph) or a node of one graph.
class Sym {
 public:
  Sym() = default;                 // the constant 0, like double{} and Dual{}
  Sym(double c) : constant_(c) {}  // NOLINT: constants mix freely with traced values
  Sym(Graph& g, int id) : graph_(&g), id_(id) {}

  // The traced input variable `index` of g.
  static Sym variable(Graph& g, int index) { return Sym(g, g.variable(index)); }

  bool is_constant() const { return graph_ == nullptr; }
  double constant_value() const { return constant_; }
  // This value's node in g (a constant gets its node on demand).
  int node_in(Graph& g) const {
    if (graph_ && graph_ != &g) throw std::logic_error("Sym: value belongs to another trace");
    return graph_ ? id_ : g.constant(constant_);
  }

  Sym& operator+=(const Sym& o) { return *this = *this + o; }
  Sym& operator-=(const Sym& o) { return *this = *this - o; }
  Sym& operator*=(const Sym& o) { return *this = *this * o; }
  Sym& operator/=(const Sym& o) { return *this = *this / o; }

  friend Sym operator+(const Sym& a, const Sym& b) { return binary(Op::kAdd, a, b); }
  friend Sym operator-(const Sym& a, const Sym& b) { return binary(Op::kSub, a, b); }
  friend Sym operator*(const Sym& a, const Sym& b) { return binary(Op::kMul, a, b); }
  friend Sym operator/(const Sym& a, const Sym& b) { return binary(Op::kDiv, a, b); }
  friend Sym operator-(const Sym& a) { return unary(Op::kNeg, a); }
  friend Sym operator+(const Sym& a) { return a; }

  friend Sym sin(const Sym& a) { return unary(Op::kSin, a); }
  friend Sym cos(const Sym& a) { return unary(Op::kCos, a); }
  friend void sincos(const Sym& a, Sym& s, Sym& c) {
    s = unary(Op::kSin, a);
    c = unary(Op::kCos, a);
  }
  friend Sym tan(const Sym& a) { return unary(Op::kTan, a); }
  friend Sym sqrt(const Sym& a) { return unary(Op::kSqrt, a); }
  friend Sym exp(const Sym& a) { return unary(Op::kExp, a); }
  friend Sym log(const Sym& a) { return unary(Op::kLog, a); }
  friend Sym atan2(const Sym& y, const Sym& x) { return binary(Op::kAtan2, y, x); }
  friend Sym square(const Sym& a) { return unary(Op::kSquare, a); }

 private:
  static Sym unary(Op op, const Sym& a) {
    if (!a.graph_) return Sym(evaluate_op(op, a.constant_, 0.0));
    return Sym(*a.graph_, a.graph_->apply(op, a.id_));
  }
  static Sym binary(Op op, const Sym& a, const Sym& b) {
    Graph* g = a.graph_ ? a.graph_ : b.graph_;
    if (!g) return Sym(evaluate_op(op, a.constant_, b.constant_));
    return Sym(*g, g->apply(op, a.node_in(*g), b.node_in(*g)));
  }

  Graph* graph_ = nullptr;
  int id_ = -1;
  double constant_ = 0.0;
};

}  // namespace nrtrack::codegen
