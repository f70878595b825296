// SPDX-License-Identifier: BSD-3-Clause
// file_text.cpp — read_file_text.
#include <nrtrack/runlog/file_text.hpp>
#include <nrtrack/runlog/run_log.hpp>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <sys/stat.h>

namespace nrtrack::runlog {

namespace {

std::string size_text(size_t bytes) {
  char buf[32];
  if (bytes >= (size_t{1} << 30)) std::snprintf(buf, sizeof buf, "%zu GiB", bytes >> 30);
  else if (bytes >= (size_t{1} << 20)) std::snprintf(buf, sizeof buf, "%zu MiB", bytes >> 20);
  else std::snprintf(buf, sizeof buf, "%zu bytes", bytes);
  return buf;
}

}  // namespace

std::string read_file_text(const std::string& path, size_t max_bytes) {
  struct stat info {};
  if (::stat(path.c_str(), &info) == 0 && S_ISDIR(info.st_mode))
    throw LogError("cannot read '" + path + "': it is a folder");
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!file) {
    const int e = errno;
    throw LogError("cannot read '" + path + "': " + std::strerror(e));
  }
  const auto too_large = [&] {
    throw LogError("cannot read '" + path + "': it holds more than " + size_text(max_bytes) +
                   ", more than a file of its kind does (the wrong file, or an endless input?)");
  };
  if (info.st_size > 0 && static_cast<unsigned long long>(info.st_size) > max_bytes) too_large();
  std::string text;
  if (info.st_size > 0) text.reserve(static_cast<size_t>(info.st_size));
  char buf[1 << 16];
  size_t n;
  // Counted as read, not trusted from stat: a device or a pipe reports no size.
  while ((n = std::fread(buf, 1, sizeof buf, file.get())) > 0) {
    if (n > max_bytes - text.size()) too_large();
    text.append(buf, n);
  }
  if (std::ferror(file.get())) {
    const int e = errno;
    throw LogError("cannot read '" + path + "': " + std::strerror(e));
  }
  // A UTF-8 byte-order mark, as spreadsheet exports write it, is no part of the text.
  if (text.starts_with("\xEF\xBB\xBF")) text.erase(0, 3);
  return text;
}

}  // namespace nrtrack::runlog
