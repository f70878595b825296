plugin: nmpc
# The blimp NMPC with the original code's quirks kept (docs/original-code.md#blimp-nmpc), to
# reproduce it rather than to fly it: body velocities and wz compared with world-frame reference
# rates, X_N unpenalised (stage sum over X_0..X_{N-1}; X_0 is fixed so it adds a constant), yaw
# not wrapped, every solve started cold from U = 0. Everything else as nmpc-blimp.yaml.
rate_hz: 25                  # Hz, hardware dT 0.04 s
horizon_steps: 13
step_s: 0.04                 # s
integrator: euler
q_output: [400, 400, 400, 328.2806]
q_output_rate: [100, 100, 100, 0.04]
q_state: [0]
r_input: [3265.306, 3265.306, 100, 4.0e6]
input_reference: fixed
u_ref: [0]
terminal_scale: 0            # quirk: nodes 1..N-1 only, U_{N-1} costs effort alone
terminal_reference: trajectory
reference_timing: nodes
rate_states: [0, 1, 2, 5]    # quirk: body vx, vy, vz, wz against xdot_d, ydot_d, zdot_d, psidot_d
wrap_yaw: false              # quirk
input_lower: [-0.035, -0.035, -0.2, -0.001]
input_upper: [0.035, 0.035, 0.2, 0.001]
algorithm: lbfgs
max_evaluations: 1000        # IPOPT max_iter 1000 (docs/original-code.md#blimp-nmpc)
max_time_s: 0
rti_iterations: 0
ftol_rel: 1e-8               # IPOPT's default tol is tight; solve to convergence
xtol_rel: 1e-8
warm_start: false            # quirk: set_initial commented out
