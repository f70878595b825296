// nrtrack/codegen/generated_file.hpp — what code generation produces: named texts, and its error.
#pragma once

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace nrtrack::codegen {

struct GeneratedFile {
  std::string name;  // a bare file name, e.g. "blimp_model.c"
  std::string text;
};

using GeneratedFiles = std::vector<GeneratedFile>;

// A request that cannot be generated (a plugin without emit_c, a config the C controller cannot
// express). `key` names the offending controller parameter, when there is one.
struct CodegenError : std::runtime_error {
  explicit CodegenError(const std::string& message, std::string k = "")
      : std::runtime_error(message), key(std::move(k)) {}
  std::string key;
};

}  // namespace nrtrack::codegen
