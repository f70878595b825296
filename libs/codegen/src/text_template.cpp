// SPDX-License-Identifier: BSD-3-Clause
// text_template.cpp — see text_template.hpp.
#include "text_template.hpp"

#include <stdexcept>

namespace nrtrack::codegen {

std::string fill(const std::string& text, const Substitutions& subs) {
  std::string out;
  out.reserve(text.size() + text.size() / 4);
  std::size_t pos = 0;
  while (pos < text.size()) {
    const std::size_t at = text.find('@', pos);
    if (at == std::string::npos) {
      out.append(text, pos, std::string::npos);
      break;
    }
    out.append(text, pos, at - pos);
    const std::size_t end = text.find('@', at + 1);
    if (end == std::string::npos) throw std::logic_error("template: unterminated placeholder");
    const std::string key = text.substr(at + 1, end - at - 1);
    bool found = false;
    for (const auto& [k, v] : subs)
      if (k == key) {
        out += v;
        found = true;
        break;
      }
    if (!found) throw std::logic_error("template: no value for @" + key + "@");
    pos = end + 1;
  }
  return out;
}

std::string comment_safe(std::string text) {
  for (std::size_t at = text.find("*/"); at != std::string::npos; at = text.find("*/", at))
    text.replace(at, 2, "* /");
  return text;
}

}  // namespace nrtrack::codegen
