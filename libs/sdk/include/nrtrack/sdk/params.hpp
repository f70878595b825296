// SPDX-License-Identifier: BSD-3-Clause
// nrtrack/sdk/params.hpp — read the validated parameter values a plugin's create() receives.
//
// The host has already checked names, counts, ranges and choices against the plugin's schema,
// so lookups here can only fail on a programming error (a key missing from the schema), which
// throws ParamError. A plugin that checks a value further (say, a vector whose length must be
// nx) throws ParamError with the key, and the host reports it with the file and line.
#pragma once

#include <nrtrack/abi.h>

#include <array>
#include <cstdio>
#include <cstring>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <vector>

namespace nrtrack::sdk {

struct ParamError : std::runtime_error {
  ParamError(std::string k, const std::string& message)
      : std::runtime_error(message), key(std::move(k)) {}
  std::string key;
};

// One name of a CHOICE parameter and the enum value it stands for (Params::choice_as).
template <class E>
struct Choice {
  const char* name;
  E value;
};

class Params {
 public:
  Params(const nrtrack_param_spec* specs, int count, const nrtrack_param_value* values)
      : specs_(specs), count_(count), values_(values) {}

  const nrtrack_param_spec& spec(const char* key) const { return specs_[index(key)]; }
  const nrtrack_param_value& raw(const char* key) const { return values_[index(key)]; }
  int index(const char* key) const {
    for (int i = 0; i < count_; ++i)
      if (std::strcmp(specs_[i].key, key) == 0) return i;
    throw ParamError(key, std::string("no parameter '") + key + "' in the plugin's schema");
  }
  int size(const char* key) const { return raw(key).count; }
  double real(const char* key) const { return at(key, 0); }
  int integer(const char* key) const { return static_cast<int>(at(key, 0)); }
  bool flag(const char* key) const { return at(key, 0) != 0.0; }
  int choice(const char* key) const { return static_cast<int>(at(key, 0)); }

  // A CHOICE read by name into an enum, so the meaning never depends on the order of the
  // schema's choices: p.choice_as<Mode>("mode", {{"fast", Mode::kFast}, {"slow", Mode::kSlow}}).
  // Every schema choice must have exactly one value here and every name here must be a schema
  // choice, whatever the config chose; otherwise ParamError (a programming error, loud on the
  // first create()).
  template <class E>
  E choice_as(const char* key, std::initializer_list<Choice<E>> names) const {
    return choice_as<E>(key, names.begin(), names.size());
  }
  template <class E>
  E choice_as(const char* key, const Choice<E>* names, std::size_t count) const {
    const char* choices = spec(key).choices ? spec(key).choices : "";
    const int chosen = choice(key);
    const E* value = nullptr;
    std::size_t position = 0;
    for (const char* name = choices;; ++position) {
      const char* bar = std::strchr(name, '|');
      const std::string item(name, bar ? static_cast<std::size_t>(bar - name) : std::strlen(name));
      const Choice<E>* hit = nullptr;
      for (std::size_t i = 0; i < count; ++i)
        if (item == names[i].name) hit = &names[i];
      if (!hit) throw ParamError(key, "choice '" + item + "' has no value in the plugin's code");
      if (static_cast<int>(position) == chosen) value = &hit->value;
      if (!bar) break;
      name = bar + 1;
    }
    if (position + 1 != count)
      throw ParamError(key, "the plugin's code names " + std::to_string(count) +
                                " choices, the schema " + std::to_string(position + 1));
    if (!value) throw ParamError(key, "choice index " + std::to_string(chosen) + " out of range");
    return *value;
  }

  template <int N>
  std::array<double, N> array(const char* key) const {
    const auto& v = raw(key);
    if (v.count != N)
      throw ParamError(key, "expected " + std::to_string(N) + " values, got " +
                                std::to_string(v.count));
    std::array<double, N> a{};
    for (int i = 0; i < N; ++i) a[i] = v.values[i];
    return a;
  }
  // A vector whose length is only known at run time (e.g. one weight per state): `expected`
  // is checked when non-negative.
  std::vector<double> vector(const char* key, int expected = -1) const {
    const auto& v = raw(key);
    if (expected >= 0 && v.count != expected)
      throw ParamError(key, "expected " + std::to_string(expected) + " values, got " +
                                std::to_string(v.count));
    return std::vector<double>(v.values, v.values + v.count);
  }

 private:
  double at(const char* key, int i) const {
    const auto& v = raw(key);
    if (v.count <= i) throw ParamError(key, "missing value");
    return v.values[i];
  }
  const nrtrack_param_spec* specs_;
  int count_;
  const nrtrack_param_value* values_;
};

inline void fill_error(nrtrack_error* err, const char* key, const char* message) {
  if (!err) return;
  std::snprintf(err->key, sizeof err->key, "%s", key ? key : "");
  std::snprintf(err->message, sizeof err->message, "%s", message ? message : "");
}

// Runs `fn`, turning any exception into a non-zero return and a filled error: nothing may
// unwind across the C ABI.
template <class Fn>
int guarded(nrtrack_error* err, Fn&& fn) noexcept {
  try {
    fn();
    return 0;
  } catch (const ParamError& e) {
    fill_error(err, e.key.c_str(), e.what());
  } catch (const std::exception& e) {
    fill_error(err, "", e.what());
  } catch (...) {
    fill_error(err, "", "unknown error");
  }
  return 1;
}

// The same for an ABI function without an error slot: any exception becomes `failed`.
template <class R, class Fn>
R caught(R failed, Fn&& fn) noexcept {
  try {
    return fn();
  } catch (...) {
    return failed;
  }
}

}  // namespace nrtrack::sdk
