# SPDX-License-Identifier: BSD-3-Clause
# nr controller: the paper's test vectors, exact sensitivities against finite differences, the
# flow and barrier properties, parameters, no allocation in step, the plugin's ABI surface and a
# quick closed loop.
nrtrack_add_test(nr_test
  SOURCES
    blimp_first_step_test.cpp
    quadrotor_prediction_test.cpp
    jacobian_inverse_test.cpp
    dual_lanes_test.cpp
    sensitivity_test.cpp
    newton_flow_test.cpp
    integral_cbf_test.cpp
    config_test.cpp
    no_allocation_test.cpp
    plugin_test.cpp
    closed_loop_test.cpp
    bad_state_test.cpp
    command_limits_test.cpp
  LIBRARIES nrtrack_allocation_counter nrtrack_nr_core nrtrack_blimp_model nrtrack_quadrotor_model nrtrack_config
            ${CMAKE_DL_LIBS})
target_include_directories(nr_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(nr_test PRIVATE NRTRACK_NR_PLUGIN="$<TARGET_FILE:nr>")
add_dependencies(nr_test nr)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # GCC 12's false "(may be) used uninitialized" in avx512fintrin.h through Eigen (see
  # plugins/nr); the sanitizer build reports the definite form.
  target_compile_options(nr_test PRIVATE -Wno-maybe-uninitialized -Wno-uninitialized)
endif()
