# SPDX-License-Identifier: BSD-3-Clause
# fbl controller: decoupling and barrier terms against finite differences, the QP against NLopt,
# closed-loop behaviour on the paper's eight blimp trajectories, and the plugin's ABI surface.
add_library(nrtrack_fbl_testbed STATIC paper_trajectories.cpp local_loop.cpp)
target_include_directories(nrtrack_fbl_testbed PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(nrtrack_fbl_testbed PUBLIC nrtrack_fbl_core nrtrack_blimp_model
                                                 nrtrack_quadrotor_model)

nrtrack_add_test(fbl_test
  SOURCES
    decoupling_test.cpp
    attitude_barrier_test.cpp
    projection_qp_test.cpp
    barrier_qp_test.cpp
    closed_loop_test.cpp
    vehicle_support_test.cpp
    plugin_test.cpp
    step_allocation_test.cpp
  LIBRARIES nrtrack_allocation_counter nrtrack_fbl_testbed NLopt::nlopt yaml-cpp ${CMAKE_DL_LIBS})
target_compile_definitions(fbl_test PRIVATE
  NRTRACK_FBL_PLUGIN="$<TARGET_FILE:fbl>"
  NRTRACK_FBL_CONFIG="${PROJECT_SOURCE_DIR}/plugins/blimp/controllers/fbl.yaml")
add_dependencies(fbl_test fbl)
