// SPDX-License-Identifier: BSD-3-Clause
// c_toolchain.hpp — compile and run generated C from a test: the system C compiler, shell
// commands with their output, and a scratch folder per case.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace codegen_test {

struct CommandOutput {
  int code = -1;
  std::string text;  // stdout and stderr together
};

// Runs `command` through /bin/sh.
CommandOutput run(const std::string& command);

// An empty folder under the build tree's tests/ folder, created afresh.
std::string fresh_folder(const std::string& name);

std::string read_text(const std::string& path);
void write_text(const std::string& path, const std::string& text);

// The C compiler CMake found (falls back to cc).
std::string c_compiler();
// Whether that compiler can build and run a program with -fsanitize=address,undefined.
bool sanitizers_work();

// The warnings generated code must compile without (as errors), and the flags with them.
std::string strict_warnings(bool single_precision);
std::string strict_c_flags(bool single_precision);

// Compiles each of `sources` (in `dir`) to `dir`/<name>.o with strict_c_flags; returns the
// compiler's output when any fails, else empty.
std::string compile_objects(const std::string& dir, const std::vector<std::string>& sources,
                            bool single_precision);

// Symbols of an object file that break the embedded contract: heap functions it calls and
// writable data it defines (static const data is read-only and allowed).
std::vector<std::string> heap_calls(const std::string& object);
std::vector<std::string> writable_data(const std::string& object);

// Builds `program` (a .c in `dir`) with `sources` and `include_dir`, sanitised when the compiler
// can, and runs it. code != 0 means the build or the run failed; text says why.
CommandOutput build_and_run(const std::string& dir, const std::string& program,
                            const std::vector<std::string>& sources, const std::string& include_dir);

// Lines "name v1 v2 ..." of a program's output as name -> values.
std::map<std::string, std::vector<double>> parse_named_numbers(const std::string& text);

// `nrtrack ARGS`, the binary of this build tree.
CommandOutput nrtrack(const std::string& args);

// Empty when every program in `tools` (program -> the Debian package that provides it) is on
// PATH; else "needs PROGRAM (Debian package PACKAGE)" for the first one missing, for GTEST_SKIP.
std::string missing_tool(const std::vector<std::pair<std::string, std::string>>& tools);

// The number after `key` in `text` ("stack blimp_nr_step 1680 bytes" -> 1680), or -1.
double number_after(const std::string& text, const std::string& key);

// "{1.5, -2, ...}" with every double spelled exactly.
std::string c_doubles(const std::vector<double>& v);

}  // namespace codegen_test
