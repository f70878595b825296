// SPDX-License-Identifier: BSD-3-Clause
// atomic_file.cpp — temp file + fsync + rename (POSIX).
#include <nrtrack/runlog/atomic_file.hpp>

#include <nrtrack/runlog/run_log.hpp>

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

namespace nrtrack::runlog {

namespace {

// The process umask without changing it: Linux reports it in /proc/self/status (4.7+). The
// fallback sets and restores it, which another thread creating a file at that instant could see.
mode_t current_umask() {
  if (std::FILE* f = std::fopen("/proc/self/status", "r")) {
    char line[256];
    while (std::fgets(line, sizeof line, f))
      if (std::strncmp(line, "Umask:", 6) == 0) {
        std::fclose(f);
        return static_cast<mode_t>(std::strtoul(line + 6, nullptr, 8)) & 0777;
      }
    std::fclose(f);
  }
  const mode_t mask = ::umask(022);
  ::umask(mask);
  return mask;
}

// Temporaries in flight, for the signal handler: an interrupted write (Ctrl-C, SIGTERM, SIGHUP)
// removes them before the process dies, so no `*.tmp-XXXXXX` is left behind. Fixed slots, since a
// handler may only touch memory that never moves; unlink() is async-signal-safe.
constexpr int kSlots = 64;
constexpr size_t kPathMax = 4096;
struct Slot {
  std::atomic<int> state{0};  // 0 free, 1 being written, 2 holds a temporary's path
  char path[kPathMax];
};
Slot g_slots[kSlots];
std::atomic<bool> g_handlers_installed{false};

void remove_temporaries_and_die(int sig) {
  for (auto& s : g_slots)
    if (s.state.load(std::memory_order_acquire) == 2) ::unlink(s.path);
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

void install_handlers() {
  if (g_handlers_installed.exchange(true)) return;
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) {
    struct sigaction old {};
    ::sigaction(sig, nullptr, &old);
    if (old.sa_handler != SIG_DFL) continue;  // the program handles (or ignores) it itself
    struct sigaction sa {};
    sa.sa_handler = remove_temporaries_and_die;
    sigemptyset(&sa.sa_mask);
    ::sigaction(sig, &sa, nullptr);
  }
}

// The slot holding `path`, or -1 when all are taken (the temporary is then only removed on
// normal exits, as before).
int track(const std::string& path) {
  if (path.size() >= kPathMax) return -1;
  install_handlers();
  for (int i = 0; i < kSlots; ++i) {
    int expected = 0;
    if (!g_slots[i].state.compare_exchange_strong(expected, 1)) continue;
    std::memcpy(g_slots[i].path, path.c_str(), path.size() + 1);
    g_slots[i].state.store(2, std::memory_order_release);
    return i;
  }
  return -1;
}

void untrack(int slot) {
  if (slot >= 0) g_slots[slot].state.store(0, std::memory_order_release);
}

}  // namespace

AtomicFile::AtomicFile(std::string path, std::string kind)
    : path_(std::move(path)), kind_(std::move(kind)) {
  if (path_.empty()) throw LogError::output("cannot write a " + kind_ + ": empty output path");
  struct stat st {};
  if (::stat(path_.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
    if (S_ISDIR(st.st_mode))
      throw LogError::output("cannot write " + kind_ + " '" + path_ + "': it is a folder");
    file_ = std::fopen(path_.c_str(), "wb");
    if (!file_) {
      const int e = errno;
      throw LogError::output("cannot write " + kind_ + " '" + path_ + "': " + std::strerror(e));
    }
    return;  // no temporary: commit() only flushes and closes
  }
  std::string pattern = path_ + ".tmp-XXXXXX";
  std::vector<char> name(pattern.begin(), pattern.end());
  name.push_back('\0');
  const int fd = ::mkstemp(name.data());
  if (fd < 0) {
    const int e = errno;
    throw LogError::output("cannot write " + kind_ + " '" + path_ +
                           "': cannot create a temporary file in its folder: " + std::strerror(e));
  }
  temp_path_.assign(name.data());
  slot_ = track(temp_path_);
  // mkstemp creates the file 0600; what a user asked for gets what open(O_CREAT, 0666) would
  // give. The temporary is ours alone, so changing it before the rename races nothing.
  ::fchmod(fd, 0666 & ~current_umask());
  file_ = ::fdopen(fd, "wb");
  if (!file_) {
    const int e = errno;
    ::close(fd);
    fail("cannot open the temporary file", e);
  }
}

AtomicFile::~AtomicFile() {
  if (!committed_) discard();
}

void AtomicFile::discard() noexcept {
  if (file_) {
    std::fclose(file_);
    file_ = nullptr;
  }
  if (!temp_path_.empty()) {
    ::unlink(temp_path_.c_str());
    temp_path_.clear();
  }
  untrack(slot_);
  slot_ = -1;
}

void AtomicFile::fail(const std::string& what, int error_number) {
  discard();
  throw LogError::output("cannot write " + kind_ + " '" + path_ + "': " + what +
                         (error_number ? std::string(": ") + std::strerror(error_number) : std::string()));
}

void AtomicFile::write(std::string_view bytes) {
  if (!file_) throw LogError::output("cannot write " + kind_ + " '" + path_ + "': file already closed");
  if (bytes.empty()) return;
  errno = 0;
  if (std::fwrite(bytes.data(), 1, bytes.size(), file_) != bytes.size()) fail("write failed", errno);
}

void AtomicFile::commit() {
  if (!file_) throw LogError::output("cannot write " + kind_ + " '" + path_ + "': file already closed");
  errno = 0;
  if (std::fflush(file_) != 0 || std::ferror(file_)) fail("write failed", errno);
  const bool direct = temp_path_.empty();
  // Data on disk before the rename makes it visible: otherwise a power cut could leave an empty
  // file under the final name.
  if (!direct && ::fsync(::fileno(file_)) != 0) fail("fsync failed", errno);
  std::FILE* f = file_;
  file_ = nullptr;
  if (std::fclose(f) != 0) fail("close failed", errno);
  if (direct) {
    committed_ = true;
    return;
  }
  if (std::rename(temp_path_.c_str(), path_.c_str()) != 0) fail("rename failed", errno);
  temp_path_.clear();
  untrack(slot_);
  slot_ = -1;
  committed_ = true;
}

}  // namespace nrtrack::runlog
