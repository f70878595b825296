// cli_parallel_runs.cpp — see parallel_runs.hpp.
#include "parallel_runs.hpp"

#include <algorithm>
#include <atomic>
#include <charconv>
#include <filesystem>
#include <mutex>
#include <optional>
#include <thread>
#include <unistd.h>

namespace nrtrack::cli {

namespace fs = std::filesystem;

void run_parallel(size_t count, int jobs, const std::function<void(size_t)>& task,
                  const std::function<void(size_t, size_t)>& progress) {
  std::vector<std::optional<Failure>> errors(count);
  std::atomic<size_t> next{0}, done{0};
  std::atomic<bool> stop{false};
  std::mutex progress_mutex;
  auto worker = [&] {
    for (size_t k; !stop && (k = next++) < count;) {
      try {
        task(k);
      } catch (const Failure& f) {
        errors[k] = f;
        stop = true;
      } catch (const std::exception& e) {
        errors[k] = Failure(e.what(), kRunFailed);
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
    if (e) throw *e;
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

void check_output_path(const std::string& path, const std::string& option,
                       const std::vector<std::string>& inputs) {
  if (path.empty()) return;
  std::error_code ec;
  for (const auto& in : inputs)
    if (!in.empty() && fs::equivalent(path, in, ec))
      throw Failure(option + " " + path + ": is one of the inputs; refusing to overwrite it");
  if (fs::is_directory(path, ec)) throw Failure(option + " " + path + ": is a folder", kOutputFailed);
  const fs::path dir = fs::path(path).has_parent_path() ? fs::path(path).parent_path() : fs::path(".");
  if (!fs::is_directory(dir, ec) || access(dir.c_str(), W_OK) != 0)
    throw Failure(option + " " + path + ": folder " + dir.string() + " is not writable",
                  kOutputFailed);
}

void check_distinct_outputs(const std::vector<std::pair<std::string, std::string>>& outputs) {
  for (size_t i = 0; i < outputs.size(); ++i)
    for (size_t j = i + 1; j < outputs.size(); ++j) {
      const auto& [a, pa] = outputs[i];
      const auto& [b, pb] = outputs[j];
      if (pa.empty() || pb.empty()) continue;
      std::error_code ec;
      if (pa == pb || fs::weakly_canonical(pa, ec) == fs::weakly_canonical(pb, ec))
        throw Failure(a + " and " + b + " name the same file " + pa + "; give each its own");
    }
}

}  // namespace nrtrack::cli
