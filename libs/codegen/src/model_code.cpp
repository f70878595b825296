// SPDX-License-Identifier: BSD-3-Clause
// model_code.cpp — see model_code.hpp.
#include <nrtrack/codegen/model_code.hpp>
#include <nrtrack/sdk/codegen_c_model.hpp>
#include <nrtrack/sdk/vehicle_model.hpp>

#include <cstring>

namespace nrtrack::codegen {
namespace {

void append(void* ctx, const char* text, size_t length) {
  static_cast<std::string*>(ctx)->append(text, length);
}

}  // namespace

GeneratedFiles model_code(const nrtrack_vehicle_model& vehicle, const std::string& vehicle_name,
                          const CodeNames& names) {
  const sdk::Vehicle v(vehicle, vehicle_name);
  if (!v.has_emit_c())
    throw CodegenError("vehicle '" + vehicle_name +
                       "' cannot generate code: its plugin provides no emit_c (plugins built on "
                       "the SDK's NRTRACK_VEHICLE_PLUGIN get it automatically; rebuild it "
                       "against this nrtrack)");
  const nrtrack_codegen_request request{names.prefix.c_str(), names.precision.single ? 1 : 0};
  std::string text;
  try {
    v.emit_c(request, &append, &text);
  } catch (const sdk::PluginError& e) {
    throw CodegenError(e.what());
  }
  if (text.empty())
    throw CodegenError("vehicle '" + vehicle_name + "' generated no model code");
  GeneratedFiles files = split_bundle(text, names.prefix + "model.c");
  for (auto& f : files) f.library = true;  // the model and what it includes (nrtrack_sincos.h)
  return files;
}

GeneratedFiles split_bundle(const std::string& text, const std::string& unnamed) {
  GeneratedFiles files;
  const std::size_t marker_size = std::strlen(kBundleFileMarker);
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    end = end == std::string::npos ? text.size() : end + 1;
    const std::string line = text.substr(pos, end - pos);
    if (line.compare(0, marker_size, kBundleFileMarker) == 0) {
      std::string name = line.substr(marker_size);
      while (!name.empty() && (name.back() == '\n' || name.back() == '\r' || name.back() == ' '))
        name.pop_back();
      if (name.empty() || name.find('/') != std::string::npos || name.find("..") != std::string::npos)
        throw CodegenError("model code names an unsafe file '" + name + "'");
      files.push_back({name, ""});
    } else {
      if (files.empty()) files.push_back({unnamed, ""});
      files.back().text += line;
    }
    pos = end;
  }
  return files;
}

}  // namespace nrtrack::codegen
