# Newton-Raphson flow on the blimp with every quirk of the original code restored, for
# reproducing its runs rather than for flying (docs/nr.md, "Differences"; the headings
# named below: docs/original-code.md#blimp-nr).
# Against nr-blimp.yaml: the reference is sampled at the truncated index n + int(T/dT)
# (47 ticks = 1.175 s at 40 Hz), J + 1e-4 I on every tick, and the quadrotor-style first input
# [0, 0, -0.15 * 9.806, 0]. The original simulator ran at dT = 0.033 s: rate_hz 30.3030303030303.
plugin: nr
rate_hz: 40                   # Hz; hardware launchers, dT = 0.025 s (Blimp control rates)
lookahead_s: 1.2              # s; T_lookahead (Blimp NR constants)
predictor: rk4                # classical RK4 with the input held (Blimp NR tick, step 3)
predictor_step_s: 0.01        # s; 120 steps (Blimp NR constants)
alpha: [30, 30, 30, 20]       # 1/s; on x, y, z, psi (Blimp NR constants)
alpha_on: outputs             # phi = pinv(J + 1e-4 I) (alpha.e + edot) (Blimp NR tick, step 8)
rate_term: true               # the "enhanced predictor" (Blimp NR tick, step 5)
rate_term_method: sensitivity # d = (dy/ds) f(s, u) through the integrator, as jax.jacfwd did
jacobian: exact               # jax.jacfwd (Blimp NR tick, step 4)
fd_step: 1e-5                 # input units; unused with jacobian: exact
singular_threshold: 0         # the original never switched: always the (regularised) inverse
pinv_damping: 1e-6            # unused with singular_threshold 0 unless J is exactly singular
jacobian_regularization: 1e-4 # units of J; added on every tick (Blimp NR constants)
cbf: true                     # I-CBF (Blimp NR tick, step 9)
cbf_lower: [-0.035, -0.035, -0.4, -0.001]   # N, N, N, N m (Blimp actuator limits)
cbf_upper: [0.035, 0.035, 0.4, 0.001]       # N, N, N, N m (Blimp actuator limits)
cbf_gamma: [1, 1, 1, 1]       # 1/s; HEAD (Blimp NR constants); the hardware test.log used gamma = alpha
cbf_switch: [0, 0, 0, 0]      # input units; the original's s = 0 (Blimp NR tick, step 9)
cbf_both_bounds: false        # one bound watched per tick (Blimp I-CBF sides)
initial_input: [0, 0, -1.4709, 0]   # N, N m; last_input = [0, 0, -0.15 * 9.806, 0] (Blimp NR initial input)
paper_lookahead_truncation: true    # reference at n + int(T/dT) (Blimp NR tick, step 6)
input_clamp: false            # no clamp of the command: the first tick's fy -0.0389 N passes the 0.035 N bound
