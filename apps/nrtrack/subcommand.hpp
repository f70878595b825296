// SPDX-License-Identifier: BSD-3-Clause
// subcommand.hpp — how each `nrtrack <command>` plugs into the binary.
//
// Every cmd_*.cpp file defines one subcommand and registers it with a static Registration:
//
//   static const nrtrack::cli::Registration reg{"simulate", 10, [](CLI::App& parent,
//                                                   nrtrack::cli::Globals& g) { ... }};
//
// The setup function adds a CLI11 subcommand to `parent`, declares its options and sets its
// callback. Callbacks report failure by throwing nrtrack::cli::Failure (message + exit code);
// main() prints it through spdlog and exits with the code. Any other exception is caught in
// main() too, so nothing escapes as a crash.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace nrtrack::cli {

// Options shared by every subcommand (set on the top-level app).
struct Globals {
  std::vector<std::string> plugin_dirs;  // --plugin-dir, searched first
  int verbose = 0;                       // -v (repeatable)
  bool quiet = false;                    // -q
};

// Exit codes: 1 = the run itself failed (divergence, solver failure), 2 = bad input (files,
// names, values), 3 = an output could not be written.
enum ExitCode : int { kRunFailed = 1, kBadInput = 2, kOutputFailed = 3 };

struct Failure : std::runtime_error {
  Failure(const std::string& message, int exit_code = kBadInput)
      : std::runtime_error(message), code(exit_code) {}
  int code;
};

using Setup = std::function<void(CLI::App& parent, Globals& globals)>;

struct Registration {
  Registration(std::string name, int order, Setup setup);
};

struct RegisteredCommand {
  std::string name;
  int order;
  Setup setup;
};
std::vector<RegisteredCommand>& registered_commands();

}  // namespace nrtrack::cli
