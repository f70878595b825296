# The paper (§V-B): "with real-time computational requirements removed and a 3 s lookahead, the
# NMPC controller achieves the lowest tracking error". No platform: every command acts at once.
name: nmpc-unlimited
figures:
  - {label: "combined RMSE", run: rmse_combined}
defaults:
  vehicle: blimp
  duration: 30
runs:
  - controllers: [nr]
    configs: {nr: nr-blimp-hardware}
    trajectories: [circle_horz, helix_spin]
  - controllers: [nmpc]
    set: [horizon_steps=30, step_s=0.1, max_evaluations=2000]
    trajectories: [circle_horz, helix_spin]
