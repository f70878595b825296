// SPDX-License-Identifier: BSD-3-Clause
// cli_tune_summary.cpp — what a sweep found: the stable interval, the plateau and the best
// point (see tune_output.hpp).
#include "tune_output.hpp"

#include <algorithm>

namespace nrtrack::cli::tune {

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
