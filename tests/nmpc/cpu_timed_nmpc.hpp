// SPDX-License-Identifier: BSD-3-Clause
// cpu_timed_nmpc.hpp — the nmpc controller built in-process and wrapped so each step() also
// records its thread CPU time. On a shared 2-core machine wall-clock percentiles mostly measure
// the scheduler (a 100 us solve preempted for a 4 ms slice); CPU time measures the solver. The
// wrapper is handed to the real simulator through the same C ABI a plugin exports.
#pragma once

#include <nmpc_controller.hpp>
#include <nmpc_schema.hpp>

#include <nrtrack/plugin_loader/registry.hpp>
#include <nrtrack/sdk/controller.hpp>

#include <ctime>
#include <memory>
#include <vector>

namespace nrtrack::test {

// Where the CPU times go (reserved by the caller, so step() does not allocate).
inline std::vector<double>& cpu_times_us() {
  static std::vector<double> v;
  return v;
}

class CpuTimedNmpc {
 public:
  CpuTimedNmpc(const sdk::Params& p, const sdk::Vehicle& v) : c_(p, v) {}
  double period() const { return c_.period(); }
  void reset(double t, const double* x, const double* u0) { c_.reset(t, x, u0); }
  void step(double t, const double* x, const sdk::Reference& ref, double* u) {
    timespec a{}, b{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &a);
    c_.step(t, x, ref, u);
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &b);
    auto& sink = cpu_times_us();
    if (sink.size() < sink.capacity())
      sink.push_back(1e6 * (b.tv_sec - a.tv_sec) + 1e-3 * (b.tv_nsec - a.tv_nsec));
  }
  void input_limits(double* lo, double* hi) const { c_.input_limits(lo, hi); }
  int counters(nrtrack_counter* out, int max) const { return c_.counters(out, max); }

 private:
  nmpc::NmpcController c_;
};

// A LoadedPlugin for CpuTimedNmpc, as if dlopen'ed.
inline const plugins::LoadedPlugin& cpu_timed_nmpc_plugin() {
  using Adapter = sdk::ControllerAdapter<CpuTimedNmpc>;
  static const plugins::LoadedPlugin loaded = [] {
    Adapter::specs() = nmpc::kSchema;
    Adapter::spec_count() = nmpc::kSchemaSize;
    static const nrtrack_plugin desc{NRTRACK_ABI_VERSION, sizeof(nrtrack_plugin),
                                     NRTRACK_KIND_CONTROLLER, "nmpc", "in-process",
                                     "nmpc with CPU timing", nmpc::kSchema, nmpc::kSchemaSize,
                                     nullptr, nullptr, "*", Adapter::vtable(), nullptr, 0};
    plugins::LoadedPlugin p;
    p.desc = &desc;
    p.path = "(in-process)";
    // The loader hands instances a host-layout copy of the vtable; built in this binary, the
    // adapter's own table is that layout already (not owned: it is static).
    p.controller_vt = std::shared_ptr<const nrtrack_controller_vtable>(Adapter::vtable(), [](const auto*) {});
    return p;
  }();
  return loaded;
}

}  // namespace nrtrack::test
