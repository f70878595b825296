# The nr controller's defaults on this vehicle, shipped inside the plugin (FILES in
# CMakeLists.txt): `nrtrack simulate --vehicle point_mass --controller nr` needs nothing else.
# The outputs are the position and the yaw; the inputs their accelerations and the yaw rate,
# so the 1 s prediction's Jacobian is diagonal (T^2/2 on the accelerations, T on the yaw rate).
plugin: nr
rate_hz: 50                   # Hz
lookahead_s: 1.0              # s; the prediction horizon T
predictor: rk4                # input held over the horizon
predictor_step_s: 0.1         # s
alpha: [4, 4, 4, 4]           # 1/s; the flow's speed-up on x, y, z, yaw
cbf: false                    # no input limits on this vehicle
