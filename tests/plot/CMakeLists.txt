# SPDX-License-Identifier: BSD-3-Clause
nrtrack_add_test(plot_test
  SOURCES run_plot_test.cpp suite_report_test.cpp
  LIBRARIES nrtrack::plot)

# The suite report in a real browser: report_sample writes a synthetic report, the script opens
# it in headless Chromium (DOM, console, screenshot). Skipped (exit 77) without Chromium.
add_executable(report_sample report_sample.cpp)
target_link_libraries(report_sample PRIVATE nrtrack::plot)
set_target_properties(report_sample PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
add_test(NAME SuiteReport.Browser
  COMMAND /bin/sh ${CMAKE_CURRENT_SOURCE_DIR}/report_browser_test.sh
          $<TARGET_FILE:report_sample> ${PROJECT_BINARY_DIR}/tests/report_browser)
set_tests_properties(SuiteReport.Browser PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
