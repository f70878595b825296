// SPDX-License-Identifier: BSD-3-Clause
// option_numbers.cpp — times with or without a unit, counts in range (see option_numbers.hpp).
#include "option_numbers.hpp"

#include "failure.hpp"

#include <charconv>
#include <climits>
#include <cmath>

namespace nrtrack::cli {
namespace {

struct UnitSpelling {
  std::string_view text;
  TimeUnit unit;
};
constexpr UnitSpelling kSpellings[] = {{"s", TimeUnit::kSeconds},
                                       {"ms", TimeUnit::kMilliseconds},
                                       {"us", TimeUnit::kMicroseconds},
                                       {"\xC2\xB5s", TimeUnit::kMicroseconds}};  // µs

// Powers of ten, so a conversion multiplies or divides by an exact integer: 0.005 s is 5 ms
// exactly, where multiplying by 1e-3 (not a binary fraction) could be off in the last bit.
int exponent(TimeUnit u) {
  switch (u) {
    case TimeUnit::kSeconds: return 0;
    case TimeUnit::kMilliseconds: return -3;
    case TimeUnit::kMicroseconds: return -6;
  }
  return 0;
}

std::string_view trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string_view::npos) return {};
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

std::string units_sentence(TimeUnit default_unit) {
  return std::string("give a number (in ") + unit_name(default_unit) + ") or a number with us, ms or s";
}

}  // namespace

const char* unit_name(TimeUnit unit) {
  switch (unit) {
    case TimeUnit::kSeconds: return "s";
    case TimeUnit::kMilliseconds: return "ms";
    case TimeUnit::kMicroseconds: return "us";
  }
  return "?";
}

double parse_quantity(std::string_view text, TimeUnit default_unit, const std::string& what) {
  const std::string_view t = trim(text);
  double v = 0;
  const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (t.empty() || ec != std::errc())
    throw Failure(what + ": '" + std::string(text) + "' is not a time: " + units_sentence(default_unit));
  if (!std::isfinite(v))
    throw Failure(what + ": '" + std::string(text) + "' is not a finite time");
  const std::string_view suffix = trim(t.substr(static_cast<size_t>(end - t.data())));
  TimeUnit unit = default_unit;
  if (!suffix.empty()) {
    bool known = false;
    for (const auto& s : kSpellings)
      if (suffix == s.text) {
        unit = s.unit;
        known = true;
      }
    if (!known)
      throw Failure(what + ": unknown unit '" + std::string(suffix) + "' in '" + std::string(text) +
                    "': " + units_sentence(default_unit));
  }
  const int shift = exponent(unit) - exponent(default_unit);
  const double factor = std::pow(10.0, std::abs(shift));  // 1, 1e3 or 1e6: exact
  const double converted = shift >= 0 ? v * factor : v / factor;
  if (!std::isfinite(converted)) throw Failure(what + ": '" + std::string(text) + "' is not a finite time");
  return converted;
}

std::string exact_number(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string time_help(const std::string& help, TimeUnit default_unit) {
  const char* u = unit_name(default_unit);
  return help + " [TIME: a bare number is " + u + "; a unit may follow: 250us, 5ms, 0.005s, '5 ms']";
}

CLI::Option* as_time_option(CLI::Option* option, TimeUnit default_unit) {
  const std::string name = option->get_name();
  option->description(time_help(option->get_description(), default_unit));
  option->type_name("TIME");
  // Rewrites the text to a bare number in the default unit before CLI11 converts it; a bad
  // time throws Failure, so the error line is this parser's, naming the option.
  option->transform(CLI::Validator(
      [default_unit, name](std::string& text) {
        text = exact_number(parse_quantity(text, default_unit, name));
        return std::string();
      },
      ""));
  return option;
}

CLI::Option* as_count_option(CLI::Option* option, unsigned long long lo, unsigned long long hi) {
  const std::string name = option->get_name();
  option->check(CLI::Validator(
      [name, lo, hi](const std::string& text) {
        unsigned long long v = 0;
        const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
        if (text.empty() || ec != std::errc() || end != text.data() + text.size() || v < lo || v > hi)
          throw Failure(name + " must be a whole number " +
                        (hi == ULLONG_MAX ? ">= " + std::to_string(lo)
                                          : "from " + std::to_string(lo) + " to " + std::to_string(hi)) +
                        " (got '" + text + "')");
        return std::string();
      },
      ""));
  return option;
}

}  // namespace nrtrack::cli
