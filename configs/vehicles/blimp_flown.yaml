# The miniature blimp as flown: the paper's nominal blimp (blimp.yaml) with the yaw channel
# fitted to the 24 hardware flights behind Table I (paper Sec. III-C). docs/fidelity.md has the fit, the
# residuals on held-out flights and how to use this file (as the plant, with the nominal model in
# the controllers, as the paper's flights were).
#
# Changed against blimp.yaml, everything else is the nominal value:
#   yaw_torque_gain  2.90        the hull yaws 2.90x harder per commanded tau_z than the model
#   damping[5]       1.10e-4 N m s   (nominal 8.62e-4)
# The flights show psi'' = (k tau_z - d psi')/I_z with I_z/k = 0.00201 kg m^2 (held-out range
# 0.00190 to 0.00208) and d/k = 3.8e-5 N m s (3.0e-5 to 4.9e-5), tau_z saturated at 0.001 N m
# and acting about 0.1 s late. The logs cannot tell a torque gain from a smaller inertia; the gain
# keeps the rigid-body inertia, and so the roll and pitch pendulum, nominal.
plugin: blimp
m_rb: 0.1249                 # kg, rigid-body mass (nominal)
i_rb: 0.005821               # kg m^2 (nominal)
added_mass: [0.0466, 0.0466, 0.0545, 0.0, 0.0, 0.0]             # kg x3, kg m^2 x3 (nominal)
damping: [0.0125, 0.0125, 0.0480, 0.000862, 0.000862, 0.000110] # N s/m x3, N m s x3: yaw fitted
r_z: 0.05                    # m, CG below the centre of buoyancy (nominal)
thrust_lever: 0.245          # m (nominal, docs/models.md)
g: 9.8                       # m/s^2
yaw_torque_gain: 2.90        # fitted: I_z / 0.00201 kg m^2
# Actuator limits: the flights' yaw response is fitted best with tau_z clipped at 0.001 N m.
input_lower: [-0.035, -0.035, -0.4, -0.001]   # N, N, N, N m
input_upper: [0.035, 0.035, 0.4, 0.001]
