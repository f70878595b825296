// SPDX-License-Identifier: BSD-3-Clause
// cmd_codegen.cpp — `nrtrack codegen`: self-contained C99 of a vehicle model (and the NR
// controller) for fixed-size embedded targets, generated from the model's one templated
// definition (docs/codegen.md).
#include "subcommand.hpp"
#include "generated_folder.hpp"
#include <nrtrack/run/resolve.hpp>
#include <nrtrack/run/terminal_text.hpp>

#include <nrtrack/codegen/example_project.hpp>
#include <nrtrack/codegen/in_the_loop.hpp>
#include <nrtrack/codegen/model_code.hpp>
#include <nrtrack/codegen/nr_code.hpp>
#include <nrtrack/codegen/parameter_lines.hpp>
#include <nrtrack/codegen/target.hpp>
#include <nrtrack/codegen/target_files.hpp>

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>

namespace nrtrack::cli {
namespace {

namespace fs = std::filesystem;

struct CodegenOptions {
  std::string vehicle = "blimp";  // every command's default vehicle
  std::vector<std::string> vehicle_sets;
  std::string controller;  // empty: the model only (unless --config names a controller)
  std::string config;
  std::vector<std::string> sets;
  bool single = false;
  bool double_precision = false;
  std::string prefix;  // empty: "<vehicle plugin>_"
  std::string target = "host";
  std::string out;
  bool force = false;  // overwrite files in --out that codegen did not write
};

int count_lines(const std::string& text) {
  return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

// The model's numbers are folded from the instance's parameters: its header says which.
void record_vehicle_parameters(const CodegenOptions& o, const VehicleSetup& vehicle,
                               const codegen::CodeNames& names, codegen::GeneratedFiles& files) {
  std::string origin = vehicle.config_path.empty()
                           ? "defaults"
                           : fs::path(vehicle.config_path).filename().string();
  for (std::size_t i = 0; i < o.vehicle_sets.size(); ++i)
    origin += (i ? ", " : " with --vehicle-set ") + o.vehicle_sets[i];
  for (auto& f : files)
    if (f.name == names.prefix + "model.h")
      f = codegen::with_parameter_comment(
          std::move(f),
          "Vehicle parameters (" + vehicle.vehicle.name() + " plugin, " + origin +
              "); every numeric constant of " + names.prefix +
              "model.c is folded from these, in double, and rounded once:",
          codegen::parameter_lines(vehicle.params));
}

// What builds, runs and measures the code on the target: the step counter, the Cortex-M4's
// start-up and memory map, the stack report, the build files.
void add_project_files(codegen::Target target, bool controller, const codegen::CodeNames& names,
                       codegen::GeneratedFiles& files) {
  files.push_back(codegen::counter_header(target, names));
  if (target == codegen::Target::kCortexM4)
    for (auto& f : codegen::bare_metal_files(names)) files.push_back(std::move(f));
  files.push_back(codegen::stack_usage_script());
  if (target == codegen::Target::kHost) files.push_back(codegen::cmake_lists(files, names, controller));
  files.push_back(codegen::makefile(files, names, target, controller));
}

// The NR controller's files, configured exactly as `simulate` would configure the plugin.
void add_controller(const plugins::Registry& registry, const CodegenOptions& o,
                    const VehicleSetup& vehicle, const std::vector<double>& rest_x,
                    const std::vector<double>& rest_u, const codegen::CodeNames& names,
                    codegen::Target target, bool quiet, codegen::GeneratedFiles& files) {
  if (!o.controller.empty() && o.controller != "nr")
    throw Failure("codegen generates the nr controller only, not '" + o.controller + "'");
  // Creating the controller runs the plugin's own checks, with file and line in the errors.
  ControllerSetup setup = make_controller(registry, o.controller.empty() ? "nr" : o.controller,
                                          o.config, o.sets, vehicle);
  if (setup.controller.name() != "nr")
    throw Failure(o.config + ": codegen generates the nr controller only, not '" +
                  setup.controller.name() + "'");
  codegen::NrSettings settings;
  try {
    settings = codegen::nr_settings(setup.params, vehicle.vehicle.model(), rest_x, rest_u);
  } catch (const codegen::CodegenError& e) {
    if (!e.key.empty()) throw Failure(setup.params.origin(e.key) + ": " + e.what(), e.kind, e.key);
    throw;
  }
  settings.vehicle = vehicle.vehicle.name();
  // The file's name, not its path: the same config gives the same bytes on every machine.
  settings.source = setup.config_path.empty()
                        ? "the nr plugin's defaults"
                        : fs::path(setup.config_path).filename().string();
  for (std::size_t i = 0; i < o.sets.size(); ++i)
    settings.source += (i ? ", " : " with --set ") + o.sets[i];
  settings.vehicle_parameters = codegen::parameter_lines(vehicle.params);
  settings.controller_parameters = codegen::parameter_lines(setup.params);
  if (!quiet)
    for (const auto& note : settings.notes) spdlog::warn("{}", note);
  files.push_back(codegen::nr_header(settings, names));
  files.push_back(codegen::nr_source(settings, names));
  // The algorithm itself: the C core the nr plugin runs, as it ships it.
  const plugins::LoadedPlugin& nr = registry.find(NRTRACK_KIND_CONTROLLER, "nr");
  for (const char* core : {"nr_core.h", "nr_core.c"}) {
    const plugins::ShippedFile* f = nr.shipped(std::string("core/") + core);
    if (!f)
      throw Failure("the nr plugin (" + terminal_safe(nr.path) + ") ships no core/" + core +
                    "; rebuild it against this nrtrack");
    files.push_back({core, f->text, true});
  }
  files.push_back(codegen::example_main_nr(settings, names));
  files.push_back(codegen::pil_main(settings, names));
  if (target == codegen::Target::kHost) {  // software in the loop: a plugin nrtrack loads
    files.push_back(codegen::plugin_adapter(settings, names));
    files.push_back(codegen::abi_header());
  }
}

// Every file of the folder, in memory, for these names. `quiet`: no warnings (a probe).
codegen::GeneratedFiles generate(const plugins::Registry& registry, const CodegenOptions& o,
                                 const VehicleSetup& vehicle, const codegen::CodeNames& names,
                                 codegen::Target target, bool quiet) {
  const auto& v = vehicle.vehicle;
  codegen::GeneratedFiles files = codegen::model_code(v.model(), v.name(), names);
  record_vehicle_parameters(o, vehicle, names, files);

  // The rest point at outputs 0: where reset starts without a u0, and the example begins.
  std::vector<double> y0(static_cast<std::size_t>(v.ny()), 0.0), rest_x(v.nx()), rest_u(v.nu());
  v.equilibrium(y0.data(), rest_x.data(), rest_u.data());

  const bool controller = !o.controller.empty() || !o.config.empty() || !o.sets.empty();
  if (controller) {
    add_controller(registry, o, vehicle, rest_x, rest_u, names, target, quiet, files);
  } else {
    files.push_back(codegen::example_main_model(rest_x, rest_u, names));
  }
  add_project_files(target, controller, names, files);
  codegen::stamp(files, NRTRACK_VERSION);
  return files;
}

// A prefix names the library's files and symbols only: one that would make a name of the
// fixed files' (main.c, nrtrack_sincosf, ...) is refused, by the rule of codegen::prefix_clash
// on this very request generated with the probe prefix.
void check_prefix_is_free(const plugins::Registry& registry, const CodegenOptions& o,
                          const VehicleSetup& vehicle, const codegen::CodeNames& names,
                          codegen::Target target) {
  const auto probe_names = codegen::CodeNames::make(codegen::kProbePrefix, o.single);
  const auto probe = generate(registry, o, vehicle, probe_names, target, true);
  if (const std::string clash = codegen::prefix_clash(probe, names.prefix); !clash.empty())
    throw Failure("--prefix " + names.prefix + ": " + clash + "; choose another prefix");
}

void run(const CodegenOptions& o, const Globals& g) {
  auto registry = open_registry(g);
  VehicleSetup vehicle = make_vehicle(*registry, o.vehicle, o.vehicle_sets);
  const auto& v = vehicle.vehicle;

  const codegen::Target target = codegen::parse_target(o.target);
  const codegen::CodeNames names =
      codegen::CodeNames::make(o.prefix.empty() ? v.name() + "_" : o.prefix, o.single);
  const codegen::GeneratedFiles files = generate(*registry, o, vehicle, names, target, false);
  check_prefix_is_free(*registry, o, vehicle, names, target);

  // Every file is generated before any is written; then all of them or none.
  const FolderWrite written = write_generated_folder(o.out, files, o.force, "--out");

  std::printf("%s: %s C99 for %s, prefix '%s', in %s\n", v.name().c_str(),
              names.precision.single ? "float" : "double", codegen::target_name(target),
              names.prefix.c_str(), terminal_safe(o.out).c_str());
  for (const auto& f : files) std::printf("  %-20s %6d lines\n", f.name.c_str(), count_lines(f.text));
  for (const auto& n : written.removed) std::printf("  %-20s removed (the previous run's)\n", terminal_safe(n).c_str());
}

const Registration reg{"codegen", 60, [](CLI::App& parent, Globals& g) {
  auto o = std::make_shared<CodegenOptions>();
  auto* cmd = parent.add_subcommand(
      "codegen",
      "Generate self-contained C99 (no malloc, float or double) of a vehicle model, its exact "
      "Jacobians and the NR controller, for embedded targets");
  cmd->footer(
      "Writes <prefix>model.h/.c (f, jacobian, jvp), with --controller nr also <prefix>nr.h/.c "
      "(one NR step, parameters compiled in, state in a caller-owned struct), pil.c and, on the "
      "host, <prefix>nr_plugin.c; plus the self-test main.c and a Makefile for the target "
      "(make, make test, make size, make run-pil, make plugin). States and inputs keep the "
      "vehicle's order and SI units (docs/models.md; <prefix>nr.h lists them). See "
      "docs/codegen.md.");
  cmd->add_option("--vehicle", o->vehicle, "Vehicle plugin, installed config name or YAML file")
      ->capture_default_str();
  cmd->add_option("--vehicle-set", o->vehicle_sets,
                  "Override a vehicle model parameter (SI units), e.g. mass=1.6")
      ->type_name("KEY=VALUE");
  cmd->add_option("--controller", o->controller,
                  "Also generate this controller (only nr); default: the model only")
      ->type_name("NAME");
  cmd->add_option("--config", o->config,
                  "Controller config (implies --controller nr): an installed name "
                  "(nr-blimp-hardware) or a YAML file; default: the vehicle's nr config")
      ->type_name("NAME|FILE");
  cmd->add_option("--set", o->sets,
                  "Override a controller parameter (its units: Hz, s, 1/s, input units), e.g. "
                  "alpha=20,20,20,10")
      ->type_name("KEY=VALUE");
  auto* single = cmd->add_flag("--float", o->single, "Compute in float (sinf, cosf, ...)");
  auto* dbl = cmd->add_flag("--double", o->double_precision, "Compute in double (the default)");
  single->excludes(dbl);
  cmd->add_option("--prefix", o->prefix,
                  "Prefix of every generated symbol and library file name (default: '<vehicle>_'); "
                  "one that would clash with a fixed name (main.c, pil.c, nrtrack_sincos, ...) is refused")
      ->type_name("P");
  cmd->add_option("--target", o->target,
                  "Where the folder builds and runs: host (cc, plus the controller as an nrtrack "
                  "plugin), cortex-m4 (arm-none-eabi-gcc, QEMU mps2-an386) or aarch64 "
                  "(static, qemu-aarch64)")
      ->capture_default_str()
      ->type_name("T");
  cmd->add_option("--out", o->out,
                  "Folder to write into, created if missing: one generated project (main.c, "
                  "Makefile, ... keep their names; --prefix names the library). All files or none "
                  "are written; files of an earlier codegen there (listed in its .nrtrack-codegen) "
                  "are replaced or removed, any other file is left alone and never overwritten")
      ->required()
      ->type_name("DIR");
  cmd->add_flag("--force", o->force, "Overwrite files in --out that codegen did not write");
  cmd->callback([o, &g] { run(*o, g); });
}};

}  // namespace
}  // namespace nrtrack::cli
