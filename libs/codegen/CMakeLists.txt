# C code generation on the host side: collects a vehicle plugin's model code (emit_c), generates
# the fixed-size NR controller in C from a controller config, and the example project around them.
add_library(nrtrack_codegen STATIC
  src/code_names.cpp
  src/model_code.cpp
  src/nr_settings.cpp
  src/parameter_lines.cpp
  src/nr_header.cpp
  src/nr_source.cpp
  src/example_main.cpp
  src/build_files.cpp
  src/text_template.cpp)
add_library(nrtrack::codegen ALIAS nrtrack_codegen)
target_include_directories(nrtrack_codegen PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(nrtrack_codegen PUBLIC nrtrack_sdk nrtrack_config)
target_compile_features(nrtrack_codegen PUBLIC cxx_std_20)
