# SPDX-License-Identifier: BSD-3-Clause
cmake_minimum_required(VERSION 3.22)
project(nrtrack VERSION 0.1.0 DESCRIPTION "Newton-Raphson flow trajectory tracking for aerial vehicles"
        LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_CXX_VISIBILITY_PRESET hidden)
set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(NRTRACK_BUILD_TESTS "Build the GoogleTest suite" ON)
option(NRTRACK_BUILD_BENCHMARKS "Build the Google Benchmark micro-benchmarks" ON)
# Off by default, so an installed binary or plugin runs on any CPU of its architecture;
# scripts/setup.sh turns it on for a build that stays on the machine it was built on.
option(NRTRACK_NATIVE_ARCH "Optimise for this machine's CPU (-march=native); the binaries may not run on another CPU" OFF)
# The plugins' builds beside the portable baseline, the loader running the best the CPU supports
# (cmake/NrtrackPlugin.cmake; docs/plugins.md, "Instruction-set levels"). x86-64: v3 (AVX2, FMA)
# and v4 (AVX-512); aarch64: the Raspberry Pi 4's Cortex-A72. Ignored with NRTRACK_NATIVE_ARCH.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  set(_isa_levels "x86-64-v3;x86-64-v4")
elseif(CMAKE_SYSTEM_PROCESSOR MATCHES "^(aarch64|arm64|ARM64)$")
  set(_isa_levels "cortex-a72")
else()
  set(_isa_levels "")
endif()
set(NRTRACK_ISA_LEVELS "${_isa_levels}" CACHE STRING
    "Instruction-set levels the plugins are also built for, beside the baseline (e.g. x86-64-v3;x86-64-v4; empty: none)")
option(NRTRACK_FUZZ "Build the libFuzzer targets of tests/fuzz, everything instrumented with ASan and UBSan (clang only; docs/fuzzing.md)" OFF)
set(NRTRACK_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. address,undefined")
set(NRTRACK_SKIP_DIRS "" CACHE STRING "Folder names under libs/, plugins/ and tests/ to leave out of the build (development aid)")

include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)

# The build tree mirrors the install tree so `build/bin/nrtrack` finds its plugins and configs
# without installing: bin/, lib/nrtrack/plugins/, share/nrtrack/configs/.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(NRTRACK_PLUGIN_SUBDIR ${CMAKE_INSTALL_LIBDIR}/nrtrack/plugins)
set(NRTRACK_PLUGIN_OUTPUT_DIR ${CMAKE_BINARY_DIR}/lib/nrtrack/plugins)
set(NRTRACK_CONFIG_SUBDIR ${CMAKE_INSTALL_DATADIR}/nrtrack/configs)

add_compile_options(-Wall -Wextra -Wno-unused-parameter)
if(NRTRACK_NATIVE_ARCH)
  add_compile_options(-march=native)
  install(CODE "message(STATUS \"nrtrack was built with -march=native: this install runs only on CPUs like the build machine's (configure with -DNRTRACK_NATIVE_ARCH=OFF for a portable one)\")")
endif()
if(NRTRACK_SANITIZE)
  add_compile_options(-fsanitize=${NRTRACK_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  # A sanitizer report needs file:line, not variables, and the sanitizers' own docs recommend -O1:
  # line tables alone (-g1) and -O1, after the config's -O2 -g, compile the Eigen-heavy files
  # 2.7 - 2.8x faster (NMPC's gradient test 144 -> 51 s CPU, the blimp plugin 121 -> 45 s;
  # docs/ci.md). Release builds keep their -O3; only the sanitizer tree runs at -O1.
  add_compile_options($<$<CONFIG:RelWithDebInfo>:-O1> $<$<CONFIG:RelWithDebInfo>:-g1>)
  add_link_options(-fsanitize=${NRTRACK_SANITIZE})
endif()

include(NrtrackFuzz)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(NLopt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(spdlog REQUIRED)
find_package(Threads REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

include(NrtrackPlugin)

add_subdirectory(libs)
# Every folder under plugins/ with a CMakeLists.txt is a plugin: adding a vehicle or a controller
# is copying a folder, with no edit here.
file(GLOB _plugin_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/plugins/*)
list(SORT _plugin_dirs)
foreach(dir IN LISTS _plugin_dirs)
  get_filename_component(_name ${dir} NAME)
  if(EXISTS ${dir}/CMakeLists.txt AND NOT _name IN_LIST NRTRACK_SKIP_DIRS)
    add_subdirectory(${dir})
  endif()
endforeach()
add_subdirectory(apps/nrtrack)
# `import nrtrack` (docs/python.md), when pybind11 and the Python headers are found.
option(NRTRACK_BUILD_PYTHON "Build the Python module nrtrack (needs pybind11-dev, python3-dev)" ON)
if(NRTRACK_BUILD_PYTHON)
  add_subdirectory(python)
endif()

# Configs are copied into the build tree's share/ so the binary finds them as it would installed.
file(COPY configs/ DESTINATION ${CMAKE_BINARY_DIR}/${NRTRACK_CONFIG_SUBDIR})
install(DIRECTORY configs/ DESTINATION ${NRTRACK_CONFIG_SUBDIR})
# The paper's flight logs, which the shipped suites name (configs/suites/*.yaml: ../../data/...).
file(COPY data/blimp data/quad DESTINATION ${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_DATADIR}/nrtrack/data)
install(DIRECTORY data/blimp data/quad DESTINATION ${CMAKE_INSTALL_DATADIR}/nrtrack/data)

if(NRTRACK_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)  # tests/fuzz among them
elseif(NRTRACK_FUZZ_ENABLED AND NOT "fuzz" IN_LIST NRTRACK_SKIP_DIRS)
  add_subdirectory(tests/fuzz)  # the fuzz targets alone
endif()

# CMake package so plugins can be built out of tree: find_package(nrtrack) + nrtrack_add_plugin().
include(CMakePackageConfigHelpers)
install(EXPORT nrtrackTargets NAMESPACE nrtrack:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/nrtrack)
configure_package_config_file(cmake/nrtrackConfig.cmake.in
  ${CMAKE_BINARY_DIR}/nrtrackConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/nrtrack)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/nrtrackConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_BINARY_DIR}/nrtrackConfig.cmake ${CMAKE_BINARY_DIR}/nrtrackConfigVersion.cmake
  cmake/NrtrackPlugin.cmake DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/nrtrack)
