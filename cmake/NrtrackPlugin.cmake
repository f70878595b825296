# SPDX-License-Identifier: BSD-3-Clause
# nrtrack_add_plugin(<name> SOURCES <files...> [LIBRARIES <targets...>] [FILES <files...>])
# Builds lib<name>.so as a run-time plugin: a MODULE library that exports only
# nrtrack_plugin_entry. In the nrtrack tree it lands in build/lib/nrtrack/plugins and installs to
# <prefix>/lib/nrtrack/plugins; out of tree it lands in the caller's build folder.
# FILES (paths relative to the calling folder, e.g. controllers/nr.yaml trajectories/square.yaml)
# are compiled into the plugin, so that the .so alone carries them (nrtrack_shipped_file in
# nrtrack/abi.h; docs/plugins.md, "Files a plugin ships"). Editing one re-runs CMake.
#
# Instruction-set levels: for each level in NRTRACK_ISA_LEVELS (e.g. x86-64-v3;x86-64-v4, or
# cortex-a72; empty or unset: the baseline file alone) the plugin is built again for that level
# into <plugin folder>/<level>/ under the same file name, with the in-tree static libraries it
# links (LIBRARIES, and theirs) built once per level beside it. The loader runs the best level the
# CPU supports (libs/plugin_loader, isa.hpp; docs/plugins.md, "Instruction-set levels"). The level
# builds are made at the end of the calling folder, so they copy every property the folder set on
# the plugin and its libraries, also after this call. NRTRACK_NATIVE_ARCH=ON builds no levels.
function(nrtrack_add_plugin name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBRARIES;FILES" ${ARGN})
  set(sources ${ARG_SOURCES})
  if(ARG_FILES)
    set(embedded ${CMAKE_CURRENT_BINARY_DIR}/${name}_shipped_files.cpp)
    _nrtrack_embed_files(${embedded} ${ARG_FILES})
    list(APPEND sources ${embedded})
  endif()
  add_library(${name} MODULE ${sources})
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
    # In the nrtrack tree a vehicle's controllers/<c>.yaml is also an installed config named
    # <c>-<vehicle> (--config nr-blimp), next to the variants in configs/controllers/.
    foreach(rel IN LISTS ARG_FILES)
      if(rel MATCHES "^controllers/([a-z0-9_]+)\\.yaml$")
        set(config_name ${CMAKE_MATCH_1}-${name}.yaml)
        configure_file(${rel} ${CMAKE_BINARY_DIR}/${NRTRACK_CONFIG_SUBDIR}/controllers/${config_name} COPYONLY)
        install(FILES ${rel} DESTINATION ${NRTRACK_CONFIG_SUBDIR}/controllers RENAME ${config_name})
      endif()
    endforeach()
  endif()
  if(NRTRACK_ISA_LEVELS AND NOT NRTRACK_NATIVE_ARCH)
    # Deferred with the name as text: a deferred call's arguments are evaluated when it runs.
    cmake_language(EVAL CODE "cmake_language(DEFER CALL _nrtrack_add_plugin_levels [[${name}]])")
  endif()
endfunction()

# The compiler options that build for `level` (the architecture's baseline needs none).
function(_nrtrack_isa_flags level out)
  if(level MATCHES "^x86-64-v[234]$")
    set(${out} -march=${level} PARENT_SCOPE)
  elseif(level STREQUAL "cortex-a72")
    set(${out} -mcpu=${level} PARENT_SCOPE)
  else()
    # The loader knows these levels only (isa.cpp): a build for another would never be loaded.
    message(FATAL_ERROR "NRTRACK_ISA_LEVELS: '${level}' is not a level nrtrack loads "
                        "(x86-64-v2, x86-64-v3, x86-64-v4, cortex-a72)")
  endif()
endfunction()

function(_nrtrack_add_plugin_levels name)
  if(DEFINED NRTRACK_PLUGIN_OUTPUT_DIR)
    set(base_dir ${NRTRACK_PLUGIN_OUTPUT_DIR})
  else()
    set(base_dir ${CMAKE_CURRENT_BINARY_DIR})
  endif()
  foreach(level IN LISTS NRTRACK_ISA_LEVELS)
    _nrtrack_isa_copy(${name} ${level} copy)
    set_target_properties(${copy} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${base_dir}/${level})
    # Whatever needs the plugin needs all its levels: a stale level file would be the one loaded.
    add_dependencies(${name} ${copy})
    if(DEFINED NRTRACK_PLUGIN_OUTPUT_DIR)
      install(TARGETS ${copy} LIBRARY DESTINATION ${NRTRACK_PLUGIN_SUBDIR}/${level})
    endif()
  endforeach()
endfunction()

# Sets `out` to the build of `target` for `level`: <target>.<level>, made on first use with the
# target's sources and properties, its in-tree static and module libraries mapped the same way;
# any other target (interface, imported, shared) is itself.
function(_nrtrack_isa_copy target level out)
  get_target_property(aliased ${target} ALIASED_TARGET)
  if(aliased)
    set(target ${aliased})
  endif()
  get_target_property(type ${target} TYPE)
  get_target_property(imported ${target} IMPORTED)
  if(imported OR NOT type MATCHES "^(STATIC|MODULE)_LIBRARY$")
    set(${out} ${target} PARENT_SCOPE)
    return()
  endif()
  set(copy ${target}.${level})
  set(${out} ${copy} PARENT_SCOPE)
  if(TARGET ${copy})
    return()
  endif()
  get_target_property(source_dir ${target} SOURCE_DIR)
  get_target_property(binary_dir ${target} BINARY_DIR)
  get_target_property(sources ${target} SOURCES)
  set(absolute "")
  foreach(s IN LISTS sources)
    if(IS_ABSOLUTE ${s})
      list(APPEND absolute ${s})
    elseif(EXISTS ${source_dir}/${s})
      list(APPEND absolute ${source_dir}/${s})
    else()
      list(APPEND absolute ${binary_dir}/${s})
    endif()
  endforeach()
  string(REPLACE "_LIBRARY" "" kind ${type})
  add_library(${copy} ${kind} ${absolute})
  # Set, not appended: the copy's own directory defaults are replaced by the target's.
  foreach(prop IN ITEMS INCLUDE_DIRECTORIES COMPILE_DEFINITIONS COMPILE_OPTIONS COMPILE_FEATURES LINK_OPTIONS
                        INTERFACE_INCLUDE_DIRECTORIES INTERFACE_SYSTEM_INCLUDE_DIRECTORIES
                        INTERFACE_COMPILE_DEFINITIONS INTERFACE_COMPILE_OPTIONS INTERFACE_COMPILE_FEATURES
                        INTERFACE_LINK_OPTIONS PREFIX OUTPUT_NAME C_STANDARD CXX_STANDARD
                        C_VISIBILITY_PRESET CXX_VISIBILITY_PRESET VISIBILITY_INLINES_HIDDEN
                        POSITION_INDEPENDENT_CODE)
    get_target_property(value ${target} ${prop})
    if(NOT value STREQUAL "value-NOTFOUND")
      set_property(TARGET ${copy} PROPERTY ${prop} "${value}")
    endif()
  endforeach()
  # A plugin's level keeps its file name (in its own folder); a library's is <target>.<level>.
  get_target_property(output_name ${target} OUTPUT_NAME)
  if(kind STREQUAL "MODULE" AND NOT output_name)
    set_property(TARGET ${copy} PROPERTY OUTPUT_NAME ${target})
  endif()
  foreach(prop IN ITEMS LINK_LIBRARIES INTERFACE_LINK_LIBRARIES)
    get_target_property(libraries ${target} ${prop})
    if(libraries STREQUAL "libraries-NOTFOUND")
      continue()
    endif()
    set(mapped "")
    foreach(lib IN LISTS libraries)
      set(only "")
      if(lib MATCHES "^\\$<LINK_ONLY:(.+)>$")
        set(only ${CMAKE_MATCH_1})
      endif()
      if(only AND TARGET ${only})
        _nrtrack_isa_copy(${only} ${level} lib_copy)
        list(APPEND mapped "$<LINK_ONLY:${lib_copy}>")
      elseif(TARGET ${lib})
        _nrtrack_isa_copy(${lib} ${level} lib_copy)
        list(APPEND mapped ${lib_copy})
      else()
        list(APPEND mapped ${lib})
      endif()
    endforeach()
    set_property(TARGET ${copy} PROPERTY ${prop} "${mapped}")
  endforeach()
  _nrtrack_isa_flags(${level} flags)
  target_compile_options(${copy} PRIVATE ${flags})
endfunction()

# Writes a C++ file defining nrtrack_plugin_files / nrtrack_plugin_file_count (declared weak in
# nrtrack/sdk/shipped_files.hpp) with the bytes of each file; written only when it changes.
function(_nrtrack_embed_files out)
  set(arrays "")
  set(entries "")
  set(index 0)
  foreach(rel IN LISTS ARGN)
    set(path ${CMAKE_CURRENT_SOURCE_DIR}/${rel})
    if(NOT EXISTS ${path})
      message(FATAL_ERROR "nrtrack_add_plugin: FILES entry '${rel}' does not exist (${path})")
    endif()
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${path})
    file(READ ${path} hex HEX)
    string(LENGTH "${hex}" hex_length)
    math(EXPR length "${hex_length} / 2")
    string(REGEX REPLACE "([0-9a-f][0-9a-f])" "0x\\1," bytes "${hex}")
    string(APPEND arrays "const unsigned char kFile${index}[] = {${bytes}0};\n")
    string(APPEND entries "    {\"${rel}\", reinterpret_cast<const char*>(kFile${index}), ${length}u},\n")
    math(EXPR index "${index} + 1")
  endforeach()
  set(text "// Generated by nrtrack_add_plugin from the plugin's FILES; do not edit.\n")
  string(APPEND text "#include <nrtrack/abi.h>\n\nnamespace {\n${arrays}}  // namespace\n\n")
  string(APPEND text "extern \"C\" {\n__attribute__((visibility(\"hidden\"))) extern const nrtrack_shipped_file nrtrack_plugin_files[];\n")
  string(APPEND text "__attribute__((visibility(\"hidden\"))) extern const int nrtrack_plugin_file_count;\n")
  string(APPEND text "const nrtrack_shipped_file nrtrack_plugin_files[] = {\n${entries}};\n")
  string(APPEND text "const int nrtrack_plugin_file_count = ${index};\n}\n")
  file(CONFIGURE OUTPUT ${out} CONTENT "${text}" @ONLY)
endfunction()
