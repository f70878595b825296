// SPDX-License-Identifier: BSD-3-Clause
// pil_process.hpp — a child process spoken to in lines: `/bin/sh -c COMMAND` with its stdin and
// stdout on one socket of ours and its stderr on ours. For `simulate --pil` (pil_controller.hpp).
#pragma once

#include <sys/types.h>

#include <string>
#include <string_view>
#include <vector>

namespace nrtrack::cli {

// Talking to the child failed: no line in time, its output ended, it stopped reading. The
// message says what happened and, where known, how the child ended.
struct PilProcessError {
  std::string message;
};

class PilProcess {
 public:
  // Starts `command` under /bin/sh in a process group of its own, so ending it ends whatever it
  // started (make, QEMU, ...). `grace_s`: how long the destructor waits for it to exit after its
  // input is closed. Throws PilProcessError when it cannot be started.
  PilProcess(const std::string& command, double grace_s);
  PilProcess(const PilProcess&) = delete;
  PilProcess& operator=(const PilProcess&) = delete;
  // Closes the child's input (end of input ends a PIL program), waits up to `grace_s`, then
  // kills its group. The child is always reaped: no zombie.
  ~PilProcess();

  // Writes all of `text`. A child that has gone away is an error, never a SIGPIPE.
  void send(std::string_view text);
  // The next line the child writes, without its line break; valid until the next call. Throws
  // when none comes within `timeout_s`, the output ends, or the line does not fit the buffer.
  // No allocation on success.
  std::string_view read_line(double timeout_s);
  // Lines read so far (the first line is line 1).
  size_t lines_read() const { return lines_; }
  // Kills the child's group at once and reaps it (after a protocol error: nothing to wait for).
  void kill_now();

 private:
  // How the child ended ("exited with status 3", "killed by signal 9"), waiting up to `wait_s`.
  std::string fate(double wait_s);
  bool reap(double wait_s);

  pid_t pid_ = -1;
  int fd_ = -1;
  bool reaped_ = false;
  int status_ = 0;
  double grace_s_;
  std::vector<char> buffer_;
  size_t begin_ = 0, end_ = 0;  // unread bytes: buffer_[begin_, end_)
  size_t lines_ = 0;
};

}  // namespace nrtrack::cli
