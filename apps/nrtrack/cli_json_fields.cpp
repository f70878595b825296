// SPDX-License-Identifier: BSD-3-Clause
// cli_json_fields.cpp — see json_fields.hpp.
#include "json_fields.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>
#include <vector>

namespace nrtrack::cli {

namespace {

std::string number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

// What a value was, short: a number or text as written (cut), or its kind.
std::string shown(const Json& v) {
  if (v.is_object()) return "an object";
  if (v.is_array()) return "a list of " + std::to_string(v.size());
  std::string s = v.dump(-1, ' ', false, Json::error_handler_t::replace);
  if (s.size() > 60) s = s.substr(0, 57) + "...";
  return s;
}

}  // namespace

std::string Range::text() const {
  const bool low = std::isfinite(lo), high = std::isfinite(hi);
  if (low && high) return "a number from " + number_text(lo) + " to " + number_text(hi);
  if (low) return std::string("a number ") + (lo_open ? "> " : ">= ") + number_text(lo);
  if (high) return "a number <= " + number_text(hi);
  return "a number";
}

void JsonField::fail(const std::string& what) const {
  throw Failure(*file_ + ": " + (path_.empty() ? "" : path_ + ": ") + what);
}

void JsonField::expected(const std::string& expected) const {
  fail("expected " + expected + " (got " + shown(*value_) + ")");
}

void JsonField::object() const {
  if (!value_->is_object()) expected("an object");
}

bool JsonField::has(const char* key) const {
  object();
  return value_->contains(key);
}

JsonField JsonField::at(const char* key) const {
  if (!has(key)) fail("missing '" + std::string(key) + "'");
  return JsonField(*file_, (*value_)[key], child(key));
}

void JsonField::only_keys(std::initializer_list<const char*> keys) const {
  object();
  for (const auto& member : value_->items()) {
    const std::string& k = member.key();
    if (std::none_of(keys.begin(), keys.end(), [&](const char* known) { return k == known; }))
      JsonField(*file_, member.value(), child(k)).fail("not a field nrtrack " NRTRACK_VERSION " writes here");
  }
}

size_t JsonField::list(size_t max) const {
  if (!value_->is_array()) expected("a list");
  if (value_->size() > max) expected("a list of at most " + std::to_string(max));
  return value_->size();
}

std::string JsonField::text() const {
  if (!value_->is_string()) expected("text");
  return value_->get<std::string>();
}

void JsonField::text_or_null() const {
  if (!value_->is_string() && !value_->is_null()) expected("text or null");
}

std::string JsonField::one_of(std::initializer_list<const char*> allowed) const {
  std::string names;
  for (const char* a : allowed) names += (names.empty() ? "" : ", ") + std::string(a);
  if (!value_->is_string()) expected("one of " + names);
  const std::string v = value_->get<std::string>();
  if (std::none_of(allowed.begin(), allowed.end(), [&](const char* a) { return v == a; }))
    expected("one of " + names);
  return v;
}

bool JsonField::boolean() const {
  if (!value_->is_boolean()) expected("true or false");
  return value_->get<bool>();
}

double JsonField::number(const Range& r) const {
  if (!value_->is_number() || !r.contains(value_->get<double>())) expected(r.text());
  return value_->get<double>();
}

bool JsonField::number_or_null(const Range& r) const {
  if (value_->is_null()) return false;
  if (!value_->is_number() || !r.contains(value_->get<double>())) expected(r.text() + " or null");
  return true;
}

uint64_t JsonField::count(uint64_t max) const {
  const std::string range = max == std::numeric_limits<uint64_t>::max()
                                ? std::string("a whole number >= 0")
                                : "a whole number from 0 to " + std::to_string(max);
  if (!value_->is_number_unsigned()) expected(range);
  const uint64_t v = value_->get<uint64_t>();
  if (v > max) expected(range);
  return v;
}

std::string first_difference(const Json& a, const Json& b, const std::string& path) {
  if (a == b) return "";
  const std::string here = path.empty() ? "the document" : path;
  if (a.is_object() && b.is_object()) {
    for (const auto& [k, v] : a.items()) {
      const std::string p = path.empty() ? k : path + "." + k;
      if (!b.contains(k)) return p;
      if (const std::string d = first_difference(v, b[k], p); !d.empty()) return d;
    }
    for (const auto& [k, v] : b.items())
      if (!a.contains(k)) return path.empty() ? k : path + "." + k;
    return here;  // the same members in another order
  }
  if (a.is_array() && b.is_array()) {
    for (size_t i = 0; i < std::min(a.size(), b.size()); ++i)
      if (const std::string d = first_difference(a[i], b[i], path + "[" + std::to_string(i) + "]");
          !d.empty())
        return d;
  }
  return here;
}

}  // namespace nrtrack::cli
