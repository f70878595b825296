// SPDX-License-Identifier: BSD-3-Clause
// code_names.cpp — see code_names.hpp.
#include <nrtrack/codegen/code_names.hpp>
#include <nrtrack/codegen/generated_file.hpp>

#include <set>
#include <stdexcept>

namespace nrtrack::codegen {
namespace {

bool identifier_char(char c, bool first) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_' || (!first && c >= '0' && c <= '9');
}

bool is_c_file(const std::string& name) {
  return name.ends_with(".c") || name.ends_with(".h");
}

// The identifiers of C text, comments and string and character literals skipped.
void identifiers(const std::string& text, std::set<std::string>& out) {
  std::size_t i = 0;
  const std::size_t n = text.size();
  while (i < n) {
    const char c = text[i];
    if (c == '/' && i + 1 < n && text[i + 1] == '*') {
      const std::size_t end = text.find("*/", i + 2);
      i = end == std::string::npos ? n : end + 2;
    } else if (c == '/' && i + 1 < n && text[i + 1] == '/') {
      const std::size_t end = text.find('\n', i);
      i = end == std::string::npos ? n : end;
    } else if (c == '"' || c == '\'') {
      for (++i; i < n && text[i] != c && text[i] != '\n'; ++i)
        if (text[i] == '\\') ++i;
      ++i;
    } else if (identifier_char(c, true)) {
      const std::size_t begin = i;
      while (i < n && identifier_char(text[i], false)) ++i;
      out.insert(text.substr(begin, i - begin));
    } else if (c >= '0' && c <= '9') {
      while (i < n && identifier_char(text[i], false)) ++i;  // 1e-3f is a number, not "f"
    } else {
      ++i;
    }
  }
}

}  // namespace

CodeNames CodeNames::make(const std::string& prefix, bool single_precision) {
  try {
    check_prefix(prefix);
  } catch (const std::invalid_argument& e) {
    throw CodegenError(e.what());
  }
  CodeNames n;
  n.prefix = prefix;
  n.macro = upper_case(prefix);
  n.real = prefix + "real";
  n.precision.single = single_precision;
  return n;
}

std::string prefix_clash(const GeneratedFiles& probe, const std::string& prefix) {
  const std::string probe_prefix = kProbePrefix, probe_macro = upper_case(kProbePrefix);
  const std::string macro = upper_case(prefix);
  std::set<std::string> fixed_files, own_files, names;
  for (const auto& f : probe) {
    (f.name.starts_with(probe_prefix) ? own_files : fixed_files).insert(f.name);
    if (is_c_file(f.name)) identifiers(f.text, names);
  }
  for (const auto& f : fixed_files)
    if (f.starts_with(prefix))
      return "the file " + f + ", which codegen writes whatever the prefix, starts with it (it would "
             "pass for one of the library's " + prefix + "* files)";
  for (const auto& f : own_files)
    if (fixed_files.count(prefix + f.substr(probe_prefix.size())))
      return "it makes the library's file " + prefix + f.substr(probe_prefix.size()) +
             " the name of another generated file";
  std::set<std::string> fixed;
  for (const auto& id : names)
    if (!id.starts_with(probe_prefix) && !id.starts_with(probe_macro)) fixed.insert(id);
  for (const auto& id : names) {
    std::string made;
    if (id.starts_with(probe_prefix)) made = prefix + id.substr(probe_prefix.size());
    else if (id.starts_with(probe_macro)) made = macro + id.substr(probe_macro.size());
    if (!made.empty() && fixed.count(made))
      return "it makes the name " + made + " (from " + id + "), which the generated code already uses "
             "for something else";
  }
  return "";
}

}  // namespace nrtrack::codegen
