# Newton-Raphson flow on the miniature blimp, with the paper's values (docs/nr.md; the
# original and the headings named below: docs/original-code.md#blimp-nr). Kept from the original: RK4 120 x 0.01 s, alpha on the outputs plus the
# "enhanced" rate term, the I-CBF bounds and gamma = 1. Changed, each with the key that restores
# the original: the reference is taken exactly 1.2 s ahead (the original's truncated index was
# 1.175 s ahead at 40 Hz: paper_lookahead_truncation: true), J is not regularised (the original
# always added 1e-4 I: jacobian_regularization: 1e-4) and the first input is the blimp's
# equilibrium, zero (the original started from a quadrotor's [0, 0, -1.4709, 0]: initial_input).
plugin: nr
rate_hz: 40                   # Hz; hardware launchers, dT = 0.025 s (Blimp control rates)
lookahead_s: 1.2              # s; T_lookahead (Blimp NR constants)
predictor: rk4                # classical RK4 with the input held (Blimp NR tick, step 3)
predictor_step_s: 0.01        # s; 120 steps over 1.2 s (Blimp NR constants)
alpha: [30, 30, 30, 20]       # 1/s; on x, y, z, psi (Blimp NR constants)
alpha_on: outputs             # phi = J^-1 (alpha.e + edot) (Blimp NR tick, step 8)
rate_term: true               # edot = rdot - (dy/dx) f(x, u), the "enhanced predictor" (Blimp NR tick, step 5)
rate_term_method: auto        # here end_state: C f(x(t+T), u); the original's jacfwd: sensitivity
jacobian: exact               # forward mode through the integrator, like jax.jacfwd (Blimp NR tick, step 4)
fd_step: 1e-5                 # input units; unused with jacobian: exact
singular_threshold: 1e-6      # on 1/cond_1(J); nr's own choice (the original never checked)
pinv_damping: 1e-6            # lambda / sigma_max of the damped pseudo-inverse; nr's own choice
jacobian_regularization: 0    # units of J; the original: 1e-4 on every tick (Blimp NR constants)
cbf: true                     # I-CBF on the inputs (Blimp NR tick, step 9)
cbf_lower: [-0.035, -0.035, -0.4, -0.001]   # N, N, N, N m (Blimp actuator limits; NR used 0.4 N on fz, NMPC 0.2)
cbf_upper: [0.035, 0.035, 0.4, 0.001]       # N, N, N, N m (Blimp actuator limits)
cbf_gamma: [1, 1, 1, 1]       # 1/s; HEAD value (Blimp NR constants; the flights used gamma = alpha, docs/fidelity.md)
cbf_switch: []                # input units; [] = midpoints, 0 here, the same as the original's s = 0
cbf_both_bounds: false        # as the original: only the bound on u's side is watched
initial_input: []             # N, N m; [] = equilibrium (0); the original: [0, 0, -1.4709, 0] (Blimp NR initial input)
paper_lookahead_truncation: false   # true: reference at t + floor(T/dt) dt (Blimp NR tick, step 6)
