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
#include <stdexcept>
#include <string>
#include <vector>

namespace nrtrack::codegen {

// The parts appended in order. Preferred over `"literal" + std::to_string(i)`, which GCC 12
// reports with a false -Wrestrict at -O3 in every plugin that includes this header.
template <class... Parts>
std::string concat(const Parts&... parts) {
  std::string s;
  ((s += parts), ...);
  return s;
}

// `name[i]`
inline std::string indexed(const char* name, int i) { return concat(name, "[", std::to_string(i), "]"); }

// Which C floating type the generated code computes in, and how it spells that.
struct CPrecision {
  bool single = false;

  const char* type() const { return single ? "float" : "double"; }
  // The <math.h> function for a double-named one: "sin" -> "sinf" in single precision.
  std::string fn(const char* name) const { return single ? std::string(name) + "f" : name; }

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
    std::string s = buf;
    if (s.find_first_of(".e") == std::string::npos) s += ".0";
    if (single) s += "f";
    return s[0] == '-' ? "(" + s + ")" : s;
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
    if (!letter && !(digit && i > 0))
      throw std::invalid_argument("prefix '" + prefix +
                                  "' is not the start of a C identifier ([A-Za-z_][A-Za-z0-9_]*)");
  }
}

// Prints a chosen set of graph nodes as straight-line C: one `const real tK = ...;` per
// operation, in dependency order, with constants as literals and variables as x[i] / u[j].
class CExpressionWriter {
 public:
  CExpressionWriter(const Graph& g, int nx, const CPrecision& precision, std::string real_type)
      : g_(g), nx_(nx), p_(precision), real_(std::move(real_type)),
        needed_(static_cast<std::size_t>(g.size()), false),
        name_(static_cast<std::size_t>(g.size()), -1) {}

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
  std::string temporaries(const std::string& indent) {
    std::string out;
    for (int id = 0; id < g_.size(); ++id) {
      const Node& n = g_[id];
      if (!needed_[id] || name_[id] >= 0 || n.op == Op::kConstant || n.op == Op::kVariable)
        continue;
      const std::string value = expression(n);
      name_[id] = temporaries_++;
      out += concat(indent, "const ", real_, " t", std::to_string(name_[id]), " = ", value, ";\n");
    }
    return out;
  }

  // How C code names a node: a literal, x[i], u[j] or a temporary written before.
  std::string ref(int id) {
    const Node& n = g_[id];
    if (n.op == Op::kConstant) return p_.literal(n.value);
    if (n.op == Op::kVariable) {
      if (n.a < nx_) {
        uses_x_ = true;
        return indexed("x", n.a);
      }
      uses_u_ = true;
      return indexed("u", n.a - nx_);
    }
    if (name_[id] < 0) throw std::logic_error("CExpressionWriter: node used before it is written");
    return concat("t", std::to_string(name_[id]));
  }

  int temporary_count() const { return temporaries_; }
  bool uses_x() const { return uses_x_; }
  bool uses_u() const { return uses_u_; }

 private:
  std::string expression(const Node& n) {
    const std::string a = ref(n.a);
    switch (n.op) {
      case Op::kAdd: return a + " + " + ref(n.b);
      case Op::kSub: return a + " - " + ref(n.b);
      case Op::kMul: return a + " * " + ref(n.b);
      case Op::kDiv: return a + " / " + ref(n.b);
      case Op::kNeg: return "-" + a;
      case Op::kSquare: return a + " * " + a;
      case Op::kAtan2: return p_.fn("atan2") + "(" + a + ", " + ref(n.b) + ")";
      case Op::kSin: return p_.fn("sin") + "(" + a + ")";
      case Op::kCos: return p_.fn("cos") + "(" + a + ")";
      case Op::kTan: return p_.fn("tan") + "(" + a + ")";
      case Op::kSqrt: return p_.fn("sqrt") + "(" + a + ")";
      case Op::kExp: return p_.fn("exp") + "(" + a + ")";
      case Op::kLog: return p_.fn("log") + "(" + a + ")";
      case Op::kConstant:
      case Op::kVariable: break;
    }
    throw std::logic_error("CExpressionWriter: not an operation");
  }

  const Graph& g_;
  int nx_;
  CPrecision p_;
  std::string real_;
  std::vector<bool> needed_;
  std::vector<int> name_;
  int temporaries_ = 0;
  bool uses_x_ = false, uses_u_ = false;
};

}  // namespace nrtrack::codegen
