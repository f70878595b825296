// SPDX-License-Identifier: BSD-3-Clause
// cli_replay_output.cpp — the replay report as a table (default) or JSON (--json).
#include <nrtrack/run/metrics_json.hpp>
#include "replay.hpp"

#include <cmath>
#include <limits>
#include <optional>
#include <tuple>
#include <cstdio>
#include <filesystem>

namespace nrtrack::cli::replay {

namespace {

double duration_of(const runlog::RunLog& log) { return log.rows() ? log.t.back() - log.t.front() : 0.0; }

std::string or_unknown(const std::string& s) { return s.empty() ? "unknown" : s; }

// Compute times span 1 us to 0.5 s across logs: print each in the unit that reads best.
std::string time_text(double us) {
  char buf[48];
  if (!std::isfinite(us)) return "-";
  if (us >= 1000.0) std::snprintf(buf, sizeof buf, "%.3f ms", us * 1e-3);
  else std::snprintf(buf, sizeof buf, "%.1f us", us);
  return buf;
}

void print_tracking(const flightlog::FlightLog& log, const flightlog::Report& r) {
  std::printf("\n  tracking (state against the reference for the same instant)\n");
  if (!r.has_tracking) {
    std::printf("    not available: %s\n",
                log.no_reference.empty() ? "no row has a reference" : log.no_reference.c_str());
    return;
  }
  const auto& m = r.tracking;
  if (log.reference_lead_s > 0)
    std::printf("    (the logged reference leads by %.1f s: each reference is paired with the state "
                "%.1f s later, %zu pairs)\n", log.reference_lead_s, log.reference_lead_s, r.tracking_rows);
  char window[96];
  std::snprintf(window, sizeof window, "t in [%.2f, %.2f] s%s", r.clip_begin_s, r.clip_end_s,
                log.vehicle == "quadrotor" ? ", hover segments clipped" : ", whole run");
  print_tracking_figures(m, window, "x, y, z, yaw together, yaw unwrapped", "rows");
}

void print_compute(const flightlog::FlightLog& log, const flightlog::Report& r) {
  std::printf("\n  controller compute (as logged%s)\n",
              log.format == "blimp-csv" ? ": process CPU time per step" : "");
  const auto& c = r.compute;
  if (c.samples == 0) {
    std::printf("    not available: the log holds no controller compute time\n");
    return;
  }
  std::printf("    median %s, mean %s, p99 %s, max %s over %zu steps\n", time_text(c.median_us).c_str(),
              time_text(c.mean_us).c_str(), time_text(c.p99_us).c_str(), time_text(c.max_us).c_str(), c.samples);
  if (log.period_s > 0)
    std::printf("    over the %.1f ms period: %zu steps (%.1f %%)\n", log.period_s * 1e3, c.deadline_misses,
                100.0 * static_cast<double>(c.deadline_misses) / static_cast<double>(c.samples));
}

void print_paper(const flightlog::Report& r) {
  const auto& p = r.paper;
  if (p.rule.empty()) {
    std::printf("\n  the paper's analysis: not applicable (%s)\n", p.why_not.c_str());
    return;
  }
  if (p.rule == "blimp") {
    std::printf("\n  the paper's analysis (docs/replay.md#blimp-rmse-rule, Tables I and II)\n");
    if (p.rmse_blimp)
      std::printf("    RMSE               %10s     (x, y, z, psi combined over every row)\n",
                  figure_text(*p.rmse_blimp).c_str());
    else std::printf("    RMSE                 n/a   (%s)\n", p.why_not.c_str());
  } else {
    std::printf("\n  the paper's analysis (docs/replay.md#quadrotor-rmse-rule, the rule behind Tables III and IV)\n");
    std::printf("    lookahead pairing  %.1f s, yaw weight %.2f, yaw %s where yaw_ref = 0\n", p.quad_rule.lookahead_s,
                p.quad_rule.yaw_weight, p.quad_rule.zero_yaw_where_ref_zero ? "zeroed" : "kept");
    for (const auto* q : {&p.quad_clipped, &p.quad_with_transients}) {
      const char* label = q == &p.quad_clipped ? "clipped transients " : "with transients    ";
      if (*q && (*q)->defined) std::printf("    RMSE %s%10s     (%zu pairs)\n", label, figure_text((*q)->rmse).c_str(), (*q)->pairs);
      else std::printf("    RMSE %s  n/a   (%s)\n", label, *q ? (*q)->why.c_str() : "not computed");
    }
  }
  if (p.compute_ms.samples)
    std::printf("    compute time       %.3f +- %.3f ms  (%s, rows %zu.., sample std, %zu samples)\n", p.compute_ms.mean,
                p.compute_ms.std, p.compute_column.c_str(), flightlog::PaperBlock::kSkippedRows + 1,
                p.compute_ms.samples);
}

void print_model_fit(const Extras& x) {
  if (!x.model_fit && x.model_fit_unavailable.empty()) return;
  std::printf("\n  model fit (prediction from each logged state with the logged inputs)\n");
  if (!x.model_fit) {
    std::printf("    not available: %s\n", x.model_fit_unavailable.c_str());
    return;
  }
  const ModelFit& f = *x.model_fit;
  std::printf("    vehicle %s, lookahead %.2f s%s%s, %zu predictions (%zu start rows skipped)\n", f.vehicle.c_str(),
              f.lookahead_s, f.thrust_map.empty() ? "" : ", throttle via ", f.thrust_map.c_str(), f.samples, f.skipped);
  std::printf("    %-8s %12s %12s %12s\n", "output", "mean error", "RMS error", "max |error|");
  for (const auto& e : f.outputs)
    std::printf("    %-8s %12.5f %12.5f %12.5f\n", e.name.c_str(), e.mean, e.rms, e.max_abs);
}

void print_counterfactual(const Extras& x) {
  if (!x.counterfactual) return;
  const Counterfactual& c = *x.counterfactual;
  std::printf("\n  counterfactual: controller %s on the logged states (not applied%s)\n", c.controller.c_str(),
              c.reset_each_row ? ", restarted at every row" : "");
  std::printf("    %-12s %14s %14s %14s %14s\n", "input", "logged mean", "its mean", "RMS diff", "max |diff|");
  for (const auto& i : c.inputs)
    std::printf("    %-12s %14.6g %14.6g %14.6g %14.6g\n", i.name.c_str(), i.logged_mean, i.controller_mean,
                i.rms_difference, i.max_abs_difference);
  const auto& m = c.compute;
  std::printf("    its compute: median %s, mean %s, p99 %s, max %s over %zu steps; %zu over its %.1f ms period\n",
              time_text(m.median_us).c_str(), time_text(m.mean_us).c_str(), time_text(m.p99_us).c_str(),
              time_text(m.max_us).c_str(), m.samples, m.deadline_misses, c.period_s * 1e3);
  if (c.failures) std::printf("    %zu steps failed; first: %s\n", c.failures, c.first_failure.c_str());
}

std::optional<double> ratio(double twin, double flight) {
  if (!std::isfinite(twin) || !std::isfinite(flight) || !(flight > 0)) return std::nullopt;
  return twin / flight;
}

}  // namespace

double flight_paper_figure(const flightlog::Report& r, const std::string& key) {
  if (key == "rmse_blimp") return r.paper.rmse_blimp.value_or(std::numeric_limits<double>::quiet_NaN());
  const auto& q = key == "rmse_quad_clipped" ? r.paper.quad_clipped : r.paper.quad_with_transients;
  return q && q->defined ? q->rmse : std::numeric_limits<double>::quiet_NaN();
}

namespace {

// The figures flight and twin share: key, flight, twin (NaN where one has none).
std::vector<std::tuple<const char*, double, double>> twin_figures(const flightlog::Report& r, const Twin& tw) {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  const auto& f = r.tracking;
  const auto& t = tw.run.tracking;
  std::vector<std::tuple<const char*, double, double>> out = {
      {"rmse_position_m", r.has_tracking ? f.rmse_position_m : nan, t.rmse_position_m},
      {"rmse_yaw_rad", r.has_tracking ? f.rmse_yaw_rad : nan, t.rmse_yaw_rad},
      {"rmse_combined", r.has_tracking ? f.rmse_combined : nan, t.rmse_combined}};
  for (const auto& [key, value] : tw.paper) out.emplace_back(key.c_str(), flight_paper_figure(r, key), value.value_or(nan));
  return out;
}

void print_twin(const flightlog::Report& r, const Extras& x) {
  if (!x.twin) return;
  const Twin& tw = *x.twin;
  const SimulateOptions& s = tw.options;
  std::printf("\n  flight twin (docs/replay.md#flight-twin---twin): %s%s%s on plant %s\n", tw.controller.c_str(),
              s.config.empty() ? "" : " with ", s.config.c_str(), s.plant.empty() ? s.vehicle.c_str() : s.plant.c_str());
  const double held_pct = tw.rows ? 100.0 * static_cast<double>(tw.held_rows) / static_cast<double>(tw.rows) : 0.0;
  std::printf("    from the log     start row %zu of %zu; %zu rows (%.1f %%) repeat the previous one (held samples)\n",
              tw.start_row + 1, tw.rows, tw.held_rows, held_pct);
  const auto short_list = [](const auto& values) {
    std::string out;
    char buf[32];
    for (double v : values) {
      std::snprintf(buf, sizeof buf, "%s%.3g", out.empty() ? "" : ", ", v);
      out += buf;
    }
    return out;
  };
  std::printf("                     steady force the model leaves unexplained %s N (world frame, %zu rows): the wind\n",
              short_list(tw.force_n).c_str(), tw.force_rows);
  std::printf("                     its fluctuation over 2-10 s: gusts of %.3g N per axis (tau %g s)\n", s.gust, s.gust_tau);
  std::printf("                     measurement noise per state %s\n", short_list(tw.noise).c_str());
  std::printf("                     compute: %s\n", tw.compute_description.c_str());
  std::printf("    stated           command delay %g ms\n", s.input_delay_ms);
  if (!tw.overridden.empty()) {
    std::string keys;
    for (const auto& k : tw.overridden) keys += (keys.empty() ? "" : ", ") + k;
    std::printf("    --twin-set       %s\n", keys.c_str());
  }
  if (tw.run.diverged) std::printf("    the twin stopped early: %s\n", tw.run.message.c_str());
  std::printf("    %-18s %10s %10s %12s\n", "", "flight", "twin", "twin/flight");
  for (const auto& [name, flight, twin] : twin_figures(r, tw)) {
    const auto q = ratio(twin, flight);
    char qt[32] = "n/a";
    if (q) std::snprintf(qt, sizeof qt, "%.3f", *q);
    std::printf("    %-18s %10s %10s %12s\n", name, std::isfinite(flight) ? figure_text(flight).c_str() : "n/a",
                std::isfinite(twin) ? figure_text(twin).c_str() : "n/a", qt);
  }
}

}  // namespace

void print_table(const flightlog::FlightLog& log, const flightlog::Report& r, const Extras& extras) {
  const runlog::RunLog& run = log.log;
  std::printf("nrtrack replay: %s\n", std::filesystem::path(log.path).filename().string().c_str());
  std::printf("  format %s, vehicle %s, controller %s, platform %s\n", log.format.c_str(),
              or_unknown(log.vehicle).c_str(), or_unknown(log.controller).c_str(), or_unknown(log.platform).c_str());
  if (run.rows())
    std::printf("  %zu rows, %.2f s (t = %.3f .. %.3f s)%s\n", run.rows(), duration_of(run), run.t.front(),
                run.t.back(), log.period_s > 0 ? "" : "");
  else
    std::printf("  no data rows\n");
  for (const auto& w : log.warnings) std::printf("  warning: %s\n", w.c_str());
  print_tracking(log, r);
  print_compute(log, r);
  print_paper(r);
  print_model_fit(extras);
  print_counterfactual(extras);
  print_twin(r, extras);
}

std::string report_json(const flightlog::FlightLog& log, const flightlog::Report& r, const Extras& extras) {
  const runlog::RunLog& run = log.log;
  JsonWriter j;
  j.begin_object()
      .field("log", log.path)
      .field("format", log.format);
  if (log.vehicle.empty()) j.key("vehicle").null();
  else j.field("vehicle", log.vehicle);
  j.field("controller", log.controller)
      .field("platform", log.platform)
      .field("rows", run.rows())
      .field("duration_s", duration_of(run))
      .field("period_s", log.period_s)
      .field("reference_lead_s", log.reference_lead_s);
  j.key("metadata").begin_object();
  for (const auto& [k, v] : run.metadata) j.field(k, v);
  j.end_object();
  j.key("notes").begin_array();
  for (const auto& n : log.notes) j.value(n);
  j.end_array();
  j.key("warnings").begin_array();
  for (const auto& w : log.warnings) j.value(w);
  j.end_array();

  j.key("metrics").begin_object().field("available", r.has_tracking);
  if (r.has_tracking) {
    const auto& m = r.tracking;
    j.field("rows", r.tracking_rows);
    write_tracking_fields(j, m);
    j.field("clip_begin_s", r.clip_begin_s).field("clip_end_s", r.clip_end_s);
  } else {
    j.field("reason", log.no_reference.empty() ? std::string("no row has a reference") : log.no_reference);
  }
  j.end_object();

  const auto& c = r.compute;
  j.key("compute").begin_object().field("available", c.samples > 0);
  write_compute_fields(j, c);
  j.field("period_ms", log.period_s * 1e3).end_object();

  const auto& p = r.paper;
  j.key("paper").begin_object();
  if (p.rule.empty()) {
    j.key("rule").null().field("reason", p.why_not);
  } else if (p.rule == "blimp") {
    j.field("rule", "docs/replay.md#blimp-rmse-rule");
    if (p.rmse_blimp) j.field("rmse_blimp", *p.rmse_blimp);
    else j.key("rmse_blimp").null().field("reason", p.why_not);
  } else {
    j.field("rule", "docs/replay.md#quadrotor-rmse-rule")
        .field("lookahead_s", p.quad_rule.lookahead_s)
        .field("yaw_weight", p.quad_rule.yaw_weight)
        .field("yaw_zeroed_where_ref_zero", p.quad_rule.zero_yaw_where_ref_zero);
    const auto figure = [&](const char* key, const char* pairs_key, const std::optional<metrics::QuadRmse>& q) {
      if (q && q->defined) j.field(key, q->rmse).field(pairs_key, q->pairs);
      else j.key(key).null();
    };
    figure("rmse_quad_clipped", "pairs_clipped", p.quad_clipped);
    figure("rmse_quad_with_transients", "pairs_with_transients", p.quad_with_transients);
    if (p.quad_clipped && p.quad_clipped->defined)
      j.key("clipped_rows").begin_array().value(p.quad_clipped->begin_row).value(p.quad_clipped->end_row).end_array();
  }
  if (!p.rule.empty() || p.compute_ms.samples) {
    j.field("compute_column", p.compute_column)
        .field("compute_skipped_rows", flightlog::PaperBlock::kSkippedRows)
        .field("compute_samples", p.compute_ms.samples);
    if (p.compute_ms.samples) j.field("compute_mean_ms", p.compute_ms.mean).field("compute_std_ms", p.compute_ms.std);
    else j.key("compute_mean_ms").null().key("compute_std_ms").null();
  }
  j.end_object();

  if (extras.model_fit || !extras.model_fit_unavailable.empty()) {
    j.key("model_fit").begin_object().field("available", extras.model_fit.has_value());
    if (extras.model_fit) {
      const ModelFit& f = *extras.model_fit;
      j.field("vehicle", f.vehicle).field("lookahead_s", f.lookahead_s).field("samples", f.samples)
          .field("skipped", f.skipped).field("thrust_map", f.thrust_map);
      j.key("outputs").begin_object();
      for (const auto& e : f.outputs)
        j.key(e.name).begin_object().field("mean", e.mean).field("rms", e.rms).field("max_abs", e.max_abs).end_object();
      j.end_object();
    } else {
      j.field("reason", extras.model_fit_unavailable);
    }
    j.end_object();
  }
  if (extras.counterfactual) {
    const Counterfactual& cf = *extras.counterfactual;
    j.key("counterfactual").begin_object()
        .field("controller", cf.controller)
        .field("period_s", cf.period_s)
        .field("reset_each_row", cf.reset_each_row)
        .field("failures", cf.failures);
    if (cf.failures) j.field("first_failure", cf.first_failure);
    j.key("inputs").begin_object();
    for (const auto& i : cf.inputs)
      j.key(i.name).begin_object()
          .field("logged_mean", i.logged_mean)
          .field("controller_mean", i.controller_mean)
          .field("rms_difference", i.rms_difference)
          .field("max_abs_difference", i.max_abs_difference)
          .end_object();
    j.end_object();
    const auto& m = cf.compute;
    j.key("compute").begin_object()
        .field("samples", m.samples).field("mean_us", m.mean_us).field("std_us", m.std_us)
        .field("median_us", m.median_us).field("p99_us", m.p99_us).field("max_us", m.max_us)
        .field("deadline_misses", m.deadline_misses)
        .end_object();
    j.end_object();
  }
  if (extras.twin) {
    const Twin& tw = *extras.twin;
    const SimulateOptions& s = tw.options;
    j.key("twin").begin_object();
    write_run_fields(j, tw.run);
    j.key("paper").begin_object();
    if (!tw.paper_rule.empty()) {
      j.field("rule", tw.paper_rule == "blimp" ? "docs/replay.md#blimp-rmse-rule" : "docs/replay.md#quadrotor-rmse-rule");
      for (const auto& [key, value] : tw.paper) {
        if (value) j.field(key, *value);
        else j.key(key).null();
      }
    } else {
      j.key("rule").null().field("reason", r.paper.why_not);
    }
    j.end_object();
    j.key("estimated").begin_object()
        .field("start_row", tw.start_row)
        .field("gust", s.gust)
        .field("held_rows", tw.held_rows)
        .field("force_rows", tw.force_rows)
        .field("wind", s.wind)
        .field("noise", s.noise)
        .field("x0", s.x0)
        .field("u0", s.u0)
        .field("compute", tw.compute_description)
        .key("fitted_states").begin_array();
    for (const auto& name : tw.fitted_states) j.value(name);
    j.end_array().end_object();
    j.key("stated").begin_object()
        .field("gust_tau", s.gust_tau).field("input_delay_ms", s.input_delay_ms)
        .field("plant", s.plant.empty() ? s.vehicle : s.plant).field("config", s.config)
        .end_object();
    j.key("overridden").begin_array();
    for (const auto& k : tw.overridden) j.value(k);
    j.end_array().end_object();
    j.key("twin_ratio").begin_object();
    for (const auto& [name, flight, twin] : twin_figures(r, tw)) {
      if (const auto q = ratio(twin, flight)) j.field(name, *q);
      else j.key(name).null();
    }
    j.end_object();
  }
  j.end_object();
  return j.str();
}


}  // namespace nrtrack::cli::replay
