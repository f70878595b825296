// SPDX-License-Identifier: BSD-3-Clause
// nrtrack/codegen/example_project.hpp — what turns the generated files into a runnable folder:
// the self-test main.c, a CMakeLists.txt and a Makefile per target.
#pragma once

#include <nrtrack/codegen/code_names.hpp>
#include <nrtrack/codegen/generated_file.hpp>
#include <nrtrack/codegen/nr_settings.hpp>
#include <nrtrack/codegen/target.hpp>

#include <string>
#include <vector>

namespace nrtrack::codegen {

// With the controller: a closed loop of the generated model and NR step on a 1 m step of the
// first output, printing the response and the measured time per step.
GeneratedFile example_main_nr(const NrSettings& settings, const CodeNames& names);
// Model only: f and the Jacobians at the vehicle's rest point, and their measured times.
GeneratedFile example_main_model(const std::vector<double>& rest_state,
                                 const std::vector<double>& rest_input, const CodeNames& names);

// CMakeLists.txt (host: the library, the example and, with the controller, its plugin) and the
// Makefile of `target` (example, test, size; with the controller run-pil, and plugin on the
// host), building the library among `files` (GeneratedFile::library) with -lm.
GeneratedFile cmake_lists(const GeneratedFiles& files, const CodeNames& names, bool controller);
GeneratedFile makefile(const GeneratedFiles& files, const CodeNames& names, Target target,
                       bool controller);

// The file `make plugin` builds: lib + "nrtrack_<prefix>nr.so", as the plugin loader expects.
std::string plugin_file_name(const CodeNames& names);

}  // namespace nrtrack::codegen
