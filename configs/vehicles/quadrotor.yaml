# Quadrotor in simulation: the Gazebo-Classic iris mass the paper's NR used in SITL. These are the
# plugin's defaults (QuadrotorParams, plugins/quadrotor/quadrotor_model.hpp) written out;
# tests/vehicles fails if this copy and the plugin disagree.
plugin: quadrotor
mass: 1.5      # kg
g: 9.806       # m/s^2
# Actuator limits [thrust p q r]: thrust 0-27 N, PX4's default rate limits 220/220/200 deg/s.
input_lower: [0, -3.8397, -3.8397, -3.4907]   # N, rad/s
input_upper: [27, 3.8397, 3.8397, 3.4907]
# Plant only: no lag between a command and the rigid body (docs/models.md#actuator-lag).
input_lag: [0, 0, 0, 0]                       # s
