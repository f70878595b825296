// atomic_file.cpp — temp file + fsync + rename (POSIX).
#include <nrtrack/runlog/atomic_file.hpp>

#include <nrtrack/runlog/run_log.hpp>

#include <cerrno>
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

}  // namespace

AtomicFile::AtomicFile(std::string path, std::string kind)
    : path_(std::move(path)), kind_(std::move(kind)) {
  if (path_.empty()) throw LogError("cannot write a " + kind_ + ": empty output path");
  struct stat st {};
  if (::stat(path_.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
    if (S_ISDIR(st.st_mode)) throw LogError("cannot write " + kind_ + " '" + path_ + "': it is a folder");
    file_ = std::fopen(path_.c_str(), "wb");
    if (!file_) {
      const int e = errno;
      throw LogError("cannot write " + kind_ + " '" + path_ + "': " + std::strerror(e));
    }
    return;  // no temporary: commit() only flushes and closes
  }
  std::string pattern = path_ + ".tmp-XXXXXX";
  std::vector<char> name(pattern.begin(), pattern.end());
  name.push_back('\0');
  const int fd = ::mkstemp(name.data());
  if (fd < 0) {
    const int e = errno;
    throw LogError("cannot write " + kind_ + " '" + path_ + "': cannot create a temporary file in its folder: " +
                   std::strerror(e));
  }
  temp_path_.assign(name.data());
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
}

void AtomicFile::fail(const std::string& what, int error_number) {
  discard();
  throw LogError("cannot write " + kind_ + " '" + path_ + "': " + what +
                 (error_number ? std::string(": ") + std::strerror(error_number) : std::string()));
}

void AtomicFile::write(std::string_view bytes) {
  if (!file_) throw LogError("cannot write " + kind_ + " '" + path_ + "': file already closed");
  if (bytes.empty()) return;
  errno = 0;
  if (std::fwrite(bytes.data(), 1, bytes.size(), file_) != bytes.size()) fail("write failed", errno);
}

void AtomicFile::commit() {
  if (!file_) throw LogError("cannot write " + kind_ + " '" + path_ + "': file already closed");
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
  committed_ = true;
}

}  // namespace nrtrack::runlog
