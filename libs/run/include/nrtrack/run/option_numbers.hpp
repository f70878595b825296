// SPDX-License-Identifier: BSD-3-Clause
// option_numbers.hpp — numbers as a user writes them, checked in one place. Times: "5ms",
// "5 ms", "0.005s", "500us", or a bare number in the option's documented unit (so every existing
// command line and file keeps its meaning); one parser for every time the CLI reads (options,
// suite files, platform files). Counts: whole numbers in a documented range.
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <string_view>

namespace nrtrack::cli {

// The units a time may carry, as written after the number.
enum class TimeUnit { kSeconds, kMilliseconds, kMicroseconds };
const char* unit_name(TimeUnit unit);  // "s", "ms", "us"

// `text` as a time in `default_unit`: a finite number, optionally followed (with or without
// spaces) by s, ms, us or µs. Throws Failure "<what>: ..." naming the text and the units.
double parse_quantity(std::string_view text, TimeUnit default_unit, const std::string& what);

// The shortest text that reads back to `v` exactly (what a converted option is rewritten to).
std::string exact_number(double v);

// `help` with the sentence every time option carries: its bare-number unit and the suffixes.
std::string time_help(const std::string& help, TimeUnit default_unit);

// Makes `option` a TIME option: a unit suffix is converted to `default_unit` before CLI11
// stores the number, and --help says so.
CLI::Option* as_time_option(CLI::Option* option, TimeUnit default_unit);

// Makes `option` a count from `lo` to `hi`: anything else ("-1", "1.5", "1e9", beyond `hi`)
// throws Failure "<option> must be a whole number from lo to hi (got '<text>')".
CLI::Option* as_count_option(CLI::Option* option, unsigned long long lo, unsigned long long hi);

}  // namespace nrtrack::cli
