# SPDX-License-Identifier: BSD-3-Clause
# The SDK every plugin builds against: the C ABI, dual numbers and the C++ adapters.
add_library(nrtrack_sdk INTERFACE)
add_library(nrtrack::sdk ALIAS nrtrack_sdk)
target_include_directories(nrtrack_sdk INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/abi/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/autodiff/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/sdk/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/sdk_text/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(nrtrack_sdk INTERFACE Eigen3::Eigen)
target_compile_features(nrtrack_sdk INTERFACE cxx_std_17)
set_target_properties(nrtrack_sdk PROPERTIES EXPORT_NAME sdk)
install(TARGETS nrtrack_sdk EXPORT nrtrackTargets)
install(DIRECTORY abi/include/ autodiff/include/ sdk/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

# The text of nrtrack/sincos.h for the model code generator (codegen_c_model.hpp), which copies it
# next to generated models: written at configure time, only when it changes.
set(_sincos_header ${CMAKE_CURRENT_SOURCE_DIR}/autodiff/include/nrtrack/sincos.h)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_sincos_header})
file(READ ${_sincos_header} _sincos_text)
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/sdk_text/include/nrtrack/sdk/sincos_text.hpp CONTENT
"// Written by libs/CMakeLists.txt from nrtrack/sincos.h; do not edit.
#pragma once
namespace nrtrack::codegen {
inline constexpr const char kSincosHeaderText[] = R\"nrtrack_text(${_sincos_text})nrtrack_text\";
}  // namespace nrtrack::codegen
" @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/sdk_text/include/nrtrack/sdk/sincos_text.hpp
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/nrtrack/sdk)

# Host-side libraries, one job each (see each folder).
foreach(lib IN ITEMS plugin_loader config trajectory metrics runlog sim run flightlog ulog plot codegen dds)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${lib}/CMakeLists.txt AND NOT lib IN_LIST NRTRACK_SKIP_DIRS)
    add_subdirectory(${lib})
  endif()
endforeach()
