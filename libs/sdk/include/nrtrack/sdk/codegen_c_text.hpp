// SPDX-License-Identifier: BSD-3-Clause
// nrtrack/sdk/codegen_c_text.hpp — C99 spelling of numbers, names and traced expressions.
//
// Shared by the model emitter inside each vehicle plugin (codegen_c_model.hpp) and by the host's
// controller generator (libs/codegen), so both halves of the generated code agree on literals,
// precision and naming.
#pragma once

#include <nrtrack/sdk/codegen_trace.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace nrtrack::codegen {

// Text built by appending pieces: `text << "x[" << i << "]"`. Every piece is one small call,
// so the plugins that include this header compile little string code (operator+ chains cost
// seconds per plugin at -O3, and GCC 12 flags some of them with a false -Wrestrict).
class CText {
 public:
  CText& operator<<(std::string_view s) {
    text_.append(s.data(), s.size());
    return *this;
  }
  CText& operator<<(int v) {
    char buf[16];
    const int n = std::snprintf(buf, sizeof buf, "%d", v);
    text_.append(buf, static_cast<std::size_t>(n));
    return *this;
  }
  const std::string& str() const { return text_; }
  std::string take() { return std::move(text_); }

 private:
  std::string text_;
};

// `name[i]`
inline std::string indexed(const char* name, int i) {
  CText t;
  t << name << "[" << i << "]";
  return t.take();
}

// Which C floating type the generated code computes in, and how it spells that.
struct CPrecision {
  bool single = false;

  const char* type() const { return single ? "float" : "double"; }
  // The <math.h> function for a double-named one: "sin" -> "sinf" in single precision.
  std::string fn(const char* name) const {
    CText t;
    t << name << (single ? "f" : "");
    return t.take();
  }

  // The shortest literal that reads back as exactly v (in the generated type), parenthesised
  // when negative so it can stand anywhere in an expression.
  std::string literal(double v) const {
    if (std::isnan(v)) return "NAN";
    if (std::isinf(v)) return v > 0 ? "INFINITY" : "(-INFINITY)";
    char buf[64];
    if (single) {
      const float f = static_cast<float>(v);
      for (int digits = 6; digits <= 9; ++digits) {
        std::snprintf(buf, sizeof buf, "%.*g", digits, static_cast<double>(f));
        if (std::strtof(buf, nullptr) == f) break;
      }
    } else {
      for (int digits = 15; digits <= 17; ++digits) {
        std::snprintf(buf, sizeof buf, "%.*g", digits, v);
        if (std::strtod(buf, nullptr) == v) break;
      }
    }
    CText t;
    const bool negative = buf[0] == '-';
    t << (negative ? "(" : "") << buf;
    if (!std::strpbrk(buf, ".e")) t << ".0";
    t << (single ? "f" : "") << (negative ? ")" : "");
    return t.take();
  }
};

// "blimp_" -> "BLIMP_": the prefix of macros.
inline std::string upper_case(const std::string& s) {
  std::string out = s;
  for (char& c : out)
    if (c >= 'a' && c <= 'z') c = static_cast<char>(c - 'a' + 'A');
  return out;
}

// A symbol prefix must keep every generated name a valid C identifier.
inline void check_prefix(const std::string& prefix) {
  for (std::size_t i = 0; i < prefix.size(); ++i) {
    const char c = prefix[i];
    const bool letter = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
    const bool digit = c >= '0' && c <= '9';
    if (!letter && !(digit && i > 0)) {
      CText t;
      t << "prefix '" << prefix << "' is not the start of a C identifier ([A-Za-z_][A-Za-z0-9_]*)";
      throw std::invalid_argument(t.str());
    }
  }
}

// Prints a chosen set of graph nodes as straight-line C: one `const real tK = ...;` per
// operation (a sine and cosine of one argument: `real tK, tL;` and one nrtrack_sincos call), in
// dependency order, with constants as literals and variables as x[i] / u[j].
class CExpressionWriter {
 public:
  CExpressionWriter(const Graph& g, int nx, const CPrecision& precision, std::string real_type)
      : g_(g), nx_(nx), p_(precision), real_(std::move(real_type)),
        needed_(static_cast<std::size_t>(g.size()), false),
        name_(static_cast<std::size_t>(g.size()), -1),
        partner_(static_cast<std::size_t>(g.size()), -1) {
    // sin a and cos a come from one nrtrack_sincos(a) call (nrtrack_sincosf in float;
    // nrtrack/sincos.h): each sine is paired with the cosine of the same argument, if any.
    std::vector<int> sine_of(static_cast<std::size_t>(g.size()), -1);
    for (int id = 0; id < g.size(); ++id)
      if (g[id].op == Op::kSin) sine_of[g[id].a] = id;
    for (int id = 0; id < g.size(); ++id)
      if (g[id].op == Op::kCos && sine_of[g[id].a] >= 0) {
        partner_[id] = sine_of[g[id].a];
        partner_[sine_of[g[id].a]] = id;
      }
  }

  // Marks `id` and everything it depends on as needed by the code about to be written.
  void need(int id) {
    std::vector<int> stack{id};
    while (!stack.empty()) {
      const int n = stack.back();
      stack.pop_back();
      if (needed_[n]) continue;
      needed_[n] = true;
      const Node& node = g_[n];
      if (node.op == Op::kConstant || node.op == Op::kVariable) continue;
      stack.push_back(node.a);
      if (node.b >= 0) stack.push_back(node.b);
    }
  }

  // The temporaries for every needed operation not written yet, one per line.
  void temporaries(CText& out, std::string_view indent) {
    for (int id = 0; id < g_.size(); ++id) {
      const Node& n = g_[id];
      if (!needed_[id] || name_[id] >= 0 || n.op == Op::kConstant || n.op == Op::kVariable)
        continue;
      const int other = partner_[id];
      if (other >= 0 && needed_[other]) {  // both: one call (the argument is written already)
        const int sine = n.op == Op::kSin ? id : other, cosine = n.op == Op::kSin ? other : id;
        name_[sine] = temporaries_++;
        name_[cosine] = temporaries_++;
        out << indent << real_ << " t" << name_[sine] << ", t" << name_[cosine] << ";\n";
        out << indent << (p_.single ? "nrtrack_sincosf(" : "nrtrack_sincos(");
        ref(out, n.a);
        out << ", &t" << name_[sine] << ", &t" << name_[cosine] << ");\n";
        continue;
      }
      out << indent << "const " << real_ << " t" << temporaries_ << " = ";
      expression(out, n);
      out << ";\n";
      name_[id] = temporaries_++;
    }
  }

  // How C code names a node: a literal, x[i], u[j] or a temporary written before.
  void ref(CText& out, int id) {
    const Node& n = g_[id];
    if (n.op == Op::kConstant) {
      out << p_.literal(n.value);
    } else if (n.op == Op::kVariable) {
      (n.a < nx_ ? uses_x_ : uses_u_) = true;
      out << (n.a < nx_ ? "x[" : "u[") << (n.a < nx_ ? n.a : n.a - nx_) << "]";
    } else {
      if (name_[id] < 0) throw std::logic_error("CExpressionWriter: node used before written");
      out << "t" << name_[id];
    }
  }

  int temporary_count() const { return temporaries_; }
  bool uses_x() const { return uses_x_; }
  bool uses_u() const { return uses_u_; }

 private:
  void expression(CText& out, const Node& n) {
    const char* infix = n.op == Op::kAdd   ? " + "
                        : n.op == Op::kSub ? " - "
                        : n.op == Op::kMul || n.op == Op::kSquare ? " * "
                        : n.op == Op::kDiv ? " / "
                                           : nullptr;
    if (infix) {
      ref(out, n.a);
      out << infix;
      ref(out, n.op == Op::kSquare ? n.a : n.b);
      return;
    }
    if (n.op == Op::kNeg) {
      out << "-";
      ref(out, n.a);
      return;
    }
    out << function_name(n.op) << (p_.single ? "f(" : "(");
    ref(out, n.a);
    if (n.op == Op::kAtan2) {
      out << ", ";
      ref(out, n.b);
    }
    out << ")";
  }

  static const char* function_name(Op op) {
    switch (op) {
      case Op::kSin: return "sin";
      case Op::kCos: return "cos";
      case Op::kTan: return "tan";
      case Op::kSqrt: return "sqrt";
      case Op::kExp: return "exp";
      case Op::kLog: return "log";
      case Op::kAtan2: return "atan2";
      default: break;
    }
    throw std::logic_error("CExpressionWriter: not a function");
  }

  const Graph& g_;
  int nx_;
  CPrecision p_;
  std::string real_;
  std::vector<bool> needed_;
  std::vector<int> name_;
  std::vector<int> partner_;  // the cosine of a sine's argument and vice versa, or -1
  int temporaries_ = 0;
  bool uses_x_ = false, uses_u_ = false;
};

}  // namespace nrtrack::codegen
