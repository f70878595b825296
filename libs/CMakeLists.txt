# The SDK every plugin builds against: the C ABI, dual numbers and the C++ adapters.
add_library(nrtrack_sdk INTERFACE)
add_library(nrtrack::sdk ALIAS nrtrack_sdk)
target_include_directories(nrtrack_sdk INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/abi/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/autodiff/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/sdk/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(nrtrack_sdk INTERFACE Eigen3::Eigen)
target_compile_features(nrtrack_sdk INTERFACE cxx_std_17)
set_target_properties(nrtrack_sdk PROPERTIES EXPORT_NAME sdk)
install(TARGETS nrtrack_sdk EXPORT nrtrackTargets)
install(DIRECTORY abi/include/ autodiff/include/ sdk/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

# Host-side libraries, one job each (see each folder).
foreach(lib IN ITEMS plugin_loader config trajectory metrics runlog sim flightlog ulog plot codegen)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${lib}/CMakeLists.txt AND NOT lib IN_LIST NRTRACK_SKIP_DIRS)
    add_subdirectory(${lib})
  endif()
endforeach()
