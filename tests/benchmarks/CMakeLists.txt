# SPDX-License-Identifier: BSD-3-Clause
# Google Benchmark micro-benchmarks. Run Release builds on a quiet machine, e.g.
#   build/bin/nr_bench --benchmark_repetitions=10 --benchmark_report_aggregates_only=true
if(NRTRACK_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)

  # The nr controller: model f and jvp through the vehicle vtable, the 4 x 4 inverse, and whole
  # NR steps on both vehicles (docs/nr.md, "Speed").
  add_executable(nr_bench nr_bench.cpp)
  target_include_directories(nr_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/nr)
  target_link_libraries(nr_bench PRIVATE nrtrack_nr_core nrtrack_blimp_model
                                         nrtrack_quadrotor_model benchmark::benchmark_main)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(nr_bench PRIVATE -Wno-maybe-uninitialized)
  endif()
endif()

# fbl: per-tick time of the FBL + HOCBF controller on a recorded flight, the QP solver against
# NLopt, and the FBL/NR ratio through the C ABI (docs/fbl.md).
if(NRTRACK_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(fbl_bench fbl_bench.cpp)
  target_link_libraries(fbl_bench PRIVATE benchmark::benchmark nrtrack_fbl_testbed NLopt::nlopt
                        yaml-cpp ${CMAKE_DL_LIBS})
  target_compile_definitions(fbl_bench PRIVATE
    NRTRACK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    NRTRACK_CONFIG_DIR="${PROJECT_BINARY_DIR}/${NRTRACK_CONFIG_SUBDIR}"
    NRTRACK_PLUGIN_DIR="${NRTRACK_PLUGIN_OUTPUT_DIR}")
  set_target_properties(fbl_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
  add_dependencies(fbl_bench fbl)
  if(TARGET nr)
    add_dependencies(fbl_bench nr)
  endif()
endif()

# nmpc: closed-loop solve times per NLopt algorithm on both paper configs (wall and thread CPU),
# and one objective+gradient evaluation (docs/nmpc.md, "Timings").
if(NRTRACK_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(nmpc_bench nmpc_bench.cpp)
  target_include_directories(nmpc_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/nmpc)
  target_link_libraries(nmpc_bench PRIVATE benchmark::benchmark nrtrack_nmpc_core
                        nrtrack_blimp_model nrtrack_quadrotor_model nrtrack_config nrtrack_sim
                        nrtrack_metrics nrtrack_trajectory nrtrack_plugin_loader)
  target_compile_definitions(nmpc_bench PRIVATE
    NRTRACK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    NRTRACK_CONFIG_DIR="${PROJECT_BINARY_DIR}/${NRTRACK_CONFIG_SUBDIR}"
    NRTRACK_PLUGIN_DIR="${NRTRACK_PLUGIN_OUTPUT_DIR}")
  set_target_properties(nmpc_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
  add_dependencies(nmpc_bench nmpc blimp quadrotor)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(nmpc_bench PRIVATE -Wno-maybe-uninitialized)
  endif()
endif()

# Every benchmark binary runs once, briefly, with the tests (label `benchmarks`): a benchmark that
# no longer builds or crashes fails CI instead of waiting for the next person who measures. The
# figures themselves are not checked (timing is never pass/fail); the closed-loop flights of
# nmpc_bench run once each (about 20 s in all).
if(NRTRACK_BUILD_BENCHMARKS AND NRTRACK_BUILD_TESTS)
  foreach(bench IN ITEMS nr_bench fbl_bench nmpc_bench)
    add_test(NAME benchmark_runs.${bench} COMMAND ${bench} --benchmark_min_time=0.01)
    set_tests_properties(benchmark_runs.${bench} PROPERTIES LABELS benchmarks TIMEOUT 300)
  endforeach()
endif()
