# SPDX-License-Identifier: BSD-3-Clause
# The controllers' defaults for this vehicle ship inside the plugin (docs/plugins.md).
nrtrack_add_plugin(quadrotor SOURCES quadrotor_plugin.cpp
  FILES controllers/nr.yaml controllers/nmpc.yaml)
add_library(nrtrack_quadrotor_model INTERFACE)
target_include_directories(nrtrack_quadrotor_model INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(nrtrack_quadrotor_model INTERFACE nrtrack_sdk)
