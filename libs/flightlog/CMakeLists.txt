# SPDX-License-Identifier: BSD-3-Clause
# Flight-log readers for `replay`: the paper's blimp and quadrotor CSVs, nrtrack logs and any CSV
# through a YAML column mapping, all into a FlightLog (a RunLog plus the producer's details).
add_library(nrtrack_flightlog STATIC
  src/flight_log.cpp
  src/csv_records.cpp
  src/csv_table.cpp
  src/format_detection.cpp
  src/blimp_csv_reader.cpp
  src/quad_csv_reader.cpp
  src/nrtrack_log_reader.cpp
  src/column_mapping.cpp
  src/mapped_csv_reader.cpp
  src/throttle_map.cpp
  src/analysis.cpp)
add_library(nrtrack::flightlog ALIAS nrtrack_flightlog)
target_include_directories(nrtrack_flightlog PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(nrtrack_flightlog PUBLIC nrtrack::runlog nrtrack::metrics PRIVATE yaml-cpp)
target_compile_features(nrtrack_flightlog PUBLIC cxx_std_20)

# PX4 ULog support when libs/ulog is in the tree (it is added after this folder, so test for its
# folder rather than its target).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/../ulog/CMakeLists.txt)
  target_sources(nrtrack_flightlog PRIVATE src/ulog_flight_reader.cpp)
  target_link_libraries(nrtrack_flightlog PUBLIC nrtrack_ulog)
  target_compile_definitions(nrtrack_flightlog PUBLIC NRTRACK_HAVE_ULOG=1)
endif()
