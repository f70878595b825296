# nrtrack_add_plugin(<name> SOURCES <files...> [LIBRARIES <targets...>])
# Builds lib<name>.so as a run-time plugin: a MODULE library that exports only
# nrtrack_plugin_entry. In the nrtrack tree it lands in build/lib/nrtrack/plugins and installs to
# <prefix>/lib/nrtrack/plugins; out of tree it lands in the caller's build folder.
function(nrtrack_add_plugin name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBRARIES" ${ARGN})
  add_library(${name} MODULE ${ARG_SOURCES})
  if(TARGET nrtrack_sdk)
    target_link_libraries(${name} PRIVATE nrtrack_sdk ${ARG_LIBRARIES})
  else()
    target_link_libraries(${name} PRIVATE nrtrack::sdk ${ARG_LIBRARIES})
  endif()
  set_target_properties(${name} PROPERTIES
    PREFIX "libnrtrack_"
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
  if(DEFINED NRTRACK_PLUGIN_OUTPUT_DIR)
    set_target_properties(${name} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${NRTRACK_PLUGIN_OUTPUT_DIR})
    install(TARGETS ${name} LIBRARY DESTINATION ${NRTRACK_PLUGIN_SUBDIR})
  endif()
endfunction()
