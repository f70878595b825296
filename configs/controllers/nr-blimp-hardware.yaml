# Newton-Raphson flow on the blimp as it was flown for Table I (paper §III-C). nr-blimp.yaml
# with two values changed, both read off the eight NR flight logs (docs/fidelity.md,
# "Controller configurations"; docs/nr.md for the keys):
#   cbf_gamma  [1, 1, 1, 1] -> [30, 30, 30, 20] (= alpha). On every NR flight an input that
#              approaches its I-CBF bound (paper §III-B) closes the remaining gap by a ratio of
#              exactly 0.25 per 25 ms tick on fx and fy and 0.5 on tau_z, i.e. 1 - gamma dT with
#              gamma = 30 and 20; gamma = 1 would give 0.975. fz never reached its barrier; it
#              takes alpha's 30 like the others.
#   lookahead_s 1.2 -> 0.75. Replaying each NR flight's logged states through this controller
#              (nrtrack replay LOG --controller nr --reset-each-row, docs/replay.md) reproduces
#              the logged commands to 0.4-1.1 mN RMS on fx, fy, fz with T = 0.75 s against
#              3-25 mN with T = 1.2 s, on all eight flights. Independently, NR's steady sag below
#              the reference under the flights' net weight (mean fz -0.020 to -0.052 N) is
#              1.3-1.6 m/N, as T^2/(2 m_z) = 1.57 m/N for T = 0.75 s predicts (1.2 s: 4.0 m/N).
# Everything else as nr-blimp.yaml; the initial input 0 also matches the logs (Circle A and C
# start with fy = 0.02625 N = 0.75 x 0.035 N, one barrier-limited step from 0).
plugin: nr
rate_hz: 40                   # Hz; dT = 0.025 s, as the logs' rows
lookahead_s: 0.75             # s; T, as flown (above; nr-blimp.yaml: 1.2)
predictor: rk4                # classical RK4 with the input held
predictor_step_s: 0.01        # s; 75 steps over 0.75 s
alpha: [30, 30, 30, 20]       # 1/s; on x, y, z, psi (as the logs' metadata)
alpha_on: outputs             # phi = J^-1 (alpha.e + edot)
rate_term: true               # edot = rdot - (dy/dx) f(x, u), the "enhanced predictor"
rate_term_method: auto        # here end_state: C f(x(t+T), u)
jacobian: exact               # forward mode through the integrator
fd_step: 1e-5                 # input units; unused with jacobian: exact
singular_threshold: 1e-6      # on 1/cond_1(J); nr's own choice
pinv_damping: 1e-6            # lambda / sigma_max of the damped pseudo-inverse; nr's own choice
jacobian_regularization: 0    # units of J (1e-4: the same agreement with the logs)
cbf: true                     # I-CBF on the inputs (paper §III-B)
cbf_lower: [-0.035, -0.035, -0.4, -0.001]   # N, N, N, N m
cbf_upper: [0.035, 0.035, 0.4, 0.001]       # N, N, N, N m
cbf_gamma: [30, 30, 30, 20]   # 1/s; = alpha, as flown (above; nr-blimp.yaml: 1)
cbf_switch: []                # input units; [] = midpoints, 0 here
cbf_both_bounds: false        # only the bound on u's side is watched
initial_input: []             # N, N m; [] = equilibrium (0), as the logs' first rows show
paper_lookahead_truncation: false   # t + T exactly (true: no better agreement with the logs)
