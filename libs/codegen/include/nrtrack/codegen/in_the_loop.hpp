// SPDX-License-Identifier: BSD-3-Clause
// nrtrack/codegen/in_the_loop.hpp — the generated controller flown by nrtrack: as a controller
// plugin on the host (software in the loop) and as a program speaking the PIL line protocol on
// its stdin/stdout (processor in the loop, on any target). docs/codegen.md describes both.
#pragma once

#include <nrtrack/codegen/code_names.hpp>
#include <nrtrack/codegen/generated_file.hpp>
#include <nrtrack/codegen/nr_settings.hpp>

#include <string>

namespace nrtrack::codegen {

// The plugin's name: the prefix, lower-cased (plugin names are [a-z0-9_]+), and "nr".
std::string plugin_name(const CodeNames& names);

// <prefix>nr_plugin.c: the generated step behind nrtrack's controller ABI, converting between
// the host's doubles and <prefix>real, sampling the reference at now + the reference lead.
GeneratedFile plugin_adapter(const NrSettings& settings, const CodeNames& names);

// nrtrack/abi.h, the ABI the adapter is written against, so the folder builds on its own.
GeneratedFile abi_header();

// pil.c: the generated step behind the PIL line protocol (docs/codegen.md).
GeneratedFile pil_main(const NrSettings& settings, const CodeNames& names);

}  // namespace nrtrack::codegen
