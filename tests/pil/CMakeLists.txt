# SPDX-License-Identifier: BSD-3-Clause
# Processor in the loop: `nrtrack simulate --pil COMMAND` against the generated pil program on the
# host and under QEMU, and against small fake PIL programs for the compute model and the errors
# (docs/simulate.md, docs/codegen.md); the PIL controller's step compiled in, for allocations.
set(_app ${PROJECT_SOURCE_DIR}/apps/nrtrack)
nrtrack_add_test(pil_test
  SOURCES pil_test.cpp pil_step_test.cpp ${PROJECT_SOURCE_DIR}/tests/codegen/c_toolchain.cpp
          ${_app}/cli_pil_controller.cpp ${_app}/cli_pil_process.cpp ${_app}/cli_terminal_text.cpp
  LIBRARIES nrtrack_allocation_counter nrtrack_plugin_loader nrtrack_config nrtrack_sim
            nrtrack_trajectory nrtrack_runlog CLI11::CLI11 nlohmann_json::nlohmann_json)
target_include_directories(pil_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/codegen ${_app})
target_compile_definitions(pil_test PRIVATE NRTRACK_C_COMPILER="${CMAKE_C_COMPILER}")
add_dependencies(pil_test nrtrack quadrotor nr)
