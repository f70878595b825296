/* nrtrack/sincos.h - sin and cos of one angle together, in double and in float.
 *
 * C99 and C++. This is the one copy: the dual numbers' sin and cos (nrtrack/dual.hpp) use the
 * double version, and `nrtrack codegen` copies this file next to generated model code, double
 * or float, which calls it where a model takes the sine and cosine of the same angle. Inline,
 * the compiler interleaves it with the model's arithmetic, which a libm call prevents; branch-
 * free, a step costs the same at every attitude (newlib's sinf takes 34 instructions near 0 and
 * 94 at 0.7 rad on a Cortex-M4). Both round the quadrant by conversion, so -ffast-math cannot
 * fold the reduction away. */
#ifndef NRTRACK_SINCOS_H
#define NRTRACK_SINCOS_H

#include <math.h>

/* Branch-free for |a| < 1e5 (libm beyond, and for NaN and infinities): Cody-Waite reduction by
 * pi/2 in two parts (the first has 33 significant bits, so k times it is exact) and fdlibm's
 * minimax polynomials on [-pi/4, pi/4]. Absolute error about 2e-16: 1-2 ulp from libm's. */
static inline void nrtrack_sincos(double a, double* s, double* c) {
  const double two_over_pi = 6.36619772367581382433e-01;
  const double pi_over_2_hi = 1.57079632673412561417e+00; /* 33 bits of pi/2 */
  const double pi_over_2_lo = 6.07710050650619224932e-11; /* pi/2 - pi_over_2_hi */
  long long n;
  double k, r, z, ps, pc, sr, cr, sa, ca;
  int q;
  if (!(fabs(a) < 1e5)) {
    *s = sin(a);
    *c = cos(a);
    return;
  }
  /* The nearest multiple of pi/2, rounded by conversion (adding and subtracting 1.5 * 2^52
   * would be folded away under -ffast-math). */
  n = (long long)(a * two_over_pi + (a >= 0.0 ? 0.5 : -0.5));
  k = (double)n;
  r = (a - k * pi_over_2_hi) - k * pi_over_2_lo;
  z = r * r;
  /* The sine and cosine polynomials side by side, one coefficient of each per power. */
  ps = 1.58969099521155010221e-10, pc = -1.13596475577881948265e-11;
  ps = ps * z + -2.50507602534068634195e-08, pc = pc * z + 2.08757232129817482790e-09;
  ps = ps * z + 2.75573137070700676789e-06, pc = pc * z + -2.75573143513906633035e-07;
  ps = ps * z + -1.98412698298579493134e-04, pc = pc * z + 2.48015872894767294178e-05;
  ps = ps * z + 8.33333333332248946124e-03, pc = pc * z + -1.38888888888741095749e-03;
  ps = ps * z + -1.66666666666666324348e-01, pc = pc * z + 4.16666666666666019037e-02;
  sr = r + r * z * ps;
  cr = 1.0 - 0.5 * z + z * z * pc;
  /* Quadrant q of a: sin a = (sr, cr, -sr, -cr)[q], cos a = (cr, -sr, -cr, sr)[q]. */
  q = (int)(n & 3); /* two's complement: -1 & 3 is 3, the quadrant of a negative n too */
  sa = (q & 1) ? cr : sr;
  ca = (q & 1) ? sr : cr;
  *s = (q & 2) ? -sa : sa;
  *c = ((q + 1) & 2) ? -ca : ca;
}

/* For |a| < 8192 (sinf and cosf beyond, and for NaN and infinities): Cody-Waite reduction by
 * pi/2 in three parts (the first two with few significant bits, so k times them is exact for
 * these k) and Cephes' minimax polynomials on [-pi/4, pi/4], all in float: nothing is computed in
 * double, which a single-precision FPU would emulate. Within 2 ulp of sinf and cosf (tested). */
static inline void nrtrack_sincosf(float a, float* s, float* c) {
  float k, r, z, sr, cr, sa, ca;
  int q;
  if (!(fabsf(a) < 8192.0f)) {
    *s = sinf(a);
    *c = cosf(a);
    return;
  }
  q = (int)(a * 0.636619772f + (a >= 0.0f ? 0.5f : -0.5f)); /* nearest multiple of pi/2 */
  k = (float)q;
  r = ((a - k * 1.5703125f) - k * 4.837512969970703125e-4f) - k * 7.549789948768648e-8f;
  z = r * r;
  sr = r + r * z * (-1.6666654611e-1f + z * (8.3321608736e-3f + z * -1.9515295891e-4f));
  cr = 1.0f - 0.5f * z +
       z * z * (4.166664568298827e-2f + z * (-1.388731625493765e-3f + z * 2.443315711809948e-5f));
  q &= 3; /* two's complement: -1 & 3 is 3, the quadrant of a negative k too */
  sa = (q & 1) ? cr : sr;
  ca = (q & 1) ? sr : cr;
  *s = (q & 2) ? -sa : sa;
  *c = ((q + 1) & 2) ? -ca : ca;
}

#endif /* NRTRACK_SINCOS_H */
