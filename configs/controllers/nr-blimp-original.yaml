# Newton-Raphson flow on the blimp with every quirk of the original code restored, for
# reproducing its runs rather than for flying (blimp_spec.md §3; docs/nr.md, "Differences").
# Against nr-blimp.yaml: the reference is sampled at the truncated index n + int(T/dT)
# (47 ticks = 1.175 s at 40 Hz), J + 1e-4 I on every tick, and the quadrotor-style first input
# [0, 0, -0.15 * 9.806, 0]. The original simulator ran at dT = 0.033 s: rate_hz 30.3030303030303.
plugin: nr
rate_hz: 40                   # Hz; hardware launchers, dT = 0.025 s (blimp_spec §2.2)
lookahead_s: 1.2              # s; T_lookahead (§3.1)
predictor: rk4                # classical RK4 with the input held (§3.2 step 3)
predictor_step_s: 0.01        # s; 120 steps (§3.1)
alpha: [30, 30, 30, 20]       # 1/s; on x, y, z, psi (§3.1)
alpha_on: outputs             # phi = pinv(J + 1e-4 I) (alpha.e + edot) (§3.2 step 8)
rate_term: true               # the "enhanced predictor" (§3.2 step 5)
rate_term_method: sensitivity # d = (dy/ds) f(s, u) through the integrator, as jax.jacfwd did
jacobian: exact               # jax.jacfwd (§3.2 step 4)
fd_step: 1e-5                 # input units; unused with jacobian: exact
singular_threshold: 0         # the original never switched: always the (regularised) inverse
pinv_damping: 1e-6            # unused with singular_threshold 0 unless J is exactly singular
jacobian_regularization: 1e-4 # units of J; added on every tick (§3.1)
cbf: true                     # I-CBF (§3.2 step 9)
cbf_lower: [-0.035, -0.035, -0.4, -0.001]   # N, N, N, N m (§2.1)
cbf_upper: [0.035, 0.035, 0.4, 0.001]       # N, N, N, N m (§2.1)
cbf_gamma: [1, 1, 1, 1]       # 1/s; HEAD (§3.1); the hardware test.log used gamma = alpha
cbf_switch: [0, 0, 0, 0]      # input units; the original's s = 0 (§3.2 step 9)
cbf_both_bounds: false        # one bound watched per tick (§3.3)
initial_input: [0, 0, -1.4709, 0]   # N, N m; last_input = [0, 0, -0.15 * 9.806, 0] (§3.4)
paper_lookahead_truncation: true    # reference at n + int(T/dT) (§3.2 step 6)
