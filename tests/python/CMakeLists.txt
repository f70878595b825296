# SPDX-License-Identifier: BSD-3-Clause
# The Python module against the CLI (docs/python.md), with pytest, on the module in build/python.
# Without the module (pybind11-dev, python3-dev), NumPy or pytest, the test skips naming the package.
if(NOT TARGET nrtrack_python)
  add_test(NAME python_module COMMAND ${CMAKE_COMMAND} -E echo
           "skipped: the Python module was not built (needs pybind11-dev and python3-dev)")
  set_tests_properties(python_module PROPERTIES SKIP_REGULAR_EXPRESSION "skipped:")
  return()
endif()
add_test(NAME python_module COMMAND ${NRTRACK_PYTHON_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_pytest.py
                                    ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(python_module PROPERTIES
  ENVIRONMENT "PYTHONPATH=${NRTRACK_PYTHON_MODULE_DIR};NRTRACK_BINARY=${PROJECT_BINARY_DIR}/bin/nrtrack"
  SKIP_RETURN_CODE 77 TIMEOUT 300)
