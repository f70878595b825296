// main.cpp — the `nrtrack` binary: global options, the registered subcommands, and the one place
// where failures become messages and exit codes.
#include "subcommand.hpp"

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cstdio>
#include <exception>

namespace nrtrack::cli {

std::vector<RegisteredCommand>& registered_commands() {
  static std::vector<RegisteredCommand> commands;
  return commands;
}

Registration::Registration(std::string name, int order, Setup setup) {
  registered_commands().push_back({std::move(name), order, std::move(setup)});
}

}  // namespace nrtrack::cli

int main(int argc, char** argv) {
  using namespace nrtrack::cli;
  // Logs go to stderr so stdout stays clean for tables and JSON.
  auto logger = spdlog::stderr_color_mt("nrtrack");
  spdlog::set_default_logger(logger);
  spdlog::set_pattern("%^%l%$: %v");

  CLI::App app{"nrtrack " NRTRACK_VERSION
               " — Newton-Raphson flow tracking control for aerial vehicles.\n"
               "Simulate, benchmark and replay NR, NMPC and FBL controllers on run-time "
               "vehicle and controller plugins."};
  app.set_version_flag("--version", std::string("nrtrack ") + NRTRACK_VERSION);
  app.require_subcommand(1);
  Globals globals;
  app.add_option("--plugin-dir", globals.plugin_dirs,
                 "Extra folder to search for plugins first (repeatable); then "
                 "$NRTRACK_PLUGIN_PATH, the folder beside the binary, the install prefix")
      ->type_name("DIR");
  app.add_flag("-v,--verbose", globals.verbose, "More log output (-vv for trace)");
  app.add_flag("-q,--quiet", globals.quiet, "Only errors on stderr");
  app.fallthrough();

  auto& commands = registered_commands();
  std::sort(commands.begin(), commands.end(),
            [](const auto& a, const auto& b) { return a.order < b.order; });
  for (auto& c : commands) c.setup(app, globals);

  app.parse_complete_callback([&] {
    if (globals.quiet) spdlog::set_level(spdlog::level::err);
    else if (globals.verbose >= 2) spdlog::set_level(spdlog::level::trace);
    else if (globals.verbose == 1) spdlog::set_level(spdlog::level::debug);
    else spdlog::set_level(spdlog::level::info);
  });

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const Failure& e) {
    spdlog::error("{}", e.what());
    return e.code;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return kRunFailed;
  } catch (...) {
    spdlog::error("unknown failure");
    return kRunFailed;
  }
  return 0;
}
