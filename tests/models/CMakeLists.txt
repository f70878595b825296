# SPDX-License-Identifier: BSD-3-Clause
nrtrack_add_test(models_test
  SOURCES blimp_model_test.cpp quadrotor_model_test.cpp jacobian_test.cpp wind_force_test.cpp
  LIBRARIES nrtrack_blimp_model nrtrack_quadrotor_model Eigen3::Eigen)
# GCC 12 reports false (maybe-)uninitialized values inside Eigen's AVX-512 reductions
# (EigenSolver with -march=native: _mm512_undefined_pd); the code is Eigen's, the warning noise.
set_source_files_properties(blimp_model_test.cpp PROPERTIES
  COMPILE_OPTIONS "-Wno-maybe-uninitialized;-Wno-uninitialized")
