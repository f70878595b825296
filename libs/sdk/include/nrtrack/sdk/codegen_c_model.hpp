// nrtrack/sdk/codegen_c_model.hpp — a traced model printed as C99: <prefix>model.h and .c.
//
// Given the trace of f (codegen_trace.hpp), this differentiates it (codegen_derivative.hpp) and
// writes three straight-line functions, each computing only what it returns:
//   <prefix>f(x, u, xdot)                 the vector field
//   <prefix>jacobian(x, u, xdot, A, B)    f and its dense Jacobians, column-major
//   <prefix>jvp(x, u, k, dx, du, xdot, dxdot)  k products A dx + B du over A's and B's non-zeros
// No malloc, no globals, no loops except jvp's loop over the k directions and the zero-fill
// of A and B. Sizes are macros, the scalar a typedef, math from <math.h> in the chosen precision.
//
// Both files travel through one text stream (the ABI's emit_c callback) as a bundle: each file
// starts with a line `//@nrtrack-file <name>` that the host strips when it writes the files.
#pragma once

#include <nrtrack/abi.h>
#include <nrtrack/sdk/codegen_c_text.hpp>
#include <nrtrack/sdk/codegen_derivative.hpp>
#include <nrtrack/sdk/codegen_trace.hpp>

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
  std::string real_ptr() const { return "const " + real + "*"; }
};

inline std::string unused_guard(const CExpressionWriter& w) {
  std::string out;
  if (!w.uses_x()) out += "  (void)x;\n";
  if (!w.uses_u()) out += "  (void)u;\n";
  return out;
}

inline std::string model_f(const ModelTrace& t, const ModelNames& n) {
  CExpressionWriter w(t.graph, t.nx, n.precision, n.real);
  for (int id : t.f) w.need(id);
  std::string body = w.temporaries("  ");
  for (int i = 0; i < t.nx; ++i)
    body += concat("  ", indexed("xdot", i), " = ", w.ref(t.f[i]), ";\n");
  return "void " + n.prefix + "f(" + n.real_ptr() + " x, " + n.real_ptr() + " u, " + n.real +
         "* xdot) {\n" + unused_guard(w) + body + "}\n";
}

inline std::string model_jacobian(const ModelTrace& t, const std::vector<int>& J,
                                  const ModelNames& n) {
  CExpressionWriter w(t.graph, t.nx, n.precision, n.real);
  const int nx = t.nx, nv = t.nx + t.nu;
  for (int id : t.f) w.need(id);
  for (int id : J)
    if (!t.graph.is_constant(id, 0.0)) w.need(id);
  std::string body = w.temporaries("  ");
  body += "  if (xdot) {\n";
  for (int i = 0; i < nx; ++i)
    body += concat("    ", indexed("xdot", i), " = ", w.ref(t.f[i]), ";\n");
  body += "  }\n";
  // Zero-fill first, then the non-zeros: the caller gets dense matrices whatever it passed in.
  body += "  for (i = 0; i < " + n.macro + "NX * " + n.macro + "NX; ++i) A[i] = " +
          n.precision.literal(0.0) + ";\n";
  body += "  for (i = 0; i < " + n.macro + "NX * " + n.macro + "NU; ++i) B[i] = " +
          n.precision.literal(0.0) + ";\n";
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nx; ++i) {
      const int id = J[static_cast<std::size_t>(j * nx + i)];
      if (t.graph.is_constant(id, 0.0)) continue;
      const bool is_x = j < nx;
      const int col = is_x ? j : j - nx;
      body += concat("  ", indexed(is_x ? "A" : "B", col * nx + i), " = ", w.ref(id),
                     ";  /* d ", indexed("xdot", i), " / d ", indexed(is_x ? "x" : "u", col),
                     " */\n");
    }
  return "void " + n.prefix + "jacobian(" + n.real_ptr() + " x, " + n.real_ptr() + " u, " +
         n.real + "* xdot, " + n.real + "* A, " + n.real + "* B) {\n  int i;\n" +
         unused_guard(w) + body + "}\n";
}

// "c * v[j]" with the coefficients 1 and -1 written as what they are.
inline std::string scaled(CExpressionWriter& w, const Graph& g, int id, const std::string& v) {
  if (g.is_constant(id, 1.0)) return v;
  if (g.is_constant(id, -1.0)) return "-" + v;
  return w.ref(id) + " * " + v;
}

inline std::string model_jvp(const ModelTrace& t, const std::vector<int>& J, const ModelNames& n) {
  CExpressionWriter w(t.graph, t.nx, n.precision, n.real);
  const int nx = t.nx, nu = t.nu;
  for (int id : t.f) w.need(id);
  for (int id : J)
    if (!t.graph.is_constant(id, 0.0)) w.need(id);
  std::string body = w.temporaries("  ");
  body += "  if (xdot) {\n";
  for (int i = 0; i < nx; ++i)
    body += concat("    ", indexed("xdot", i), " = ", w.ref(t.f[i]), ";\n");
  body += "  }\n";
  body += "  for (c = 0; c < k; ++c) {\n";
  body += "    const " + n.real + "* dxc = dx + " + n.macro + "NX * c;\n";
  body += "    " + n.real + "* o = dxdot + " + n.macro + "NX * c;\n";
  std::string input_part;
  bool any_state_term = false;
  for (int i = 0; i < nx; ++i) {
    std::string state_terms, input_terms;
    for (int j = 0; j < nx; ++j) {
      const int id = J[static_cast<std::size_t>(j * nx + i)];
      if (t.graph.is_constant(id, 0.0)) continue;
      state_terms += (state_terms.empty() ? "" : " + ") +
                     scaled(w, t.graph, id, indexed("dxc", j));
    }
    for (int j = 0; j < nu; ++j) {
      const int id = J[static_cast<std::size_t>((nx + j) * nx + i)];
      if (t.graph.is_constant(id, 0.0)) continue;
      input_terms += (input_terms.empty() ? "" : " + ") +
                     scaled(w, t.graph, id, indexed("duc", j));
    }
    any_state_term = any_state_term || !state_terms.empty();
    body += concat("    ", indexed("o", i), " = ",
                   state_terms.empty() ? n.precision.literal(0.0) : state_terms, ";\n");
    if (!input_terms.empty())
      input_part += concat("      ", indexed("o", i), " += ", input_terms, ";\n");
  }
  if (!any_state_term) body += "    (void)dxc;\n";
  if (!input_part.empty()) {
    body += "    if (du) {\n";
    body += "      const " + n.real + "* duc = du + " + n.macro + "NU * c;\n";
    body += input_part + "    }\n";
  }
  body += "  }\n";
  return "void " + n.prefix + "jvp(" + n.real_ptr() + " x, " + n.real_ptr() + " u, int k, " +
         n.real_ptr() + " dx, " + n.real_ptr() + " du, " + n.real + "* xdot, " + n.real +
         "* dxdot) {\n  int c;\n" + unused_guard(w) + (input_part.empty() ? "  (void)du;\n" : "") +
         body + "}\n";
}

inline int count_nonzeros(const Graph& g, const std::vector<int>& J, std::size_t begin,
                          std::size_t end) {
  int count = 0;
  for (std::size_t i = begin; i < end; ++i) count += g.is_constant(J[i], 0.0) ? 0 : 1;
  return count;
}

inline std::string model_header(const ModelTrace& t, const std::vector<int>& J,
                                const ModelNames& n) {
  const std::string guard = n.macro + "MODEL_H";
  const std::size_t a_size = static_cast<std::size_t>(t.nx * t.nx);
  const std::string p = n.prefix, r = n.real, cr = n.real_ptr();
  std::string h;
  h += "/* " + p + "model.h: the vehicle model x' = f(x, u) and its exact Jacobians, in C99.\n";
  h += " *\n";
  h += " * Generated by `nrtrack codegen` from the model's own templated definition (traced,\n";
  h += " * simplified and differentiated symbolically). Do not edit: regenerate instead.\n";
  h += " *\n";
  h += " * Embedded contract: no dynamic memory, no global state, only <math.h>; every array is\n";
  h += " * owned by the caller. Matrices are column-major. Computes in " +
       std::string(n.precision.type()) + " (" + n.precision.fn("sin") + ", " +
       n.precision.fn("cos") + ", ...).\n */\n";
  h += "#ifndef " + guard + "\n#define " + guard + "\n\n";
  h += concat("#define ", n.macro, "NX ", std::to_string(t.nx), "  /* states */\n");
  h += concat("#define ", n.macro, "NU ", std::to_string(t.nu), "  /* inputs */\n");
  h += concat("#define ", n.macro, "NY ", std::to_string(t.ny), "  /* tracked outputs */\n");
  h += concat("#define ", n.macro, "A_NONZEROS ",
              std::to_string(count_nonzeros(t.graph, J, 0, a_size)), "  /* of NX * NX */\n");
  h += concat("#define ", n.macro, "B_NONZEROS ",
              std::to_string(count_nonzeros(t.graph, J, a_size, J.size())),
              "  /* of NX * NU */\n\n");
  h += "typedef " + std::string(n.precision.type()) + " " + r + ";\n\n";
  h += "#ifdef __cplusplus\nextern \"C\" {\n#endif\n\n";
  h += "/* xdot = f(x, u). x: NX values, u: NU, xdot: NX. */\n";
  h += "void " + p + "f(" + cr + " x, " + cr + " u, " + r + "* xdot);\n\n";
  h += "/* A = df/dx (NX x NX) and B = df/du (NX x NU), column-major:\n";
  h += " *   A[i + NX * j] = d xdot[i] / d x[j],   B[i + NX * j] = d xdot[i] / d u[j].\n";
  h += " * Every entry is written, structural zeros included. xdot = f(x, u) unless NULL. */\n";
  h += "void " + p + "jacobian(" + cr + " x, " + cr + " u, " + r + "* xdot, " + r + "* A, " + r +
       "* B);\n\n";
  h += "/* k directional derivatives in one call: dxdot_c = A dx_c + B du_c for c = 0 .. k-1,\n";
  h += " * with dx (NX x k), du (NU x k) and dxdot (NX x k) column-major; du == NULL means zero\n";
  h += " * input directions. Only the non-zeros of A and B are multiplied, so this is cheaper than\n";
  h += " * jacobian() and a product. xdot = f(x, u) unless NULL. */\n";
  h += "void " + p + "jvp(" + cr + " x, " + cr + " u, int k, " + cr + " dx, " + cr + " du, " + r +
       "* xdot, " + r + "* dxdot);\n\n";
  h += "#ifdef __cplusplus\n}\n#endif\n\n#endif /* " + guard + " */\n";
  return h;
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
  std::string c;
  c += "/* " + n.prefix + "model.c: generated by `nrtrack codegen`; see " + n.prefix +
       "model.h. Do not edit. */\n";
  c += "#include \"" + n.prefix + "model.h\"\n\n#include <math.h>\n\n";
  c += detail::model_f(t, n) + "\n" + detail::model_jacobian(t, J, n) + "\n" +
       detail::model_jvp(t, J, n);

  return std::string(kBundleFileMarker) + n.prefix + "model.h\n" + detail::model_header(t, J, n) +
         kBundleFileMarker + n.prefix + "model.c\n" + c;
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
