plugin: nmpc
# The quadrotor NMPC with the acados code's flagged quirks kept (docs/original-code.md#quadrotor-nmpc):
# velocity references zero, terminal reference never set (zero state: ground level, yaw 0),
# reference times linspace(t, t + 3, 20) against nodes at i 0.15 s, yaw error unwrapped.
# The model difference (acados took Euler rates as inputs) is the vehicle's, not this file's.
rate_hz: 100
horizon_steps: 20
step_s: 0.15
integrator: rk4
q_output: [1000, 1000, 1000, 1000]
q_output_rate: [0]                         # quirk: no rate tracking ...
q_state: [0, 0, 0, 100, 100, 100, 50, 50, 0]  # ... v pulled to zero instead
r_input: [1, 1, 1, 1]
input_reference: equilibrium
terminal_scale: 1
terminal_reference: origin                 # quirk: yref_e = 0
reference_timing: paper_linspace           # quirk: node i at t + 3 i / 19
rate_states: [-1]
wrap_yaw: false                            # quirk
input_lower: [0, -0.8, -0.8, -0.8]
input_upper: [27, 0.8, 0.8, 0.8]
algorithm: lbfgs
max_evaluations: 200
max_time_s: 0
rti_iterations: 0
ftol_rel: 1e-6
xtol_rel: 1e-6
warm_start: true
