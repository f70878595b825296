// SPDX-License-Identifier: BSD-3-Clause
// document_file.cpp — write_document.
#include "document_file.hpp"

#include <nrtrack/runlog/atomic_file.hpp>

namespace nrtrack::plot {

void write_document(const std::string& path, const std::string& kind, std::string_view bytes) {
  runlog::AtomicFile file(path, kind);
  file.write(bytes);
  file.commit();
}

}  // namespace nrtrack::plot
