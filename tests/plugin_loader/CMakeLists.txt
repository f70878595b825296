# Deliberately broken plugins the loader must refuse, built into their own folder.
set(_broken_dir ${PROJECT_BINARY_DIR}/tests/broken_plugins)
foreach(case IN ITEMS wrong_abi no_entry incomplete_vehicle short_vtable)
  add_library(broken_${case} MODULE broken/${case}.cpp)
  target_link_libraries(broken_${case} PRIVATE nrtrack_sdk)
  set_target_properties(broken_${case} PROPERTIES PREFIX "lib" LIBRARY_OUTPUT_DIRECTORY ${_broken_dir})
endforeach()
nrtrack_add_test(plugin_loader_test SOURCES registry_test.cpp
  LIBRARIES nrtrack_plugin_loader)
target_compile_definitions(plugin_loader_test PRIVATE NRTRACK_BROKEN_PLUGIN_DIR="${_broken_dir}")
add_dependencies(plugin_loader_test broken_wrong_abi broken_no_entry broken_incomplete_vehicle broken_short_vtable blimp quadrotor)

nrtrack_add_test(config_test SOURCES config_test.cpp LIBRARIES nrtrack_config nrtrack_plugin_loader)
add_dependencies(config_test blimp)
