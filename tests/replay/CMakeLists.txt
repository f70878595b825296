nrtrack_add_test(replay_paper_test
  SOURCES paper_numbers_test.cpp quad_rule_test.cpp
  LIBRARIES nrtrack::flightlog)
nrtrack_add_test(flightlog_test
  SOURCES readers_test.cpp bad_logs_test.cpp mapping_test.cpp csv_records_test.cpp
  LIBRARIES nrtrack::flightlog)
