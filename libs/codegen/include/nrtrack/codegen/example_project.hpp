// nrtrack/codegen/example_project.hpp — what turns the generated files into a runnable folder:
// an example main.c, a CMakeLists.txt and a Makefile.
#pragma once

#include <nrtrack/codegen/code_names.hpp>
#include <nrtrack/codegen/generated_file.hpp>
#include <nrtrack/codegen/nr_settings.hpp>

#include <string>
#include <vector>

namespace nrtrack::codegen {

// With the controller: a closed loop of the generated model and NR step on a 1 m step of the
// first output, printing the response and the measured time per step.
GeneratedFile example_main_nr(const NrSettings& settings, const CodeNames& names);
// Model only: f and the Jacobians at the vehicle's rest point, and their measured times.
GeneratedFile example_main_model(const std::vector<double>& rest_state,
                                 const std::vector<double>& rest_input, const CodeNames& names);

// CMakeLists.txt and Makefile building `sources` (.c files) and main.c with -lm.
GeneratedFile cmake_lists(const std::vector<std::string>& sources, const CodeNames& names);
GeneratedFile makefile(const std::vector<std::string>& sources);

}  // namespace nrtrack::codegen
