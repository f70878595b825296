// SPDX-License-Identifier: BSD-3-Clause
// nrtrack/sdk/param_table.hpp — one table that binds each parameter key to one member of a
// plugin's config struct, and yields both the schema the host validates against and the reader
// that fills the struct from the validated values. Adding a key is one line here and one member.
//
// The defaults are the struct's own member initializers (Config{}), read once when the table is
// built: the numbers exist once, next to the members they initialise.
//
//   struct Config { double rate_hz = 40.0; Mode mode = Mode::kFast; std::vector<double> gains; };
//   inline const sdk::ParamTable kParams{{
//       sdk::field(&Config::rate_hz, "rate_hz", 0.1, 1e5, "Hz", "control rate"),
//       sdk::choice(&Config::mode, "mode", {{"fast", Mode::kFast}, {"slow", Mode::kSlow}}, "..."),
//       sdk::field(&Config::gains, "gains", 0.0, 1e6, "1/s", "one per output"),
//   }};
//   NRTRACK_CONTROLLER_PLUGIN(..., kParams.specs())   // the schema
//   Config c = kParams.read(params);                  // the reader
#pragma once

#include <nrtrack/abi.h>
#include <nrtrack/sdk/params.hpp>

#include <array>
#include <cstddef>
#include <functional>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <vector>

namespace nrtrack::sdk {

// One key bound to one member of Config: its schema entry less the defaults, the member's value
// as the host holds it (one double per element; a choice's index; 0 or 1), and how a validated
// value is stored in the member.
template <class Config>
struct ParamBinding {
  const char* key = "";
  nrtrack_param_type type = NRTRACK_PARAM_REAL;
  int count = 1;  // values expected; 0 = any positive length
  double min = 0.0, max = 0.0;
  std::string choices;  // CHOICE only: "a|b|c"
  const char* unit = "";
  const char* help = "";
  std::function<std::vector<double>(const Config&)> values;
  std::function<void(const Params&, Config&)> read;
};

// A real, integer, fixed-length or any-length vector member.
template <class C>
ParamBinding<C> field(double C::*m, const char* key, double min, double max, const char* unit,
                      const char* help) {
  return {key, NRTRACK_PARAM_REAL, 1, min, max, "", unit, help,
          [m](const C& c) { return std::vector<double>{c.*m}; },
          [m, key](const Params& p, C& c) { c.*m = p.real(key); }};
}
template <class C>
ParamBinding<C> field(int C::*m, const char* key, double min, double max, const char* unit,
                      const char* help) {
  return {key, NRTRACK_PARAM_INT, 1, min, max, "", unit, help,
          [m](const C& c) { return std::vector<double>{static_cast<double>(c.*m)}; },
          [m, key](const Params& p, C& c) { c.*m = p.integer(key); }};
}
template <class C>
ParamBinding<C> field(std::vector<double> C::*m, const char* key, double min, double max,
                      const char* unit, const char* help) {
  return {key, NRTRACK_PARAM_REAL, 0, min, max, "", unit, help,
          [m](const C& c) { return c.*m; },
          [m, key](const Params& p, C& c) { c.*m = p.vector(key); }};
}
template <class C, std::size_t N>
ParamBinding<C> field(std::array<double, N> C::*m, const char* key, double min, double max,
                      const char* unit, const char* help) {
  return {key, NRTRACK_PARAM_REAL, static_cast<int>(N), min, max, "", unit, help,
          [m](const C& c) { return std::vector<double>((c.*m).begin(), (c.*m).end()); },
          [m, key](const Params& p, C& c) { c.*m = p.array<static_cast<int>(N)>(key); }};
}

template <class C>
ParamBinding<C> flag(bool C::*m, const char* key, const char* help) {
  return {key, NRTRACK_PARAM_BOOL, 1, 0.0, 1.0, "", "", help,
          [m](const C& c) { return std::vector<double>{c.*m ? 1.0 : 0.0}; },
          [m, key](const Params& p, C& c) { c.*m = p.flag(key); }};
}

// An enum member: the schema's choices are the names, in this order, and the value is read by
// name (Params::choice_as), so reordering the enum cannot change a meaning.
template <class C, class E>
ParamBinding<C> choice(E C::*m, const char* key, std::initializer_list<Choice<E>> names,
                       const char* help) {
  std::string joined;
  for (const auto& n : names) {
    if (!joined.empty()) joined += '|';
    joined += n.name;
  }
  const std::vector<Choice<E>> list(names);
  return {key, NRTRACK_PARAM_CHOICE, 1, 0.0, static_cast<double>(list.size()) - 1.0, joined, "",
          help,
          [m, list, key](const C& c) {
            for (std::size_t i = 0; i < list.size(); ++i)
              if (list[i].value == c.*m) return std::vector<double>{static_cast<double>(i)};
            throw std::logic_error(std::string(key) + ": the value has no name in the choices");
          },
          [m, list, key](const Params& p, C& c) {
            c.*m = p.choice_as<E>(key, list.data(), list.size());
          }};
}

// A key the plugin reads elsewhere (say, sdk::InputLimits): the spec as written, defaults
// included; the table only publishes it.
template <class C>
ParamBinding<C> unbound(const nrtrack_param_spec& s) {
  const std::vector<double> defaults(s.defaults, s.defaults + s.default_count);
  return {s.key, s.type, s.count, s.min, s.max, s.choices ? s.choices : "", s.unit, s.help,
          [defaults](const C&) { return defaults; }, [](const Params&, C&) {}};
}

template <class Config, std::size_t N>
class ParamTable {
 public:
  explicit ParamTable(const ParamBinding<Config> (&bindings)[N]) {
    static const double kNoValue = 0.0;  // a valid pointer for an empty default
    const Config defaults{};
    for (std::size_t i = 0; i < N; ++i) {
      const ParamBinding<Config>& b = bindings_[i] = bindings[i];
      defaults_[i] = b.values(defaults);
      if (b.count > 0 && static_cast<int>(defaults_[i].size()) != b.count)
        throw std::logic_error(std::string(b.key) + ": default has the wrong length");
      specs_[i] = {b.key,
                   b.type,
                   b.count,
                   defaults_[i].empty() ? &kNoValue : defaults_[i].data(),
                   static_cast<int>(defaults_[i].size()),
                   b.min,
                   b.max,
                   b.choices.empty() ? nullptr : b.choices.c_str(),
                   b.unit,
                   b.help};
    }
  }
  // The specs point into this object.
  ParamTable(const ParamTable&) = delete;
  ParamTable& operator=(const ParamTable&) = delete;

  // The schema, as an array so NRTRACK_*_PLUGIN can count it.
  const nrtrack_param_spec (&specs() const)[N] { return specs_; }
  static constexpr int size() { return static_cast<int>(N); }

  // The config the validated values describe: Config{} with every bound member read.
  Config read(const Params& p) const {
    Config c{};
    for (const auto& b : bindings_) b.read(p, c);
    return c;
  }
  // Entry i of `c` as the host would hold it (compare two configs key by key, write one out).
  std::vector<double> values(int i, const Config& c) const { return bindings_[i].values(c); }

 private:
  std::array<ParamBinding<Config>, N> bindings_;
  std::array<std::vector<double>, N> defaults_;
  nrtrack_param_spec specs_[N];
};

}  // namespace nrtrack::sdk
