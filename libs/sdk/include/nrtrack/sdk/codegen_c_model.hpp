// SPDX-License-Identifier: BSD-3-Clause
// nrtrack/sdk/codegen_c_model.hpp — a traced model printed as C99: <prefix>model.h and .c.
//
// Given the trace of f (codegen_trace.hpp), this differentiates it (codegen_derivative.hpp) and
// writes three straight-line functions, each computing only what it returns (jvp also has a
// four-directions-at-a-time block for targets with a vector unit):
//   <prefix>f(x, u, xdot)                 the vector field
//   <prefix>jacobian(x, u, xdot, A, B)    f and its dense Jacobians, column-major
//   <prefix>jvp(x, u, k, dx, du, xdot, dxdot)  k products A dx + B du over A's and B's non-zeros
// No malloc, no globals, no loops except jvp's over the k directions (with its transposes) and
// the zero-fill of A and B. Sizes are macros, the scalar a typedef, math from <math.h> in the
// chosen precision and sine-cosine pairs from nrtrack/sincos.h.
//
// Both files travel through one text stream (the ABI's emit_c callback) as a bundle: each file
// starts with a line `//@nrtrack-file <name>` that the host strips when it writes the files.
#pragma once

#include <nrtrack/abi.h>
#include <nrtrack/sdk/codegen_c_text.hpp>
#include <nrtrack/sdk/codegen_derivative.hpp>
#include <nrtrack/sdk/codegen_trace.hpp>
#include <nrtrack/sdk/sincos_text.hpp>

#include <string>
#include <vector>

namespace nrtrack::codegen {

inline constexpr const char kBundleFileMarker[] = "//@nrtrack-file ";

// One traced evaluation of a model: variables 0..nx-1 are x, nx..nx+nu-1 are u.
struct ModelTrace {
  Graph graph;
  int nx = 0, nu = 0, ny = 0;
  std::vector<int> f;  // nx node ids: xdot_i
};

namespace detail {

struct ModelNames {
  std::string prefix, macro, real;
  CPrecision precision;
};

// "(const real* x, const real* u, " and the like: the parameter lists are spelled once here.
inline void signature(CText& out, const ModelNames& n, const char* name, const char* rest) {
  out << "void " << n.prefix << name << "(const " << n.real << "* x, const " << n.real
      << "* u" << rest;
}

inline void unused_guard(CText& out, const CExpressionWriter& w) {
  if (!w.uses_x()) out << "  (void)x;\n";
  if (!w.uses_u()) out << "  (void)u;\n";
}

inline void assign_xdot(CText& out, CExpressionWriter& w, const ModelTrace& t, const char* indent) {
  for (int i = 0; i < t.nx; ++i) {
    out << indent << "xdot[" << i << "] = ";
    w.ref(out, t.f[i]);
    out << ";\n";
  }
}

inline void model_f(CText& out, const ModelTrace& t, const ModelNames& n) {
  CExpressionWriter w(t.graph, t.nx, n.precision, n.real);
  for (int id : t.f) w.need(id);
  CText body;
  w.temporaries(body, "  ");
  assign_xdot(body, w, t, "  ");
  signature(out, n, "f", (", " + n.real + "* xdot) {\n").c_str());
  unused_guard(out, w);
  out << body.str() << "}\n";
}

inline void model_jacobian(CText& out, const ModelTrace& t, const std::vector<int>& J,
                           const ModelNames& n) {
  CExpressionWriter w(t.graph, t.nx, n.precision, n.real);
  const int nx = t.nx, nv = t.nx + t.nu;
  for (int id : t.f) w.need(id);
  for (int id : J)
    if (!t.graph.is_constant(id, 0.0)) w.need(id);
  CText body;
  w.temporaries(body, "  ");
  body << "  if (xdot) {\n";
  assign_xdot(body, w, t, "    ");
  body << "  }\n";
  // Zero-fill first, then the non-zeros: the caller gets dense matrices whatever it passed in.
  const std::string zero = n.precision.literal(0.0);
  body << "  for (i = 0; i < " << n.macro << "NX * " << n.macro << "NX; ++i) A[i] = " << zero
       << ";\n";
  body << "  for (i = 0; i < " << n.macro << "NX * " << n.macro << "NU; ++i) B[i] = " << zero
       << ";\n";
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nx; ++i) {
      const int id = J[static_cast<std::size_t>(j * nx + i)];
      if (t.graph.is_constant(id, 0.0)) continue;
      const bool is_x = j < nx;
      const int col = is_x ? j : j - nx;
      body << "  " << (is_x ? "A[" : "B[") << col * nx + i << "] = ";
      w.ref(body, id);
      body << ";  /* d xdot[" << i << "] / d " << (is_x ? "x[" : "u[") << col << "] */\n";
    }
  signature(out, n, "jacobian",
            (", " + n.real + "* xdot, " + n.real + "* A, " + n.real + "* B) {\n  int i;\n").c_str());
  unused_guard(out, w);
  out << body.str() << "}\n";
}

// One term "c * v[j]" of a product (v[j]<lane> with a lane suffix such as "[l]"), with the
// coefficients 1 and -1 written as what they are.
inline void term(CText& out, CExpressionWriter& w, const Graph& g, int id, const char* v, int j,
                 bool first, const char* lane = "") {
  const bool negative = g.is_constant(id, -1.0);
  out << (first ? "" : negative ? " - " : " + ") << (first && negative ? "-" : "");
  if (!g.is_constant(id, 1.0) && !negative) {
    w.ref(out, id);
    out << " * ";
  }
  out << v << "[" << j << "]" << lane;
}

// The rows of dxdot = A dx + B du for direction `lane` of variables dx / du (e.g. "dt", "[l]"),
// one statement per row; `target` names the row (e.g. "ot[%d][l]").
inline bool product_rows(CText& out, CExpressionWriter& w, const ModelTrace& t,
                         const std::vector<int>& J, const ModelNames& n, const char* indent,
                         const std::string& row_open, const std::string& row_close,
                         const char* dx, const char* du, const char* lane) {
  const int nx = t.nx, nu = t.nu;
  bool any_input = false;
  for (int i = 0; i < nx; ++i) {
    out << indent << row_open << i << row_close << " = ";
    bool first = true;
    for (int j = 0; j < nx + nu; ++j) {
      const int id = J[static_cast<std::size_t>(j * nx + i)];
      if (t.graph.is_constant(id, 0.0)) continue;
      term(out, w, t.graph, id, j < nx ? dx : du, j < nx ? j : j - nx, first, lane);
      first = false;
      any_input = any_input || j >= nx;
    }
    if (first) out << n.precision.literal(0.0);
    out << ";\n";
  }
  return any_input;
}

// The jvp's four-directions-at-a-time block for targets with a vector unit: the directions are
// transposed side by side (lane l is direction c + l), so each product row is one vector
// operation for all four, as the dual numbers of the C++ models do. Scalar targets (the
// Cortex-M4) skip it: the transposes would only add instructions there.
inline void jvp_vector_block(CText& body, CExpressionWriter& w, const ModelTrace& t,
                             const std::vector<int>& J, const ModelNames& n) {
  const std::string& r = n.real;
  const std::string NX = n.macro + "NX", NU = n.macro + "NU";
  body << "#if defined(__SSE2__) || defined(__ARM_NEON) || defined(__ARM_NEON__)\n";
  body << "  for (c = 0; c + 4 <= k; c += 4) {\n";
  body << "    " << r << " dt[" << NX << "][4], ut[" << NU << "][4], ot[" << NX << "][4];\n";
  body << "    int j, l;\n";
  body << "    for (j = 0; j < " << NX << "; ++j)\n";
  body << "      for (l = 0; l < 4; ++l) dt[j][l] = dx[j + " << NX << " * (c + l)];\n";
  body << "    for (j = 0; j < " << NU << "; ++j)\n";
  body << "      for (l = 0; l < 4; ++l) ut[j][l] = du ? du[j + " << NU << " * (c + l)] : "
       << n.precision.literal(0.0) << ";\n";
  body << "    for (l = 0; l < 4; ++l) {\n";
  CText rows;
  const bool uses_inputs = product_rows(rows, w, t, J, n, "      ", "ot[", "][l]", "dt", "ut", "[l]");
  body << rows.str() << "    }\n";
  if (!uses_inputs) body << "    (void)ut;\n";
  body << "    for (j = 0; j < " << NX << "; ++j)\n";
  body << "      for (l = 0; l < 4; ++l) dxdot[j + " << NX << " * (c + l)] = ot[j][l];\n";
  body << "  }\n";
  body << "#else\n  c = 0;\n#endif\n";
}

inline void model_jvp(CText& out, const ModelTrace& t, const std::vector<int>& J,
                      const ModelNames& n) {
  CExpressionWriter w(t.graph, t.nx, n.precision, n.real);
  const int nx = t.nx, nu = t.nu;
  for (int id : t.f) w.need(id);
  for (int id : J)
    if (!t.graph.is_constant(id, 0.0)) w.need(id);
  CText body, input_part;
  w.temporaries(body, "  ");
  body << "  if (xdot) {\n";
  assign_xdot(body, w, t, "    ");
  body << "  }\n";
  jvp_vector_block(body, w, t, J, n);
  body << "  for (; c < k; ++c) { /* one direction at a time */\n";
  body << "    const " << n.real << "* dxc = dx + " << n.macro << "NX * c;\n";
  body << "    " << n.real << "* o = dxdot + " << n.macro << "NX * c;\n";
  bool any_state_term = false;
  for (int i = 0; i < nx; ++i) {
    body << "    o[" << i << "] = ";
    bool first = true;
    for (int j = 0; j < nx; ++j) {
      const int id = J[static_cast<std::size_t>(j * nx + i)];
      if (t.graph.is_constant(id, 0.0)) continue;
      term(body, w, t.graph, id, "dxc", j, first);
      first = false;
    }
    if (first) body << n.precision.literal(0.0);
    any_state_term = any_state_term || !first;
    body << ";\n";
    bool first_input = true;
    for (int j = 0; j < nu; ++j) {
      const int id = J[static_cast<std::size_t>((nx + j) * nx + i)];
      if (t.graph.is_constant(id, 0.0)) continue;
      if (first_input) input_part << "      o[" << i << "] += ";
      term(input_part, w, t.graph, id, "duc", j, first_input);
      first_input = false;
    }
    if (!first_input) input_part << ";\n";
  }
  if (!any_state_term) body << "    (void)dxc;\n";
  const bool has_inputs = !input_part.str().empty();
  if (has_inputs) {
    body << "    if (du) {\n";
    body << "      const " << n.real << "* duc = du + " << n.macro << "NU * c;\n";
    body << input_part.str() << "    }\n";
  }
  body << "  }\n";
  signature(out, n, "jvp",
            (", int k, const " + n.real + "* dx, const " + n.real + "* du, " + n.real +
             "* xdot, " + n.real + "* dxdot) {\n  int c;\n")
                .c_str());
  unused_guard(out, w);
  if (!has_inputs) out << "  (void)du;\n";
  out << body.str() << "}\n";
}

inline int count_nonzeros(const Graph& g, const std::vector<int>& J, std::size_t begin,
                          std::size_t end) {
  int count = 0;
  for (std::size_t i = begin; i < end; ++i) count += g.is_constant(J[i], 0.0) ? 0 : 1;
  return count;
}

inline void model_header(CText& h, const ModelTrace& t, const std::vector<int>& J,
                         const ModelNames& n) {
  const std::string guard = n.macro + "MODEL_H";
  const std::size_t a_size = static_cast<std::size_t>(t.nx * t.nx);
  const std::string& p = n.prefix;
  const std::string& r = n.real;
  h << "/* " << p << "model.h: the vehicle model x' = f(x, u) and its exact Jacobians, in C99.\n"
    << " *\n"
    << " * Generated by `nrtrack codegen` from the model's own templated definition (traced,\n"
    << " * simplified and differentiated symbolically). Do not edit: regenerate instead.\n"
    << " *\n"
    << " * Embedded contract: no dynamic memory, no global state, only <math.h>; every array is\n"
    << " * owned by the caller. Matrices are column-major. Computes in " << n.precision.type()
    << " (" << n.precision.fn("sin") << ", " << n.precision.fn("cos") << ", ...).\n */\n"
    << "#ifndef " << guard << "\n#define " << guard << "\n\n"
    << "#define " << n.macro << "NX " << t.nx << "  /* states */\n"
    << "#define " << n.macro << "NU " << t.nu << "  /* inputs */\n"
    << "#define " << n.macro << "NY " << t.ny << "  /* tracked outputs */\n"
    << "#define " << n.macro << "A_NONZEROS " << count_nonzeros(t.graph, J, 0, a_size)
    << "  /* of NX * NX */\n"
    << "#define " << n.macro << "B_NONZEROS " << count_nonzeros(t.graph, J, a_size, J.size())
    << "  /* of NX * NU */\n\n"
    << "typedef " << n.precision.type() << " " << r << ";\n\n"
    << "#ifdef __cplusplus\nextern \"C\" {\n#endif\n\n"
    << "/* xdot = f(x, u). x: NX values, u: NU, xdot: NX. */\n";
  signature(h, n, "f", (", " + r + "* xdot);\n\n").c_str());
  h << "/* A = df/dx (NX x NX) and B = df/du (NX x NU), column-major:\n"
    << " *   A[i + NX * j] = d xdot[i] / d x[j],   B[i + NX * j] = d xdot[i] / d u[j].\n"
    << " * Every entry is written, structural zeros included. xdot = f(x, u) unless NULL. */\n";
  signature(h, n, "jacobian", (", " + r + "* xdot, " + r + "* A, " + r + "* B);\n\n").c_str());
  h << "/* k directional derivatives in one call: dxdot_c = A dx_c + B du_c for c = 0 .. k-1,\n"
    << " * with dx (NX x k), du (NU x k) and dxdot (NX x k) column-major; du == NULL means zero\n"
    << " * input directions. Only the non-zeros of A and B are multiplied, so this is cheaper\n"
    << " * than jacobian() and a product. xdot = f(x, u) unless NULL. */\n";
  signature(h, n, "jvp",
            (", int k, const " + r + "* dx, const " + r + "* du, " + r + "* xdot, " + r +
             "* dxdot);\n\n")
                .c_str());
  h << "#ifdef __cplusplus\n}\n#endif\n\n#endif /* " << guard << " */\n";
}

}  // namespace detail

// The bundle of <prefix>model.h and <prefix>model.c for a trace. Throws std::invalid_argument
// for a prefix that is not a C identifier start.
inline std::string model_c_bundle(ModelTrace& t, const nrtrack_codegen_request& request) {
  detail::ModelNames n;
  n.prefix = request.prefix ? request.prefix : "";
  check_prefix(n.prefix);
  n.macro = upper_case(n.prefix);
  n.real = n.prefix + "real";
  n.precision.single = request.single_precision != 0;

  const std::vector<int> J = jacobian_nodes(t.graph, t.f, t.nx + t.nu);
  CText functions;
  detail::model_f(functions, t, n);
  functions << "\n";
  detail::model_jacobian(functions, t, J, n);
  functions << "\n";
  detail::model_jvp(functions, t, J, n);
  const std::string code = functions.take();
  // Models that take the sine and cosine of one angle call nrtrack_sincos (nrtrack_sincosf in
  // float), whose one copy (nrtrack/sincos.h) travels with them.
  const bool sincos = code.find("nrtrack_sincos") != std::string::npos;

  CText out;
  out << kBundleFileMarker << n.prefix << "model.h\n";
  detail::model_header(out, t, J, n);
  out << kBundleFileMarker << n.prefix << "model.c\n"
      << "/* " << n.prefix << "model.c: generated by `nrtrack codegen`; see " << n.prefix
      << "model.h. Do not edit. */\n"
      << "#include \"" << n.prefix << "model.h\"\n\n#include <math.h>\n"
      << (sincos ? "\n#include \"nrtrack_sincos.h\"\n" : "") << "\n"
      << code;
  if (sincos) out << kBundleFileMarker << "nrtrack_sincos.h\n" << kSincosHeaderText;
  return out.take();
}

// Traces model.f<Sym> once: the glue the SDK's vehicle adapter uses for emit_c.
template <class Model>
ModelTrace trace_model(const Model& model) {
  ModelTrace t;
  t.nx = Model::nx;
  t.nu = Model::nu;
  t.ny = Model::ny;
  std::vector<Sym> x, u, xdot(static_cast<std::size_t>(Model::nx));
  for (int i = 0; i < Model::nx; ++i) x.push_back(Sym::variable(t.graph, i));
  for (int j = 0; j < Model::nu; ++j) u.push_back(Sym::variable(t.graph, Model::nx + j));
  model.template f<Sym>(x.data(), u.data(), xdot.data());
  for (const Sym& s : xdot) t.f.push_back(s.node_in(t.graph));
  return t;
}

}  // namespace nrtrack::codegen
