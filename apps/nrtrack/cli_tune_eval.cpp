// SPDX-License-Identifier: BSD-3-Clause
// cli_tune_eval.cpp — flying and judging tune points (see tune.hpp, docs/tune.md).
#include "tune.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>

namespace nrtrack::cli::tune {

namespace {

// A run with inputs at their limits this much of the time is not tracking by feedback.
constexpr double kSaturatedFraction = 0.5;
// Off by more than twice the reference's size (its RMS distance from its centroid): the vehicle
// is farther from the path than the path is wide, flying somewhere else — bounded, but not
// tracking. A steady offset from a model mismatch (the 1.5 kg model flying the 1.75 kg plant
// sags 0.46 m on a 0.35 m figure-8) stays below it and counts as stable, with its RMSE.
constexpr double kUnstableShareOfSize = 2.0;
// Error in the last quarter of the tracked window this many times that of the second quarter
// (and above a quarter of the size): growing, a slow instability that has not diverged yet.
// Generous on purpose: a stable loop's error also varies along a trajectory (by 4x on the
// quadrotor circle for a first-order lag).
constexpr double kGrowthFactor = 10.0;
constexpr double kGrowthShareOfSize = 0.25;
constexpr double kMinSize_m = 0.1;

int rank(const std::string& status) {
  if (status == "stable") return 0;
  if (status == "saturated") return 1;
  if (status == "unstable") return 2;
  if (status == "diverged") return 3;
  return 4;  // invalid
}

std::string exact(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string joined(const std::vector<double>& v) {
  std::string s;
  for (double x : v) s += (s.empty() ? "" : ",") + exact(x);
  return s;
}

std::string fmt(const char* f, double a, double b = 0) {
  char buf[200];
  std::snprintf(buf, sizeof buf, f, a, b);
  return buf;
}

const char* const kFigures[] = {"rmse_position_m", "rmse_position_clipped_m", "rmse_yaw_rad",
                                "rmse_combined"};

}  // namespace

Verdict classify(const RunOutput& run) {
  if (run.diverged) return {"diverged", run.message};
  const auto& log = run.log;
  // The reference's size: RMS distance of its positions from their centroid over the tracked
  // window (a circle of radius R: R).
  std::vector<size_t> rows;
  for (size_t r = 0; r < log.rows(); ++r)
    if (log.t[r] >= run.track_begin_s - 1e-9 && log.t[r] <= run.track_end_s + 1e-9) rows.push_back(r);
  if (rows.size() < 8) return {"stable", ""};  // too short to judge; the RMSE says the rest
  double c[3] = {0, 0, 0};
  for (size_t r : rows)
    for (int i = 0; i < 3; ++i) c[i] += log.ref[r * 4 + i] / static_cast<double>(rows.size());
  double spread = 0;
  for (size_t r : rows)
    for (int i = 0; i < 3; ++i) spread += std::pow(log.ref[r * 4 + i] - c[i], 2);
  const double size = std::max(kMinSize_m, std::sqrt(spread / static_cast<double>(rows.size())));
  const double rmse = run.tracking.rmse_position_clipped_m;
  if (std::isnan(rmse)) return {"invalid", "no figure: " + run.tracking.clipped_why_not};
  if (!(rmse <= kUnstableShareOfSize * size))
    return {"unstable", fmt("clipped position RMSE %.4g m exceeds twice the reference's size "
                            "(%.3g m): not following it", rmse, size)};
  auto rms_error = [&](size_t from, size_t to) {
    double s = 0;
    const int nx = log.nx();
    for (size_t k = from; k < to; ++k) {
      const size_t r = rows[k];
      for (int i = 0; i < 3; ++i)
        s += std::pow(log.x[r * nx + log.output_state[i]] - log.ref[r * 4 + i], 2);
    }
    return std::sqrt(s / static_cast<double>(std::max<size_t>(1, to - from)));
  };
  const size_t q = rows.size() / 4;
  const double second = rms_error(q, 2 * q), last = rms_error(3 * q, rows.size());
  if (last > kGrowthFactor * second && last > kGrowthShareOfSize * size)
    return {"unstable", fmt("error growing: %.3g m RMS in the last quarter against %.3g m in the "
                            "second", last, second)};
  if (run.tracking.saturation_fraction > kSaturatedFraction)
    return {"saturated", fmt("inputs at their limits on %.0f %% of ticks",
                             100.0 * run.tracking.saturation_fraction)};
  return {"stable", ""};
}

std::vector<Json> evaluate(const Job& job, const std::vector<Point>& points,
                           const plugins::Registry& registry, int jobs, bool progress) {
  const size_t per_point = job.trajectories.size() * job.seeds.size();
  std::vector<Json> runs(points.size() * per_point);
  auto task = [&](size_t k) {
    const Point& p = points[k / per_point];
    const size_t within = k % per_point;
    SimulateOptions o = job.base;
    o.trajectory = job.trajectories[within / job.seeds.size()];
    o.seed = job.seeds[within % job.seeds.size()];
    if (!p.alpha_matrix.empty()) o.sets.push_back("alpha_matrix=" + joined(p.alpha_matrix));
    else o.sets.push_back("alpha=" + joined(p.alpha));
    o.sets.push_back("lookahead_s=" + exact(p.lookahead_s));
    Json r;
    r["trajectory"] = o.trajectory;
    r["seed"] = o.seed;
    try {
      const RunOutput out = simulate_run(o, registry, job.platform);
      const Verdict v = classify(out);
      r["status"] = v.status;
      r["reason"] = v.reason;
      const Json m = run_json_tree(out)["metrics"];
      for (const char* f : kFigures) r[f] = m[f];
      r["objective"] = m.contains(job.objective) ? m[job.objective] : Json();
      r["duration_s"] = out.log.rows() ? out.log.t.back() : 0.0;
    } catch (const Failure& f) {
      // A point the controller refuses (e.g. a lookahead shorter than the predictor step) is
      // reported as such; the sweep goes on.
      r["status"] = "invalid";
      r["reason"] = f.what();
    }
    runs[k] = std::move(r);
  };
  std::function<void(size_t, size_t)> show;
  if (progress)
    show = [&](size_t done, size_t count) {
      std::fprintf(stderr, "\r  tune: %zu / %zu runs", done, count);
    };
  run_parallel(runs.size(), jobs, task, show);
  if (progress) std::fprintf(stderr, "\r%50s\r", "");

  std::vector<Json> out;
  for (size_t i = 0; i < points.size(); ++i) {
    const Point& p = points[i];
    Json j;
    j["scale"] = p.scale;
    j["alpha"] = p.alpha;
    if (!p.alpha_matrix.empty()) j["alpha_matrix"] = p.alpha_matrix;
    j["lookahead_s"] = p.lookahead_s;
    std::string status = "stable", reason;
    Json list = Json::array();
    for (size_t k = 0; k < per_point; ++k) {
      const Json& r = runs[i * per_point + k];
      if (rank(r["status"]) > rank(status)) {
        status = r["status"];
        reason = r["trajectory"].get<std::string>() + ": " + r["reason"].get<std::string>();
      }
      list.push_back(r);
    }
    j["status"] = status;
    j["reason"] = reason.empty() ? Json() : Json(reason);
    // Figures only for stable points: a diverged or unstable run's RMSE is no result. A stable
    // run may still lack one (no clipped window in a run shorter than its cushions): then the
    // point's mean is null too, never a mean over fewer runs.
    const bool stable = status == "stable";
    for (const char* f : kFigures) {
      double sum = 0;
      bool all = stable;
      for (const auto& r : list)  // an invalid run has no figures at all: contains() first
        if (!r.contains(f) || !r[f].is_number()) all = false;
        else sum += r[f].get<double>();
      j[f] = all ? Json(sum / static_cast<double>(per_point)) : Json();
    }
    double objective = 0;
    bool have = stable;
    if (stable)
      for (const auto& r : list) {
        if (!r.contains("objective") || !r["objective"].is_number()) have = false;
        else objective += r["objective"].get<double>();
      }
    j["objective"] = have ? Json(objective / static_cast<double>(per_point)) : Json();
    j["runs"] = std::move(list);
    out.push_back(std::move(j));
  }
  return out;
}

}  // namespace nrtrack::cli::tune
