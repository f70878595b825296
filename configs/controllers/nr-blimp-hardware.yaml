# PROVISIONAL (being fitted against the flight logs): nr-blimp.yaml with the flights' I-CBF gamma = alpha.
plugin: nr
rate_hz: 40                   # Hz; hardware launchers, dT = 0.025 s (blimp_spec §2.2)
lookahead_s: 1.2              # s; T_lookahead (§3.1)
predictor: rk4                # classical RK4 with the input held (§3.2 step 3)
predictor_step_s: 0.01        # s; 120 steps over 1.2 s (§3.1)
alpha: [30, 30, 30, 20]       # 1/s; on x, y, z, psi (§3.1)
alpha_on: outputs             # phi = J^-1 (alpha.e + edot) (§3.2 step 8)
rate_term: true               # edot = rdot - (dy/dx) f(x, u), the "enhanced predictor" (§3.2 step 5)
rate_term_method: auto        # here end_state: C f(x(t+T), u); the original's jacfwd: sensitivity
jacobian: exact               # forward mode through the integrator, like jax.jacfwd (§3.2 step 4)
fd_step: 1e-5                 # input units; unused with jacobian: exact
singular_threshold: 1e-6      # on 1/cond_1(J); nr's own choice (the original never checked)
pinv_damping: 1e-6            # lambda / sigma_max of the damped pseudo-inverse; nr's own choice
jacobian_regularization: 0    # units of J; the original: 1e-4 on every tick (§3.1)
cbf: true                     # I-CBF on the inputs (§3.2 step 9)
cbf_lower: [-0.035, -0.035, -0.4, -0.001]   # N, N, N, N m (§2.1; NR used 0.4 N on fz, NMPC 0.2)
cbf_upper: [0.035, 0.035, 0.4, 0.001]       # N, N, N, N m (§2.1)
cbf_gamma: [30, 30, 30, 20]
cbf_switch: []                # input units; [] = midpoints, 0 here, the same as the original's s = 0
cbf_both_bounds: false        # as the original: only the bound on u's side is watched
initial_input: []             # N, N m; [] = equilibrium (0); the original: [0, 0, -1.4709, 0] (§3.4)
paper_lookahead_truncation: false   # true: reference at t + floor(T/dt) dt (§3.2 step 6)
