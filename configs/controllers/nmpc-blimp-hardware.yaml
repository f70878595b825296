plugin: nmpc
# NMPC on the blimp as it was flown for Table I (paper §III-C): the formulation with every
# quirk of the original code kept (docs/nmpc.md, "Original quirks and what this plugin does"),
# i.e. the same values as nmpc-blimp-original.yaml. What differs from the default
# nmpc-blimp.yaml: body vx, vy, vz, wz compared with the world-frame reference rates
# (rate_states [0, 1, 2, 5]), X_N unpenalised (terminal_scale 0), yaw not wrapped, every solve
# started cold, solved to convergence.
# How the logs show it: replaying each NMPC flight's logged states through this controller
# (nrtrack replay LOG --controller nmpc, docs/replay.md) reproduces the logged commands to a
# median RMS of 0.5 mN (fx), 0.03 mN (fy), 0.3 mN (fz), 0.1 uN m (tau_z) over the eight flights
# (Circle A: 0.01 mN and 0.0 uN m); nmpc-blimp.yaml gives 1.9, 1.0, 2.7 mN and 20 uN m. The
# logs' metadata carry this Q, R (times the 0.1 effort weight) and N = 13; dT is 0.04 s; the
# commands saturate at +-0.035, +-0.035, +-0.2 N, +-0.001 N m, the bounds below.
# The flights' solve times (52-73 ms against the 40 ms period, paper Table II) are not part of
# a controller config: emulate them with simulate --latency or --platform (docs/simulate.md).
rate_hz: 25                  # Hz: dT 0.04 s
horizon_steps: 13            # N = 13 (logs' metadata)
step_s: 0.04                 # s, shooting step = controller dT
integrator: euler
q_output: [400, 400, 400, 328.2806]       # 1/m^2, 1/rad^2 on x, y, z, psi errors (logs' Q)
q_output_rate: [100, 100, 100, 0.04]      # on the rate entries of the logs' Q
q_state: [0]
r_input: [3265.306, 3265.306, 100, 4.0e6] # 0.1 x the logs' R
input_reference: fixed
u_ref: [0]
terminal_scale: 0            # as flown: nodes 1..N-1 only
terminal_reference: trajectory
reference_timing: nodes
rate_states: [0, 1, 2, 5]    # as flown: body vx, vy, vz, wz against xdot_d, ydot_d, zdot_d, psidot_d
wrap_yaw: false              # as flown
input_lower: [-0.035, -0.035, -0.2, -0.001]
input_upper: [0.035, 0.035, 0.2, 0.001]
algorithm: lbfgs
max_evaluations: 1000        # the original solved to convergence (IPOPT max_iter 1000)
max_time_s: 0
rti_iterations: 0
ftol_rel: 1e-8
xtol_rel: 1e-8
warm_start: false            # as flown (warm starting gives the same commands, only faster)
