// SPDX-License-Identifier: BSD-3-Clause
// flightlog_input.cpp — what `nrtrack replay LOG` does with a file: detect its format from its
// bytes (blimp CSV, quadrotor NR / NMPC CSV, nrtrack's own log, ULog), read it, analyse it.
#include "flight_checks.hpp"
#include "inputs.hpp"

#include <nrtrack/flightlog/readers.hpp>

namespace nrtrack::fuzz {

void flightlog_input(Bytes input) {
  flightlog::FlightLog log;
  try {
    log = flightlog::parse_flight_log("fuzz.log", as_text(input));
  } catch (const runlog::LogError&) {
    return;  // refused with a message: the reader's job done
  }
  check_and_analyse(log);
}

}  // namespace nrtrack::fuzz
