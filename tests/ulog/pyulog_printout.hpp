// SPDX-License-Identifier: BSD-3-Clause
// pyulog_printout.hpp — the text pyulog's command-line tools print, rebuilt from a LogContainer.
//
// The sample logs come with that text (data/ulog/*_info.txt, *_messages.txt); printing the same
// from our container and comparing whole files checks every value they list.
#pragma once

#include <string>
#include <string_view>

#include "nrtrack/ulog/container.hpp"

namespace nrtrack::ulog::test {

// `ulog_info -v`: start time and duration, dropouts, info and multi-info messages, topic table.
std::string pyulog_info_text(const LogContainer& log);
// `ulog_messages` (the version without milliseconds): "h:mm:ss LEVEL: text" per plain string.
std::string pyulog_messages_text(const LogContainer& log);
// Python's repr() of a str.
std::string python_str_repr(std::string_view s);

}  // namespace nrtrack::ulog::test
