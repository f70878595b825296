// SPDX-License-Identifier: BSD-3-Clause
// report_sample.cpp — writes the synthetic suite report (sample_suite.hpp) to the path given, for
// the browser test (report_browser_test.sh).
#include "sample_suite.hpp"

#include <cstdio>
#include <exception>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s OUT.html\n", argv[0]);
    return 2;
  }
  try {
    const nrtrack::plot::testing::SampleSuite sample;
    nrtrack::plot::write_suite_report(sample.report, argv[1]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 3;
  }
  return 0;
}
