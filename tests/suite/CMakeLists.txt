# SPDX-License-Identifier: BSD-3-Clause
nrtrack_add_test(suite_test SOURCES suite_test.cpp LIBRARIES nlohmann_json::nlohmann_json)
target_include_directories(suite_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/cli)
add_dependencies(suite_test nrtrack blimp quadrotor nr nmpc fbl)

# The paper's claims on the shipped suites: a minute of closed-loop flying in Release. Labelled
# `paper_claims` so the sanitizer stage of .ci/run can leave them to the Release stage.
add_executable(suite_claims_test suite_claims_test.cpp)
target_link_libraries(suite_claims_test PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json)
target_include_directories(suite_claims_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/cli)
target_compile_definitions(suite_claims_test PRIVATE NRTRACK_BINARY_DIR="${PROJECT_BINARY_DIR}"
                           NRTRACK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(suite_claims_test PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
add_dependencies(suite_claims_test nrtrack blimp quadrotor nr nmpc fbl)
gtest_discover_tests(suite_claims_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 LABELS paper_claims)

add_test(NAME suite_gnu_parallel_shards
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/parallel_shards_test.sh $<TARGET_FILE:nrtrack>
                 ${CMAKE_CURRENT_SOURCE_DIR}/small-blimp.yaml ${PROJECT_BINARY_DIR}/tests/suite_parallel)
set_tests_properties(suite_gnu_parallel_shards PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
