# SPDX-License-Identifier: BSD-3-Clause
# nrtrack's own run log: the in-memory RunLog and its CSV format (docs/log-format.md).
add_library(nrtrack_runlog STATIC
  src/run_log.cpp
  src/number_text.cpp
  src/metadata_text.cpp
  src/file_text.cpp
  src/csv_lines.cpp
  src/csv_writer.cpp
  src/csv_reader.cpp
  src/atomic_file.cpp)
add_library(nrtrack::runlog ALIAS nrtrack_runlog)
target_include_directories(nrtrack_runlog PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(nrtrack_runlog PUBLIC nrtrack_sdk)  # nrtrack/error.hpp
target_compile_features(nrtrack_runlog PUBLIC cxx_std_20)
