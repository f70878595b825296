# SPDX-License-Identifier: BSD-3-Clause
add_library(nrtrack_plugin_loader STATIC src/registry.cpp src/instances.cpp src/isa.cpp)
add_library(nrtrack::plugin_loader ALIAS nrtrack_plugin_loader)
target_include_directories(nrtrack_plugin_loader PUBLIC include)
target_link_libraries(nrtrack_plugin_loader PUBLIC nrtrack_sdk PRIVATE spdlog::spdlog ${CMAKE_DL_LIBS})
# Where `cmake --install` puts plugins: the last entry of the search path.
target_compile_definitions(nrtrack_plugin_loader PRIVATE
  NRTRACK_INSTALL_PLUGIN_DIR="${CMAKE_INSTALL_PREFIX}/${NRTRACK_PLUGIN_SUBDIR}")
