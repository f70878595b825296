# blimp identified from 24 flights: nrtrack identify --suite paper-blimp --vehicle blimp
#     (docs/identify.md), output-error windows of 4 s every 2 s.
#   yaw_torque_gain 2.93 (nominal 1)
#   damping[5] 0.000119 N m s (nominal 0.000862)
#   bias tau_z 1.25e-05 N m (nominal 0): not a parameter of the model; a condition of the flights
#   command delay 0.075 s: not a parameter of the model; fly it with --input-delay 75
#   held nominal: i_rb: the flights cannot tell a yaw torque gain from a smaller yaw inertia; the
#     gain carries the yaw response, so the inertia of the roll and pitch pendulum stays nominal
#   held nominal: added_mass[1..2], damping[1..2]: y and z answer the controllers' disturbance
#     rejection as much as their mass: closed-loop flights cannot separate the two
#   held nominal: added_mass[0], damping[0]: x: the flights' surge response is the nominal one
#     (inverse dynamics: 0.19-0.20 kg against the nominal model's 0.185 kg through the same fit,
#     docs/fidelity.md)
#   held nominal: r_z, thrust_lever: the flights' roll/pitch pendulum fits a lower CG, but the flown
#     NR goes unstable in roll against it, which the flights contradict
#   held nominal: input_lower, input_upper: the actuators' limits; the commands are saturated at
#     them
plugin: blimp
m_rb: 0.1249
i_rb: 0.005821
added_mass: [0.0466, 0.0466, 0.0545, 0, 0, 0]
damping: [0.0125, 0.0125, 0.048, 0.000862, 0.000862, 0.000119]
r_z: 0.05
thrust_lever: 0.245
g: 9.8
yaw_torque_gain: 2.93
input_lower: [-0.035, -0.035, -0.4, -0.001]
input_upper: [0.035, 0.035, 0.4, 0.001]
