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
      const Json m = Json::parse(out.json)["metrics"];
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
    // Figures only for stable points: a diverged or unstable run's RMSE is no result. (Every run
    // of a stable point is stable and carries its figures.)
    const bool stable = status == "stable";
    for (const char* f : kFigures) {
      double sum = 0;
      if (stable)
        for (const auto& r : list) sum += r[f].get<double>();
      j[f] = stable ? Json(sum / static_cast<double>(per_point)) : Json();
    }
    double objective = 0;
    bool have = stable;
    if (stable)
      for (const auto& r : list) {
        if (!r["objective"].is_number()) have = false;
        else objective += r["objective"].get<double>();
      }
    j["objective"] = have ? Json(objective / static_cast<double>(per_point)) : Json();
    j["runs"] = std::move(list);
    out.push_back(std::move(j));
  }
  return out;
}

namespace {

// Over points[idx[0..]] ordered by x: the stable run around the best point, and its plateau.
Json summarize_line(const std::vector<Json>& points, const std::vector<size_t>& idx,
                    const char* x_key, const char* best_key) {
  Json s;
  size_t best = idx.size();
  for (size_t k = 0; k < idx.size(); ++k) {
    const Json& p = points[idx[k]];
    if (p["status"] == "stable" && p["objective"].is_number() &&
        (best == idx.size() || p["objective"].get<double>() < points[idx[best]]["objective"].get<double>()))
      best = k;
  }
  if (best == idx.size()) {
    s["stable_interval"] = nullptr;
    s["plateau"] = nullptr;
    s[best_key] = nullptr;
    s["reason"] = "no stable point in the grid";
    return s;
  }
  auto x = [&](size_t k) { return points[idx[k]][x_key].get<double>(); };
  auto stable = [&](size_t k) { return points[idx[k]]["status"] == "stable"; };
  const double best_value = points[idx[best]]["objective"].get<double>();
  auto flat = [&](size_t k) {
    return stable(k) && points[idx[k]]["objective"].is_number() &&
           points[idx[k]]["objective"].get<double>() <= 1.05 * best_value;
  };
  size_t lo = best, hi = best;
  while (lo > 0 && stable(lo - 1)) --lo;
  while (hi + 1 < idx.size() && stable(hi + 1)) ++hi;
  size_t plo = best, phi = best;
  while (plo > lo && flat(plo - 1)) --plo;
  while (phi < hi && flat(phi + 1)) ++phi;
  s["stable_interval"] = {x(lo), x(hi)};
  s["plateau"] = {x(plo), x(phi)};
  s[best_key] = x(best);
  s["best_objective"] = best_value;
  return s;
}

}  // namespace

Json summarize(const std::vector<Json>& points, const std::string& kind) {
  if (kind != "map") {
    std::vector<size_t> idx(points.size());
    for (size_t i = 0; i < idx.size(); ++i) idx[i] = i;
    const bool alpha = kind == "alpha";
    return summarize_line(points, idx, alpha ? "scale" : "lookahead_s",
                          alpha ? "best_scale" : "best_lookahead_s");
  }
  // The map: one alpha line per lookahead, and the best point of all.
  Json s;
  std::vector<double> ts;
  for (const auto& p : points) {
    const double t = p["lookahead_s"].get<double>();
    if (std::find(ts.begin(), ts.end(), t) == ts.end()) ts.push_back(t);
  }
  Json rows = Json::array();
  const Json* best = nullptr;
  for (double t : ts) {
    std::vector<size_t> idx;
    for (size_t i = 0; i < points.size(); ++i)
      if (points[i]["lookahead_s"].get<double>() == t) idx.push_back(i);
    Json row = summarize_line(points, idx, "scale", "best_scale");
    row["lookahead_s"] = t;
    rows.push_back(row);
    for (size_t i : idx)
      if (points[i]["objective"].is_number() && points[i]["status"] == "stable" &&
          (!best || points[i]["objective"].get<double>() < (*best)["objective"].get<double>()))
        best = &points[i];
  }
  s["rows"] = rows;
  if (best) {
    s["best"] = {{"scale", (*best)["scale"]}, {"lookahead_s", (*best)["lookahead_s"]},
                 {"objective", (*best)["objective"]}};
  } else {
    s["best"] = nullptr;
    s["reason"] = "no stable point in the grid";
  }
  return s;
}

}  // namespace nrtrack::cli::tune
