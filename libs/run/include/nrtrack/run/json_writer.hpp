// SPDX-License-Identifier: BSD-3-Clause
// json_writer.hpp — a minimal streaming JSON writer for the CLI's --json outputs (objects,
// arrays, numbers, strings; non-finite numbers become null, as JSON has no NaN). In tree mode it
// builds the same document as JSON values instead (a suite embeds a run's object without
// printing and parsing it back), each number as the text would print it (printed_number()).
#pragma once

#include "terminal_text.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace nrtrack::cli {

// The text of a number in every --json output: ten significant digits.
inline std::string number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}
// `v` as the JSON text gives it back: what a reader of --json sees, to the last printed digit.
inline double printed_number(double v) { return std::strtod(number_text(v).c_str(), nullptr); }

class JsonWriter {
 public:
  using Json = nlohmann::ordered_json;
  enum Mode { kText, kTree };
  explicit JsonWriter(Mode mode = kText) : mode_(mode) {}

  JsonWriter& begin_object() { return open('{'); }
  JsonWriter& end_object() { return close('}'); }
  JsonWriter& begin_array() { return open('['); }
  JsonWriter& end_array() { return close(']'); }
  JsonWriter& key(const std::string& k) {
    if (mode_ == kTree) {
      key_ = valid_utf8(k);
      return *this;
    }
    comma();
    quote(k);
    out_ += ':';
    after_key_ = true;
    return *this;
  }
  JsonWriter& value(double v) {
    if (mode_ == kTree) return put(std::isfinite(v) ? Json(printed_number(v)) : Json());
    comma();
    out_ += std::isfinite(v) ? number_text(v) : "null";
    return *this;
  }
  JsonWriter& value(int v) { return integer(v); }
  JsonWriter& value(long v) { return integer(v); }
  JsonWriter& value(long long v) { return integer(v); }
  JsonWriter& value(unsigned long v) { return integer(static_cast<long long>(v)); }
  JsonWriter& value(unsigned long long v) { return integer(static_cast<long long>(v)); }
  JsonWriter& value(bool v) {
    if (mode_ == kTree) return put(v);
    comma();
    out_ += v ? "true" : "false";
    return *this;
  }
  JsonWriter& value(const std::string& s) {
    if (mode_ == kTree) return put(valid_utf8(s));
    comma();
    quote(s);
    return *this;
  }
  JsonWriter& value(const char* s) { return value(std::string(s)); }
  JsonWriter& null() {
    if (mode_ == kTree) return put(Json());
    comma();
    out_ += "null";
    return *this;
  }
  template <class T>
  JsonWriter& field(const std::string& k, const T& v) {
    key(k);
    return value(v);
  }
  JsonWriter& array(const std::string& k, const std::vector<double>& v) {
    key(k);
    begin_array();
    for (double d : v) value(d);
    return end_array();
  }
  const std::string& str() const { return out_; }
  // The document, in tree mode.
  const Json& tree() const { return tree_; }

 private:
  // Tree mode: `v` at the open container (under the last key in an object), or as the root.
  JsonWriter& put(Json v) {
    if (open_.empty()) {
      tree_ = std::move(v);
    } else if (open_.back()->is_object()) {
      (*open_.back())[key_] = std::move(v);
    } else {
      open_.back()->push_back(std::move(v));
    }
    return *this;
  }
  JsonWriter& integer(long long v) {
    if (mode_ == kTree) return put(v);
    comma();
    out_ += std::to_string(v);
    return *this;
  }
  JsonWriter& open(char c) {
    if (mode_ == kTree) {
      put(c == '{' ? Json::object() : Json::array());
      Json* at = open_.empty()                ? &tree_
                 : open_.back()->is_object() ? &(*open_.back())[key_]
                                             : &open_.back()->back();
      open_.push_back(at);
      return *this;
    }
    comma();
    out_ += c;
    first_.push_back(true);
    return *this;
  }
  JsonWriter& close(char c) {
    if (mode_ == kTree) {
      open_.pop_back();
      return *this;
    }
    out_ += c;
    first_.pop_back();
    return *this;
  }
  void comma() {
    if (after_key_) {
      after_key_ = false;
      return;
    }
    if (!first_.empty()) {
      if (!first_.back()) out_ += ',';
      first_.back() = false;
    }
  }
  void quote(const std::string& text) {
    out_ += '"';
    // JSON is UTF-8: bytes from files or names that are not valid UTF-8 become U+FFFD.
    for (unsigned char c : valid_utf8(text)) {
      switch (c) {
        case '"': out_ += "\\\""; break;
        case '\\': out_ += "\\\\"; break;
        case '\n': out_ += "\\n"; break;
        case '\t': out_ += "\\t"; break;
        case '\r': out_ += "\\r"; break;
        default:
          if (c < 0x20) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\u%04x", c);
            out_ += buf;
          } else {
            out_ += static_cast<char>(c);
          }
      }
    }
    out_ += '"';
  }
  Mode mode_;
  Json tree_;
  std::vector<Json*> open_;  // the containers being written, outermost first
  std::string key_;          // the key the next value goes under
  std::string out_;
  std::vector<bool> first_;
  bool after_key_ = false;
};

}  // namespace nrtrack::cli
