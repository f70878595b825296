# SPDX-License-Identifier: BSD-3-Clause
# The analytic test plant, as a plugin in its own folder (found with --plugin-dir).
set(_tune_plugin_dir ${PROJECT_BINARY_DIR}/tests/tune_plugins)
add_library(tune_first_order_vehicle MODULE first_order_plugin.cpp)
target_link_libraries(tune_first_order_vehicle PRIVATE nrtrack_sdk)
set_target_properties(tune_first_order_vehicle PROPERTIES PREFIX "lib"
                      LIBRARY_OUTPUT_DIRECTORY ${_tune_plugin_dir})

nrtrack_add_test(tune_test SOURCES tune_test.cpp LIBRARIES nlohmann_json::nlohmann_json)
target_include_directories(tune_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/cli)
target_link_libraries(tune_test PRIVATE Eigen3::Eigen)
target_compile_definitions(tune_test PRIVATE NRTRACK_TUNE_PLUGIN_DIR="${_tune_plugin_dir}")
add_dependencies(tune_test nrtrack quadrotor blimp nr tune_first_order_vehicle)

add_test(NAME tune_gnu_parallel_shards
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/parallel_shards_test.sh $<TARGET_FILE:nrtrack>
                 ${PROJECT_BINARY_DIR}/tests/tune_parallel)
set_tests_properties(tune_gnu_parallel_shards PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
