# SPDX-License-Identifier: BSD-3-Clause
add_library(nrtrack_config STATIC src/config_file.cpp src/param_set.cpp src/config_search.cpp)
add_library(nrtrack::config ALIAS nrtrack_config)
target_include_directories(nrtrack_config PUBLIC include)
target_link_libraries(nrtrack_config PUBLIC nrtrack_sdk PRIVATE yaml-cpp nrtrack_runlog)
target_compile_definitions(nrtrack_config PRIVATE
  NRTRACK_INSTALL_CONFIG_DIR="${CMAKE_INSTALL_PREFIX}/${NRTRACK_CONFIG_SUBDIR}")
