// SPDX-License-Identifier: BSD-3-Clause
// json_fields.hpp — a typed walk over a JSON document read from a file: each field is checked
// once for its type and range where it is read, and a field that is not what it should be is one
// Failure naming the file and the field's JSON path, e.g.
//   part2.json: results[3].result.run.metrics.rmse_position_m: expected a number >= 0 or null (got -1)
// The merge commands read their shard files through it (shard_file.hpp).
#pragma once

#include "subcommand.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <initializer_list>
#include <limits>
#include <string>

namespace nrtrack::cli {

using Json = nlohmann::ordered_json;

// The numbers a field may hold: [lo, hi], or (lo, hi] with lo_open; "a number > 0" and the like.
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool contains(double v) const { return (lo_open ? v > lo : v >= lo) && v <= hi; }
  std::string text() const;
};
inline constexpr Range kAnyNumber{};
inline constexpr Range kNonNegative{0.0};
inline constexpr Range kPositive{0.0, std::numeric_limits<double>::infinity(), true};
inline constexpr Range kFraction{0.0, 1.0};

class JsonField {
 public:
  // `file` names the document in messages and must outlive every field walked from it.
  JsonField(const std::string& file, const Json& value, std::string path = "")
      : file_(&file), value_(&value), path_(std::move(path)) {}

  const Json& json() const { return *value_; }
  const std::string& path() const { return path_; }

  // Members of an object: `at` requires the key, `has` tells; both require an object.
  JsonField at(const char* key) const;
  bool has(const char* key) const;
  // Refuses a member not in `keys` (a field this nrtrack does not write is no part file of its).
  void only_keys(std::initializer_list<const char*> keys) const;
  // An object's members, in file order, walked by `f(name, field)`.
  template <class F>
  void each_member(F&& f) const {
    object();
    for (const auto& [k, v] : value_->items()) f(k, JsonField(*file_, v, child(k)));
  }

  // A list: its size (at most `max`), then its items.
  size_t list(size_t max = std::numeric_limits<size_t>::max()) const;
  JsonField item(size_t i) const {
    return JsonField(*file_, (*value_)[i], path_ + "[" + std::to_string(i) + "]");
  }

  void object() const;
  std::string text() const;
  void text_or_null() const;
  // A text that is one of `allowed`.
  std::string one_of(std::initializer_list<const char*> allowed) const;
  bool boolean() const;
  double number(const Range& range = kAnyNumber) const;
  // A number in `range`, or null (a figure computed from nothing); true when a number.
  bool number_or_null(const Range& range) const;
  // A whole number from 0 to `max`.
  uint64_t count(uint64_t max = std::numeric_limits<uint64_t>::max()) const;

  // One error line: "<file>: <path>: <what>" (exit 2).
  [[noreturn]] void fail(const std::string& what) const;
  // "... expected <expected> (got <the value, cut>)".
  [[noreturn]] void expected(const std::string& expected) const;

 private:
  std::string child(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

  const std::string* file_;
  const Json* value_;
  std::string path_;
};

// The JSON path of the first place where `a` and `b` differ ("" when they are equal), under
// `path`: "options.noise", "entries[3].seed".
std::string first_difference(const Json& a, const Json& b, const std::string& path = "");

}  // namespace nrtrack::cli
