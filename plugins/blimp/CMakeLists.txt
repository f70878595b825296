# SPDX-License-Identifier: BSD-3-Clause
# The controllers' defaults for this vehicle ship inside the plugin (docs/plugins.md).
nrtrack_add_plugin(blimp SOURCES blimp_plugin.cpp
  FILES controllers/nr.yaml controllers/nmpc.yaml controllers/fbl.yaml)
# Tests and code generation include the model template directly.
add_library(nrtrack_blimp_model INTERFACE)
target_include_directories(nrtrack_blimp_model INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(nrtrack_blimp_model INTERFACE nrtrack_sdk)
