# SPDX-License-Identifier: BSD-3-Clause
# libs/run linked: a run's spec, result and JSON without spawning the binary (against the CLI's own
# output where the two must agree).
nrtrack_add_test(run_test SOURCES run_test.cpp LIBRARIES nrtrack_run)
add_dependencies(run_test nrtrack blimp quadrotor nr)
