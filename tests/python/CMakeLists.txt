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
set(_python_env "PYTHONPATH=${NRTRACK_PYTHON_MODULE_DIR};NRTRACK_BINARY=${PROJECT_BINARY_DIR}/bin/nrtrack")
# A sanitized module in the system's (unsanitized) python3: the sanitizers' runtimes must load
# first, and CPython's own allocations alive at exit are not the module's leaks.
if(NRTRACK_SANITIZE)
  set(_preload "")
  foreach(runtime asan ubsan)
    if(NRTRACK_SANITIZE MATCHES "address" AND runtime STREQUAL "asan" OR
       NRTRACK_SANITIZE MATCHES "undefined" AND runtime STREQUAL "ubsan")
      execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=lib${runtime}.so
                      OUTPUT_VARIABLE _lib OUTPUT_STRIP_TRAILING_WHITESPACE)
      list(APPEND _preload ${_lib})
    endif()
  endforeach()
  list(JOIN _preload ":" _preload)
  list(APPEND _python_env "LD_PRELOAD=${_preload}" "ASAN_OPTIONS=detect_leaks=0")
endif()
set_tests_properties(python_module PROPERTIES ENVIRONMENT "${_python_env}" SKIP_RETURN_CODE 77 TIMEOUT 300)
