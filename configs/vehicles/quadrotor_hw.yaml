# Quadrotor hardware: Holybro X500 V2 as the paper's NR modelled it (docs/models.md#quadrotor-parameters). The
# authors' MPC used 2.0 kg for the same vehicle and the logged hover throttle suggests 2.0-2.2 kg
# effective; 1.75 kg is what NR used, so it is the default here.
plugin: quadrotor
mass: 1.75     # kg
g: 9.806       # m/s^2
# Actuator limits [thrust p q r]: thrust 0-27 N, PX4's default rate limits 220/220/200 deg/s.
input_lower: [0, -3.8397, -3.8397, -3.4907]   # N, rad/s
input_upper: [27, 3.8397, 3.8397, 3.4907]
