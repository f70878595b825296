// SPDX-License-Identifier: BSD-3-Clause
// abi_header_text.hpp — the text of nrtrack/abi.h, compiled into the code generator (CMake
// writes abi_header_text.cpp from the header at configure time), so an installed nrtrack copies
// the very ABI it was built with into a generated folder.
#pragma once

#include <string>

namespace nrtrack::codegen {

const char* abi_header_text();

}  // namespace nrtrack::codegen
