# The paper (Sec. III-D): "with real-time computational requirements removed and a 3 s lookahead, the
# NMPC controller achieves the lowest tracking error" - in simulation, against the code's NR
# (nr-blimp.yaml, T = 1.2 s; the flights' T = 0.75 s tracks the simulated circle tighter still).
# No platform: every command acts at once.
name: nmpc-unlimited
figures:
  - {label: "combined RMSE", run: rmse_combined}
defaults:
  vehicle: blimp
  duration: 30
runs:
  - controllers: [nr]
    trajectories: [circle_horz, helix_spin]
  - controllers: [nmpc]
    set: [horizon_steps=30, step_s=0.1, max_evaluations=2000]
    trajectories: [circle_horz, helix_spin]
