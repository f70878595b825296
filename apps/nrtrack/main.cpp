// SPDX-License-Identifier: BSD-3-Clause
// main.cpp — the `nrtrack` binary: global options, the registered subcommands, and the one place
// where failures become messages and exit codes.
#include "subcommand.hpp"
#include <nrtrack/run/terminal_text.hpp>

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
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

// CLI11's message, with the subcommand the user did not name spelled out.
std::string parse_error_text(const CLI::App& app, const CLI::ParseError& e, int argc, char** argv) {
  std::string what = e.what();
  if (what != "A subcommand is required") return what + " (see --help)";
  // The deepest command the user named, and the subcommands it has.
  const CLI::App* at = &app;
  std::string path = "nrtrack", unknown;
  for (int i = 1; i < argc && argv[i][0] != '-'; ++i) {
    const auto subs = at->get_subcommands([&](const CLI::App* s) { return s->get_name() == argv[i]; });
    if (subs.empty()) {
      unknown = argv[i];
      break;
    }
    at = subs.front();
    path += " " + at->get_name();
  }
  std::string known;
  for (const auto* s : at->get_subcommands([](const CLI::App*) { return true; }))
    known += (known.empty() ? "" : ", ") + s->get_name();
  if (!unknown.empty())
    return "unknown command '" + unknown + "' for " + path + " (commands: " + known + "; see --help)";
  return path + ": a command is required (" + known + "; see --help)";
}

// An option given an empty value (--log "", --config "") names nothing; taking it as "not given"
// would quietly drop what the user asked for. Checked for every option of the commands used.
void refuse_empty_values(const CLI::App& app) {
  for (const CLI::Option* opt : app.get_options()) {
    if (opt->count() == 0 || opt->get_expected_min() == 0) continue;  // not given, or a flag
    for (const auto& value : opt->results())
      if (value.empty())
        throw Failure(opt->get_name() + ": an empty value names nothing; give a value or leave the option out");
  }
  for (const CLI::App* sub : app.get_subcommands()) refuse_empty_values(*sub);
}

// Forwards each message to `inner` with its text made terminal-safe.
class TerminalSafeSink : public spdlog::sinks::sink {
 public:
  explicit TerminalSafeSink(std::shared_ptr<spdlog::sinks::sink> inner) : inner_(std::move(inner)) {}
  void log(const spdlog::details::log_msg& msg) override {
    const std::string safe = terminal_safe(std::string_view(msg.payload.data(), msg.payload.size()));
    spdlog::details::log_msg copy = msg;
    copy.payload = safe;
    inner_->log(copy);
  }
  void flush() override { inner_->flush(); }
  void set_pattern(const std::string& pattern) override { inner_->set_pattern(pattern); }
  void set_formatter(std::unique_ptr<spdlog::formatter> f) override { inner_->set_formatter(std::move(f)); }

 private:
  std::shared_ptr<spdlog::sinks::sink> inner_;
};

}  // namespace nrtrack::cli

namespace {

int run_app(int argc, char** argv) {
  using namespace nrtrack::cli;
  // Logs go to stderr so stdout stays clean for tables and JSON.
  // Every message passes terminal_safe: names, cells and arguments from outside can hold ESC,
  // BEL or invalid UTF-8, and none of it reaches the terminal raw.
  auto sink = std::make_shared<TerminalSafeSink>(std::make_shared<spdlog::sinks::stderr_color_sink_mt>());
  auto logger = std::make_shared<spdlog::logger>("nrtrack", sink);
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
    refuse_empty_values(app);
    if (globals.quiet) spdlog::set_level(spdlog::level::err);
    else if (globals.verbose >= 2) spdlog::set_level(spdlog::level::trace);
    else if (globals.verbose == 1) spdlog::set_level(spdlog::level::debug);
    else spdlog::set_level(spdlog::level::info);
  });

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);  // --help: the help on stdout, exit 0
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // Bad command lines are bad input like any other: one error line, exit 2.
    spdlog::error("{}", parse_error_text(app, e, argc, argv));
    return exit_code(nrtrack::ErrorKind::kBadInput);
  } catch (const nrtrack::plugins::PluginError& e) {
    // A plugin call that failed (f, a Jacobian, a period): the run failed. Where a plugin refuses
    // what the user gave, resolve.cpp says so as bad input.
    spdlog::error("{}", e.what());
    return exit_code(nrtrack::ErrorKind::kRunFailed);
  } catch (const nrtrack::Error& e) {
    // The one place an error's kind becomes the exit code (README, "Exit codes").
    spdlog::error("{}", e.what());
    return exit_code(e.kind);
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return exit_code(nrtrack::ErrorKind::kRunFailed);
  } catch (...) {
    spdlog::error("unknown failure");
    return exit_code(nrtrack::ErrorKind::kRunFailed);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace nrtrack::cli;
  guard_stdout();
  const int code = run_app(argc, argv);
  // A table or JSON that did not reach its destination is an output failure, not a success.
  if (!flush_stdout()) {
    spdlog::error("cannot write to standard output: {}", std::strerror(errno));
    return code ? code : exit_code(nrtrack::ErrorKind::kOutput);
  }
  return code;
}
