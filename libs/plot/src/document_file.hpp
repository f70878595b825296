// SPDX-License-Identifier: BSD-3-Clause
// document_file.hpp — how the plot library writes its documents (run figures, suite reports).
#pragma once

#include <string>
#include <string_view>

namespace nrtrack::plot {

// Writes `bytes` to `path` through a temporary file in the same folder and a rename
// (runlog::AtomicFile: mode 0666 & ~umask), so a failure never leaves a half-written document
// under the real name. Throws runlog::LogError "cannot write <kind> '<path>': ...".
void write_document(const std::string& path, const std::string& kind, std::string_view bytes);

}  // namespace nrtrack::plot
