# SPDX-License-Identifier: BSD-3-Clause
# fbl: feedback linearisation of [x y z psi] with high-order CBFs on roll and pitch, solved as a
# small QP every tick (docs/fbl.md; the original: docs/original-code.md#blimp-fbl).
#
# The controller lives in a static core so tests and benchmarks link it in-process; the plugin is
# only the C ABI export around it.
add_library(nrtrack_fbl_core STATIC
  fbl_config.cpp
  vehicle_structure.cpp
  output_decoupling.cpp
  attitude_barrier.cpp
  projection_qp.cpp
  barrier_qp.cpp
  fbl_controller.cpp)
target_include_directories(nrtrack_fbl_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(nrtrack_fbl_core PUBLIC nrtrack_sdk)
target_compile_features(nrtrack_fbl_core PUBLIC cxx_std_20)

nrtrack_add_plugin(fbl SOURCES fbl_plugin.cpp LIBRARIES nrtrack_fbl_core)
