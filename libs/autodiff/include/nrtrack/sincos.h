/* SPDX-License-Identifier: BSD-3-Clause */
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
#include <stdint.h>
#include <string.h>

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

/* sin and cos of a = (4k + q) pi/2 + r, r in [-pi/4, pi/4]: Cephes' minimax polynomials on
 * r, then the quadrant q (0-3) picks and signs them. */
static inline void nrtrack_sincosf_quadrant(int q, float r, float* s, float* c) {
  const float z = r * r;
  const float sr = r + r * z * (-1.6666654611e-1f + z * (8.3321608736e-3f + z * -1.9515295891e-4f));
  const float cr = 1.0f - 0.5f * z +
                   z * z * (4.166664568298827e-2f + z * (-1.388731625493765e-3f + z * 2.443315711809948e-5f));
  const float sa = (q & 1) ? cr : sr;
  const float ca = (q & 1) ? sr : cr;
  *s = (q & 2) ? -sa : sa;
  *c = ((q + 1) & 2) ? -ca : ca;
}

/* Not inline (gcc warns on an inline function marked noinline); unused is no warning. */
#if defined(__GNUC__)
#define NRTRACK_SINCOS_RARE static __attribute__((noinline, cold, unused))
#else
#define NRTRACK_SINCOS_RARE static inline
#endif

/* |a| >= 8192, out of line (NRTRACK_SINCOS_RARE) so that nrtrack_sincosf stays small enough to
 * inline: sinf and cosf for NaN and infinities; for a finite a, an exact reduction
 * (Payne-Hanek): a = m 2^e with the 24-bit integer m, so a (2/pi) mod 4 = m ((2/pi) 2^e mod 4),
 * and the bits of 2/pi that matter are 96 from weight 2^1 down, taken from a table: a
 * 24 x 96-bit product in integer arithmetic, the same few dozen instructions for every such a
 * (newlib's sinf takes thousands on the Cortex-M4, 5.85 M instructions in a blimp step at
 * 1e30). The angle is wrapped by whole turns only: the derivatives stay exactly cos and -sin. */
NRTRACK_SINCOS_RARE void nrtrack_sincosf_large(float a, float* s, float* c) {
  /* 2/pi in binary after 32 zero bits: bit p of the stream has weight 2^(31 - p). */
  static const uint32_t two_over_pi[8] = {0x00000000u, 0xA2F9836Eu, 0x4E441529u, 0xFC2757D1u,
                                          0xF534DDC0u, 0xDB629599u, 0x3C439041u, 0xFE5163ABu};
  uint32_t bits, m, x[3], hi, mid, lo;
  uint64_t p, f;
  int e, at, w, shift, i, up, q;
  int64_t signed_f;
  float r;
  if (!(fabsf(a) <= 3.40282347e38f)) {
    *s = sinf(a);
    *c = cosf(a);
    return;
  }
  memcpy(&bits, &a, sizeof bits);
  m = (bits & 0x7FFFFFu) | 0x800000u;
  e = (int)((bits >> 23) & 0xFFu) - 150; /* |a| = m 2^e, e >= -10 here */
  at = e + 30;                           /* the stream's bit of weight 2^(1 - e) */
  w = at >> 5;
  shift = at & 31;
  for (i = 0; i < 3; ++i)
    x[i] = (two_over_pi[w + i] << shift) | (shift ? two_over_pi[w + i + 1] >> (32 - shift) : 0u);
  /* m times the window x (2 integer bits, 94 fraction bits), modulo 4. */
  p = (uint64_t)m * x[2];
  lo = (uint32_t)p;
  p = (uint64_t)m * x[1] + (p >> 32);
  mid = (uint32_t)p;
  hi = (uint32_t)((uint64_t)m * x[0] + (p >> 32));
  /* The fraction in 64 bits, rounded to the nearest quadrant: f - 1 from one half on. */
  f = ((uint64_t)(hi & 0x3FFFFFFFu) << 34) | ((uint64_t)mid << 2) | (lo >> 30);
  up = (int)(f >> 63);
  signed_f = up ? -(int64_t)(~f) - 1 : (int64_t)f;
  q = (int)((hi >> 30) + (uint32_t)up) & 3;
  r = (float)signed_f * 8.515303950216386e-20f; /* pi/2 2^-64 */
  if (bits >> 31) { /* a < 0: the same reduction of -a, negated */
    q = -q & 3;
    r = -r;
  }
  nrtrack_sincosf_quadrant(q, r, s, c);
}

/* Branch-free for |a| < 8192: Cody-Waite reduction by pi/2 in three parts (the first two with
 * few significant bits, so k times them is exact for these k), all in float: nothing is
 * computed in double, which a single-precision FPU would emulate. Within 2 ulp of sinf and
 * cosf there, 3 beyond (the exact reduction above; tested). Every finite angle costs a bounded
 * number of instructions. */
static inline void nrtrack_sincosf(float a, float* s, float* c) {
  float k, r;
  int q;
  if (!(fabsf(a) < 8192.0f)) {
    nrtrack_sincosf_large(a, s, c);
    return;
  }
  q = (int)(a * 0.636619772f + (a >= 0.0f ? 0.5f : -0.5f)); /* nearest multiple of pi/2 */
  k = (float)q;
  r = ((a - k * 1.5703125f) - k * 4.837512969970703125e-4f) - k * 7.549789948768648e-8f;
  nrtrack_sincosf_quadrant(q & 3, r, s, c); /* two's complement: -1 & 3 is 3 */
}

#endif /* NRTRACK_SINCOS_H */
