// SPDX-License-Identifier: BSD-3-Clause
// file_bytes.cpp — a whole file into memory in one read (the reader parses from one buffer).
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>

#include "nrtrack/ulog/reader.hpp"

namespace nrtrack::ulog {

std::vector<uint8_t> read_file_bytes(const std::filesystem::path& path) {
  const auto fail = [&](const char* what) {
    throw UlogError(path.string(), 0, ErrorKind::CannotOpen,
                    std::string(what) + ": " + std::strerror(errno));
  };
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"),
                                                       &std::fclose);
  if (!file) fail("cannot open");
  std::vector<uint8_t> bytes;
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (!ec) bytes.reserve(static_cast<size_t>(size));
  // Read in blocks rather than trusting file_size alone: the file may be growing or a pipe. A
  // log of hours is a few GiB; an endless input (/dev/zero) stops there.
  constexpr size_t kMaxBytes = size_t{4} << 30;
  uint8_t block[1 << 16];
  while (true) {
    const size_t n = std::fread(block, 1, sizeof block, file.get());
    if (n > kMaxBytes - bytes.size()) {
      errno = EFBIG;
      fail("more than 4 GiB, more than a flight log holds (an endless input?)");
    }
    bytes.insert(bytes.end(), block, block + n);
    if (n < sizeof block) break;
  }
  if (std::ferror(file.get())) fail("cannot read");
  return bytes;
}

}  // namespace nrtrack::ulog
