// SPDX-License-Identifier: BSD-3-Clause
// text_template.hpp — fills @name@ placeholders in C text written as C.
//
// The generated C is kept readable in this source by writing it as raw strings with
// placeholders (@p@ for the prefix, @M@ for the macro prefix, @real@ for the scalar type, ...)
// instead of assembling it from fragments.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace nrtrack::codegen {

using Substitutions = std::vector<std::pair<std::string, std::string>>;

// Replaces every "@key@" of `subs` in `text`; throws std::logic_error on a placeholder left.
std::string fill(const std::string& text, const Substitutions& subs);

// `text` made safe inside a C block comment (no "*/").
std::string comment_safe(std::string text);

}  // namespace nrtrack::codegen
