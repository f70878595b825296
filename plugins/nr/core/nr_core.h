/* SPDX-License-Identifier: BSD-3-Clause */
/* nr_core.h - the Newton-Raphson flow step in C99 (docs/nr.md; paper Sec. II-A, eq. (12)).
 *
 * This is the one copy of the algorithm. The nr plugin compiles it in double (nr_core_double.c)
 * and calls it from C++; `nrtrack codegen` copies this file and nr_core.c unchanged next to each
 * generated controller, which compiles them in its own precision with its configuration as
 * constants (the compiler folds them, so what is not configured costs nothing on the target).
 *
 * Each tick (NR_CORE_NAME(step)):
 *   1-2. predict the tracked outputs y at t + T from the measured state x with the held input u
 *        (Euler or RK4 over the lookahead), with J = dy/du exact through the integrator and,
 *        with the rate term, (dy/dx) f(x, u);
 *   3.   the error e = r(t+T) - y (angles the shortest way round) and edot = rdot - rate;
 *   4.   the Newton-Raphson direction phi = J^-1 (alpha e + edot) (the inverse: cofactors for
 *        4 x 4, else LU; damped least squares when J is near singular or not square);
 *   5.   the integral CBF correction v that keeps each input within its bounds;
 *   6.   u+ = u + dt u', u' = phi + v (alpha on outputs) or alpha (phi + v) (alpha on inputs);
 *   7.   u+ clamped into the limits (the vehicle's actuators; none: the paper's flow).
 *
 * The file is a template instantiated by macros, so that two generated controllers can share
 * one translation unit (a unity build). Define before including it:
 *   NR_CORE_FLOAT     1: float arithmetic and float literals; 0: double
 *   NR_CORE_NAME(n)   the name of core item n, e.g. quad_nr_core_##n
 *   NR_CORE_API       storage class of the functions: static in a generated controller
 *   NR_CORE_MAX_NX    capacity for states (the vehicle's nx must not exceed it)
 *   NR_CORE_MAX_NU    capacity for inputs and for outputs
 *   NR_CORE_MAX_NT    capacity for tangent directions: nu, plus one for RATE_SENSITIVITY
 * and optionally NR_CORE_RK4 0 for an instantiation whose setup never asks for RK4 (Euler only):
 * RK4's two block arrays then stay out of the workspace (half the prediction's memory).
 * nr_core.c #undefs them at its end. No dynamic memory, no global state, only <math.h>.
 * This header includes nothing, so it may sit inside extern "C" { }. */

#if !defined(NR_CORE_NAME) || !defined(NR_CORE_API) || !defined(NR_CORE_FLOAT) || \
    !defined(NR_CORE_MAX_NX) || !defined(NR_CORE_MAX_NU) || !defined(NR_CORE_MAX_NT)
#error "define NR_CORE_FLOAT, NR_CORE_NAME, NR_CORE_API and NR_CORE_MAX_NX/NU/NT before nr_core.h (it is included by a generated <prefix>nr.c, not compiled on its own)"
#endif

#if NR_CORE_FLOAT
#define NRC_REAL float
#else
#define NRC_REAL double
#endif
/* The prediction's block: the state and its tangents. */
#define NRC_MAX_NZ (NR_CORE_MAX_NX * (1 + NR_CORE_MAX_NT))
#ifndef NR_CORE_RK4
#define NR_CORE_RK4 1
#endif
#define NRC_RK4_NZ (NR_CORE_RK4 ? NRC_MAX_NZ : 1)

/* The core's version: a generated <prefix>nr.c checks it, since its setup initializer must match
 * this file's struct. Results and rate-term methods, the same in every instantiation, stay
 * defined after nr_core.c (the generated interface uses them). */
#define NR_CORE_VERSION 2
#ifndef NR_CORE_OK
#define NR_CORE_OK 0
#define NR_CORE_NOT_FINITE 1    /* the new command was not finite; the held input is kept */
#define NR_CORE_BAD_STATE 2     /* the measured state had a NaN or an infinity; nothing changed */
#define NR_CORE_MODEL_FAILED 3  /* f, jvp or the predictor hook reported a failure */
#define NR_CORE_BAD_REFERENCE 4 /* r (or rdot, when read) had a NaN or an infinity; nothing changed */
#define NR_CORE_BAD_INPUT 5     /* set_input's u0 had a NaN or an infinity; nothing changed */
/* A flag on NR_CORE_OK: the new command was clamped into the setup's limits. A call succeeded
 * when (rc & ~NR_CORE_CLAMPED) == NR_CORE_OK, i.e. rc is NR_CORE_OK or NR_CORE_CLAMPED. */
#define NR_CORE_CLAMPED 16
/* How the rate term (dy/dx) f(x, u) is obtained (docs/nr.md, rate_term_method). */
#define NR_CORE_RATE_OFF 0
#define NR_CORE_RATE_END_STATE 1   /* f at the predicted end state: exact for the ODE */
#define NR_CORE_RATE_SENSITIVITY 2 /* one more tangent through the integrator */
#endif

/* What the step needs to know: the vehicle, the prediction, the flow and the barrier. Every
 * array is owned by the caller and outlives the setup. */
typedef struct NR_CORE_NAME(setup) {
  /* The vehicle: sizes (nx <= NR_CORE_MAX_NX, nu and ny <= NR_CORE_MAX_NU), the state index of
   * each output, which outputs are angles (NULL: none), and x' = f(x, u) with its Jacobian-vector
   * products [f | A dx + B du] for k directions: the signatures and contract of the vehicle
   * vtable in nrtrack/abi.h, so a plugin's functions are called directly. Both return 0 on
   * success. */
  int nx, nu, ny;
  const int* output_state;
  const int* output_is_angle;
  int (*f)(void* model, const NRC_REAL* x, const NRC_REAL* u, NRC_REAL* xdot);
  int (*jvp)(void* model, const NRC_REAL* x, const NRC_REAL* u, int k, const NRC_REAL* dx,
             const NRC_REAL* du, NRC_REAL* xdot, NRC_REAL* dxdot);
  void* model;
  /* Replaces the exact predictor when set (the plugin's finite differences): fills y (ny),
   * J (ny x nu, column-major) and, with the rate term, rate (ny); returns 0 on success. */
  int (*predict)(void* predictor, const NRC_REAL* x, const NRC_REAL* u, NRC_REAL* y,
                 NRC_REAL* J, NRC_REAL* rate);
  void* predictor;

  /* The prediction: `steps` steps of step_s seconds with the input held. */
  int rk4; /* 1: classical RK4 (needs NR_CORE_RK4); 0: explicit Euler */
  int steps;
  NRC_REAL step_s;
  int rate_term; /* NR_CORE_RATE_... */
  /* du of each tangent, nu x (nu + 1) column-major: the identity on the input directions, then
   * a zero column for the rate direction (used with RATE_SENSITIVITY). */
  const NRC_REAL* input_seed;

  /* The flow. */
  NRC_REAL period_s;            /* dt, s */
  int alpha_on_inputs;          /* 0: gains on the output error; 1: on the input rate */
  const NRC_REAL* alpha;        /* ny (on outputs) or nu (on inputs) gains, 1/s */
  const NRC_REAL* alpha_matrix; /* replaces alpha by this n x n matrix (column-major); or NULL */
  NRC_REAL singular_threshold;  /* 1/cond_1(J) below this takes damped least squares */
  NRC_REAL pinv_damping;        /* lambda / sigma_max of the damped least squares */
  NRC_REAL regularization;      /* added to J's diagonal first; 0: none */

  /* The integral CBF on the inputs; cbf = 0: none. Per input: bounds, gains (1/s) and the
   * value at or above which only the upper bound is watched (unless both_bounds). */
  int cbf, cbf_both_bounds;
  const NRC_REAL *cbf_lower, *cbf_upper, *cbf_gamma, *cbf_switch;

  /* The command's limits, nu each (+-INFINITY where none): every new command is clamped into
   * them, and the result is flagged NR_CORE_CLAMPED when that changed it. NULL: unclamped, the
   * paper's flow (docs/nr.md, input_clamp). */
  const NRC_REAL *limit_lower, *limit_upper;
} NR_CORE_NAME(setup);

/* One step's workspace and, after it, its terms (for logs and tests). The caller owns it: on
 * the stack of a generated step, inside the plugin's controller object. */
typedef struct NR_CORE_NAME(work) {
  NRC_REAL z[NRC_MAX_NZ], k[NRC_MAX_NZ], stage[NRC_RK4_NZ], sum[NRC_RK4_NZ];
  NRC_REAL end_rate[NR_CORE_MAX_NX];          /* f at the end state (RATE_END_STATE) */
  /* The prediction. */
  NRC_REAL y[NR_CORE_MAX_NU], J[NR_CORE_MAX_NU * NR_CORE_MAX_NU], rate[NR_CORE_MAX_NU];
  /* The flow: e (wrapped), edot (0 without the rate term), the solve's right-hand side, phi,
   * the barrier's v, u' and the proposed next input. */
  NRC_REAL e[NR_CORE_MAX_NU], edot[NR_CORE_MAX_NU], target[NR_CORE_MAX_NU];
  NRC_REAL phi[NR_CORE_MAX_NU], v[NR_CORE_MAX_NU], udot[NR_CORE_MAX_NU], next[NR_CORE_MAX_NU];
  /* The solve's scratch: the (regularised) J, LU factors, inverse, SVD rotations. */
  NRC_REAL a[NR_CORE_MAX_NU * NR_CORE_MAX_NU], lu[NR_CORE_MAX_NU * NR_CORE_MAX_NU];
  NRC_REAL inverse[NR_CORE_MAX_NU * NR_CORE_MAX_NU], rotation[NR_CORE_MAX_NU * NR_CORE_MAX_NU];
  NRC_REAL sigma[NR_CORE_MAX_NU];
  NRC_REAL rcond;  /* 1/cond_1 of the square J when LU took it, else 0 */
  int damped;      /* 1: damped least squares gave phi */
  int cbf_active;  /* 1: the barrier corrected some input */
  int clamped;     /* 1: the limits changed the command (the step returned NR_CORE_CLAMPED) */
  int model_result;     /* after NR_CORE_MODEL_FAILED: what f, jvp or the predictor hook returned */
  int model_directions; /* ... and which call: jvp's k, 0 for f, -1 for the predictor hook */
} NR_CORE_NAME(work);

/* One tick: from the measured state x (nx), the reference r at t + T and its rate rdot (ny
 * each; rdot read only with the rate term), moves the held input u (nu, in place) one period
 * along the flow, clamped into the limits. Returns NR_CORE_OK or NR_CORE_CLAMPED on success;
 * on any other result (a non-finite x or r before anything is computed, a model failure, a
 * non-finite command) u is unchanged. */
NR_CORE_API int NR_CORE_NAME(step)(const NR_CORE_NAME(setup) * s, NR_CORE_NAME(work) * w,
                                   const NRC_REAL* x, const NRC_REAL* r, const NRC_REAL* rdot,
                                   NRC_REAL* u);

/* The held input's start: u (nu) = u0, or NR_CORE_BAD_INPUT, u unchanged, when u0 has a NaN or
 * an infinity (every later step would fail). Not clamped: the blimp original starts from an
 * input outside its bounds, which its first command leaves (docs/nr.md). */
NR_CORE_API int NR_CORE_NAME(set_input)(const NR_CORE_NAME(setup) * s, const NRC_REAL* u0,
                                        NRC_REAL* u);

/* The parts of the step, for the plugin's tests and its finite-difference predictor. */
/* 1-2: w->y, w->J and w->rate from x with u held (the exact predictor; ignores s->predict). */
NR_CORE_API int NR_CORE_NAME(predict)(const NR_CORE_NAME(setup) * s, NR_CORE_NAME(work) * w,
                                      const NRC_REAL* x, const NRC_REAL* u);
/* 3-6 from the prediction in w: w->next, and the terms. */
NR_CORE_API void NR_CORE_NAME(flow)(const NR_CORE_NAME(setup) * s, NR_CORE_NAME(work) * w,
                                    const NRC_REAL* r, const NRC_REAL* rdot, const NRC_REAL* u);
/* 4: phi (nu) = J^-1 b for J (ny x nu, column-major); returns 1 if damped least squares was
 * used. Sets w->rcond. A non-finite J or b gives a NaN phi at once (no SVD sweeps). */
NR_CORE_API int NR_CORE_NAME(solve)(const NR_CORE_NAME(setup) * s, NR_CORE_NAME(work) * w,
                                    const NRC_REAL* J, const NRC_REAL* b, NRC_REAL* phi);
/* 5: v (nu) for inputs u and proposed rates phi; returns 1 if any input was corrected. */
NR_CORE_API int NR_CORE_NAME(barrier)(const NR_CORE_NAME(setup) * s, const NRC_REAL* u,
                                      const NRC_REAL* phi, NRC_REAL* v);
/* a wrapped to (-pi, pi]. */
NR_CORE_API NRC_REAL NR_CORE_NAME(wrap_angle)(NRC_REAL a);
