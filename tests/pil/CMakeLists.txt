# SPDX-License-Identifier: BSD-3-Clause
# Processor in the loop: `nrtrack simulate --pil COMMAND` against the generated pil program on the
# host and under QEMU, and against small fake PIL programs for the compute model and the errors
# (docs/simulate.md, docs/codegen.md); the PIL controller's step compiled in, for allocations.
nrtrack_add_test(pil_test
  SOURCES pil_test.cpp pil_step_test.cpp ${PROJECT_SOURCE_DIR}/tests/codegen/c_toolchain.cpp
  LIBRARIES nrtrack_allocation_counter nrtrack_run)
target_include_directories(pil_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/codegen)
target_compile_definitions(pil_test PRIVATE NRTRACK_C_COMPILER="${CMAKE_C_COMPILER}")
add_dependencies(pil_test nrtrack quadrotor nr)
