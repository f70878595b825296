# SPDX-License-Identifier: BSD-3-Clause
# ULog reader tests: the pyulog sample logs (data/ulog), round trips through a test-only writer,
# and damaged files made in memory. Run once under -DNRTRACK_SANITIZE=address,undefined too.
nrtrack_add_test(ulog_test
  SOURCES
    test_log_writer.cpp
    pyulog_printout.cpp
    format_test.cpp
    round_trip_test.cpp
    sample_logs_test.cpp
    corruption_test.cpp
    parse_time_test.cpp
  LIBRARIES nrtrack::ulog)
