// SPDX-License-Identifier: BSD-3-Clause
// c_toolchain.cpp — see c_toolchain.hpp.
#include "c_toolchain.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace codegen_test {

CommandOutput run(const std::string& command) {
  CommandOutput out;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return out;
  std::array<char, 4096> buf{};
  size_t n = 0;
  while ((n = std::fread(buf.data(), 1, buf.size(), pipe)) > 0) out.text.append(buf.data(), n);
  const int status = pclose(pipe);
  out.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return out;
}

std::string fresh_folder(const std::string& name) {
  const auto dir = std::filesystem::path(NRTRACK_BINARY_DIR) / "tests" / "codegen_work" / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_text(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

std::string c_compiler() {
#ifdef NRTRACK_C_COMPILER
  return NRTRACK_C_COMPILER;
#else
  return "cc";
#endif
}

bool sanitizers_work() {
  static const bool works = [] {
    // One folder per process: ctest runs the tests of this binary in parallel processes.
    const std::string dir = fresh_folder("sanitizer_probe_" + std::to_string(::getpid()));
    write_text(dir + "/probe.c", "int main(void) { return 0; }\n");
    const auto r = run(c_compiler() + " -fsanitize=address,undefined -o " + dir + "/probe " + dir +
                       "/probe.c && " + dir + "/probe");
    std::filesystem::remove_all(dir);
    return r.code == 0;
  }();
  return works;
}

std::string strict_warnings(bool single_precision) {
  // -Wdouble-promotion catches any silent double arithmetic in float code, which would be
  // software-emulated on a single-precision FPU.
  return std::string("-pedantic -Wall -Wextra -Werror") + (single_precision ? " -Wdouble-promotion" : "");
}

std::string strict_c_flags(bool single_precision) {
  return "-std=c99 -O2 " + strict_warnings(single_precision);
}

std::string compile_objects(const std::string& dir, const std::vector<std::string>& sources,
                            bool single_precision) {
  std::string log;
  for (const auto& src : sources) {
    const auto r = run(c_compiler() + " " + strict_c_flags(single_precision) + " -c " + dir + "/" +
                       src + " -o " + dir + "/" + src + ".o");
    if (r.code != 0) log += src + ":\n" + r.text;
  }
  return log;
}

namespace {

// nm's "type name" pairs of an object.
std::vector<std::pair<char, std::string>> symbols(const std::string& object) {
  std::vector<std::pair<char, std::string>> out;
  std::istringstream lines(run("nm " + object).text);
  std::string line;
  while (std::getline(lines, line)) {
    std::istringstream words(line);
    std::vector<std::string> w;
    std::string word;
    while (words >> word) w.push_back(word);
    if (w.size() >= 2 && w[w.size() - 2].size() == 1) out.emplace_back(w[w.size() - 2][0], w.back());
  }
  return out;
}

}  // namespace

std::vector<std::string> heap_calls(const std::string& object) {
  std::vector<std::string> out;
  for (const auto& [type, name] : symbols(object))
    for (const char* heap : {"malloc", "calloc", "realloc", "free", "aligned_alloc", "posix_memalign"})
      if (name == heap) out.push_back(name);
  return out;
}

std::vector<std::string> writable_data(const std::string& object) {
  std::vector<std::string> out;
  for (const auto& [type, name] : symbols(object))
    if (type == 'B' || type == 'b' || type == 'D' || type == 'd' || type == 'C')
      out.push_back(std::string(1, type) + " " + name);
  return out;
}

CommandOutput build_and_run(const std::string& dir, const std::string& program,
                            const std::vector<std::string>& sources, const std::string& include_dir) {
  std::string files = dir + "/" + program;
  for (const auto& s : sources) files += " " + include_dir + "/" + s;
  const std::string sanitize =
      sanitizers_work() ? " -fsanitize=address,undefined -fno-sanitize-recover=all" : "";
  const auto built = run(c_compiler() + " -std=c99 -Wall -Werror -O2" + sanitize + " -I" +
                         include_dir + " -o " + dir + "/check " + files + " -lm");
  if (built.code != 0) return {built.code == 0 ? 1 : built.code, "build failed:\n" + built.text};
  return run(dir + "/check");
}

std::map<std::string, std::vector<double>> parse_named_numbers(const std::string& text) {
  std::map<std::string, std::vector<double>> out;
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    std::istringstream words(line);
    std::string name;
    if (!(words >> name)) continue;
    std::vector<double> values;
    std::string w;
    while (words >> w) values.push_back(std::strtod(w.c_str(), nullptr));
    out[name] = values;
  }
  return out;
}

CommandOutput nrtrack(const std::string& args) {
  return run(std::string(NRTRACK_BINARY_DIR) + "/bin/nrtrack " + args);
}

std::string missing_tool(const std::vector<std::pair<std::string, std::string>>& tools) {
  for (const auto& [program, package] : tools)
    if (run("command -v " + program + " >/dev/null").code != 0)
      return "needs " + program + " (Debian package " + package + ")";
  return "";
}

double number_after(const std::string& text, const std::string& key) {
  const auto at = text.find(key);
  if (at == std::string::npos) return -1;
  return std::strtod(text.c_str() + at + key.size(), nullptr);
}

std::string c_doubles(const std::vector<double>& v) {
  std::string s = "{";
  char buf[40];
  for (size_t i = 0; i < v.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%.17g", v[i]);
    s += (i ? ", " : "") + std::string(buf);
  }
  return s + "}";
}

}  // namespace codegen_test
