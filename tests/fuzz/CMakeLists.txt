# SPDX-License-Identifier: BSD-3-Clause
# Fuzzing (docs/fuzzing.md). One input function per target (inputs.hpp), shared by
#  - the libFuzzer executables fuzz_<name> (NRTRACK_FUZZ=ON with clang; scripts/fuzz.sh runs them)
#  - fuzz_regression_test, which replays the seeds and every past crash in the ordinary test
#    builds (GCC, and under ASan/UBSan in CI's sanitizer stage), so no fix can quietly regress.
# A target is <name>_input.cpp plus its line in targets.cpp.
file(GLOB _fuzz_inputs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_input.cpp)
list(SORT _fuzz_inputs)

add_library(nrtrack_fuzz_inputs STATIC
  ${_fuzz_inputs}
  targets.cpp
  flight_checks.cpp
  schemas.cpp
  # The blimp's real schema, through its own plugin entry point (nothing is loaded at run time).
  ${PROJECT_SOURCE_DIR}/plugins/blimp/blimp_plugin.cpp
  # The merge commands' shard reader and what prints a merge (suite tables, tune summary).
  ${PROJECT_SOURCE_DIR}/apps/nrtrack/cli_shard_file.cpp
  ${PROJECT_SOURCE_DIR}/apps/nrtrack/cli_json_fields.cpp
  ${PROJECT_SOURCE_DIR}/apps/nrtrack/cli_suite_output.cpp
  ${PROJECT_SOURCE_DIR}/apps/nrtrack/cli_tune_summary.cpp)
target_include_directories(nrtrack_fuzz_inputs
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/apps/nrtrack
  PRIVATE ${PROJECT_SOURCE_DIR}/plugins/nr)  # nr_schema.hpp, header-only (schemas.cpp)
target_compile_definitions(nrtrack_fuzz_inputs PRIVATE NRTRACK_VERSION="${PROJECT_VERSION}")
target_link_libraries(nrtrack_fuzz_inputs PUBLIC
  nrtrack::run nrtrack::flightlog nrtrack::ulog nrtrack::config nrtrack::trajectory nrtrack::plot nrtrack_sdk
  CLI11::CLI11 nlohmann_json::nlohmann_json Threads::Threads)

if(NRTRACK_FUZZ_ENABLED)
  add_custom_target(nrtrack_fuzzers)
  foreach(input IN LISTS _fuzz_inputs)
    string(REGEX REPLACE ".*/(.+)_input\\.cpp$" "\\1" name ${input})
    add_executable(fuzz_${name} fuzzer_main.cpp)
    target_compile_definitions(fuzz_${name} PRIVATE NRTRACK_FUZZ_TARGET="${name}")
    target_link_libraries(fuzz_${name} PRIVATE nrtrack_fuzz_inputs)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    set_target_properties(fuzz_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
    add_dependencies(nrtrack_fuzzers fuzz_${name})
  endforeach()
endif()

if(COMMAND nrtrack_add_test)
  nrtrack_add_test(fuzz_regression_test
    SOURCES regression_test.cpp fixes_test.cpp seeds_test.cpp
    LIBRARIES nrtrack_fuzz_inputs)
  target_compile_definitions(fuzz_regression_test PRIVATE NRTRACK_FUZZ_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
endif()
