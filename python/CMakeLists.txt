# SPDX-License-Identifier: BSD-3-Clause
# The Python module `nrtrack` (docs/python.md): libs/run under pybind11, for the system python3.
# Built when pybind11 and the Python headers are found; otherwise left out with a message.
# From the build tree: PYTHONPATH=build/python python3 -c 'import nrtrack'.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)  # the system python3, whose Debian packages it is built with
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
find_package(pybind11 CONFIG QUIET)
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "nrtrack Python module: left out (needs pybind11-dev and python3-dev)")
  return()
endif()

pybind11_add_module(nrtrack_python MODULE module.cpp)
set_target_properties(nrtrack_python PROPERTIES OUTPUT_NAME _nrtrack
                      LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python/nrtrack)
target_link_libraries(nrtrack_python PRIVATE nrtrack_run)
file(RELATIVE_PATH _plugins ${PROJECT_BINARY_DIR}/python/nrtrack ${NRTRACK_PLUGIN_OUTPUT_DIR})
file(RELATIVE_PATH _configs ${PROJECT_BINARY_DIR}/python/nrtrack
     ${PROJECT_BINARY_DIR}/${NRTRACK_CONFIG_SUBDIR})
target_compile_definitions(nrtrack_python PRIVATE NRTRACK_PY_PLUGINS_FROM_MODULE="${_plugins}"
                                                  NRTRACK_PY_CONFIGS_FROM_MODULE="${_configs}")
# The package's Python half beside the extension, so build/python is importable as installed.
configure_file(nrtrack/__init__.py ${PROJECT_BINARY_DIR}/python/nrtrack/__init__.py COPYONLY)

# Installed where Debian's python3 looks below a prefix (/usr/local/lib/python3.11/dist-packages).
set(NRTRACK_PYTHON_INSTALL_DIR
    lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages CACHE STRING
    "Where `nrtrack` is installed, below the prefix")
set(_site ${NRTRACK_PYTHON_INSTALL_DIR})
install(TARGETS nrtrack_python LIBRARY DESTINATION ${_site}/nrtrack)
install(FILES nrtrack/__init__.py DESTINATION ${_site}/nrtrack)
# For tests/python: the module folder and the interpreter it is built for.
set(NRTRACK_PYTHON_MODULE_DIR ${PROJECT_BINARY_DIR}/python CACHE INTERNAL "")
set(NRTRACK_PYTHON_EXECUTABLE ${Python3_EXECUTABLE} CACHE INTERNAL "")
