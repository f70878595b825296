# SPDX-License-Identifier: BSD-3-Clause
# Code generation: the tracer against the models, and the generated C compiled with the system
# C compiler, run, and compared with the plugins (docs/codegen.md).

# A vehicle without emit_c, in its own folder so it never shows up among the real plugins.
set(_codegen_plugin_dir ${PROJECT_BINARY_DIR}/tests/codegen_plugins)
add_library(codegen_no_emit_vehicle MODULE no_emit_vehicle.cpp)
target_link_libraries(codegen_no_emit_vehicle PRIVATE nrtrack_sdk)
set_target_properties(codegen_no_emit_vehicle PROPERTIES
  PREFIX "lib" LIBRARY_OUTPUT_DIRECTORY ${_codegen_plugin_dir})

# The out-of-tree example vehicle, built as a user would (C++17, the SDK only): it gets code
# generation without a line of its own.
add_library(codegen_point_mass_vehicle MODULE
  ${PROJECT_SOURCE_DIR}/tests/out_of_tree/point_mass/point_mass_plugin.cpp)
target_link_libraries(codegen_point_mass_vehicle PRIVATE nrtrack_sdk)
set_target_properties(codegen_point_mass_vehicle PROPERTIES
  PREFIX "lib" CXX_STANDARD 17 LIBRARY_OUTPUT_DIRECTORY ${_codegen_plugin_dir})

nrtrack_add_test(codegen_test
  SOURCES trace_test.cpp derivative_test.cpp all_ops_c_test.cpp generated_c_test.cpp
          codegen_cli_test.cpp firmware_test.cpp target_test.cpp sil_test.cpp drift_test.cpp
          c_toolchain.cpp
  LIBRARIES nrtrack_blimp_model nrtrack_quadrotor_model nrtrack_plugin_loader nrtrack_config
            nrtrack_codegen nrtrack_sim nrtrack_trajectory nlohmann_json::nlohmann_json)
target_compile_definitions(codegen_test PRIVATE
  NRTRACK_C_COMPILER="${CMAKE_C_COMPILER}"
  NRTRACK_CODEGEN_TEST_PLUGIN_DIR="${_codegen_plugin_dir}")
add_dependencies(codegen_test nrtrack blimp quadrotor nr codegen_no_emit_vehicle
                 codegen_point_mass_vehicle)
