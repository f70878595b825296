# SPDX-License-Identifier: BSD-3-Clause
# nrtrack::ulog — a reader for PX4 ULog files (docs/ulog.md), written from the public format
# specification. Standard library only: the replay command and the tests are its only users.
add_library(nrtrack_ulog STATIC
  src/error.cpp
  src/basic_type.cpp
  src/format.cpp
  src/value.cpp
  src/framing.cpp
  src/reader.cpp
  src/file_bytes.cpp
  src/topic.cpp
  src/container.cpp)
add_library(nrtrack::ulog ALIAS nrtrack_ulog)
target_include_directories(nrtrack_ulog
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_features(nrtrack_ulog PUBLIC cxx_std_20)
set_target_properties(nrtrack_ulog PROPERTIES EXPORT_NAME ulog)
