# SPDX-License-Identifier: BSD-3-Clause
# test_plugins(<folder> <prefix> <source folder> <name>...): plugin <prefix>_<name> from
# <source folder>/<name>.cpp, built as lib<prefix>_<name>.so into <folder>, away from the real ones.
function(test_plugins folder prefix sources)
  foreach(name IN LISTS ARGN)
    add_library(${prefix}_${name} MODULE ${sources}/${name}.cpp)
    target_link_libraries(${prefix}_${name} PRIVATE nrtrack_sdk)
    set_target_properties(${prefix}_${name} PROPERTIES PREFIX "lib" LIBRARY_OUTPUT_DIRECTORY ${folder})
  endforeach()
endfunction()

# Deliberately broken plugins the loader must refuse.
set(_broken_dir ${PROJECT_BINARY_DIR}/tests/broken_plugins)
test_plugins(${_broken_dir} broken broken wrong_abi no_entry incomplete_vehicle short_vtable null_version
             huge_vehicle)
# Plugins that load fine and then fail or throw inside their calls.
set(_doubles_dir ${PROJECT_BINARY_DIR}/tests/plugin_doubles)
test_plugins(${_doubles_dir} double doubles failing_vehicle throwing_controller)
nrtrack_add_test(plugin_loader_test SOURCES registry_test.cpp call_checks_test.cpp isa_test.cpp
  LIBRARIES nrtrack_plugin_loader)
# What the plugins' own files say they were built for: "native" in a -march=native build.
if(NRTRACK_NATIVE_ARCH)
  set(_top_isa native)
else()
  set(_top_isa baseline)
endif()
target_compile_definitions(plugin_loader_test PRIVATE NRTRACK_BROKEN_PLUGIN_DIR="${_broken_dir}"
  NRTRACK_DOUBLE_PLUGIN_DIR="${_doubles_dir}" NRTRACK_TOP_ISA="${_top_isa}")
add_dependencies(plugin_loader_test broken_wrong_abi broken_no_entry broken_incomplete_vehicle broken_short_vtable
  broken_null_version broken_huge_vehicle double_failing_vehicle double_throwing_controller blimp quadrotor)

# The same doubles through the nrtrack binary: one error line naming the plugin; bench. The
# instruction-set levels as the binary shows and records them.
nrtrack_add_test(plugin_calls_cli_test SOURCES host_errors_test.cpp isa_cli_test.cpp)
target_include_directories(plugin_calls_cli_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/cli)
target_compile_definitions(plugin_calls_cli_test PRIVATE NRTRACK_DOUBLE_PLUGIN_DIR="${_doubles_dir}"
  NRTRACK_BROKEN_PLUGIN_DIR="${_broken_dir}" NRTRACK_TOP_ISA="${_top_isa}")
add_dependencies(plugin_calls_cli_test nrtrack double_failing_vehicle double_throwing_controller
  broken_null_version broken_huge_vehicle
  blimp quadrotor nr nmpc fbl)

# A vehicle description whose sizes are not its model's does not compile: each case must fail
# with the SDK's own static_assert message.
foreach(case IN ITEMS 1 2)
  add_test(NAME sdk_vehicle_info_sizes_checked_${case}
           COMMAND ${CMAKE_CXX_COMPILER} -std=c++17 -fsyntax-only -DCASE=${case}
                   -I${PROJECT_SOURCE_DIR}/libs/abi/include -I${PROJECT_SOURCE_DIR}/libs/autodiff/include
                   -I${PROJECT_SOURCE_DIR}/libs/sdk/include -I${PROJECT_BINARY_DIR}/libs/sdk_text/include
                   ${CMAKE_CURRENT_SOURCE_DIR}/info_mismatch.cpp)
endforeach()
set_tests_properties(sdk_vehicle_info_sizes_checked_1 PROPERTIES
  PASS_REGULAR_EXPRESSION "state_names, state_units and state_limit need Model::nx entries each")
set_tests_properties(sdk_vehicle_info_sizes_checked_2 PROPERTIES
  PASS_REGULAR_EXPRESSION "the vehicle info's nx, nu, ny differ from the model's")

nrtrack_add_test(config_test SOURCES config_test.cpp LIBRARIES nrtrack_config nrtrack_plugin_loader)
add_dependencies(config_test blimp)

# Files a plugin ships: an older descriptor without the table, and a corrupt table.
set(_shipped_dir ${PROJECT_BINARY_DIR}/tests/shipped_plugins)
test_plugins(${_shipped_dir} shipped shipped old_descriptor bad_files)
nrtrack_add_test(shipped_files_test SOURCES shipped_files_test.cpp LIBRARIES nrtrack_plugin_loader nrtrack_runlog)
target_compile_definitions(shipped_files_test PRIVATE NRTRACK_SHIPPED_PLUGIN_DIR="${_shipped_dir}")
add_dependencies(shipped_files_test shipped_old_descriptor shipped_bad_files blimp quadrotor)
