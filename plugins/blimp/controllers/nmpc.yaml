plugin: nmpc
# NMPC on the blimp: the formulation of the authors' CasADi/IPOPT controller (CtrlCasadi.py,
# docs/original-code.md#blimp-nmpc, hardware dT), with the original's bugs fixed. nmpc-blimp-original.yaml
# switches the quirks back on. Weights are the code's Q and 0.1 R, diagonal, mapped onto
# q_output / q_output_rate (docs/nmpc.md, "Paper formulations").
rate_hz: 25                  # Hz: the NMPC's dT 0.04 s on hardware (Blimp control rates; NR and FBL ran at 40 Hz)
horizon_steps: 13            # N = 13 (Blimp NMPC): 0.52 s of look-ahead
step_s: 0.04                 # s, shooting step = controller dT (Blimp NMPC)
integrator: euler            # X+ = X + dT f(X, U) (Blimp NMPC)
# Q = diag(1/0.1^2 x3, 1/5^2, 1/0.05^2 x3, 10/(10 deg)^2) on [vx vy vz wz x y z psi] (Blimp NMPC):
q_output: [400, 400, 400, 328.2806]       # 1/m^2, 1/rad^2 on x, y, z, psi errors
q_output_rate: [100, 100, 100, 0.04]      # s^2/m^2, s^2/rad^2 on world-frame xdot, ydot, zdot, psidot
q_state: [0]                              # no extra state weights
# 0.1 * R, R = 40 diag(1/0.035^2, 1/0.035^2, 1/0.2^2, 1/0.001^2) (Blimp NMPC):
r_input: [3265.306, 3265.306, 100, 4.0e6] # 1/N^2, 1/(N m)^2
input_reference: equilibrium              # zero for the neutrally buoyant blimp: the code's U^T R U
terminal_scale: 1                         # fix: X_N weighted like a stage (the code left it free)
terminal_reference: trajectory
reference_timing: nodes                   # r(t + i dT): the code's reference index n + i
rate_states: [-1]                         # fix: world-frame rates R(Theta) v, not body vx vy vz wz
wrap_yaw: true                            # fix: the code compared psi raw
input_lower: [-0.035, -0.035, -0.2, -0.001]  # N, N, N, N m (Blimp NMPC hard bounds)
input_upper: [0.035, 0.035, 0.2, 0.001]
algorithm: lbfgs             # fastest by measurement (docs/nmpc.md, "Timings")
max_evaluations: 200         # safety budget per solve; hits are counted
max_time_s: 0                # s, none: deterministic runs; set ~0.02 on a real deadline
rti_iterations: 0            # full solves (the code ran IPOPT to convergence)
ftol_rel: 1e-6
xtol_rel: 1e-6
warm_start: true             # fix: the code started every solve cold (Blimp NMPC)
