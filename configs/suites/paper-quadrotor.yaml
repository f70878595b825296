# The paper's quadrotor comparison (Sec. IV-B, Tables III and IV): NR and NMPC on the ten quadrotor
# trajectories at 1x and 2x speed on the Holybro X500 model (1.75 kg), next to the 1x flights.
#   nrtrack simulate --suite paper-quadrotor --report quadrotor.html
name: paper-quadrotor
description: "Paper Sec. IV: NR vs NMPC on the quadrotor (Tables III, IV), 1x and 2x, simulation beside the 1x flights"
platform: paper-quadrotor-rpi4
notes:
  - "Flights are scored by the paper's analysis (reference paired with the state 0.8 s (NR) or 3.0 s (NMPC) later, yaw weighted 0.18, docs/replay.md); simulated runs by position alone, reference and state at the same instant."
  - "No NMPC flight of Helix B is in the data set."
figures:
  - {label: "position RMSE, clipped transients [m]", run: rmse_position_clipped_m, flight: rmse_quad_clipped}
  - {label: "position RMSE, with transients [m]", run: rmse_position_m, flight: rmse_quad_with_transients}
defaults:
  vehicle: quadrotor_hw
runs:
  - controllers: [nr, nmpc]
    trajectories: [circle_horz, circle_vert, fig8_horz, fig8_vert_short, fig8_vert_tall, helix, helix_spin, circle_horz_spin, sawtooth, triangle]
    speeds: [1, 2]
logs:
  - {controller: nr, trajectory: circle_horz, file: ../../data/quad/nr_comp_0_quad_CH.log}
  - {controller: nmpc, trajectory: circle_horz, file: ../../data/quad/mpc_CH.log}
  - {controller: nr, trajectory: circle_vert, file: ../../data/quad/nr_comp_0_quad_CV.log}
  - {controller: nmpc, trajectory: circle_vert, file: ../../data/quad/mpc_CV.log}
  - {controller: nr, trajectory: fig8_horz, file: ../../data/quad/nr_comp_0_quad_F8H.log}
  - {controller: nmpc, trajectory: fig8_horz, file: ../../data/quad/mpc_F8H.log}
  - {controller: nr, trajectory: fig8_vert_short, file: ../../data/quad/nr_comp_0_quad_F8VS.log}
  - {controller: nmpc, trajectory: fig8_vert_short, file: ../../data/quad/mpc_F8VS.log}
  - {controller: nr, trajectory: fig8_vert_tall, file: ../../data/quad/nr_comp_0_quad_F8VT.log}
  - {controller: nmpc, trajectory: fig8_vert_tall, file: ../../data/quad/mpc_F8VT.log}
  - {controller: nr, trajectory: helix, file: ../../data/quad/nr_comp_0_quad_HELIX.log}
  - {controller: nmpc, trajectory: helix, file: ../../data/quad/mpc_HELIX.log}
  - {controller: nr, trajectory: helix_spin, file: ../../data/quad/nr_comp_0_quad_HELIX_SPIN.log}
  - {controller: nr, trajectory: circle_horz_spin, file: ../../data/quad/nr_comp_0_quad_CHS.log}
  - {controller: nmpc, trajectory: circle_horz_spin, file: ../../data/quad/mpc_CHS.log}
  - {controller: nr, trajectory: sawtooth, file: ../../data/quad/nr_comp_0_quad_sawtooth.log}
  - {controller: nmpc, trajectory: sawtooth, file: ../../data/quad/mpc_sawtooth.log}
  - {controller: nr, trajectory: triangle, file: ../../data/quad/nr_comp_0_quad_triangle.log}
  - {controller: nmpc, trajectory: triangle, file: ../../data/quad/mpc_triangle.log}
