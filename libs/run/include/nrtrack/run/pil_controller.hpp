// SPDX-License-Identifier: BSD-3-Clause
// pil_controller.hpp — `simulate --pil COMMAND`: any process speaking the processor-in-the-loop
// line protocol (docs/codegen.md) is a run's controller. It is presented to the simulator as a
// plugin controller (an in-process controller vtable), so the closed loop has no special case.
#pragma once

#include <nrtrack/plugin_loader/instances.hpp>

#include <cmath>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

namespace nrtrack::cli {

// The process's hello line: NRTRACK-PIL 1 <name> NX NU NY PERIOD_S LEAD_S USES_RDOT UNIT.
struct PilHello {
  std::string name;  // the controller's name (the generated pil: <prefix>nr)
  int nx = 0, nu = 0, ny = 0;
  double period_s = 0, lead_s = 0;  // control period; the reference is sampled at t + lead_s
  bool uses_rdot = false;           // whether the reference rate is sent (zeros otherwise)
  std::string unit;                 // of the counts: "ns", "cycles", "instructions", ...
};

// What the steps' counts came to.
struct PilCounts {
  size_t samples = 0;
  double median = NAN, mean = NAN, max = NAN;  // in PilHello::unit; NaN over no step
};

class PilController {
 public:
  // Starts `command` (/bin/sh -c), reads its hello and checks it against `model`. `timeout_s`
  // bounds every line the process owes (the hello included). Throws Failure: exit 2 when the
  // process is for another vehicle or protocol version, exit 1 when it cannot be started, ends
  // or writes something else than a hello line.
  PilController(const std::string& command, double timeout_s, const plugins::Vehicle& model);
  ~PilController();
  PilController(PilController&&) noexcept;
  PilController& operator=(PilController&&) = delete;

  // The controller the simulator steps; each step is one S/U exchange with the process.
  plugins::Controller& controller() { return *controller_; }
  const PilHello& hello() const;
  // Room for the counts of `steps` steps, so recording them during the run does not allocate.
  void reserve(size_t steps);
  // The last step's count, in hello().unit.
  uint64_t last_count() const;
  PilCounts counts() const;

  struct Link;  // the process and its buffers (pil_controller.cpp)

 private:
  Link* link_ = nullptr;  // owned by controller_ (its instance, destroyed with it)
  std::optional<plugins::Controller> controller_;
};

}  // namespace nrtrack::cli
