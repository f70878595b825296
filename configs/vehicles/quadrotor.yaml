# Quadrotor in simulation: the Gazebo-Classic iris mass the paper's NR used in SITL.
plugin: quadrotor
mass: 1.5      # kg
g: 9.806       # m/s^2
