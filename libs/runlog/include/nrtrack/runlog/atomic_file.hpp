// SPDX-License-Identifier: BSD-3-Clause
// nrtrack/runlog/atomic_file.hpp — a file that appears under its final name only once completely written.
//
// The bytes go to `<path>.tmp-XXXXXX` in the same folder (so the final rename stays on one file
// system and is atomic); commit() flushes, syncs, closes and renames. Any failure, or destruction
// without commit(), removes the temporary file, so a crash or a full disk never leaves a
// half-written log under the real name. A path that exists and is not a regular file (/dev/null,
// /dev/stdout, a FIFO) is written directly: renaming over it would replace the device. SIGINT,
// SIGTERM and SIGHUP remove the temporaries in flight before the process dies (unless the program
// installed its own handler for that signal).
#pragma once

#include <cstdio>
#include <string>
#include <string_view>

namespace nrtrack::runlog {

class AtomicFile {
 public:
  // `kind` names the document in error messages: "cannot write <kind> '<path>': ...".
  explicit AtomicFile(std::string path, std::string kind = "log");  // throws LogError
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  void write(std::string_view bytes);  // throws LogError
  void commit();                       // throws LogError; the file is in place afterwards

  const std::string& temp_path() const { return temp_path_; }

 private:
  [[noreturn]] void fail(const std::string& what, int error_number);
  void discard() noexcept;

  std::string path_;
  std::string kind_;
  std::string temp_path_;
  std::FILE* file_ = nullptr;
  bool committed_ = false;
  int slot_ = -1;  // where the signal handler finds the temporary's path
};

}  // namespace nrtrack::runlog
