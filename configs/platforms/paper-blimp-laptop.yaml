# The authors' laptop running the blimp controllers (paper Sec. III, Tables II and V): Python
# controllers called from one ROS node, single-threaded, so a step that overruns its period
# misses the ticks behind it (blocking). Compute times are the paper's Table II, mean ± std per
# trajectory, drawn per step from a lognormal with exactly that mean and std (seeded: same
# --seed, same times). power_w is the CPU energy per step of Table V divided by the mean compute
# time of Table II over the eight trajectories: an estimate, and the output says so.
name: paper-blimp-laptop
description: "The paper's blimp laptop: Table II compute times, blocking ROS node, Table V energy"
compute:
  # NR: power 14.164 W = Table V 1.25e4 uJ / 0.8825 ms
  - {controller: nr, vehicle: blimp, trajectory: circle_horz, model: lognormal, mean_ms: 0.84, std_ms: 0.046, architecture: blocking, power_w: 14.164}   # Circle A
  - {controller: nr, vehicle: blimp, trajectory: circle_vert, model: lognormal, mean_ms: 0.82, std_ms: 0.031, architecture: blocking, power_w: 14.164}   # Circle B
  - {controller: nr, vehicle: blimp, trajectory: fig8_horz, model: lognormal, mean_ms: 0.82, std_ms: 0.019, architecture: blocking, power_w: 14.164}   # Lemniscate A
  - {controller: nr, vehicle: blimp, trajectory: fig8_vert_short, model: lognormal, mean_ms: 0.87, std_ms: 0.23, architecture: blocking, power_w: 14.164}   # Lemniscate B
  - {controller: nr, vehicle: blimp, trajectory: fig8_vert_tall, model: lognormal, mean_ms: 0.86, std_ms: 0.018, architecture: blocking, power_w: 14.164}   # Lemniscate C
  - {controller: nr, vehicle: blimp, trajectory: helix, model: lognormal, mean_ms: 0.94, std_ms: 0.041, architecture: blocking, power_w: 14.164}   # Helix A
  - {controller: nr, vehicle: blimp, trajectory: helix_spin, model: lognormal, mean_ms: 0.95, std_ms: 0.022, architecture: blocking, power_w: 14.164}   # Helix B
  - {controller: nr, vehicle: blimp, trajectory: circle_horz_spin, model: lognormal, mean_ms: 0.96, std_ms: 0.034, architecture: blocking, power_w: 14.164}   # Circle C
  # NMPC: power 3.554 W = Table V 2.04e5 uJ / 57.4 ms
  - {controller: nmpc, vehicle: blimp, trajectory: circle_horz, model: lognormal, mean_ms: 58.67, std_ms: 15.67, architecture: blocking, power_w: 3.554}   # Circle A
  - {controller: nmpc, vehicle: blimp, trajectory: circle_vert, model: lognormal, mean_ms: 51.47, std_ms: 12.23, architecture: blocking, power_w: 3.554}   # Circle B
  - {controller: nmpc, vehicle: blimp, trajectory: fig8_horz, model: lognormal, mean_ms: 52.67, std_ms: 12.49, architecture: blocking, power_w: 3.554}   # Lemniscate A
  - {controller: nmpc, vehicle: blimp, trajectory: fig8_vert_short, model: lognormal, mean_ms: 54.18, std_ms: 6.84, architecture: blocking, power_w: 3.554}   # Lemniscate B
  - {controller: nmpc, vehicle: blimp, trajectory: fig8_vert_tall, model: lognormal, mean_ms: 54.84, std_ms: 11.93, architecture: blocking, power_w: 3.554}   # Lemniscate C
  - {controller: nmpc, vehicle: blimp, trajectory: helix, model: lognormal, mean_ms: 53.15, std_ms: 6.78, architecture: blocking, power_w: 3.554}   # Helix A
  - {controller: nmpc, vehicle: blimp, trajectory: helix_spin, model: lognormal, mean_ms: 60.76, std_ms: 12.78, architecture: blocking, power_w: 3.554}   # Helix B
  - {controller: nmpc, vehicle: blimp, trajectory: circle_horz_spin, model: lognormal, mean_ms: 73.49, std_ms: 20.92, architecture: blocking, power_w: 3.554}   # Circle C
  # FBL: power 2.925 W = Table V 3.06e4 uJ / 10.46 ms
  - {controller: fbl, vehicle: blimp, trajectory: circle_horz, model: lognormal, mean_ms: 10.42, std_ms: 9.69, architecture: blocking, power_w: 2.925}   # Circle A
  - {controller: fbl, vehicle: blimp, trajectory: circle_vert, model: lognormal, mean_ms: 10.86, std_ms: 10.43, architecture: blocking, power_w: 2.925}   # Circle B
  - {controller: fbl, vehicle: blimp, trajectory: fig8_horz, model: lognormal, mean_ms: 10.51, std_ms: 10.66, architecture: blocking, power_w: 2.925}   # Lemniscate A
  - {controller: fbl, vehicle: blimp, trajectory: fig8_vert_short, model: lognormal, mean_ms: 10.84, std_ms: 10.12, architecture: blocking, power_w: 2.925}   # Lemniscate B
  - {controller: fbl, vehicle: blimp, trajectory: fig8_vert_tall, model: lognormal, mean_ms: 10.72, std_ms: 10.42, architecture: blocking, power_w: 2.925}   # Lemniscate C
  - {controller: fbl, vehicle: blimp, trajectory: helix, model: lognormal, mean_ms: 9.89, std_ms: 9.49, architecture: blocking, power_w: 2.925}   # Helix A
  - {controller: fbl, vehicle: blimp, trajectory: helix_spin, model: lognormal, mean_ms: 10.27, std_ms: 10.05, architecture: blocking, power_w: 2.925}   # Helix B
  - {controller: fbl, vehicle: blimp, trajectory: circle_horz_spin, model: lognormal, mean_ms: 10.18, std_ms: 9.88, architecture: blocking, power_w: 2.925}   # Circle C
