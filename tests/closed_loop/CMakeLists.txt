# SPDX-License-Identifier: BSD-3-Clause
nrtrack_add_test(closed_loop_test SOURCES flight_setup.cpp nr_tracking_test.cpp actuator_lag_test.cpp
  LIBRARIES nrtrack_sim nrtrack_metrics nrtrack_config nrtrack_plugin_loader nrtrack_trajectory)
add_dependencies(closed_loop_test blimp quadrotor nr)
