plugin: fbl
# Feedback linearisation with roll/pitch HOCBFs on the blimp as it was flown for Table I
# (paper §III-C). fbl-blimp.yaml with one value changed: paper_roll_cbf true, the original's
# roll barrier term (docs/fbl.md, "The two bugs of the original"). How the logs show it:
# replaying each FBL flight's logged states through this controller (nrtrack replay LOG
# --controller fbl, docs/replay.md) gives the same fx, fz and, where the roll barrier is
# inactive, the same fy and tau_z; on the two flights where it acts (Circle A, Lemniscate A)
# the flown term reproduces the logged fy to 5.4 and 3.4 mN RMS (fixed term: 11.9 and 29.7 mN)
# and tau_z to 0.27 and 0.51 mN m (fixed: 0.77 and 11.4 mN m). With the flown term the roll
# barrier never changed fy (replays with cbf: false give the same fy).
# The gains, barrier gains, limits and the psi-CBF flag are the logs' metadata (k1 = k2 =
# [0.32, 0.32, 5, 0.3], gamma 10, 10 deg, psi CBF off); dT 0.025 s. Not reproducible here: the
# original also read phi-dot from psi-dot and took rates from the lagged finite-difference
# estimates, which is why the replayed fz still differs by 2-78 mN RMS (docs/fbl.md).
rate_hz: 40                     # Hz; dT = 0.025 s
k1: [0.32, 0.32, 5.0, 0.3]      # 1/s^2, position gains [x y z psi] (logs' metadata)
k2: [0.32, 0.32, 5.0, 0.3]      # 1/s, rate gains [x y z psi] (logs' metadata)
feedforward: false              # no r-ddot term, as flown
cbf: true                       # HOCBFs on theta and phi
roll_limit_rad: 0.174533        # rad, 10 deg (logs' metadata)
pitch_limit_rad: 0.174533       # rad, 10 deg (logs' metadata)
cbf_gamma: 10                   # 1/s, both orders and both angles (logs' metadata)
input_box: false                # the flown QP had no input bounds (commands reached 43 N m)
input_lower: [-0.035, -0.035, -0.2, -0.001]  # N, N, N, N m; used only with input_box
input_upper: [0.035, 0.035, 0.2, 0.001]      # N, N, N, N m; used only with input_box
slack_weight: 1.0e6             # rho of rho |s|^2, only when the exact QP is infeasible (ours)
paper_roll_cbf: true            # as flown (above; fbl-blimp.yaml: false)
