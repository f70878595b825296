// SPDX-License-Identifier: BSD-3-Clause
// schema_values.hpp — the parameter values a host would hand create(): the schema defaults with
// some keys overridden, as nrtrack_param_value views.
#pragma once

#include "nr_schema.hpp"

#include <cstring>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <vector>

namespace nrtrack::nr::testing {

class SchemaValues {
 public:
  SchemaValues() {
    for (int i = 0; i < schema::kParamCount; ++i) {
      const auto& s = schema::kParams[i];
      storage_.emplace_back(s.defaults, s.defaults + s.default_count);
    }
  }
  SchemaValues& set(const char* key, std::vector<double> values) {
    for (int i = 0; i < schema::kParamCount; ++i)
      if (std::strcmp(schema::kParams[i].key, key) == 0) {
        storage_[i] = std::move(values);
        return *this;
      }
    throw std::invalid_argument(std::string("no key ") + key);
  }
  const nrtrack_param_value* values() {
    views_.clear();
    for (const auto& v : storage_) views_.push_back({v.data(), static_cast<int>(v.size())});
    return views_.data();
  }

 private:
  std::vector<std::vector<double>> storage_;
  std::vector<nrtrack_param_value> views_;
};

}  // namespace nrtrack::nr::testing
