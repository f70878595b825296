// SPDX-License-Identifier: BSD-3-Clause
// cli_generated_folder.cpp — generated files written all or nothing (see generated_folder.hpp).
#include "generated_folder.hpp"

#include "subcommand.hpp"

#include <nrtrack/runlog/atomic_file.hpp>
#include <nrtrack/runlog/run_log.hpp>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <thread>

namespace nrtrack::cli {
namespace {

namespace fs = std::filesystem;

// A name codegen may write or remove: relative, inside the folder, no "." or ".." parts. A
// manifest line that is not one (edited by hand) is never acted on.
bool inside_name(const std::string& name) {
  if (name.empty() || name.front() == '/') return false;
  for (const auto& part : fs::path(name))
    if (part == "." || part == ".." || part.empty()) return false;
  return true;
}

std::set<std::string> read_manifest(const fs::path& path) {
  std::set<std::string> names;
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);)
    if (!line.empty() && line.front() != '#' && inside_name(line)) names.insert(line);
  return names;
}

std::string manifest_text(const std::set<std::string>& names) {
  std::string text =
      "# Written by nrtrack codegen: the files it generated in this folder. A later codegen into\n"
      "# this folder replaces them (and removes those it no longer generates), and refuses to\n"
      "# overwrite any other file without --force.\n";
  for (const auto& n : names) text += n + "\n";
  return text;
}

std::string joined(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

// How long a run waits for another codegen's write into the same folder (a write takes
// milliseconds: only it is locked, not the generation before it).
constexpr auto kLockWait = std::chrono::seconds(2);

// One codegen at a time writes into a folder: flock on the folder itself (no lock file is left
// among the user's), from before the manifest is read until the last rename. Two runs at once
// would otherwise leave one's main.c beside the other's Makefile.
class FolderLock {
 public:
  FolderLock(const fs::path& dir, const std::string& where) {
    fd_ = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd_ < 0)
      throw Failure(where + ": cannot open the folder (" + std::strerror(errno) + ")", kOutputFailed);
    const auto until = std::chrono::steady_clock::now() + kLockWait;
    while (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      if (errno == EINTR) continue;
      if (errno != EWOULDBLOCK || std::chrono::steady_clock::now() >= until) {
        ::close(fd_);
        throw Failure(where + ": another nrtrack codegen is writing into this folder; nothing was "
                      "written (run again once it has finished)", kOutputFailed);
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  }
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;
  ~FolderLock() { ::close(fd_); }  // releases the lock

 private:
  int fd_ = -1;
};

// Folders below `folder` left empty by removing `name`, removed up to the folder itself.
void remove_empty_parents(const fs::path& folder, const std::string& name) {
  std::error_code ec;
  for (fs::path p = fs::path(name).parent_path(); !p.empty(); p = p.parent_path())
    if (!fs::remove(folder / p, ec)) break;  // not empty (or gone): stop
}

}  // namespace

FolderWrite write_generated_folder(const std::string& folder, const codegen::GeneratedFiles& files,
                                   bool force, const std::string& option) {
  const fs::path dir(folder);
  const std::string where = option + " " + folder;
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw Failure(where + ": is not a folder", kOutputFailed);

  std::set<std::string> names;
  for (const auto& f : files) {
    if (!inside_name(f.name) || f.name == kCodegenManifest || !names.insert(f.name).second)
      throw Failure("codegen: generated file name '" + f.name + "' is not a new name inside the folder",
                    kRunFailed);
  }
  // The folder first, to lock it: removed again if the run fails.
  std::vector<fs::path> created;  // folders made here, removed again on failure
  auto make_folder = [&](const fs::path& p) {
    std::vector<fs::path> missing;
    for (fs::path q = p; !q.empty() && !fs::exists(q, ec); q = q.parent_path()) missing.push_back(q);
    if (!fs::create_directories(p, ec) && !fs::is_directory(p, ec))
      throw Failure(where + ": cannot create the folder " + p.string() + " (" + ec.message() + ")",
                    kOutputFailed);
    created.insert(created.end(), missing.begin(), missing.end());
  };
  auto undo_folders = [&] {
    std::sort(created.begin(), created.end(), [](const fs::path& a, const fs::path& b) {
      return a.string().size() > b.string().size();  // deepest first; only empty ones go
    });
    for (const auto& p : created) fs::remove(p, ec);
  };
  make_folder(dir);
  std::optional<FolderLock> lock;
  try {
    lock.emplace(dir, where);
  } catch (...) {
    undo_folders();
    throw;
  }
  const fs::path manifest = dir / kCodegenManifest;
  const std::set<std::string> previous = read_manifest(manifest);

  // 1. Nothing of the user's is replaced: every existing target is a file the manifest lists.
  std::vector<std::string> foreign, not_files;
  for (const auto& n : names) {
    const auto st = fs::symlink_status(dir / n, ec);
    if (!fs::exists(st)) continue;
    if (!fs::is_regular_file(st)) not_files.push_back(n);
    else if (!previous.count(n)) foreign.push_back(n);
  }
  if (!not_files.empty())
    throw Failure(where + ": " + joined(not_files) + " would be replaced but " +
                  (not_files.size() == 1 ? "is" : "are") + " not a regular file; give another folder");
  if (!foreign.empty() && !force)
    throw Failure(where + ": would overwrite " + joined(foreign) + ", which nrtrack codegen did not write (" +
                  kCodegenManifest + " does not list " + (foreign.size() == 1 ? "it" : "them") +
                  "); give another folder, or --force to overwrite");

  // 2. Every file written beside its final name before any is renamed into place.
  std::set<std::string> listed = previous;  // what may be ours once renames start
  listed.insert(names.begin(), names.end());
  std::vector<std::unique_ptr<runlog::AtomicFile>> staged;
  try {
    for (const auto& f : files) {
      if (fs::path(f.name).has_parent_path()) make_folder(dir / fs::path(f.name).parent_path());
      staged.push_back(std::make_unique<runlog::AtomicFile>((dir / f.name).string(), "generated file"));
      staged.back()->write(f.text);
    }
    // The manifest first, listing the old and the new files: were the run cut short among the
    // renames, the next run still knows every file of the folder that is codegen's.
    runlog::AtomicFile interim(manifest.string(), "codegen manifest");
    interim.write(manifest_text(listed));
    interim.commit();
  } catch (...) {
    staged.clear();
    undo_folders();
    throw;
  }
  for (auto& f : staged) f->commit();
  // 3. The previous run's files this one did not write go, and the manifest lists this run's.
  FolderWrite result;
  for (const auto& n : previous) {
    if (names.count(n)) continue;
    const auto st = fs::symlink_status(dir / n, ec);
    if (fs::is_regular_file(st) || fs::is_symlink(st)) {
      fs::remove(dir / n, ec);
      remove_empty_parents(dir, n);
      result.removed.push_back(n);
    }
  }
  runlog::AtomicFile final_manifest(manifest.string(), "codegen manifest");
  final_manifest.write(manifest_text(names));
  final_manifest.commit();
  return result;
}

}  // namespace nrtrack::cli
