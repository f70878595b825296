// SPDX-License-Identifier: BSD-3-Clause
// allocation_counter.hpp — counts heap allocations inside a window, for the tests that check a
// control-loop function (a controller's step, a trajectory's sample) never allocates.
//
// Linking nrtrack_allocation_counter replaces every form of the global operator new/delete of
// that test binary (scalar, array, aligned) with malloc/free-based versions that count while a
// window is open. One window at a time.
#pragma once

namespace allocation_counter {

class Window {
 public:
  Window();   // opens the window, counting from zero
  ~Window();  // closes it if still open
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;

  long close();  // stops counting; returns the allocations made while open
};

}  // namespace allocation_counter
