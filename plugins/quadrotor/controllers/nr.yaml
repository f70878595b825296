# Newton-Raphson flow on the quadrotor, with the paper's values (TCST-NR ctrl_type 1,
# as in the TCST logs; docs/nr.md; the headings named below: docs/original-code.md#quadrotor-nr). Kept from the original: forward Euler 8 x 0.1 s,
# alpha applied per input after the I-CBF, thrust [0.5, 27] N and rates +-0.8 rad/s with
# gamma = 1. Changed: the CBF switch sits at the middle of each range, so the 0.5 N thrust floor
# acts (the original's switch at 0 left it dead: cbf_switch: [0, 0, 0, 0] restores that), and a
# near-singular J takes a damped pseudo-inverse instead of a plain inverse.
plugin: nr
rate_hz: 100                  # Hz; the 10 ms ROS timer, also the flow's dt (Quadrotor limits and rates)
lookahead_s: 0.8              # s; T_LOOKAHEAD (Quadrotor NR constants)
predictor: euler              # forward Euler with the input held (Quadrotor NR constants)
predictor_step_s: 0.1         # s; LOOKAHEAD_STEP, 8 steps (Quadrotor NR constants)
alpha: [20, 30, 30, 30]       # 1/s; on thrust, p, q, r (Quadrotor NR constants)
alpha_on: inputs              # u' = alpha.(J^-1 e + v) (Quadrotor NR tick, step 7-9)
rate_term: false              # the quadrotor NR has no rate term (Quadrotor NR tick)
jacobian: exact               # forward mode through the integrator, like jax.jacfwd (Quadrotor NR tick, step 6)
fd_step: 1e-5                 # input units; unused with jacobian: exact
singular_threshold: 1e-6      # on 1/cond_1(J); the original used a plain inverse (Quadrotor NR tick, step 7)
pinv_damping: 1e-6            # lambda / sigma_max of the damped pseudo-inverse; nr's own choice
jacobian_regularization: 0    # units of J; none in the original
cbf: true                     # I-CBF on the inputs (Quadrotor I-CBF)
cbf_lower: [0.5, -0.8, -0.8, -0.8]   # N, rad/s, rad/s, rad/s (Quadrotor limits and rates, TCST-NR)
cbf_upper: [27, 0.8, 0.8, 0.8]       # N, rad/s, rad/s, rad/s (Quadrotor limits and rates, TCST-NR)
cbf_gamma: [1, 1, 1, 1]       # 1/s; thrust and rates (Quadrotor NR constants); alpha gamma dt = 0.2-0.3 <= 1
cbf_switch: []                # input units; [] = midpoints: 13.75 N, 0, 0, 0 (the original: all 0)
cbf_both_bounds: false        # as the original: only the bound on u's side is watched
initial_input: []             # N, rad/s; [] = hover, [m g, 0, 0, 0], as the original (Quadrotor NR tick)
paper_lookahead_truncation: false   # the quadrotor original sampled t + T exactly (Quadrotor NR tick, step 3)
