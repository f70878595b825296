// SPDX-License-Identifier: BSD-3-Clause
// subcommand.hpp — how each `nrtrack <command>` plugs into the binary.
//
// Every cmd_*.cpp file defines one subcommand and registers it with a static Registration:
//
//   static const nrtrack::cli::Registration reg{"simulate", 10, [](CLI::App& parent,
//                                                   nrtrack::cli::Globals& g) { ... }};
//
// The setup function adds a CLI11 subcommand to `parent`, declares its options and sets its
// callback. Callbacks report failure by throwing nrtrack::Error (cli::Failure: a message and its
// kind), as the libraries do; main() prints it through spdlog and exits with the kind's code. Any
// other exception is caught in main() too (exit 1), so nothing escapes as a crash.
#pragma once

#include <nrtrack/run/failure.hpp>
#include <nrtrack/run/resolve.hpp>

#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <vector>

namespace nrtrack::cli {

// Options shared by every subcommand (set on the top-level app).
struct Globals {
  std::vector<std::string> plugin_dirs;  // --plugin-dir, searched first
  int verbose = 0;                       // -v (repeatable)
  bool quiet = false;                    // -q
};

// Every plugin on the search path, --plugin-dir first.
inline std::unique_ptr<plugins::Registry> open_registry(const Globals& globals) {
  return open_registry(globals.plugin_dirs);
}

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
