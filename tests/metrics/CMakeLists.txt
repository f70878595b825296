# SPDX-License-Identifier: BSD-3-Clause
nrtrack_add_test(metrics_test
  SOURCES tracking_test.cpp compute_test.cpp root_mean_square_test.cpp
  LIBRARIES nrtrack::metrics)
