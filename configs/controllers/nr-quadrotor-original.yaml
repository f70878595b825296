# Newton-Raphson flow on the quadrotor with the original's choices restored (TCST-NR
# ctrl_type 1, docs/original-code.md#quadrotor-nr; docs/nr.md, "Differences"). Against nr-quadrotor.yaml: the CBF switch at 0
# on every channel, so the 0.5 N thrust floor is dead as in the original, and the plain inverse
# of J on every tick (jnp.linalg.inv) unless it is exactly singular.
plugin: nr
rate_hz: 100                  # Hz; the 10 ms ROS timer and the flow's dt (Quadrotor limits and rates)
lookahead_s: 0.8              # s; T_LOOKAHEAD (Quadrotor NR constants)
predictor: euler              # forward Euler with the input held (Quadrotor NR constants)
predictor_step_s: 0.1         # s; 8 steps (Quadrotor NR constants)
alpha: [20, 30, 30, 30]       # 1/s; on thrust, p, q, r (Quadrotor NR constants)
alpha_on: inputs              # u' = alpha.(J^-1 e + v) (Quadrotor NR tick, step 7-9)
rate_term: false              # no rate term (Quadrotor NR tick)
jacobian: exact               # jax.jacfwd (Quadrotor NR tick, step 6)
fd_step: 1e-5                 # input units; unused with jacobian: exact
singular_threshold: 0         # always the inverse, as jnp.linalg.inv (Quadrotor NR tick, step 7)
pinv_damping: 1e-6            # unused unless J is exactly singular
jacobian_regularization: 0    # units of J; none in the original
cbf: true                     # I-CBF (Quadrotor I-CBF)
cbf_lower: [0.5, -0.8, -0.8, -0.8]   # N, rad/s, rad/s, rad/s (Quadrotor limits and rates, TCST-NR)
cbf_upper: [27, 0.8, 0.8, 0.8]       # N, rad/s, rad/s, rad/s (Quadrotor limits and rates, TCST-NR)
cbf_gamma: [1, 1, 1, 1]       # 1/s (Quadrotor NR constants)
cbf_switch: [0, 0, 0, 0]      # input units; s = 0 everywhere (Quadrotor I-CBF)
cbf_both_bounds: false        # one bound watched per tick
initial_input: []             # N, rad/s; [] = hover [m g, 0, 0, 0], as the original (Quadrotor NR tick)
paper_lookahead_truncation: false   # t + T exactly (Quadrotor NR tick, step 3)
input_clamp: false            # no clamp of the command, as the original
