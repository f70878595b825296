// SPDX-License-Identifier: BSD-3-Clause
// terminal_text.hpp — text from files and arguments made safe to print: control bytes (ESC,
// BEL, ...) and invalid UTF-8 never reach the terminal, and a runaway line is cut.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace nrtrack::cli {

// C0 control characters other than tab (and newline with `keep_newlines`) become \xNN, as do
// bytes that are not valid UTF-8; DEL and the C1 controls (U+0080-U+009F, e.g. the one-byte CSI
// U+009B) become \u00NN, the spelling that keeps a JSON string valid. Text beyond `max_bytes`
// is cut with "...". Valid UTF-8 otherwise passes unchanged.
std::string terminal_safe(std::string_view text, size_t max_bytes = 2000, bool keep_newlines = false);

// The first control character of `text` (C0 but tab, DEL, C1) spelled as terminal_safe spells it,
// or nothing: for names that must be one line of plain text.
std::optional<std::string> first_control_character(std::string_view text);

// Routes stdout (printf, puts, std::cout) through terminal_safe with newlines kept, so no byte
// from a file or a plugin reaches the terminal raw, whichever print forgot to escape it (JSON
// stays valid: its own escapes are plain ASCII). Call once, first thing in main.
void guard_stdout();
// Flushes stdout; false when writing it failed (a full disk, a closed pipe).
bool flush_stdout();

// Invalid UTF-8 sequences replaced by U+FFFD (for JSON, which must be valid UTF-8).
std::string valid_utf8(std::string_view text);

}  // namespace nrtrack::cli
