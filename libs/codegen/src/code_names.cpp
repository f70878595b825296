// code_names.cpp — see code_names.hpp.
#include <nrtrack/codegen/code_names.hpp>
#include <nrtrack/codegen/generated_file.hpp>

#include <stdexcept>

namespace nrtrack::codegen {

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

}  // namespace nrtrack::codegen
