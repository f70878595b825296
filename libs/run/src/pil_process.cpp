// SPDX-License-Identifier: BSD-3-Clause
// pil_process.cpp — see pil_process.hpp.
#include "pil_process.hpp"

#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <thread>

extern char** environ;

namespace nrtrack::cli {

namespace {

// A line longer than this is not the protocol speaking (a step's reply is a few hundred bytes).
constexpr size_t kLineBuffer = 64 * 1024;

using Clock = std::chrono::steady_clock;

std::string system_error(const char* what) { return std::string(what) + ": " + std::strerror(errno); }

}  // namespace

PilProcess::PilProcess(const std::string& command, double grace_s)
    : grace_s_(grace_s), buffer_(kLineBuffer) {
  // One socket for the child's stdin and stdout: send() with MSG_NOSIGNAL turns a vanished
  // reader into EPIPE without touching nrtrack's own SIGPIPE disposition.
  int sv[2];
  if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sv) != 0)
    throw PilProcessError{system_error("cannot create the socket for the PIL process")};
  posix_spawn_file_actions_t files;
  posix_spawnattr_t attr;
  posix_spawn_file_actions_init(&files);
  posix_spawnattr_init(&attr);
  // dup2 clears close-on-exec on 0 and 1; the socket's own descriptors close at exec.
  posix_spawn_file_actions_adddup2(&files, sv[1], STDIN_FILENO);
  posix_spawn_file_actions_adddup2(&files, sv[1], STDOUT_FILENO);
  sigset_t defaults;
  sigemptyset(&defaults);
  sigaddset(&defaults, SIGPIPE);  // whatever nrtrack's parent set, the child gets the default
  posix_spawnattr_setsigdefault(&attr, &defaults);
  posix_spawnattr_setpgroup(&attr, 0);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGDEF);
  std::string sh = "sh", dash_c = "-c", cmd = command;
  char* argv[] = {sh.data(), dash_c.data(), cmd.data(), nullptr};
  const int rc = posix_spawn(&pid_, "/bin/sh", &files, &attr, argv, environ);
  posix_spawn_file_actions_destroy(&files);
  posix_spawnattr_destroy(&attr);
  close(sv[1]);
  if (rc != 0) {
    close(sv[0]);
    errno = rc;
    throw PilProcessError{system_error("cannot start /bin/sh")};
  }
  fd_ = sv[0];
}

PilProcess::~PilProcess() {
  if (!reaped_) {
    shutdown(fd_, SHUT_WR);  // end of input: the PIL program returns
    if (!reap(grace_s_)) kill_now();
  }
  close(fd_);
}

void PilProcess::kill_now() {
  if (reaped_) return;
  // The leader is not reaped yet, so its pid (the group's id) cannot have been reused.
  kill(-pid_, SIGKILL);
  reap(-1);
}

bool PilProcess::reap(double wait_s) {
  const auto until = Clock::now() + std::chrono::duration<double>(std::max(0.0, wait_s));
  while (!reaped_) {
    // WNOWAIT: the leader, once it has ended, stays a zombie until reaped, so the group's id is
    // still its own and the group can be killed without hitting a process that reused the id:
    // whatever it left running (a QEMU, a background child) ends with it, success or not.
    siginfo_t info{};
    const int options = WEXITED | WNOWAIT | (wait_s < 0 ? 0 : WNOHANG);
    const int r = waitid(P_PID, static_cast<id_t>(pid_), &info, options);
    if (r == 0 && info.si_pid == pid_) {
      kill(-pid_, SIGKILL);
      while (waitpid(pid_, &status_, 0) < 0 && errno == EINTR) {}
      reaped_ = true;
    } else if (r < 0 && errno == ECHILD) {
      reaped_ = true;
    } else if (r < 0 && errno == EINTR) {
      continue;
    } else if (wait_s >= 0) {
      if (Clock::now() >= until) return false;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  }
  return true;
}

std::string PilProcess::fate(double wait_s) {
  if (!reap(wait_s)) return "it is still running";
  if (WIFEXITED(status_)) return "it exited with status " + std::to_string(WEXITSTATUS(status_));
  if (WIFSIGNALED(status_)) return "it was killed by signal " + std::to_string(WTERMSIG(status_));
  return "it ended";
}

void PilProcess::send(std::string_view text) {
  while (!text.empty()) {
    const ssize_t n = ::send(fd_, text.data(), text.size(), MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const std::string why = errno == EPIPE || errno == ECONNRESET ? "it stopped reading its input"
                                                                    : system_error("cannot write to it");
      throw PilProcessError{why + " after line " + std::to_string(lines_) + " (" + fate(1.0) + ")"};
    }
    text.remove_prefix(static_cast<size_t>(n));
  }
}

std::string_view PilProcess::read_line(double timeout_s) {
  const auto until = Clock::now() + std::chrono::duration<double>(timeout_s);
  for (;;) {
    if (const void* nl = std::memchr(buffer_.data() + begin_, '\n', end_ - begin_)) {
      const size_t at = static_cast<const char*>(nl) - buffer_.data();
      std::string_view line(buffer_.data() + begin_, at - begin_);
      if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
      begin_ = at + 1;
      ++lines_;
      return line;
    }
    if (begin_ > 0) {  // keep the partial line at the front
      std::memmove(buffer_.data(), buffer_.data() + begin_, end_ - begin_);
      end_ -= begin_;
      begin_ = 0;
    }
    if (end_ == buffer_.size())
      throw PilProcessError{"line " + std::to_string(lines_ + 1) + " is longer than " +
                            std::to_string(kLineBuffer / 1024) + " KiB"};
    const double left_s = std::chrono::duration<double>(until - Clock::now()).count();
    pollfd p{fd_, POLLIN, 0};
    const int ready = left_s > 0 ? poll(&p, 1, static_cast<int>(std::ceil(left_s * 1e3))) : 0;
    if (ready < 0 && errno == EINTR) continue;
    if (ready < 0) throw PilProcessError{system_error("cannot wait for its output")};
    if (ready == 0) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "no line %zu within %g s", lines_ + 1, timeout_s);
      throw PilProcessError{std::string(buf) + " (" + fate(0.0) + ")"};
    }
    const ssize_t n = ::read(fd_, buffer_.data() + end_, buffer_.size() - end_);
    if (n < 0 && errno == EINTR) continue;
    // ECONNRESET: the child closed its end with our last line unread; its output has ended.
    if (n < 0 && errno != ECONNRESET) throw PilProcessError{system_error("cannot read its output")};
    if (n <= 0) {
      const std::string partial = end_ > begin_ ? " in the middle of a line" : "";
      throw PilProcessError{"its output ended after line " + std::to_string(lines_) + partial +
                            " (" + fate(1.0) + ")"};
    }
    end_ += static_cast<size_t>(n);
  }
}

}  // namespace nrtrack::cli
