# SPDX-License-Identifier: BSD-3-Clause
nrtrack_add_test(trajectory_test
  SOURCES
    blimp_set_test.cpp
    quadrotor_set_test.cpp
    catalogue_test.cpp
    user_file_test.cpp
    no_allocation_test.cpp
  LIBRARIES nrtrack_allocation_counter nrtrack::trajectory)
