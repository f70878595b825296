// SPDX-License-Identifier: BSD-3-Clause
// flight_log.cpp — FlightLog accessors.
#include <nrtrack/flightlog/flight_log.hpp>

namespace nrtrack::flightlog {

const ExtraColumn* FlightLog::find_extra(const std::string& name) const {
  for (const ExtraColumn& c : extra)
    if (c.name == name) return &c;
  return nullptr;
}

}  // namespace nrtrack::flightlog
