# nr: Newton-Raphson flow tracking (docs/nr.md; paper Sec. II-A, eq. (12)).
#
# The controller lives in a static core so tests and benchmarks link the code the plugin runs,
# in-process; the plugin is only the C ABI export around it.
add_library(nrtrack_nr_core STATIC
  forward_sensitivity.cpp
  finite_difference_predictor.cpp
  jacobian_inverse.cpp
  integral_cbf.cpp
  newton_flow.cpp
  nr_config.cpp
  nr_controller.cpp
  nr_step.cpp)
target_include_directories(nrtrack_nr_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(nrtrack_nr_core PUBLIC nrtrack_sdk)
target_compile_features(nrtrack_nr_core PUBLIC cxx_std_20)
# GCC 12 reports false "may be used uninitialized" inside avx512fintrin.h for Eigen's AVX-512
# reductions and SVD under -march=native; the code is Eigen's, not ours.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(nrtrack_nr_core PRIVATE -Wno-maybe-uninitialized)
endif()

nrtrack_add_plugin(nr SOURCES nr_plugin.cpp LIBRARIES nrtrack_nr_core)
