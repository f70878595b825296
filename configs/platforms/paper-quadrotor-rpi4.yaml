# The quadrotor's onboard Raspberry Pi 4 (paper Sec. IV, Tables IV and V) at the 100 Hz the PX4 rate
# loop needs. NR runs blocking (its 2.4 ms fit the 10 ms period). NMPC (acados SQP-RTI, 13 ms on
# average) runs "decoupled compute-and-publish" with computational delay compensation (Sec. IV-A):
# a publisher sends the newest finished command every 10 ms while the solver works from the
# state predicted to the tick its command will go out at. Compute times: Table IV, mean ± std
# per trajectory, lognormal, seeded. power_w: Table V energy per step / mean Table IV time.
name: paper-quadrotor-rpi4
description: "The paper's quadrotor Raspberry Pi 4: Table IV compute times, NMPC decoupled, Table V energy"
compute:
  # NR: power 7.074 W = Table V 1.73e4 uJ / 2.446 ms
  - {controller: nr, vehicle: quadrotor, trajectory: circle_horz, model: lognormal, mean_ms: 2.381, std_ms: 0.206, architecture: blocking, power_w: 7.074}   # Circle A
  - {controller: nr, vehicle: quadrotor, trajectory: circle_vert, model: lognormal, mean_ms: 2.426, std_ms: 0.201, architecture: blocking, power_w: 7.074}   # Circle B
  - {controller: nr, vehicle: quadrotor, trajectory: fig8_horz, model: lognormal, mean_ms: 2.438, std_ms: 0.239, architecture: blocking, power_w: 7.074}   # Lemniscate A
  - {controller: nr, vehicle: quadrotor, trajectory: fig8_vert_short, model: lognormal, mean_ms: 2.486, std_ms: 0.2, architecture: blocking, power_w: 7.074}   # Lemniscate B
  - {controller: nr, vehicle: quadrotor, trajectory: fig8_vert_tall, model: lognormal, mean_ms: 2.397, std_ms: 0.2, architecture: blocking, power_w: 7.074}   # Lemniscate C
  - {controller: nr, vehicle: quadrotor, trajectory: helix, model: lognormal, mean_ms: 2.48, std_ms: 0.222, architecture: blocking, power_w: 7.074}   # Helix A
  - {controller: nr, vehicle: quadrotor, trajectory: helix_spin, model: lognormal, mean_ms: 2.471, std_ms: 0.271, architecture: blocking, power_w: 7.074}   # Helix B
  - {controller: nr, vehicle: quadrotor, trajectory: circle_horz_spin, model: lognormal, mean_ms: 2.454, std_ms: 0.255, architecture: blocking, power_w: 7.074}   # Circle C
  - {controller: nr, vehicle: quadrotor, trajectory: sawtooth, model: lognormal, mean_ms: 2.507, std_ms: 0.254, architecture: blocking, power_w: 7.074}   # Sawtooth
  - {controller: nr, vehicle: quadrotor, trajectory: triangle, model: lognormal, mean_ms: 2.417, std_ms: 0.196, architecture: blocking, power_w: 7.074}   # Triangle
  # NMPC: power 4.775 W = Table V 6.15e4 uJ / 12.88 ms
  - {controller: nmpc, vehicle: quadrotor, trajectory: circle_horz, model: lognormal, mean_ms: 13.036, std_ms: 0.173, architecture: decoupled, delay_compensation: true, power_w: 4.775}   # Circle A
  - {controller: nmpc, vehicle: quadrotor, trajectory: circle_vert, model: lognormal, mean_ms: 13.352, std_ms: 0.139, architecture: decoupled, delay_compensation: true, power_w: 4.775}   # Circle B
  - {controller: nmpc, vehicle: quadrotor, trajectory: fig8_horz, model: lognormal, mean_ms: 13.088, std_ms: 0.092, architecture: decoupled, delay_compensation: true, power_w: 4.775}   # Lemniscate A
  - {controller: nmpc, vehicle: quadrotor, trajectory: fig8_vert_short, model: lognormal, mean_ms: 13.288, std_ms: 0.246, architecture: decoupled, delay_compensation: true, power_w: 4.775}   # Lemniscate B
  - {controller: nmpc, vehicle: quadrotor, trajectory: fig8_vert_tall, model: lognormal, mean_ms: 9.216, std_ms: 5.646, architecture: decoupled, delay_compensation: true, power_w: 4.775}   # Lemniscate C
  - {controller: nmpc, vehicle: quadrotor, trajectory: helix, model: lognormal, mean_ms: 13.307, std_ms: 0.196, architecture: decoupled, delay_compensation: true, power_w: 4.775}   # Helix A
  - {controller: nmpc, vehicle: quadrotor, trajectory: helix_spin, model: lognormal, mean_ms: 13.294, std_ms: 0.11, architecture: decoupled, delay_compensation: true, power_w: 4.775}   # Helix B
  - {controller: nmpc, vehicle: quadrotor, trajectory: circle_horz_spin, model: lognormal, mean_ms: 13.705, std_ms: 0.222, architecture: decoupled, delay_compensation: true, power_w: 4.775}   # Circle C
  - {controller: nmpc, vehicle: quadrotor, trajectory: sawtooth, model: lognormal, mean_ms: 13.329, std_ms: 0.14, architecture: decoupled, delay_compensation: true, power_w: 4.775}   # Sawtooth
  - {controller: nmpc, vehicle: quadrotor, trajectory: triangle, model: lognormal, mean_ms: 13.182, std_ms: 0.291, architecture: decoupled, delay_compensation: true, power_w: 4.775}   # Triangle
