# quadrotor identified from 19 flights: nrtrack identify --suite paper-quadrotor --vehicle
#     quadrotor_hw (docs/identify.md), output-error windows of 2 s every 1 s.
#   mass 2.2 kg (nominal 1.75)
#   input_lag[0] 0.0398 s (nominal 0)
#   command delay 0.05 s: not a parameter of the model; fly it with --input-delay 50
#   held nominal: delay: the flights cannot tell the command delay from the lags: delay and lags fit
#     alike at 0.08 + 0, 0.06 + 0.035 and 0.1 + 0.01 s; the delay is held at the twins' stated 50 ms
#     and the thrust lag fitted behind it
#   held nominal: thrust map: the flights cannot tell the mass from the thrust map's scale: the mass
#     carries both, the platform's throttle-to-thrust curve stays
#   held nominal: input_lag[1..3]: the body rates' lag (PX4's rate loop): fitted per axis it runs to
#     the fit's floor (10-14 ms, the logs' 10 ms rows) and leaves the position windows as they were;
#     held at 0, the commanded rates act at once
#   held nominal: g: gravity
#   held nominal: input_lower, input_upper: the actuators' limits; the commands are saturated at
#     them
plugin: quadrotor
mass: 2.2
g: 9.806
input_lower: [0, -3.8397, -3.8397, -3.4907]
input_upper: [27, 3.8397, 3.8397, 3.4907]
input_lag: [0.0398, 0, 0, 0]
