// example_main.cpp — main.c of the generated folder: the generated code in use, and timed.
#include "c_arrays.hpp"
#include "text_template.hpp"

#include <nrtrack/codegen/example_project.hpp>

namespace nrtrack::codegen {
namespace {

const char* const kClosedLoop = R"(/* main.c: the generated @vehicle@ model and NR controller in a closed loop.
 *
 * The plant is the generated model itself, integrated with RK4 between control ticks; the
 * reference is a unit step of the first output (@first_output@) from the vehicle's rest point.
 * Prints the response once a second and the measured time per controller step.
 * Build with `make` or `cmake -S . -B build && cmake --build build`.
 */
#include "@p@nr.h"

#include <stdio.h>
#include <time.h>

static const @real@ rest_state[@M@NX] = @rest_state@;
static const int output_state[@M@NY] = @output_state@;

/* One RK4 step of length h of the plant with the input held. */
static void plant_step(@real@* x, const @real@* u, @real@ h) {
  @real@ k1[@M@NX], k2[@M@NX], k3[@M@NX], k4[@M@NX], s[@M@NX];
  int i;
  @p@f(x, u, k1);
  for (i = 0; i < @M@NX; ++i) s[i] = x[i] + h / 2 * k1[i];
  @p@f(s, u, k2);
  for (i = 0; i < @M@NX; ++i) s[i] = x[i] + h / 2 * k2[i];
  @p@f(s, u, k3);
  for (i = 0; i < @M@NX; ++i) s[i] = x[i] + h * k3[i];
  @p@f(s, u, k4);
  for (i = 0; i < @M@NX; ++i) x[i] += h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
}

int main(void) {
  const int ticks_per_second = (int)(1.0 / @M@NR_PERIOD_S + 0.5);
  const int ticks = 10 * ticks_per_second;
  const int substeps = 10;
  const @real@ h = (@real@)(@M@NR_PERIOD_S / substeps);
  @p@nr_state controller;
  @real@ x[@M@NX], u[@M@NU], r[@M@NY], rdot[@M@NY];
  double busy = 0.0;
  int n, i;

  for (i = 0; i < @M@NX; ++i) x[i] = rest_state[i];
  for (i = 0; i < @M@NY; ++i) {
    r[i] = rest_state[output_state[i]] + (i == 0 ? 1 : 0);
    rdot[i] = 0;
  }
  @p@nr_reset(&controller, NULL);

  printf("%6s", "t [s]");
  for (i = 0; i < @M@NY; ++i) printf("   y[%d]    ", i);
  for (i = 0; i < @M@NU; ++i) printf("   u[%d]    ", i);
  printf("\n");
  for (n = 1; n <= ticks; ++n) {
    const clock_t start = clock();
    if (@p@nr_step(&controller, x, r, rdot, u) != @M@NR_OK) {
      fprintf(stderr, "the command is not finite at tick %d\n", n);
      return 1;
    }
    busy += (double)(clock() - start);
    for (i = 0; i < substeps; ++i) plant_step(x, u, h);
    if (n % ticks_per_second == 0) {
      printf("%6.2f", n * @M@NR_PERIOD_S);
      for (i = 0; i < @M@NY; ++i) printf(" %11.4g", (double)x[output_state[i]]);
      for (i = 0; i < @M@NU; ++i) printf(" %11.4g", (double)u[i]);
      printf("\n");
    }
  }
  printf("nr step: %.1f us on average over %d steps (%lu near-singular, %lu barrier)\n",
         1e6 * busy / CLOCKS_PER_SEC / ticks, ticks, controller.damped_pinv,
         controller.cbf_active);
  return 0;
}
)";

const char* const kModelOnly = R"(/* main.c: the generated model at its rest point: f, the Jacobians, and their cost.
 * Build with `make` or `cmake -S . -B build && cmake --build build`.
 */
#include "@p@model.h"

#include <stdio.h>
#include <time.h>

static const @real@ rest_state[@M@NX] = @rest_state@;
static const @real@ rest_input[@M@NU] = @rest_input@;

int main(void) {
  @real@ x[@M@NX], xdot[@M@NX], A[@M@NX * @M@NX], B[@M@NX * @M@NU];
  const int repeats = 100000;
  clock_t start;
  double f_time, jacobian_time;
  int i, n;

  for (i = 0; i < @M@NX; ++i) x[i] = rest_state[i];
  @p@jacobian(x, rest_input, xdot, A, B);
  printf("xdot at rest:");
  for (i = 0; i < @M@NX; ++i) printf(" %.6g", (double)xdot[i]);
  printf("\nnon-zeros: A %d of %d, B %d of %d\n", @M@A_NONZEROS, @M@NX * @M@NX,
         @M@B_NONZEROS, @M@NX * @M@NU);

  /* The state moves a little each call so nothing can be hoisted out of the loops. */
  start = clock();
  for (n = 0; n < repeats; ++n) {
    @p@f(x, rest_input, xdot);
    x[0] += (@real@)1e-9 * xdot[0];
  }
  f_time = (double)(clock() - start) / CLOCKS_PER_SEC / repeats;
  start = clock();
  for (n = 0; n < repeats; ++n) {
    @p@jacobian(x, rest_input, xdot, A, B);
    x[0] += (@real@)1e-9 * A[0];
  }
  jacobian_time = (double)(clock() - start) / CLOCKS_PER_SEC / repeats;
  printf("f: %.3f us, jacobian: %.3f us per call\n", 1e6 * f_time, 1e6 * jacobian_time);
  return 0;
}
)";

}  // namespace

GeneratedFile example_main_nr(const NrSettings& s, const CodeNames& n) {
  const Substitutions subs = {
      {"p", n.prefix},
      {"M", n.macro},
      {"real", n.real},
      {"vehicle", s.vehicle},
      {"first_output", comment_safe(s.output_names.empty() ? "" : s.output_names[0])},
      {"rest_state", real_list(s.rest_state, n.precision)},
      {"output_state", int_list(s.output_state)},
  };
  return {"main.c", fill(kClosedLoop, subs)};
}

GeneratedFile example_main_model(const std::vector<double>& rest_state,
                                 const std::vector<double>& rest_input, const CodeNames& n) {
  const Substitutions subs = {
      {"p", n.prefix},
      {"M", n.macro},
      {"real", n.real},
      {"rest_state", real_list(rest_state, n.precision)},
      {"rest_input", real_list(rest_input, n.precision)},
  };
  return {"main.c", fill(kModelOnly, subs)};
}

}  // namespace nrtrack::codegen
