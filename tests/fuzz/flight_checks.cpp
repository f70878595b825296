// SPDX-License-Identifier: BSD-3-Clause
// flight_checks.cpp — the shape check and the analysis every accepted flight log gets.
#include "flight_checks.hpp"

#include "inputs.hpp"

#include <nrtrack/flightlog/analysis.hpp>

namespace nrtrack::fuzz {

void check_and_analyse(const flightlog::FlightLog& log) {
  try {
    runlog::check_shape(log.log);
  } catch (const runlog::LogError& e) {
    throw InvariantBroken(log.format + " reader returned an inconsistent log: " + e.what());
  }
  try {
    flightlog::analyse(log);
  } catch (const runlog::LogError&) {
  }
}

}  // namespace nrtrack::fuzz
