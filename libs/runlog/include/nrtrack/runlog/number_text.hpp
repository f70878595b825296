// SPDX-License-Identifier: BSD-3-Clause
// nrtrack/runlog/number_text.hpp — numbers to and from text, exactly and without allocation.
//
// Doubles are printed in the shortest form that reads back to the same bits (std::to_chars), so
// a log round trip is exact; parsing uses std::from_chars (locale-independent, no allocation).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace nrtrack::runlog {

// Appends the shortest round-trip text of v ("inf", "-inf", "nan" for non-finite values).
void append_number(std::string& out, double v);
void append_number(std::string& out, int64_t v);
void append_number(std::string& out, uint32_t v);

// Whole-cell parsers: true only when all of `text` is one number (no spaces, no trailing junk).
// parse_double accepts what append_number writes plus a leading '+', and "inf"/"nan" spellings.
bool parse_double(std::string_view text, double& v);
bool parse_int64(std::string_view text, int64_t& v);
bool parse_uint32(std::string_view text, uint32_t& v);

}  // namespace nrtrack::runlog
