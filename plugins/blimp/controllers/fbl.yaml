plugin: fbl
# The paper's blimp baseline: feedback linearisation of [x y z psi] with high-order CBFs on roll
# and pitch (Morales-Cuadrado et al., TCST; code CtrlCBF, docs/original-code.md#blimp-fbl, whose headings the
# comments below name). Values are the
# zHardwareCBF* launchers'. The two bugs of the original (roll L_f psi1 and phi-dot read from
# psi-dot) are fixed here; see docs/fbl.md.
rate_hz: 40                     # Hz; dT = 0.025 s on hardware (Blimp control rates)
k1: [0.32, 0.32, 5.0, 0.3]      # 1/s^2, position gains [x y z psi] (FBL tracking law)
k2: [0.32, 0.32, 5.0, 0.3]      # 1/s, rate gains [x y z psi] (FBL tracking law)
feedforward: false              # the paper's CtrlCBF has + r-ddot commented out (FBL tracking law)
cbf: true                       # HOCBFs on theta and phi (FBL barriers)
roll_limit_rad: 0.174533        # rad, 10 deg (FBL barriers)
pitch_limit_rad: 0.174533       # rad, 10 deg (FBL barriers)
cbf_gamma: 10                   # 1/s, both orders and both angles (FBL barriers)
input_box: false                # the original QP has no input bounds (FBL QP)
input_lower: [-0.035, -0.035, -0.2, -0.001]  # N, N, N, N m; used only with input_box
input_upper: [0.035, 0.035, 0.2, 0.001]      # N, N, N, N m; used only with input_box
slack_weight: 1.0e6             # rho of rho |s|^2, only when the exact QP is infeasible (ours)
paper_roll_cbf: false           # true reproduces the original's wrong roll term (FBL roll term)
