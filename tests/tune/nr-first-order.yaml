# NR on the first-order test plant: alpha on the inputs, one Euler step over the lookahead, no
# rate term and no barrier, so one tick is the linear map of tune_test.cpp.
plugin: nr
rate_hz: 100
lookahead_s: 0.5
predictor: euler
predictor_step_s: 0.5
alpha: [10]
alpha_on: inputs
rate_term: false
cbf: false
