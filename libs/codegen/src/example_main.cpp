// SPDX-License-Identifier: BSD-3-Clause
// example_main.cpp — main.c of the generated folder: the generated code in use, and timed.
#include "c_arrays.hpp"
#include "text_template.hpp"

#include <nrtrack/codegen/example_project.hpp>

namespace nrtrack::codegen {
namespace {

const char* const kClosedLoop = R"(/* main.c: the generated @vehicle@ model and NR controller in a closed loop, as a self-test.
 *
 * The plant is the generated model itself, integrated with RK4 between control ticks; the
 * reference is a unit step of the first output (@first_output@) from the vehicle's rest point.
 * Prints the response once a second and what a step costs (@p@counter.h: nanoseconds on a
 * host, cycles or instructions on the Cortex-M4). Exits non-zero if a step fails, the step is
 * not approached, or a non-finite state is accepted: `make test` runs it on the target.
 */
#define _POSIX_C_SOURCE 199309L /* clock_gettime, on hosted targets */
#include "@p@counter.h"
#include "@p@nr.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

static const @real@ @s@rest_state[@NX@] = @rest_state@;
static const int @s@output_state[@NY@] = @output_state@;
static const int @s@is_angle[@NX@] = @state_is_angle@; /* 1: an angle state (rad) */

/* One RK4 step of length h of the plant with the input held. */
static void @s@plant_step(@real@* x, const @real@* u, @real@ h) {
  @real@ k1[@NX@], k2[@NX@], k3[@NX@], k4[@NX@], s[@NX@];
  const @real@ half = h / 2, sixth = h / 6;
  int i;
  @p@f(x, u, k1);
  for (i = 0; i < @NX@; ++i) s[i] = x[i] + half * k1[i];
  @p@f(s, u, k2);
  for (i = 0; i < @NX@; ++i) s[i] = x[i] + half * k2[i];
  @p@f(s, u, k3);
  for (i = 0; i < @NX@; ++i) s[i] = x[i] + h * k3[i];
  @p@f(s, u, k4);
  for (i = 0; i < @NX@; ++i) x[i] += sixth * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
}

/* The step's cost far outside any flight: random states and references up to 1e6 in every
 * component, angles up to 1e30 rad, a NaN and an infinite state and reference, each from a
 * fresh reset. The worst of them bounds what a step can cost. */
static @p@count @s@worst_case(int* steps) {
  static const double scales[] = {1, 1e3, 1e6};
  static const double angles[] = {0, 9000, 1e5, 1e30, -1e30};
  const double nan = (double)NAN, inf = (double)INFINITY;
  @p@nr_state s;
  @real@ x[@NX@], r[@NY@], rdot[@NY@], u[@NU@];
  @p@count worst = 0;
  unsigned long seed = 12345;
  int draw, i;
  *steps = 0;
  for (draw = 0; draw < 34; ++draw) {
    const double scale = scales[draw % 3];
    @p@count begin, spent;
    for (i = 0; i < @NX@ + 2 * @NY@; ++i) {
      double v;
      seed = (seed * 1103515245ul + 12345ul) & 0x7FFFFFFFul;
      v = scale * (2.0 * (double)seed / 2147483647.0 - 1.0);
      if (i < @NX@) x[i] = (@real@)((double)@s@rest_state[i] + v);
      else if (i < @NX@ + @NY@) r[i - @NX@] = (@real@)v;
      else rdot[i - @NX@ - @NY@] = (@real@)v;
    }
    for (i = 0; i < @NX@; ++i)
      if (@s@is_angle[i]) x[i] = (@real@)angles[draw % 5];
    if (draw == 30) x[0] = (@real@)nan;
    if (draw == 31) x[0] = (@real@)inf;
    if (draw == 32) r[0] = (@real@)nan;
    if (draw == 33) r[0] = (@real@)inf;
    @p@nr_reset(&s, NULL);
    begin = @p@count_now();
    (void)@p@nr_step(&s, x, r, rdot, u);
    spent = @p@count_elapsed(begin, @p@count_now());
    if (spent > worst) worst = spent;
    *steps += 1;
  }
  return worst;
}

/* A NaN in the measurement must be refused and leave the controller exactly as it was. */
static int @s@refuses_bad_state(const @p@nr_state* s, const @real@* x, const @real@* r,
                                const @real@* rdot) {
  @p@nr_state copy = *s;
  @real@ bad[@NX@], u[@NU@];
  memcpy(bad, x, sizeof bad);
  bad[0] = NAN;
  return @p@nr_step(&copy, bad, r, rdot, u) == @M@NR_BAD_STATE && memcmp(&copy, s, sizeof copy) == 0;
}

int main(void) {
  const int ticks_per_second = (int)(1 / @M@NR_PERIOD_S + (@real@)0.5);
  const int ticks = 10 * ticks_per_second;
  const int substeps = 10;
  const @real@ h = @M@NR_PERIOD_S / substeps;
  @p@nr_state controller;
  @real@ x[@NX@], u[@NU@], r[@NY@], rdot[@NY@];
  @p@count total = 0, worst = 0, extreme;
  double start_error, end_error, share;
  int n, i;

  @p@count_init();
  for (i = 0; i < @NX@; ++i) x[i] = @s@rest_state[i];
  for (i = 0; i < @NY@; ++i) {
    r[i] = @s@rest_state[@s@output_state[i]] + (i == 0 ? 1 : 0);
    rdot[i] = 0;
  }
  start_error = (double)(r[0] - x[@s@output_state[0]]);
  @p@nr_reset(&controller, NULL);

  printf("%6s", "t [s]");
  for (i = 0; i < @NY@; ++i) printf("   y[%d]    ", i);
  for (i = 0; i < @NU@; ++i) printf("   u[%d]    ", i);
  printf("\n");
  for (n = 1; n <= ticks; ++n) {
    const @p@count begin = @p@count_now();
    @p@count spent;
    const int rc = @p@nr_step(&controller, x, r, rdot, u);
    if (rc != @M@NR_OK && rc != @M@NR_CLAMPED) {
      printf("FAILED: the step returned %d at tick %d\n", rc, n);
      return 1;
    }
    spent = @p@count_elapsed(begin, @p@count_now());
    total += spent;
    if (spent > worst) worst = spent;
    for (i = 0; i < substeps; ++i) @s@plant_step(x, u, h);
    if (n % ticks_per_second == 0) {
      printf("%6.2f", (double)n / ticks_per_second);
      for (i = 0; i < @NY@; ++i) printf(" %11.4g", (double)x[@s@output_state[i]]);
      for (i = 0; i < @NU@; ++i) printf(" %11.4g", (double)u[i]);
      printf("\n");
    }
  }
  printf("nr step: %.1f %s on average, %llu at most, over %d steps (%lu near-singular, %lu barrier, "
         "%lu clamped)\n", (double)total / ticks, @p@count_unit(), (unsigned long long)worst, ticks,
         controller.damped_pinv, controller.cbf_active, controller.clamped);
  /* The worst step as a share of the period, at the clock @p@counter.h states. */
  share = (double)worst / (@M@COUNT_HZ * (double)@M@NR_PERIOD_S);
  printf("nr step: at most %.3g %% of the %g s period at %g %s per second\n", 100 * share,
         (double)@M@NR_PERIOD_S, @M@COUNT_HZ, @p@count_unit());
  if (share > 1000) {
    printf("FAILED: a step counted %llu %s, over 1000 periods: the counter is broken or wrapped\n",
           (unsigned long long)worst, @p@count_unit());
    return 1;
  }
  if (share > 1)
    printf("WARNING: the step takes %.3g times its period: at this clock it misses its deadlines\n",
           share);
  extreme = @s@worst_case(&n);
  share = (double)extreme / (@M@COUNT_HZ * (double)@M@NR_PERIOD_S);
  printf("nr step: worst case %llu %s over %d extreme states (%.3g %% of the period); stack: make size\n",
         (unsigned long long)extreme, @p@count_unit(), n, 100 * share);
  if (share > 1)
    printf("WARNING: at its worst the step takes %.3g times its period\n", share);

  end_error = (double)(r[0] - x[@s@output_state[0]]);
  if (!(end_error < 0.5 * start_error && end_error > -0.5 * start_error)) {
    printf("FAILED: after 10 s the first output is still %g from the step's %g\n", end_error,
           start_error);
    return 1;
  }
  if (!@s@refuses_bad_state(&controller, x, r, rdot)) {
    printf("FAILED: a NaN in the state was not refused with @M@NR_BAD_STATE\n");
    return 1;
  }
  printf("self-test passed\n");
  return 0;
}
)";

const char* const kModelOnly = R"(/* main.c: the generated model at its rest point: f, the Jacobians, and their cost
 * (@p@counter.h: nanoseconds on a host, cycles or instructions on the Cortex-M4).
 * Build with `make` or `cmake -S . -B build && cmake --build build`.
 */
#define _POSIX_C_SOURCE 199309L /* clock_gettime, on hosted targets */
#include "@p@counter.h"
#include "@p@model.h"

#include <stdio.h>

static const @real@ @s@rest_state[@NX@] = @rest_state@;
static const @real@ @s@rest_input[@NU@] = @rest_input@;

int main(void) {
  @real@ x[@NX@], xdot[@NX@], A[@NX@ * @NX@], B[@NX@ * @NU@];
  const int repeats = 1000;
  const @real@ nudge = (@real@)1e-9;
  @p@count start, f_cost, jacobian_cost;
  int i, n;

  @p@count_init();
  for (i = 0; i < @NX@; ++i) x[i] = @s@rest_state[i];
  @p@jacobian(x, @s@rest_input, xdot, A, B);
  printf("xdot at rest:");
  for (i = 0; i < @NX@; ++i) printf(" %.6g", (double)xdot[i]);
  printf("\nnon-zeros: A %d of %d, B %d of %d\n", @M@A_NONZEROS, @NX@ * @NX@,
         @M@B_NONZEROS, @NX@ * @NU@);

  /* The state moves a little each call so nothing can be hoisted out of the loops. */
  start = @p@count_now();
  for (n = 0; n < repeats; ++n) {
    @p@f(x, @s@rest_input, xdot);
    x[0] += nudge * xdot[0];
  }
  f_cost = @p@count_elapsed(start, @p@count_now());
  start = @p@count_now();
  for (n = 0; n < repeats; ++n) {
    @p@jacobian(x, @s@rest_input, xdot, A, B);
    x[0] += nudge * A[0];
  }
  jacobian_cost = @p@count_elapsed(start, @p@count_now());
  printf("f: %.1f %s, jacobian: %.1f %s per call\n", (double)f_cost / repeats, @p@count_unit(),
         (double)jacobian_cost / repeats, @p@count_unit());
  return 0;
}
)";

}  // namespace

GeneratedFile example_main_nr(const NrSettings& s, const CodeNames& n) {
  const Substitutions subs = {
      {"p", n.prefix},
      {"M", n.macro},
      {"real", n.real},
      {"s", n.prefix + "example_"},
      {"NX", n.macro + "NX"},
      {"NU", n.macro + "NU"},
      {"NY", n.macro + "NY"},
      {"vehicle", s.vehicle},
      {"first_output", comment_safe(s.output_names.empty() ? "" : s.output_names[0])},
      {"rest_state", real_list(s.rest_state, n.precision)},
      {"output_state", int_list(s.output_state)},
      {"state_is_angle", int_list(s.state_is_angle)},
  };
  return {"main.c", fill(kClosedLoop, subs)};
}

GeneratedFile example_main_model(const std::vector<double>& rest_state,
                                 const std::vector<double>& rest_input, const CodeNames& n) {
  const Substitutions subs = {
      {"p", n.prefix},
      {"M", n.macro},
      {"real", n.real},
      {"s", n.prefix + "example_"},
      {"NX", n.macro + "NX"},
      {"NU", n.macro + "NU"},
      {"rest_state", real_list(rest_state, n.precision)},
      {"rest_input", real_list(rest_input, n.precision)},
  };
  return {"main.c", fill(kModelOnly, subs)};
}

}  // namespace nrtrack::codegen
