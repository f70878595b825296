# SPDX-License-Identifier: BSD-3-Clause
nrtrack_add_test(runlog_test
  SOURCES csv_round_trip_test.cpp atomic_write_test.cpp csv_errors_test.cpp
  LIBRARIES nrtrack::runlog)
