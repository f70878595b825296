// SPDX-License-Identifier: BSD-3-Clause
// atomic_write_test.cpp — a failed or interrupted write leaves nothing behind and an older log untouched.
#include "sample_log.hpp"

#include <nrtrack/runlog/atomic_file.hpp>

#include <gtest/gtest.h>

#include <csignal>
#include <fstream>
#include <sstream>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

namespace nrtrack::runlog {
namespace {

using testing::sample_log;
using testing::TempDir;

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

size_t entries(const std::filesystem::path& dir) {
  return static_cast<size_t>(std::distance(std::filesystem::directory_iterator(dir), {}));
}

// The message names the path the user asked for, whatever went wrong.
void expect_error_names(const RunLog& log, const std::string& path) {
  try {
    write_csv(log, path);
    FAIL() << "no LogError for " << path;
  } catch (const LogError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

TEST(AtomicWrite, MissingFolderFailsCleanly) {
  TempDir dir;
  const std::string path = dir.file("no/such/folder/run.csv");
  expect_error_names(sample_log(), path);
  EXPECT_EQ(entries(dir.path), 0u);
}

TEST(AtomicWrite, FailedRenameRemovesTheTemporaryFile) {
  TempDir dir;
  // A non-empty folder in the way: rename() over it fails after all bytes were written.
  std::filesystem::create_directories(dir.path / "run.csv" / "inside");
  expect_error_names(sample_log(), dir.file("run.csv"));
  EXPECT_EQ(entries(dir.path), 1u);  // only the folder itself
}

// A full disk, simulated with the file-size limit: writes past it fail with EFBIG (SIGXFSZ is
// ignored so the process survives), which is the same path as ENOSPC through fwrite/fflush.
class FileSizeLimit {
 public:
  explicit FileSizeLimit(rlim_t bytes) {
    old_handler_ = std::signal(SIGXFSZ, SIG_IGN);
    getrlimit(RLIMIT_FSIZE, &old_);
    rlimit limit = old_;
    limit.rlim_cur = bytes;
    setrlimit(RLIMIT_FSIZE, &limit);
  }
  ~FileSizeLimit() {
    setrlimit(RLIMIT_FSIZE, &old_);
    std::signal(SIGXFSZ, old_handler_);
  }

 private:
  rlimit old_{};
  void (*old_handler_)(int) = nullptr;
};

TEST(AtomicWrite, DiskFullKeepsTheOldLogAndRemovesTheTemporaryFile) {
  TempDir dir;
  const std::string path = dir.file("run.csv");
  write_csv(sample_log(2), path);
  const std::string before = slurp(path);
  {
    FileSizeLimit limit(4096);
    expect_error_names(sample_log(5000), path);
  }
  EXPECT_EQ(slurp(path), before);
  EXPECT_EQ(entries(dir.path), 1u);
}

TEST(AtomicWrite, SuccessReplacesTheOldLog) {
  TempDir dir;
  const std::string path = dir.file("run.csv");
  write_csv(sample_log(2), path);
  write_csv(sample_log(7), path);
  EXPECT_EQ(read_csv(path).rows(), 7u);
  EXPECT_EQ(entries(dir.path), 1u);
}

TEST(AtomicWrite, AnInterruptedWriteLeavesNoTemporary) {
  // #21.3: SIGINT, SIGTERM or SIGHUP while a file is half written: the process dies of that
  // signal as before, and the temporary is gone with it.
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) {
    TempDir dir;
    const std::string path = dir.file("run.csv");
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      AtomicFile file(path);
      file.write("t,x\n0,1\n");
      ::raise(sig);
      ::_exit(0);  // not reached: the signal ends the process
    }
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == sig) << "signal " << sig;
    EXPECT_EQ(entries(dir.path), 0u) << "signal " << sig << ": a temporary was left";
  }
}

}  // namespace
}  // namespace nrtrack::runlog
