// SPDX-License-Identifier: BSD-3-Clause
// Every operation a model may use, printed as C by the SDK emitter, compiled and run in both
// precisions: the C agrees with f<double> and the Dual Jacobian.
#include "c_toolchain.hpp"

#include <nrtrack/codegen/model_code.hpp>
#include <nrtrack/sdk/vehicle.hpp>

#include <gtest/gtest.h>

#include <cmath>

namespace nrtrack::codegen_test_models {

// Inside nrtrack, as vehicle models are, so sincos and square resolve for S = double too.
struct EveryOperation {
  static constexpr int nx = 3, nu = 2, ny = 1;
  template <class S>
  void f(const S* x, const S* u, S* xdot) const {
    using std::atan2;
    using std::exp;
    using std::log;
    using std::sqrt;
    using std::tan;
    S s, c;
    sincos(x[0], s, c);
    xdot[0] = s * u[0] + tan(x[1]) - sqrt(x[2] * x[2] + 1.0);
    xdot[1] = exp(-x[0]) * log(2.0 + c) + atan2(x[1], x[2] + 2.0) / (1.0 + square(u[1]));
    xdot[2] = 3.0 - x[2] * 0.25;
  }
};

}  // namespace nrtrack::codegen_test_models

namespace {

using Model = nrtrack::codegen_test_models::EveryOperation;
using namespace codegen_test;

void check(bool single) {
  const std::string dir = fresh_folder(single ? "every_operation_float" : "every_operation_double");
  Model m;
  nrtrack::codegen::ModelTrace trace = nrtrack::codegen::trace_model(m);
  const nrtrack_codegen_request request{"ops_", single ? 1 : 0};
  const auto files = nrtrack::codegen::split_bundle(
      nrtrack::codegen::model_c_bundle(trace, request), "ops_model.c");
  // The sine and cosine of one angle come from nrtrack_sincos(f), whose header travels with
  // the model.
  ASSERT_EQ(files.size(), 3u);
  EXPECT_EQ(files[2].name, "nrtrack_sincos.h");
  EXPECT_EQ(files[2].text, nrtrack::codegen::kSincosHeaderText);
  for (const auto& f : files) write_text(dir + "/" + f.name, f.text);
  ASSERT_EQ(compile_objects(dir, {"ops_model.c"}, single), "");

  const std::vector<std::vector<double>> points = {{0.3, -0.4, 1.2, 0.7, -1.1},
                                                   {-1.0, 0.2, -0.5, -0.3, 2.0}};
  std::string program = "#include \"ops_model.h\"\n#include <stdio.h>\n";
  program += "static const double points[2][5] = {" + c_doubles(points[0]) + ", " +
             c_doubles(points[1]) + "};\n";
  program += R"(static void print(const char* name, int k, const ops_real* v, int n) {
  int i;
  printf("%s%d", name, k);
  for (i = 0; i < n; ++i) printf(" %.17g", (double)v[i]);
  printf("\n");
}
int main(void) {
  int k, i;
  for (k = 0; k < 2; ++k) {
    ops_real x[3], u[2], xdot[3], A[9], B[6], dx[3] = {1, -2, 0.5}, du[2] = {0.25, 1}, jv[3];
    for (i = 0; i < 3; ++i) x[i] = (ops_real)points[k][i];
    for (i = 0; i < 2; ++i) u[i] = (ops_real)points[k][3 + i];
    ops_f(x, u, xdot);
    print("f", k, xdot, 3);
    ops_jacobian(x, u, NULL, A, B);
    print("A", k, A, 9);
    print("B", k, B, 6);
    ops_jvp(x, u, 1, dx, du, NULL, jv);
    print("jvp", k, jv, 3);
  }
  return 0;
}
)";
  write_text(dir + "/check.c", program);
  const auto r = build_and_run(dir, "check.c", {"ops_model.c"}, dir);
  ASSERT_EQ(r.code, 0) << r.text;
  const auto out = parse_named_numbers(r.text);

  using Adapter = nrtrack::sdk::VehicleAdapter<Model>;
  const double tol = single ? 2e-5 : 1e-13;
  for (int k = 0; k < 2; ++k) {
    const std::string key = std::to_string(k);
    const double* x = points[k].data();
    const double* u = points[k].data() + 3;
    double f[3], A[9], B[6];
    m.f(x, u, f);
    Adapter::jacobian(&m, x, u, nullptr, A, B);
    const double dx[3] = {1, -2, 0.5}, du[2] = {0.25, 1};
    ASSERT_EQ(out.at("f" + key).size(), 3u);
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(out.at("f" + key)[i], f[i], tol * (1 + std::abs(f[i])));
      double jv = 0;
      for (int j = 0; j < 3; ++j) jv += A[j * 3 + i] * dx[j];
      for (int j = 0; j < 2; ++j) jv += B[j * 3 + i] * du[j];
      EXPECT_NEAR(out.at("jvp" + key)[i], jv, tol * (1 + std::abs(jv)));
    }
    for (int i = 0; i < 9; ++i) EXPECT_NEAR(out.at("A" + key)[i], A[i], tol * (1 + std::abs(A[i])));
    for (int i = 0; i < 6; ++i) EXPECT_NEAR(out.at("B" + key)[i], B[i], tol * (1 + std::abs(B[i])));
  }
}

TEST(EveryOperationInC, Double) { check(false); }
TEST(EveryOperationInC, Float) { check(true); }

}  // namespace
