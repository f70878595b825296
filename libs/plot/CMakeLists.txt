# SPDX-License-Identifier: BSD-3-Clause
# Run figures (SVG, or HTML with inline SVG) for simulate --plot and replay --plot, and the suite
# report page (simulate --suite --report) and the tune figures (tune --plot).
add_library(nrtrack_plot STATIC
  src/svg_writer.cpp
  src/axis_ticks.cpp
  src/panel.cpp
  src/figure_data.cpp
  src/run_figure.cpp
  src/run_plot.cpp
  src/document_file.cpp
  src/suite_report.cpp
  src/tune_plot.cpp)
add_library(nrtrack::plot ALIAS nrtrack_plot)
target_include_directories(nrtrack_plot PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(nrtrack_plot PUBLIC nrtrack::runlog PRIVATE nrtrack::metrics)
target_compile_features(nrtrack_plot PUBLIC cxx_std_20)
