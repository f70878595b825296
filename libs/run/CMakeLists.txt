# SPDX-License-Identifier: BSD-3-Clause
# One simulated run from its options, and what every command builds runs from: names resolved to
# plugins and trajectories, platforms, the processor-in-the-loop controller, the parallel runner.
add_library(nrtrack_run STATIC
  src/simulate_run.cpp
  src/platform.cpp
  src/pil_controller.cpp
  src/pil_process.cpp
  src/parallel_runs.cpp
  src/resolve.cpp
  src/option_numbers.cpp
  src/yaml_file.cpp
  src/terminal_text.cpp)
add_library(nrtrack::run ALIAS nrtrack_run)
target_include_directories(nrtrack_run PUBLIC include PRIVATE include/nrtrack/run)
target_link_libraries(nrtrack_run
  PUBLIC nrtrack_plugin_loader nrtrack_config nrtrack_trajectory nrtrack_metrics nrtrack_runlog nrtrack_sim
         CLI11::CLI11 nlohmann_json::nlohmann_json yaml-cpp
  PRIVATE spdlog::spdlog Threads::Threads)
target_compile_definitions(nrtrack_run PRIVATE NRTRACK_VERSION="${PROJECT_VERSION}")
target_compile_features(nrtrack_run PUBLIC cxx_std_20)
