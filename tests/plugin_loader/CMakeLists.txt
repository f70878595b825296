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

# Files a plugin ships: an older descriptor without the table, and a corrupt table.
set(_shipped_dir ${PROJECT_BINARY_DIR}/tests/shipped_plugins)
test_plugins(${_shipped_dir} shipped shipped old_descriptor bad_files)
nrtrack_add_test(shipped_files_test SOURCES shipped_files_test.cpp LIBRARIES nrtrack_plugin_loader)
target_compile_definitions(shipped_files_test PRIVATE NRTRACK_SHIPPED_PLUGIN_DIR="${_shipped_dir}")
add_dependencies(shipped_files_test shipped_old_descriptor shipped_bad_files blimp quadrotor)
