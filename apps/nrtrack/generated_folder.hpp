// SPDX-License-Identifier: BSD-3-Clause
// generated_folder.hpp — a folder of generated files written all or nothing, never over a file
// the generator did not write (codegen --out).
//
// The folder keeps a manifest, `.nrtrack-codegen`, listing what the last run wrote. A run:
//  1. refuses (exit 2, naming them) files in the folder that it would replace and that the
//     manifest does not list: the user's own main.c or Makefile, unless `force`;
//  2. writes every file to a temporary beside its final name, and only when all of them are
//     written renames them into place (a failure leaves the folder as it was, exit 3);
//  3. removes the files the previous run wrote that this one did not (a different --prefix or
//     --target), so no stale file stays.
// Files are created 0666 minus the umask (runlog::AtomicFile).
#pragma once

#include <nrtrack/codegen/generated_file.hpp>

#include <string>
#include <vector>

namespace nrtrack::cli {

inline constexpr const char* kCodegenManifest = ".nrtrack-codegen";

struct FolderWrite {
  std::vector<std::string> removed;  // stale files of the previous run, removed
};

// Writes `files` (names relative to `folder`, "nrtrack/abi.h" allowed) into `folder`, created if
// missing. `option` names the folder in errors ("--out"). Throws Failure.
FolderWrite write_generated_folder(const std::string& folder, const codegen::GeneratedFiles& files,
                                   bool force, const std::string& option);

}  // namespace nrtrack::cli
