// SPDX-License-Identifier: BSD-3-Clause
// parallel_runs.cpp — see parallel_runs.hpp.
#include "parallel_runs.hpp"

#include <algorithm>
#include <atomic>
#include <charconv>
#include <filesystem>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>
#include <unistd.h>

namespace nrtrack::cli {

namespace fs = std::filesystem;

void run_parallel(size_t count, int jobs, const std::function<void(size_t)>& task,
                  const std::function<void(size_t, size_t)>& progress) {
  std::vector<std::exception_ptr> errors(count);
  std::atomic<size_t> next{0}, done{0};
  std::atomic<bool> stop{false};
  std::mutex progress_mutex;
  auto worker = [&] {
    for (size_t k; !stop && (k = next++) < count;) {
      try {
        task(k);
      } catch (...) {
        errors[k] = std::current_exception();
        stop = true;
      }
      const size_t n = ++done;
      if (progress) {
        std::lock_guard lock(progress_mutex);
        progress(n, count);
      }
    }
  };
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int threads = std::max(1, std::min<int>(jobs > 0 ? jobs : cores, static_cast<int>(count)));
  std::vector<std::thread> pool;
  for (int i = 1; i < threads; ++i) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  for (auto& e : errors)
    if (e) std::rethrow_exception(e);
}

Shard parse_shard(const std::string& text) {
  Shard s;
  if (text.empty()) return s;
  const auto slash = text.find('/');
  auto whole = [](const std::string& t, size_t& v) {
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    return !t.empty() && ec == std::errc() && end == t.data() + t.size();
  };
  if (slash == std::string::npos || !whole(text.substr(0, slash), s.index) ||
      !whole(text.substr(slash + 1), s.count) || s.count < 1 || s.index < 1 || s.index > s.count)
    throw Failure("--shard '" + text + "': expected I/N with 1 <= I <= N, e.g. --shard 2/4");
  return s;
}

namespace {

// One file, however spelled: an existing file by its inode, a new one by its absolute path with
// the folders' symlinks resolved.
bool same_file(const std::string& a, const std::string& b) {
  std::error_code ec;
  if (fs::equivalent(a, b, ec)) return true;
  std::error_code ea, eb;
  const fs::path ca = fs::weakly_canonical(fs::absolute(a, ea), ea);
  const fs::path cb = fs::weakly_canonical(fs::absolute(b, eb), eb);
  return !ea && !eb && ca == cb;
}

void check_output_path(const std::string& option, const std::string& path,
                       const std::vector<std::string>& inputs) {
  std::error_code ec;
  for (const auto& in : inputs)
    if (!in.empty() && fs::exists(in, ec) && same_file(path, in))
      throw Failure(option + " " + path + ": is one of the inputs; refusing to overwrite it");
  if (fs::is_directory(path, ec)) throw Failure(option + " " + path + ": is a folder", kOutputFailed);
  const fs::path dir = fs::path(path).has_parent_path() ? fs::path(path).parent_path() : fs::path(".");
  if (!fs::is_directory(dir, ec) || access(dir.c_str(), W_OK) != 0)
    throw Failure(option + " " + path + ": folder " + dir.string() + " is not writable",
                  kOutputFailed);
}

}  // namespace

void check_outputs(const std::vector<std::pair<std::string, std::string>>& outputs,
                   const std::vector<std::string>& inputs) {
  for (size_t i = 0; i < outputs.size(); ++i) {
    const auto& [a, pa] = outputs[i];
    if (pa.empty()) continue;
    check_output_path(a, pa, inputs);
    for (size_t j = i + 1; j < outputs.size(); ++j) {
      const auto& [b, pb] = outputs[j];
      if (!pb.empty() && same_file(pa, pb))
        throw Failure(a + " and " + b + " name the same file " + pa + "; give each its own");
    }
  }
}

}  // namespace nrtrack::cli
