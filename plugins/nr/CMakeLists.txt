# SPDX-License-Identifier: BSD-3-Clause
# nr: Newton-Raphson flow tracking (docs/nr.md; paper Sec. II-A, eq. (12)).
#
# The controller lives in a static core so tests and benchmarks link the code the plugin runs,
# in-process; the plugin is only the C ABI export around it.

# The configuration on its own (NrConfig, its parameter table, resolve() against a vehicle): the
# one copy that both the plugin and the code generator (libs/codegen, nr_settings.cpp) run, so a
# config is resolved the same way wherever it is used.
add_library(nrtrack_nr_config STATIC nr_config.cpp)
target_include_directories(nrtrack_nr_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(nrtrack_nr_config PUBLIC nrtrack_sdk)
target_compile_features(nrtrack_nr_config PUBLIC cxx_std_20)

add_library(nrtrack_nr_core STATIC
  core/nr_core_double.c
  core_setup.cpp
  forward_sensitivity.cpp
  finite_difference_predictor.cpp
  jacobian_inverse.cpp
  integral_cbf.cpp
  newton_flow.cpp
  nr_controller.cpp
  nr_step.cpp)
target_include_directories(nrtrack_nr_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(nrtrack_nr_core PUBLIC nrtrack_nr_config nrtrack_sdk)
target_compile_features(nrtrack_nr_core PUBLIC cxx_std_20)
# GCC 12 reports false "may be used uninitialized" inside avx512fintrin.h for Eigen's AVX-512
# reductions under -march=native (the C++ faces and the finite-difference predictor use Eigen's
# fixed-capacity types); the code is Eigen's, not ours.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(nrtrack_nr_core PRIVATE -Wno-maybe-uninitialized)
  target_compile_options(nrtrack_nr_config PRIVATE -Wno-maybe-uninitialized)
endif()

# The plugin ships its C core (FILES): `nrtrack codegen` copies the very files this plugin was
# compiled from next to each generated controller.
nrtrack_add_plugin(nr SOURCES nr_plugin.cpp LIBRARIES nrtrack_nr_core
                   FILES core/nr_core.h core/nr_core.c)
