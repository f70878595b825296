nrtrack_add_plugin(blimp SOURCES blimp_plugin.cpp)
# Tests and code generation include the model template directly.
add_library(nrtrack_blimp_model INTERFACE)
target_include_directories(nrtrack_blimp_model INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(nrtrack_blimp_model INTERFACE nrtrack_sdk)
