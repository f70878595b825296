// SPDX-License-Identifier: BSD-3-Clause
// pil_controller.cpp — see pil_controller.hpp. The protocol (docs/codegen.md):
//   process, once:  NRTRACK-PIL 1 <name> NX NU NY PERIOD_S LEAD_S USES_RDOT UNIT
//   nrtrack:        R u0...                    process: R rc
//   nrtrack:        S t x... r... rdot...      process: U rc count u...
// rc as the generated step returns it: 0 ok, 16 ok and clamped; else a failure.
// Numbers go out as the shortest text that reads back to the same double (std::to_chars), so
// the process sees exactly the simulator's values, as %.17g would give them.
#include "pil_controller.hpp"

#include "pil_process.hpp"
#include "failure.hpp"
#include "terminal_text.hpp"

#include <nrtrack/runlog/number_text.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <vector>

namespace nrtrack::cli {

namespace {

constexpr int kProtocolVersion = 1;
// The generated step's results (libs/codegen's <prefix>nr.h, the nr core's codes).
constexpr int64_t kOk = 0, kClamped = 16;

bool succeeded(int64_t rc) { return rc == kOk || rc == kClamped; }

const char* step_failure(int64_t rc) {
  switch (rc) {
    case 1: return "the PIL step returned 1: the new command is not finite";
    case 2: return "the PIL step returned 2: the measured state is not finite";
    case 4: return "the PIL step returned 4: the reference is not finite";
    default: return "the PIL step returned an unknown code";
  }
}
// Text of a line shown in a message: escaped, and short enough for one error line.
constexpr size_t kShownBytes = 160;

std::string shown(std::string_view line) { return "'" + terminal_safe(line, kShownBytes) + "'"; }

// The next word of `line` from `at` on (words are separated by spaces or tabs); empty at the end.
std::string_view next_word(std::string_view line, size_t& at) {
  const size_t begin = line.find_first_not_of(" \t", at);
  if (begin == std::string_view::npos) {
    at = line.size();
    return {};
  }
  at = std::min(line.find_first_of(" \t", begin), line.size());
  return line.substr(begin, at - begin);
}

bool next_int(std::string_view line, size_t& at, int64_t& v) { return runlog::parse_int64(next_word(line, at), v); }
bool next_double(std::string_view line, size_t& at, double& v) { return runlog::parse_double(next_word(line, at), v); }
bool at_end(std::string_view line, size_t at) { return next_word(line, at).empty(); }

// A name or unit word: letters, digits and _ . / - (nothing a terminal or a CSV could misread).
bool is_word(std::string_view w) {
  return !w.empty() && w.size() <= 64 && std::all_of(w.begin(), w.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
           c == '.' || c == '/' || c == '-';
  });
}

void append_numbers(std::string& out, const double* v, int n) {
  for (int i = 0; i < n; ++i) {
    out += ' ';
    runlog::append_number(out, v[i]);
  }
}

// The in-process controller's callbacks get a Link as `self`; PilController::PilController
// hands its Link to create() through this slot (a running process is no parameter value).
thread_local PilController::Link* g_adopt = nullptr;

}  // namespace

struct PilController::Link {
  Link(const std::string& command, double timeout) : process(command, timeout), timeout_s(timeout) {}

  PilProcess process;
  double timeout_s;
  PilHello hello;
  std::vector<double> r, rdot;
  std::string request;  // one R or S line; its capacity reserved for the longest numbers once
  std::vector<uint64_t> counts;  // every step's, reserved for the run
  uint64_t last_count = 0;
  double clamped = 0;  // steps the process reported as clamped into its limits (rc 16)

  // "line 12: ..." for the line just read.
  std::string at_line(const std::string& what) const {
    return "line " + std::to_string(process.lines_read()) + ": " + what;
  }

  void reset(const double* u0) {
    request = "R";
    if (u0) append_numbers(request, u0, hello.nu);
    request += '\n';
    process.send(request);
    const std::string_view line = process.read_line(timeout_s);
    size_t at = 0;
    int64_t rc = -1;
    if (next_word(line, at) != "R" || !next_int(line, at, rc) || !at_end(line, at))
      throw PilProcessError{at_line("expected 'R rc' (the reply to a reset), got " + shown(line))};
    if (!succeeded(rc))
      throw PilProcessError{at_line("the PIL process refused the reset (" + shown(line) +
                                    (rc == 5 ? ": the initial input is not finite)" : ")"))};
  }

  // One step; false with `error` set when the process's step failed (its rc) — the protocol
  // itself failing throws.
  bool step(double t, const double* x, const nrtrack_reference& ref, double* u, std::string_view& error) {
    std::fill(rdot.begin(), rdot.end(), 0.0);
    if (ref.sample(ref.ctx, t + hello.lead_s, r.data(), hello.uses_rdot ? rdot.data() : nullptr, nullptr) != 0) {
      error = "the reference could not be sampled at the lookahead time";
      return false;
    }
    request = "S";  // within the reserved capacity: no allocation
    append_numbers(request, &t, 1);
    append_numbers(request, x, hello.nx);
    append_numbers(request, r.data(), hello.ny);
    append_numbers(request, rdot.data(), hello.ny);
    request += '\n';
    process.send(request);

    const std::string_view line = process.read_line(timeout_s);
    size_t at = 0;
    int64_t rc = -1, count = -1;
    bool ok = next_word(line, at) == "U" && next_int(line, at, rc) && next_int(line, at, count) && count >= 0;
    for (int i = 0; ok && i < hello.nu; ++i) ok = next_double(line, at, u[i]);
    if (!ok || !at_end(line, at))
      throw PilProcessError{at_line("expected 'U rc count' and " + std::to_string(hello.nu) +
                                    " inputs (the reply to a step), got " + shown(line))};
    last_count = static_cast<uint64_t>(count);
    if (counts.size() < counts.capacity()) counts.push_back(last_count);  // reserved: no allocation
    if (!succeeded(rc)) {
      error = step_failure(rc);
      return false;
    }
    clamped += rc == kClamped ? 1 : 0;
    // A NaN command reported as a success is the PIL program's failure, not the plant's.
    for (int i = 0; i < hello.nu; ++i)
      if (!std::isfinite(u[i]))
        throw PilProcessError{at_line("the PIL process sent a non-finite command (u[" + std::to_string(i) +
                                      "] in " + shown(line) + ")")};
    return true;
  }
};

namespace {

using Link = PilController::Link;

// Protocol failures end the process at once; the message goes to the simulator's report.
int failed(Link* link, const std::string& message, nrtrack_error* err) {
  link->process.kill_now();
  if (err) std::snprintf(err->message, sizeof err->message, "pil process: %s", message.c_str());
  return 1;
}

void* pil_create(const nrtrack_param_value*, const nrtrack_vehicle_model*, nrtrack_error*) {
  return std::exchange(g_adopt, nullptr);
}
void pil_destroy(void* self) { delete static_cast<Link*>(self); }
double pil_period(void* self) { return static_cast<Link*>(self)->hello.period_s; }
int pil_reset(void* self, double, const double*, const double* u0, nrtrack_error* err) {
  auto* link = static_cast<Link*>(self);
  try {
    link->reset(u0);
    return 0;
  } catch (const PilProcessError& e) {
    return failed(link, e.message, err);
  }
}
int pil_step(void* self, double t, const double* x, const nrtrack_reference* ref, double* u,
             nrtrack_error* err) {
  auto* link = static_cast<Link*>(self);
  try {
    std::string_view error;
    if (link->step(t, x, *ref, u, error)) return 0;
    if (err) std::snprintf(err->message, sizeof err->message, "%.*s", static_cast<int>(error.size()), error.data());
    return 1;
  } catch (const PilProcessError& e) {
    return failed(link, e.message, err);
  }
}
// The protocol carries no limits: the plant's apply (the simulator takes the narrower).
int pil_input_limits(void* self, double* lo, double* hi) {
  for (int i = 0; i < static_cast<Link*>(self)->hello.nu; ++i) {
    lo[i] = -std::numeric_limits<double>::infinity();
    hi[i] = std::numeric_limits<double>::infinity();
  }
  return 0;
}
// As the nr plugin counts them; the process's other counters stay on its side of the protocol.
int pil_counters(void* self, nrtrack_counter* out, int max) {
  if (max > 0) out[0] = {"clamped", static_cast<Link*>(self)->clamped};
  return 1;
}

const nrtrack_controller_vtable kPilVtable{sizeof(nrtrack_controller_vtable), &pil_create, &pil_destroy,
                                           &pil_period, &pil_reset, &pil_step, &pil_input_limits,
                                           &pil_counters};

// The hello line, checked word by word; garbage throws (exit 1), another vehicle's or protocol's
// process fails with exit 2.
PilHello read_hello(PilProcess& process, double timeout_s, const plugins::Vehicle& model) {
  const std::string_view line = process.read_line(timeout_s);
  std::vector<std::string_view> w;
  for (size_t at = 0; !at_end(line, at);) w.push_back(next_word(line, at));
  const std::string expected = "expected the hello 'NRTRACK-PIL 1 <name> NX NU NY PERIOD_S LEAD_S USES_RDOT UNIT'";
  if (w.size() < 2 || w[0] != "NRTRACK-PIL")
    throw Failure("pil process: line 1: " + expected + ", got " + shown(line), kRunFailed);
  int64_t version = 0;
  if (!runlog::parse_int64(w[1], version) || version != kProtocolVersion)
    throw Failure("pil process: line 1: protocol version " + shown(w[1]) + "; nrtrack speaks " +
                  std::to_string(kProtocolVersion) + " (regenerate the PIL program with this nrtrack)");
  PilHello h;
  int64_t nx = 0, nu = 0, ny = 0, rdot = -1;
  const bool ok = w.size() == 10 && is_word(w[2]) && runlog::parse_int64(w[3], nx) &&
                  runlog::parse_int64(w[4], nu) && runlog::parse_int64(w[5], ny) &&
                  runlog::parse_double(w[6], h.period_s) && runlog::parse_double(w[7], h.lead_s) &&
                  runlog::parse_int64(w[8], rdot) && is_word(w[9]) && nx > 0 && nu > 0 && ny > 0 &&
                  nx <= 1000 && nu <= 1000 && ny <= 1000 && h.period_s > 0 && std::isfinite(h.period_s) &&
                  h.lead_s >= 0 && std::isfinite(h.lead_s) && (rdot == 0 || rdot == 1);
  if (!ok) throw Failure("pil process: line 1: " + expected + ", got " + shown(line), kRunFailed);
  h.name = std::string(w[2]);
  h.unit = std::string(w[9]);
  h.uses_rdot = rdot == 1;
  h.nx = static_cast<int>(nx);
  h.nu = static_cast<int>(nu);
  h.ny = static_cast<int>(ny);
  if (h.nx != model.nx() || h.nu != model.nu() || h.ny != model.ny())
    throw Failure("pil process '" + h.name + "' is for " + std::to_string(h.nx) + " states, " +
                  std::to_string(h.nu) + " inputs and " + std::to_string(h.ny) + " outputs; vehicle '" +
                  model.name() + "' has " + std::to_string(model.nx()) + ", " + std::to_string(model.nu()) +
                  " and " + std::to_string(model.ny()));
  return h;
}

}  // namespace

PilController::PilController(const std::string& command, double timeout_s, const plugins::Vehicle& model) {
  std::unique_ptr<Link> link;
  try {
    link = std::make_unique<Link>(command, timeout_s);
    link->hello = read_hello(link->process, timeout_s, model);
  } catch (const PilProcessError& e) {
    throw Failure("pil process: " + e.message, kRunFailed);
  } catch (const Failure&) {
    if (link) link->process.kill_now();
    throw;
  }
  const PilHello& h = link->hello;
  link->r.assign(h.ny, 0.0);
  link->rdot.assign(h.ny, 0.0);
  // 'S', then t, x, r, rdot: each at most 24 characters and a space; the line break.
  link->request.reserve(2 + static_cast<size_t>(1 + h.nx + 2 * h.ny) * 26);
  nrtrack_plugin desc{};  // only what a controller instance reads: its name and vehicles
  desc.abi_version = NRTRACK_ABI_VERSION;
  desc.struct_size = sizeof(nrtrack_plugin);
  desc.kind = NRTRACK_KIND_CONTROLLER;
  desc.name = h.name.c_str();
  desc.supported_vehicles = "*";
  desc.controller_vt = &kPilVtable;
  plugins::LoadedPlugin plugin;
  plugin.desc = &desc;
  plugin.path = command;
  // Static: the controller keeps the table's address for its whole life.
  static const auto shared_vtable = std::shared_ptr<const nrtrack_controller_vtable>(&kPilVtable, [](auto*) {});
  plugin.controller_vt = shared_vtable;
  g_adopt = link.get();
  controller_.emplace(plugin, nullptr, model);
  link_ = link.release();  // the controller's instance now
}

PilController::~PilController() = default;
PilController::PilController(PilController&& o) noexcept
    : link_(std::exchange(o.link_, nullptr)), controller_(std::move(o.controller_)) {
  o.controller_.reset();
}

const PilHello& PilController::hello() const { return link_->hello; }
void PilController::reserve(size_t steps) { link_->counts.reserve(steps); }
uint64_t PilController::last_count() const { return link_->last_count; }

PilCounts PilController::counts() const {
  PilCounts c;
  std::vector<uint64_t> v = link_->counts;
  c.samples = v.size();
  if (v.empty()) return c;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  c.median = n % 2 ? static_cast<double>(v[n / 2]) : 0.5 * (static_cast<double>(v[n / 2 - 1]) + static_cast<double>(v[n / 2]));
  c.max = static_cast<double>(v.back());
  double sum = 0;
  for (uint64_t x : v) sum += static_cast<double>(x);
  c.mean = sum / static_cast<double>(n);
  return c;
}

}  // namespace nrtrack::cli
