// SPDX-License-Identifier: BSD-3-Clause
// flight_checks.hpp — what every flight-log target checks on a log a reader accepted.
#pragma once

#include <nrtrack/flightlog/flight_log.hpp>

namespace nrtrack::fuzz {

// The reader's log must be consistent (every block sized for its rows: the analysis indexes by
// that), and analysing it, as `replay` does next, may refuse it only with a runlog::LogError.
void check_and_analyse(const flightlog::FlightLog& log);

}  // namespace nrtrack::fuzz
