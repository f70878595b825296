# SPDX-License-Identifier: BSD-3-Clause
# The generated plugin adapter is written against nrtrack/abi.h; its text is compiled in here
# (rewritten only when the header changes) and copied into every generated folder.
set(_abi_header ${PROJECT_SOURCE_DIR}/libs/abi/include/nrtrack/abi.h)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_abi_header})
file(READ ${_abi_header} _abi_text)
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/abi_header_text.cpp CONTENT
"// Written by libs/codegen/CMakeLists.txt from nrtrack/abi.h; do not edit.
#include \"abi_header_text.hpp\"
const char* nrtrack::codegen::abi_header_text() {
  return R\"nrtrack_abi(${_abi_text})nrtrack_abi\";
}
" @ONLY)

# C code generation on the host side: collects a vehicle plugin's model code (emit_c), generates
# the fixed-size NR controller in C from a controller config, and the example project around them.
add_library(nrtrack_codegen STATIC
  src/code_names.cpp
  src/generated_file.cpp
  src/model_code.cpp
  src/nr_settings.cpp
  src/parameter_lines.cpp
  src/nr_header.cpp
  src/nr_source.cpp
  src/example_main.cpp
  src/build_files.cpp
  src/text_template.cpp
  src/target.cpp
  src/target_files.cpp
  src/plugin_adapter.cpp
  src/pil_main.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/abi_header_text.cpp)
add_library(nrtrack::codegen ALIAS nrtrack_codegen)
target_include_directories(nrtrack_codegen PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_include_directories(nrtrack_codegen PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# nrtrack_nr_config (plugins/nr): the nr plugin's own config reader and resolve(), so the generated
# controller is configured by the code the plugin runs, not by a second copy here.
target_link_libraries(nrtrack_codegen PUBLIC nrtrack_sdk nrtrack_config PRIVATE nrtrack_nr_config)
target_compile_features(nrtrack_codegen PUBLIC cxx_std_20)
