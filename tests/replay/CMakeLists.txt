# SPDX-License-Identifier: BSD-3-Clause
nrtrack_add_test(replay_paper_test
  SOURCES paper_numbers_test.cpp quad_rule_test.cpp
  LIBRARIES nrtrack::flightlog)
nrtrack_add_test(flightlog_test
  SOURCES readers_test.cpp bad_logs_test.cpp mapping_test.cpp csv_records_test.cpp
          replay_speed_test.cpp
  LIBRARIES nrtrack::flightlog)
nrtrack_add_test(replay_cli_test
  SOURCES cli_test.cpp twin_test.cpp
  LIBRARIES nrtrack::flightlog nlohmann_json::nlohmann_json)
# The end-to-end tests run the binary and, for --model-fit and --controller, its plugins.
foreach(target IN ITEMS nrtrack blimp quadrotor nr)
  if(TARGET ${target})
    add_dependencies(replay_cli_test ${target})
  endif()
endforeach()
# PX4 ULog as a FlightLog, on files made with the ULog tests' writer.
if(TARGET nrtrack_ulog)
  nrtrack_add_test(ulog_flight_test
    SOURCES ulog_flight_test.cpp ${PROJECT_SOURCE_DIR}/tests/ulog/test_log_writer.cpp
    LIBRARIES nrtrack::flightlog)
endif()
