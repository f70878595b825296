// SPDX-License-Identifier: BSD-3-Clause
// A plugin built before the descriptor had its optional `files` table: its struct_size ends at
// controller_vt, and whatever lies beyond (here a garbage count) must never be read.
#include "stub_controller.hpp"

namespace {
struct OlderLayout {
  nrtrack_plugin head;
} const kPlugin{{NRTRACK_ABI_VERSION, static_cast<uint32_t>(NRTRACK_PLUGIN_MIN_SIZE),
                 NRTRACK_KIND_CONTROLLER, "old_layout", "0.0.1", "", nullptr, 0, nullptr, nullptr,
                 "*", &stub::vtable, reinterpret_cast<const nrtrack_shipped_file*>(1), -7}};
}  // namespace

extern "C" NRTRACK_EXPORT const nrtrack_plugin* nrtrack_plugin_entry(void) { return &kPlugin.head; }
