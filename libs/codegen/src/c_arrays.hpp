// SPDX-License-Identifier: BSD-3-Clause
// c_arrays.hpp — C initialiser lists for the constants baked into generated code.
#pragma once

#include <nrtrack/sdk/codegen_c_text.hpp>

#include <string>
#include <vector>

namespace nrtrack::codegen {

inline std::string real_list(const std::vector<double>& v, const CPrecision& p) {
  std::string out = "{";
  for (std::size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + p.literal(v[i]);
  return out + "}";
}

inline std::string int_list(const std::vector<int>& v) {
  std::string out = "{";
  for (std::size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + std::to_string(v[i]);
  return out + "}";
}

// A number for a comment or a macro: shortest exact double spelling, without parentheses.
inline std::string plain_number(double v) {
  std::string s = CPrecision{}.literal(v);
  if (s.size() > 2 && s.front() == '(') s = s.substr(1, s.size() - 2);
  return s;
}

}  // namespace nrtrack::codegen
