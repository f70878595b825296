/* SPDX-License-Identifier: BSD-3-Clause */
/* nr_core.c - the Newton-Raphson flow step in C99; see nr_core.h, which must be included
 * first with the instantiation's macros defined. */

/* An IDE or a build that compiles every .c file of a folder stops here with the instruction,
 * rather than on the first macro this file expects. */
#ifndef NR_CORE_VERSION
#error "nr_core.c is not compiled on its own: the generated <prefix>nr.c includes it (after nr_core.h and the instantiation's macros). Leave nr_core.c out of the build's sources and compile <prefix>nr.c."
#else /* to the end of the file: the #error is the only message */

/* A fixed-size variant (the nr plugin compiles one per shipped vehicle shape): NR_CORE_VARIANT(n)
 * names its functions, which take the instantiation's setup and work types, and
 * NR_CORE_FIXED_NX, _NU, _NY and _NT (tangents) make the sizes compile-time constants, so the
 * compiler unrolls and vectorizes the passes over the block; the setup's sizes must equal them.
 * NR_CORE_KEEP keeps the instantiation's macros defined for another inclusion. */
#ifdef NR_CORE_VARIANT
#define NRC_FN(n) NR_CORE_VARIANT(n)
#else
#define NRC_FN(n) NR_CORE_NAME(n)
#endif
#ifdef NR_CORE_FIXED_NX
#define NRC_NX(s) NR_CORE_FIXED_NX
#define NRC_NU(s) NR_CORE_FIXED_NU
#define NRC_NY(s) NR_CORE_FIXED_NY
#define NRC_NT(s) NR_CORE_FIXED_NT
#else
#define NRC_NX(s) ((s)->nx)
#define NRC_NU(s) ((s)->nu)
#define NRC_NY(s) ((s)->ny)
#define NRC_NT(s) ((s)->nu + ((s)->rate_term == NR_CORE_RATE_SENSITIVITY ? 1 : 0))
#endif

#include <float.h>
#include <math.h>

#if NR_CORE_FLOAT
#define NRC_K(v) v##f /* a literal in the step's precision: no double promotions on an FPU */
#define NRC_FABS fabsf
#define NRC_SQRT sqrtf
#define NRC_REMAINDER remainderf
#define NRC_EPSILON FLT_EPSILON
#define NRC_PINV_CUTOFF (NRC_K(4.0) * FLT_EPSILON) /* singular values below this, relative, are noise */
#else
#define NRC_K(v) v
#define NRC_FABS fabs
#define NRC_SQRT sqrt
#define NRC_REMAINDER remainder
#define NRC_EPSILON DBL_EPSILON
#define NRC_PINV_CUTOFF 1e-15 /* numpy's pinv cut-off, relative to sigma_max */
#endif

/* The step's NaN checks are its only defence against a diverging prediction or a corrupt
 * measurement; -ffast-math and -ffinite-math-only let the compiler assume every value is finite
 * and delete them. */
#if defined(__FAST_MATH__) || (defined(__FINITE_MATH_ONLY__) && __FINITE_MATH_ONLY__)
#error "nr_core.c must not be compiled with -ffast-math or -ffinite-math-only: its NaN checks would be removed"
#endif

NR_CORE_API NRC_REAL NRC_FN(wrap_angle)(NRC_REAL a) {
  const NRC_REAL w = NRC_REMAINDER(a, NRC_K(6.283185307179586)); /* [-pi, pi] */
  return w <= -NRC_K(3.141592653589793) ? w + NRC_K(6.283185307179586) : w;
}

/* ---- 1-2. The prediction ---------------------------------------------------------------- */

/* dz = [f(z0, u) | A Z + B seed] at the state z0 of block z: the state's derivative and every
 * tangent's in one jvp call, so each integrator stage also advances the exact sensitivities
 * (the tangent equation is linear, so the integrator's step applied to it is exactly the
 * derivative of that step: no step-size error in J). */
static int NRC_FN(derivative)(const NR_CORE_NAME(setup) * s, NR_CORE_NAME(work) * w,
                                    int nt, const NRC_REAL* z, const NRC_REAL* u, NRC_REAL* dz) {
  w->model_result = s->jvp(s->model, z, u, nt, z + NRC_NX(s), s->input_seed, dz,
                            dz + NRC_NX(s));
  w->model_directions = nt;
  return w->model_result;
}

/* for (i = 0; i < n; ++i) S(i) over the prediction's block, the busiest loops after the model.
 * A vectorizing target (SSE2, NEON) gets the plain loop, which its compiler vectorizes best;
 * without a vector unit (the Cortex-M4) four at a time, since compilers do not unroll at -O2:
 * a quarter fewer instructions there, and 10-15 % slower on the host if done there too. */
#if defined(__SSE2__) || defined(__ARM_NEON) || defined(__ARM_NEON__)
#define NRC_EACH(i, n, S) for (i = 0; i < (n); ++i) S(i)
#else
/* The bound is n rounded down to four, not i + 3 < n: gcc then warns (-Waggressive-loop-
 * optimizations) that a wrapped i + 3 would be undefined, on the Cortex-M4 at -O2. */
#define NRC_EACH(i, n, S)                     \
  for (i = 0; i < (n) - (n) % 4; i += 4) {    \
    S(i);                                     \
    S(i + 1);                                 \
    S(i + 2);                                 \
    S(i + 3);                                 \
  }                                           \
  for (; i < (n); ++i) S(i)
#endif

NR_CORE_API int NRC_FN(predict)(const NR_CORE_NAME(setup) * s, NR_CORE_NAME(work) * w,
                                      const NRC_REAL* x, const NRC_REAL* u) {
  const int nx = NRC_NX(s), nu = NRC_NU(s), ny = NRC_NY(s), nt = NRC_NT(s);
  const int nz = nx * (1 + nt);
  const NRC_REAL h = s->step_s, half_h = NRC_K(0.5) * h, sixth_h = h / NRC_K(6.0);
  NRC_REAL* restrict z = w->z;
  NRC_REAL* restrict k = w->k;
  NRC_REAL* restrict stage = w->stage;
  NRC_REAL* restrict sum = w->sum;
  int i, j, n;

  /* Input directions start at zero (x does not depend on u), seeded du = e_j; the rate
   * direction starts as the state's motion now, f(x, u), with du = 0 (s->input_seed). */
  for (i = 0; i < nx; ++i) z[i] = x[i];
  for (i = nx; i < nz; ++i) z[i] = NRC_K(0.0);
  w->model_directions = 0;
  if (s->rate_term == NR_CORE_RATE_SENSITIVITY &&
      (w->model_result = s->f(s->model, x, u, z + nx * (1 + nu))) != 0)
    return NR_CORE_MODEL_FAILED;

  for (n = 0; n < s->steps; ++n) {
    if (NRC_FN(derivative)(s, w, nt, z, u, k)) return NR_CORE_MODEL_FAILED;
    if (!NR_CORE_RK4 || !s->rk4) {
#define NRC_EULER(i) z[i] += h * k[i]
      NRC_EACH(i, nz, NRC_EULER);
#undef NRC_EULER
      continue;
    }
    /* Classical RK4, z+ = z + h/6 (k1 + 2 k2 + 2 k3 + k4), on state and tangents alike. */
#define NRC_RK4_1(i) sum[i] = k[i], stage[i] = z[i] + half_h * k[i]
#define NRC_RK4_2(i) sum[i] += NRC_K(2.0) * k[i], stage[i] = z[i] + half_h * k[i]
#define NRC_RK4_3(i) sum[i] += NRC_K(2.0) * k[i], stage[i] = z[i] + h * k[i]
#define NRC_RK4_4(i) z[i] += sixth_h * (sum[i] + k[i])
    NRC_EACH(i, nz, NRC_RK4_1);
    if (NRC_FN(derivative)(s, w, nt, stage, u, k)) return NR_CORE_MODEL_FAILED;
    NRC_EACH(i, nz, NRC_RK4_2);
    if (NRC_FN(derivative)(s, w, nt, stage, u, k)) return NR_CORE_MODEL_FAILED;
    NRC_EACH(i, nz, NRC_RK4_3);
    if (NRC_FN(derivative)(s, w, nt, stage, u, k)) return NR_CORE_MODEL_FAILED;
    NRC_EACH(i, nz, NRC_RK4_4);
#undef NRC_RK4_1
#undef NRC_RK4_2
#undef NRC_RK4_3
#undef NRC_RK4_4
  }

  /* With u held, moving x along its own motion only shifts time, so (dy/dx) f(x, u) is f at the
   * end state (docs/nr.md, rate_term_method). */
  w->model_directions = 0;
  if (s->rate_term == NR_CORE_RATE_END_STATE &&
      (w->model_result = s->f(s->model, z, u, w->end_rate)) != 0)
    return NR_CORE_MODEL_FAILED;
  for (i = 0; i < ny; ++i) {
    const int o = s->output_state[i];
    w->y[i] = z[o];
    for (j = 0; j < nu; ++j) w->J[i + ny * j] = z[o + nx * (1 + j)];
    w->rate[i] = s->rate_term == NR_CORE_RATE_SENSITIVITY ? z[o + nx * (1 + nu)]
                 : s->rate_term == NR_CORE_RATE_END_STATE ? w->end_rate[o]
                                                           : NRC_K(0.0);
  }
  return NR_CORE_OK;
}

/* ---- 4. The Newton-Raphson direction ---------------------------------------------------- */

/* Whether v (n values) has no NaN and no infinity: v - v is 0 exactly for every finite v and
 * NaN otherwise, so one comparison checks them all, where n isfinite tests branch n times (on
 * the Cortex-M4 each is a compare, a flag transfer and a branch). */
static int NRC_FN(all_finite)(const NRC_REAL* v, int n) {
  NRC_REAL poison = NRC_K(0.0);
  int i;
  for (i = 0; i < n; ++i) poison += v[i] - v[i];
  return poison == NRC_K(0.0);
}

/* The largest column sum of |a| (n x n). */
static NRC_REAL NRC_FN(one_norm)(const NRC_REAL* a, int n) {
  NRC_REAL best = NRC_K(0.0);
  int i, j;
  for (j = 0; j < n; ++j) {
    NRC_REAL sum = NRC_K(0.0);
    for (i = 0; i < n; ++i) sum += NRC_FABS(a[i + n * j]);
    if (best < sum) best = sum;
  }
  return best;
}

/* LU with partial pivoting of a (n x n) in place, then inv = a^-1 from the factors (the row
 * swaps applied to the identity, two triangular solves per column). Returns 0 on a zero or
 * non-finite pivot. */
static int NRC_FN(lu_inverse)(NRC_REAL* a, NRC_REAL* inv, int n) {
  int pivot[NR_CORE_MAX_NU];
  int c, r, k, j;
  for (c = 0; c < n; ++c) {
    int p = c;
    for (r = c + 1; r < n; ++r)
      if (NRC_FABS(a[r + n * c]) > NRC_FABS(a[p + n * c])) p = r;
    pivot[c] = p;
    if (a[p + n * c] == NRC_K(0.0) || !isfinite(a[p + n * c])) return 0;
    if (p != c)
      for (k = 0; k < n; ++k) {
        const NRC_REAL t = a[p + n * k];
        a[p + n * k] = a[c + n * k];
        a[c + n * k] = t;
      }
    {
      const NRC_REAL inv_pivot = NRC_K(1.0) / a[c + n * c];
      for (r = c + 1; r < n; ++r) {
        const NRC_REAL l = a[r + n * c] * inv_pivot;
        a[r + n * c] = l;
        for (k = c + 1; k < n; ++k) a[r + n * k] -= l * a[c + n * k];
      }
    }
  }
  for (j = 0; j < n * n; ++j) inv[j] = NRC_K(0.0);
  for (j = 0; j < n; ++j) inv[j + n * j] = NRC_K(1.0);
  for (c = 0; c < n; ++c)
    if (pivot[c] != c)
      for (k = 0; k < n; ++k) {
        const NRC_REAL t = inv[pivot[c] + n * k];
        inv[pivot[c] + n * k] = inv[c + n * k];
        inv[c + n * k] = t;
      }
  for (j = 0; j < n; ++j) {
    for (r = 1; r < n; ++r) {
      NRC_REAL sum = inv[r + n * j];
      for (k = 0; k < r; ++k) sum -= a[r + n * k] * inv[k + n * j];
      inv[r + n * j] = sum;
    }
    for (r = n - 1; r >= 0; --r) {
      NRC_REAL sum = inv[r + n * j];
      for (k = r + 1; k < n; ++k) sum -= a[r + n * k] * inv[k + n * j];
      inv[r + n * j] = sum / a[r + n * r];
    }
  }
  return 1;
}

/* inv = a^-1 for a 4 x 4 a by cofactors (Laplace expansion in complementary 2 x 2 minors):
 * both shipped vehicles have 4 inputs and 4 outputs, and this is a fraction of LU's cost with
 * no pivot search. Its error is of the order of cond(a) eps, like LU's; anything near singular
 * fails the condition test and goes to damped least squares. Returns 0 if det is 0 or not
 * finite. */
static int NRC_FN(inverse4)(const NRC_REAL* a, NRC_REAL* inv) {
#define NRC_M(r, c) a[(r) + 4 * (c)]
  const NRC_REAL s0 = NRC_M(0, 0) * NRC_M(1, 1) - NRC_M(1, 0) * NRC_M(0, 1);
  const NRC_REAL s1 = NRC_M(0, 0) * NRC_M(1, 2) - NRC_M(1, 0) * NRC_M(0, 2);
  const NRC_REAL s2 = NRC_M(0, 0) * NRC_M(1, 3) - NRC_M(1, 0) * NRC_M(0, 3);
  const NRC_REAL s3 = NRC_M(0, 1) * NRC_M(1, 2) - NRC_M(1, 1) * NRC_M(0, 2);
  const NRC_REAL s4 = NRC_M(0, 1) * NRC_M(1, 3) - NRC_M(1, 1) * NRC_M(0, 3);
  const NRC_REAL s5 = NRC_M(0, 2) * NRC_M(1, 3) - NRC_M(1, 2) * NRC_M(0, 3);
  const NRC_REAL c5 = NRC_M(2, 2) * NRC_M(3, 3) - NRC_M(3, 2) * NRC_M(2, 3);
  const NRC_REAL c4 = NRC_M(2, 1) * NRC_M(3, 3) - NRC_M(3, 1) * NRC_M(2, 3);
  const NRC_REAL c3 = NRC_M(2, 1) * NRC_M(3, 2) - NRC_M(3, 1) * NRC_M(2, 2);
  const NRC_REAL c2 = NRC_M(2, 0) * NRC_M(3, 3) - NRC_M(3, 0) * NRC_M(2, 3);
  const NRC_REAL c1 = NRC_M(2, 0) * NRC_M(3, 2) - NRC_M(3, 0) * NRC_M(2, 2);
  const NRC_REAL c0 = NRC_M(2, 0) * NRC_M(3, 1) - NRC_M(3, 0) * NRC_M(2, 1);
  const NRC_REAL det = s0 * c5 - s1 * c4 + s2 * c3 + s3 * c2 - s4 * c1 + s5 * c0;
  NRC_REAL d;
  int i;
  if (det == NRC_K(0.0) || !isfinite(det)) return 0;
  d = NRC_K(1.0) / det;
  inv[0 + 4 * 0] = NRC_M(1, 1) * c5 - NRC_M(1, 2) * c4 + NRC_M(1, 3) * c3;
  inv[0 + 4 * 1] = -NRC_M(0, 1) * c5 + NRC_M(0, 2) * c4 - NRC_M(0, 3) * c3;
  inv[0 + 4 * 2] = NRC_M(3, 1) * s5 - NRC_M(3, 2) * s4 + NRC_M(3, 3) * s3;
  inv[0 + 4 * 3] = -NRC_M(2, 1) * s5 + NRC_M(2, 2) * s4 - NRC_M(2, 3) * s3;
  inv[1 + 4 * 0] = -NRC_M(1, 0) * c5 + NRC_M(1, 2) * c2 - NRC_M(1, 3) * c1;
  inv[1 + 4 * 1] = NRC_M(0, 0) * c5 - NRC_M(0, 2) * c2 + NRC_M(0, 3) * c1;
  inv[1 + 4 * 2] = -NRC_M(3, 0) * s5 + NRC_M(3, 2) * s2 - NRC_M(3, 3) * s1;
  inv[1 + 4 * 3] = NRC_M(2, 0) * s5 - NRC_M(2, 2) * s2 + NRC_M(2, 3) * s1;
  inv[2 + 4 * 0] = NRC_M(1, 0) * c4 - NRC_M(1, 1) * c2 + NRC_M(1, 3) * c0;
  inv[2 + 4 * 1] = -NRC_M(0, 0) * c4 + NRC_M(0, 1) * c2 - NRC_M(0, 3) * c0;
  inv[2 + 4 * 2] = NRC_M(3, 0) * s4 - NRC_M(3, 1) * s2 + NRC_M(3, 3) * s0;
  inv[2 + 4 * 3] = -NRC_M(2, 0) * s4 + NRC_M(2, 1) * s2 - NRC_M(2, 3) * s0;
  inv[3 + 4 * 0] = -NRC_M(1, 0) * c3 + NRC_M(1, 1) * c1 - NRC_M(1, 2) * c0;
  inv[3 + 4 * 1] = NRC_M(0, 0) * c3 - NRC_M(0, 1) * c1 + NRC_M(0, 2) * c0;
  inv[3 + 4 * 2] = -NRC_M(3, 0) * s3 + NRC_M(3, 1) * s1 - NRC_M(3, 2) * s0;
  inv[3 + 4 * 3] = NRC_M(2, 0) * s3 - NRC_M(2, 1) * s1 + NRC_M(2, 2) * s0;
#undef NRC_M
  for (i = 0; i < 16; ++i) inv[i] *= d;
  return 1;
}

/* phi = sum_i sigma_i / (sigma_i^2 + lambda^2) v_i u_i^T b, lambda = pinv_damping sigma_max:
 * bounded gain in every direction however singular a (m x n) is. A one-sided (Hestenes)
 * Jacobi SVD: rotating the columns of W = a V until they are orthogonal gives W = U diag(sigma),
 * so u_i sigma_i is W's column i. It needs no workspace beyond W and V and is accurate for small
 * singular values, which is where the damping matters. a is overwritten with W. */
static void NRC_FN(damped_least_squares)(const NR_CORE_NAME(setup) * s,
                                               NR_CORE_NAME(work) * ws, NRC_REAL* a,
                                               const NRC_REAL* b, NRC_REAL* phi) {
  const int m = NRC_NY(s), n = NRC_NU(s);
  NRC_REAL *v = ws->rotation, *sigma = ws->sigma;
  NRC_REAL sigma_max = NRC_K(0.0), lambda, cutoff;
  int i, j, p, q, sweep;
  /* A NaN or an infinity in J or b (a diverged prediction; the inverse's determinant test sends
   * it here) has no direction: phi is NaN, so the step reports NR_CORE_NOT_FINITE at once, not
   * after every one of the SVD's sweeps. */
  if (!NRC_FN(all_finite)(a, m * n) || !NRC_FN(all_finite)(b, m)) {
    for (j = 0; j < n; ++j) phi[j] = (NRC_REAL)NAN;
    return;
  }
  for (i = 0; i < n * n; ++i) v[i] = NRC_K(0.0);
  for (i = 0; i < n; ++i) v[i + n * i] = NRC_K(1.0);
  for (sweep = 0; sweep < 60; ++sweep) {
    int rotated = 0;
    for (p = 0; p + 1 < n; ++p)
      for (q = p + 1; q < n; ++q) {
        NRC_REAL app = NRC_K(0.0), aqq = NRC_K(0.0), apq = NRC_K(0.0), zeta, t, c, sn;
        for (i = 0; i < m; ++i) {
          app += a[i + m * p] * a[i + m * p];
          aqq += a[i + m * q] * a[i + m * q];
          apq += a[i + m * p] * a[i + m * q];
        }
        if (apq == NRC_K(0.0) || NRC_FABS(apq) <= NRC_EPSILON * NRC_SQRT(app * aqq)) continue;
        rotated = 1;
        zeta = (aqq - app) / (NRC_K(2.0) * apq);
        t = (zeta >= NRC_K(0.0) ? NRC_K(1.0) : NRC_K(-1.0)) /
            (NRC_FABS(zeta) + NRC_SQRT(NRC_K(1.0) + zeta * zeta));
        c = NRC_K(1.0) / NRC_SQRT(NRC_K(1.0) + t * t);
        sn = c * t;
        for (i = 0; i < m; ++i) {
          const NRC_REAL wp = a[i + m * p], wq = a[i + m * q];
          a[i + m * p] = c * wp - sn * wq;
          a[i + m * q] = sn * wp + c * wq;
        }
        for (i = 0; i < n; ++i) {
          const NRC_REAL vp = v[i + n * p], vq = v[i + n * q];
          v[i + n * p] = c * vp - sn * vq;
          v[i + n * q] = sn * vp + c * vq;
        }
      }
    if (!rotated) break;
  }
  for (j = 0; j < n; ++j) {
    NRC_REAL sum = NRC_K(0.0);
    for (i = 0; i < m; ++i) sum += a[i + m * j] * a[i + m * j];
    sigma[j] = NRC_SQRT(sum);
    if (sigma[j] > sigma_max) sigma_max = sigma[j];
  }
  for (j = 0; j < n; ++j) phi[j] = NRC_K(0.0);
  if (!(sigma_max > NRC_K(0.0))) return; /* J = 0 (or NaN): no direction at all */
  lambda = s->pinv_damping * sigma_max;
  cutoff = NRC_PINV_CUTOFF * sigma_max; /* pinv_damping 0 is the pseudo-inverse */
  for (j = 0; j < n; ++j) {
    NRC_REAL along = NRC_K(0.0), gain;
    if (sigma[j] <= cutoff) continue;
    for (i = 0; i < m; ++i) along += a[i + m * j] * b[i];
    gain = NRC_K(1.0) / (sigma[j] * sigma[j] + lambda * lambda);
    if (!isfinite(gain)) continue;
    for (i = 0; i < n; ++i) phi[i] += (gain * along) * v[i + n * j];
  }
}

/* Well-conditioned square J (the normal case): the inverse (by cofactors for 4 x 4, else LU),
 * formed to get the exact 1-norm condition number kappa_1 = |J|_1 |J^-1|_1 (what LAPACK's
 * rcond reports; 1/kappa_1 is within a factor n of sigma_min/sigma_max). Otherwise damped least
 * squares. */
NR_CORE_API int NRC_FN(solve)(const NR_CORE_NAME(setup) * s, NR_CORE_NAME(work) * w,
                                    const NRC_REAL* J, const NRC_REAL* b, NRC_REAL* phi) {
  const int m = NRC_NY(s), n = NRC_NU(s);
  NRC_REAL* a = w->a;
  int i, j;
  for (i = 0; i < m * n; ++i) a[i] = J[i];
  if (s->regularization != NRC_K(0.0))
    for (i = 0; i < (m < n ? m : n); ++i) a[i + m * i] += s->regularization;
  w->rcond = NRC_K(0.0);
  if (m == n) {
    const NRC_REAL norm1 = NRC_FN(one_norm)(a, n);
    int inverted;
    if (n == 4) {
      inverted = NRC_FN(inverse4)(a, w->inverse);
    } else {
      for (i = 0; i < n * n; ++i) w->lu[i] = a[i];
      inverted = NRC_FN(lu_inverse)(w->lu, w->inverse, n);
    }
    if (inverted) {
      const NRC_REAL inverse_norm1 = NRC_FN(one_norm)(w->inverse, n);
      const NRC_REAL rcond = (norm1 > NRC_K(0.0) && inverse_norm1 > NRC_K(0.0))
                                 ? NRC_K(1.0) / (norm1 * inverse_norm1)
                                 : NRC_K(0.0);
      w->rcond = isfinite(rcond) ? rcond : NRC_K(0.0);
      if (isfinite(rcond) && rcond >= s->singular_threshold) {
        for (i = 0; i < n; ++i) {
          NRC_REAL sum = NRC_K(0.0);
          for (j = 0; j < n; ++j) sum += w->inverse[i + n * j] * b[j];
          phi[i] = sum;
        }
        return 0;
      }
    }
  }
  NRC_FN(damped_least_squares)(s, w, a, b, phi);
  return 1;
}

/* ---- 5. The integral CBF (paper eq. (21)) ----------------------------------------------- */

/* With the barrier h = hi - u (or u - lo), h' >= -gamma h asks u' <= gamma (hi - u) (or
 * u' >= gamma (lo - u)); v is the smallest correction of phi that satisfies it. As in the
 * originals only the bound on u's side of the switch is watched, so a large phi of the other sign
 * can carry u past the far bound in one tick; both_bounds watches both. */
NR_CORE_API int NRC_FN(barrier)(const NR_CORE_NAME(setup) * s, const NRC_REAL* u,
                                      const NRC_REAL* phi, NRC_REAL* v) {
  int i, active = 0;
  for (i = 0; i < NRC_NU(s); ++i) {
    const NRC_REAL upper_room = s->cbf_gamma[i] * (s->cbf_upper[i] - u[i]) - phi[i]; /* < 0: too fast up */
    const NRC_REAL lower_room = s->cbf_gamma[i] * (s->cbf_lower[i] - u[i]) - phi[i]; /* > 0: too fast down */
    const NRC_REAL down = upper_room < NRC_K(0.0) ? upper_room : NRC_K(0.0);
    const NRC_REAL up = lower_room > NRC_K(0.0) ? lower_room : NRC_K(0.0);
    if (s->cbf_both_bounds)
      v[i] = down + up;
    else
      v[i] = u[i] >= s->cbf_switch[i] ? down : up;
    if (v[i] != NRC_K(0.0)) active = 1;
  }
  return active;
}

/* ---- 3-6. The flow ---------------------------------------------------------------------- */

/* target = alpha . b, or alpha_matrix b (n values). */
static void NRC_FN(gain)(const NR_CORE_NAME(setup) * s, int n, const NRC_REAL* b,
                               NRC_REAL* out) {
  int i, j;
  for (i = 0; i < n; ++i) {
    NRC_REAL sum = NRC_K(0.0);
    if (!s->alpha_matrix) {
      out[i] = s->alpha[i] * b[i];
      continue;
    }
    for (j = 0; j < n; ++j) sum += s->alpha_matrix[i + n * j] * b[j];
    out[i] = sum;
  }
}

NR_CORE_API void NRC_FN(flow)(const NR_CORE_NAME(setup) * s, NR_CORE_NAME(work) * w,
                                    const NRC_REAL* r, const NRC_REAL* rdot, const NRC_REAL* u) {
  const int ny = NRC_NY(s), nu = NRC_NU(s);
  int i, j;
  /* 3. The error at t + T: r and y are continuous angles, and the shortest way round is what
   *    the vehicle should turn; the rate error is a rate, never wrapped. */
  for (i = 0; i < ny; ++i) {
    const NRC_REAL e = r[i] - w->y[i];
    w->e[i] = s->output_is_angle && s->output_is_angle[i] ? NRC_FN(wrap_angle)(e) : e;
    w->edot[i] = s->rate_term != NR_CORE_RATE_OFF ? rdot[i] - w->rate[i] : NRC_K(0.0);
  }
  if (s->alpha_on_inputs) {
    for (i = 0; i < ny; ++i) w->target[i] = w->e[i] + w->edot[i];
  } else {
    NRC_FN(gain)(s, ny, w->e, w->target);
    for (i = 0; i < ny; ++i) w->target[i] += w->edot[i];
  }

  /* 4. phi = J^-1 target. */
  w->damped = NRC_FN(solve)(s, w, w->J, w->target, w->phi);

  /* 5. The barrier. */
  w->cbf_active = 0;
  if (s->cbf)
    w->cbf_active = NRC_FN(barrier)(s, u, w->phi, w->v);
  else
    for (j = 0; j < nu; ++j) w->v[j] = NRC_K(0.0);

  /* 6. u+ = u + dt u'. */
  for (j = 0; j < nu; ++j) w->next[j] = w->phi[j] + w->v[j];
  if (s->alpha_on_inputs)
    NRC_FN(gain)(s, nu, w->next, w->udot);
  else
    for (j = 0; j < nu; ++j) w->udot[j] = w->next[j];
  for (j = 0; j < nu; ++j) w->next[j] = u[j] + s->period_s * w->udot[j];
}

/* u clamped into the setup's limits, if it has them; 1 if that changed u. */
static int NRC_FN(clamp)(const NR_CORE_NAME(setup) * s, NRC_REAL* u) {
  int j, changed = 0;
  if (!s->limit_lower || !s->limit_upper) return 0;
  for (j = 0; j < NRC_NU(s); ++j) {
    if (u[j] < s->limit_lower[j]) u[j] = s->limit_lower[j], changed = 1;
    if (u[j] > s->limit_upper[j]) u[j] = s->limit_upper[j], changed = 1;
  }
  return changed;
}

NR_CORE_API int NRC_FN(set_input)(const NR_CORE_NAME(setup) * s, const NRC_REAL* u0,
                                        NRC_REAL* u) {
  int j;
  if (!NRC_FN(all_finite)(u0, NRC_NU(s))) return NR_CORE_BAD_INPUT;
  for (j = 0; j < NRC_NU(s); ++j) u[j] = u0[j];
  return NR_CORE_OK;
}

NR_CORE_API int NRC_FN(step)(const NR_CORE_NAME(setup) * s, NR_CORE_NAME(work) * w,
                                   const NRC_REAL* x, const NRC_REAL* r, const NRC_REAL* rdot,
                                   NRC_REAL* u) {
  int j;
  w->clamped = 0;
  /* 0. A non-finite measurement or reference would poison the prediction and the command;
   *    refuse it before anything changes. */
  if (!NRC_FN(all_finite)(x, NRC_NX(s))) return NR_CORE_BAD_STATE;
  if (!NRC_FN(all_finite)(r, NRC_NY(s)) ||
      (s->rate_term != NR_CORE_RATE_OFF && !NRC_FN(all_finite)(rdot, NRC_NY(s))))
    return NR_CORE_BAD_REFERENCE;
  /* 1-2. */
  if (s->predict) {
    w->model_directions = -1;
    if ((w->model_result = s->predict(s->predictor, x, u, w->y, w->J, w->rate)) != 0)
      return NR_CORE_MODEL_FAILED;
  } else if (NRC_FN(predict)(s, w, x, u) != NR_CORE_OK) {
    return NR_CORE_MODEL_FAILED;
  }
  /* 3-6. */
  NRC_FN(flow)(s, w, r, rdot, u);
  if (!NRC_FN(all_finite)(w->next, NRC_NU(s))) return NR_CORE_NOT_FINITE; /* keep the last good command */
  /* 7. Within the limits: a huge reference error or a J just above the damped least squares'
   *    threshold asks for any command at all, and the held input must stay one the vehicle
   *    can give (no wind-up past its actuators). */
  w->clamped = NRC_FN(clamp)(s, w->next);
  for (j = 0; j < NRC_NU(s); ++j) u[j] = w->next[j];
  return w->clamped ? NR_CORE_CLAMPED : NR_CORE_OK;
}

#undef NRC_EACH
#undef NRC_K
#undef NRC_FABS
#undef NRC_SQRT
#undef NRC_REMAINDER
#undef NRC_EPSILON
#undef NRC_PINV_CUTOFF
#undef NRC_FN
#undef NRC_NX
#undef NRC_NU
#undef NRC_NY
#undef NRC_NT
#undef NR_CORE_VARIANT
#undef NR_CORE_FIXED_NX
#undef NR_CORE_FIXED_NU
#undef NR_CORE_FIXED_NY
#undef NR_CORE_FIXED_NT
#ifndef NR_CORE_KEEP
#undef NRC_REAL
#undef NRC_MAX_NZ
#undef NRC_RK4_NZ
#undef NR_CORE_RK4
#undef NR_CORE_FLOAT
#undef NR_CORE_NAME
#undef NR_CORE_API
#undef NR_CORE_MAX_NX
#undef NR_CORE_MAX_NU
#undef NR_CORE_MAX_NT
#endif
#endif /* NR_CORE_VERSION */
