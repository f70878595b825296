// terminal_text.hpp — text from files and arguments made safe to print: control bytes (ESC,
// BEL, ...) and invalid UTF-8 never reach the terminal, and a runaway line is cut.
#pragma once

#include <string>
#include <string_view>

namespace nrtrack::cli {

// Control characters other than tab become \xNN, bytes that are not valid UTF-8 become \xNN,
// and text beyond `max_bytes` is cut with "...". Valid UTF-8 passes unchanged.
std::string terminal_safe(std::string_view text, size_t max_bytes = 2000);

// Invalid UTF-8 sequences replaced by U+FFFD (for JSON, which must be valid UTF-8).
std::string valid_utf8(std::string_view text);

}  // namespace nrtrack::cli
