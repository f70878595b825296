// document_file.cpp — write_document.
#include "document_file.hpp"

#include <nrtrack/runlog/atomic_file.hpp>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sys/stat.h>
#include <sys/types.h>

namespace nrtrack::plot {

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

void write_document(const std::string& path, const std::string& kind, std::string_view bytes) {
  runlog::AtomicFile file(path, kind);
  file.write(bytes);
  // AtomicFile's temporary starts as 0644; a document gets what open(O_CREAT, 0666) would give.
  // The temporary is ours alone (mkstemp), so changing it before the rename races nothing.
  ::chmod(file.temp_path().c_str(), 0666 & ~current_umask());
  file.commit();
}

}  // namespace nrtrack::plot
