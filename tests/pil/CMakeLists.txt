# Processor in the loop: `nrtrack simulate --pil COMMAND` against the generated pil program on the
# host and under QEMU, and against small fake PIL programs for the compute model and the errors
# (docs/simulate.md, docs/codegen.md).
nrtrack_add_test(pil_test
  SOURCES pil_test.cpp ${PROJECT_SOURCE_DIR}/tests/codegen/c_toolchain.cpp
  LIBRARIES nlohmann_json::nlohmann_json)
target_include_directories(pil_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/codegen)
target_compile_definitions(pil_test PRIVATE NRTRACK_C_COMPILER="${CMAKE_C_COMPILER}")
add_dependencies(pil_test nrtrack quadrotor nr)
