// SPDX-License-Identifier: BSD-3-Clause
// parameter_lines.cpp — see parameter_lines.hpp.
#include "c_arrays.hpp"
#include "text_template.hpp"

#include <nrtrack/codegen/parameter_lines.hpp>

namespace nrtrack::codegen {
namespace {

// The name of choice `index` in "a|b|c".
std::string choice_name(const char* choices, int index) {
  std::string names = choices ? choices : "";
  for (int i = 0; i < index; ++i) {
    const auto bar = names.find('|');
    if (bar == std::string::npos) return std::to_string(index);
    names = names.substr(bar + 1);
  }
  return names.substr(0, names.find('|'));
}

}  // namespace

std::vector<std::string> parameter_lines(const config::ParamSet& params) {
  std::vector<std::string> lines;
  const nrtrack_plugin& plugin = params.plugin();
  for (int i = 0; i < plugin.param_count; ++i) {
    const nrtrack_param_spec& spec = plugin.params[i];
    const auto values = params.get(spec.key);
    std::string text;
    for (std::size_t k = 0; k < values.size(); ++k) {
      text += k ? ", " : "";
      if (spec.type == NRTRACK_PARAM_CHOICE)
        text += choice_name(spec.choices, static_cast<int>(values[k]));
      else if (spec.type == NRTRACK_PARAM_BOOL)
        text += values[k] != 0.0 ? "true" : "false";
      else
        text += plain_number(values[k]);
    }
    if (values.size() != 1) text = "[" + text + "]";
    std::string line = std::string(spec.key) + " = " + text;
    if (spec.unit && spec.unit[0]) line += std::string(" ") + spec.unit;
    lines.push_back(line);
  }
  return lines;
}

GeneratedFile with_parameter_comment(GeneratedFile header, const std::string& title,
                                     const std::vector<std::string>& lines) {
  std::string block = "/* " + comment_safe(title) + "\n";
  for (const auto& line : lines) block += " *   " + comment_safe(line) + "\n";
  block += " */\n";
  const std::size_t guard = header.text.find("\n#ifndef ");
  if (guard == std::string::npos)
    header.text = block + header.text;
  else
    header.text.insert(guard + 1, block);
  return header;
}

}  // namespace nrtrack::codegen
