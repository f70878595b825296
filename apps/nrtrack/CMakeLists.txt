# SPDX-License-Identifier: BSD-3-Clause
# The nrtrack binary: main.cpp plus one cmd_*.cpp per subcommand (each registers itself).
file(GLOB _commands CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/cli_*.cpp)
# `fly` and `plant` talk DDS: without Cyclone DDS (libs/dds) they are left out.
if(NOT TARGET nrtrack_dds)
  list(FILTER _commands EXCLUDE REGEX "/(cmd_fly|cmd_plant|cli_dds_[a-z_]+|cli_fly_[a-z_]+)\\.cpp$")
endif()
add_executable(nrtrack main.cpp ${_commands})
target_link_libraries(nrtrack PRIVATE CLI11::CLI11 spdlog::spdlog nlohmann_json::nlohmann_json yaml-cpp NLopt::nlopt
                      Threads::Threads)
foreach(lib IN ITEMS nrtrack_plugin_loader nrtrack_config nrtrack_trajectory nrtrack_metrics
                     nrtrack_runlog nrtrack_sim nrtrack_run nrtrack_flightlog nrtrack_ulog nrtrack_plot nrtrack_codegen nrtrack_dds)
  if(TARGET ${lib})
    target_link_libraries(nrtrack PRIVATE ${lib})
  endif()
endforeach()
target_compile_definitions(nrtrack PRIVATE NRTRACK_VERSION="${PROJECT_VERSION}")
install(TARGETS nrtrack RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
