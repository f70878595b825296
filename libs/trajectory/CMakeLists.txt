# SPDX-License-Identifier: BSD-3-Clause
# nrtrack::trajectory — reference trajectories r(t): the papers' blimp and quadrotor sets and
# user files (YAML waypoints, CSV samples). Host-side only; controllers sample it every tick.
add_library(nrtrack_trajectory STATIC
  src/blimp_set.cpp
  src/quadrotor_set.cpp
  src/polyline_path.cpp
  src/catalogue.cpp
  src/waypoint_track.cpp
  src/yaml_waypoints.cpp
  src/csv_samples.cpp
  src/user_file.cpp)
add_library(nrtrack::trajectory ALIAS nrtrack_trajectory)
target_include_directories(nrtrack_trajectory
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(nrtrack_trajectory PUBLIC nrtrack_sdk PRIVATE yaml-cpp nrtrack_runlog)
target_compile_features(nrtrack_trajectory PUBLIC cxx_std_20)
set_target_properties(nrtrack_trajectory PROPERTIES EXPORT_NAME trajectory)
