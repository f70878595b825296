// SPDX-License-Identifier: BSD-3-Clause
// json_writer.hpp — a minimal streaming JSON writer for the CLI's --json outputs (objects,
// arrays, numbers, strings; non-finite numbers become null, as JSON has no NaN).
#pragma once

#include "terminal_text.hpp"

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace nrtrack::cli {

class JsonWriter {
 public:
  JsonWriter& begin_object() { return open('{'); }
  JsonWriter& end_object() { return close('}'); }
  JsonWriter& begin_array() { return open('['); }
  JsonWriter& end_array() { return close(']'); }
  JsonWriter& key(const std::string& k) {
    comma();
    quote(k);
    out_ += ':';
    after_key_ = true;
    return *this;
  }
  JsonWriter& value(double v) {
    comma();
    if (!std::isfinite(v)) {
      out_ += "null";
    } else {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.10g", v);
      out_ += buf;
    }
    return *this;
  }
  JsonWriter& value(int v) { return integer(v); }
  JsonWriter& value(long v) { return integer(v); }
  JsonWriter& value(long long v) { return integer(v); }
  JsonWriter& value(unsigned long v) { return integer(static_cast<long long>(v)); }
  JsonWriter& value(unsigned long long v) { return integer(static_cast<long long>(v)); }
  JsonWriter& value(bool v) {
    comma();
    out_ += v ? "true" : "false";
    return *this;
  }
  JsonWriter& value(const std::string& s) {
    comma();
    quote(s);
    return *this;
  }
  JsonWriter& value(const char* s) { return value(std::string(s)); }
  JsonWriter& null() {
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
  // Continues an object written elsewhere (a complete "{...}", e.g. a run's summary): its fields
  // stay, more may follow, end_object() closes it.
  JsonWriter& extend_object(const std::string& object) {
    comma();
    out_.append(object, 0, object.empty() ? 0 : object.size() - 1);
    first_.push_back(object.size() <= 2);  // "{}" has no field yet
    return *this;
  }
  const std::string& str() const { return out_; }

 private:
  JsonWriter& integer(long long v) {
    comma();
    out_ += std::to_string(v);
    return *this;
  }
  JsonWriter& open(char c) {
    comma();
    out_ += c;
    first_.push_back(true);
    return *this;
  }
  JsonWriter& close(char c) {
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
  std::string out_;
  std::vector<bool> first_;
  bool after_key_ = false;
};

}  // namespace nrtrack::cli
