// SPDX-License-Identifier: BSD-3-Clause
// cli_shard_file.cpp — shard part files: the writer, the schemas of suite and tune parts, the
// merge (see shard_file.hpp).
#include "shard_file.hpp"

#include "json_fields.hpp"

#include <nrtrack/runlog/file_text.hpp>
#include <nrtrack/runlog/run_log.hpp>

#include <algorithm>
#include <map>
#include <set>
#include <tuple>

namespace nrtrack::cli {

namespace {

constexpr const char* kFigures[] = {"rmse_position_m", "rmse_position_clipped_m", "rmse_yaw_rad",
                                    "rmse_combined"};

void text_list(const JsonField& f) {
  for (size_t i = 0, n = f.list(); i < n; ++i) f.item(i).text();
}

// ---- suite parts (cli_suite.cpp writes them; cli_suite_output.cpp prints the merge) ----

void suite_header(const JsonField& h) {
  h.only_keys({"suite", "platform", "figures", "controllers", "notes"});
  h.at("suite").text();
  h.at("platform").text_or_null();
  const JsonField figures = h.at("figures");
  for (size_t i = 0, n = figures.list(); i < n; ++i) {
    const JsonField f = figures.item(i);
    f.only_keys({"label", "run", "flight"});
    for (const char* k : {"label", "run", "flight"}) f.at(k).text();
  }
  text_list(h.at("controllers"));
  text_list(h.at("notes"));
}

// job.entries: one object per suite entry, the options it runs with (what makes two parts one
// job); the count of the job's entries.
size_t suite_job(const JsonField& job) {
  job.only_keys({"entries"});
  const JsonField entries = job.at("entries");
  const size_t n = entries.list();
  if (n == 0) entries.expected("a list of the suite's entries (a suite has at least one)");
  for (size_t i = 0; i < n; ++i)
    entries.item(i).each_member([](const std::string& key, const JsonField& v) {
      if (key == "twins")
        v.boolean();
      else if (v.json().is_array())
        text_list(v);
      else if (!v.json().is_number())
        v.text();
    });
  return n;
}

void run_metrics(const JsonField& m) {
  m.only_keys({"rmse_position_m", "rmse_yaw_rad", "rmse_combined", "rmse_position_clipped_m",
               "max_position_error_m", "saturation_fraction", "rows", "non_finite_rows", "reason",
               "clipped_reason"});
  for (const char* k : kFigures) m.at(k).number_or_null(kNonNegative);
  m.at("max_position_error_m").number_or_null(kNonNegative);
  m.at("saturation_fraction").number_or_null(kFraction);
  m.at("rows").count();
  m.at("non_finite_rows").count();
  for (const char* k : {"reason", "clipped_reason"})
    if (m.has(k)) m.at(k).text();
}

void run_compute(const JsonField& c) {
  c.only_keys({"samples", "mean_us", "std_us", "median_us", "p99_us", "max_us", "deadline_misses", "source",
               "model", "platform_entry", "pil"});
  c.at("samples").count();
  for (const char* k : {"mean_us", "std_us", "median_us", "p99_us", "max_us"})
    c.at(k).number_or_null(kNonNegative);
  c.at("deadline_misses").count();
  c.at("source").one_of({"measured", "emulated"});
  c.at("model").text();
  if (c.has("platform_entry")) c.at("platform_entry").text();
  if (c.has("pil")) {
    const JsonField p = c.at("pil");
    p.only_keys({"command", "unit", "samples", "median", "mean", "max", "mcu_hz"});
    p.at("command").text();
    p.at("unit").text();
    p.at("samples").count();
    for (const char* k : {"median", "mean", "max"}) p.at(k).number_or_null(kNonNegative);
    p.at("mcu_hz").number_or_null(kPositive);
  }
}

void run_energy(const JsonField& e) {
  e.only_keys({"estimate", "per_step_uj_mean", "per_step_uj_std", "reason", "power_w"});
  e.at("estimate").boolean();
  e.at("per_step_uj_mean").number_or_null(kNonNegative);
  e.at("per_step_uj_std").number_or_null(kNonNegative);
  if (e.has("reason")) e.at("reason").text();
  if (e.has("power_w")) e.at("power_w").number(kNonNegative);
}

// A result's controller: one of the table's columns (another would vanish from the tables), and
// the one its entry of the job runs.
void suite_controller(const JsonField& controller, const Json& controllers, const Json& entry,
                      size_t index) {
  controller.text();
  if (std::find(controllers.begin(), controllers.end(), controller.json()) == controllers.end())
    controller.expected("one of header.controllers " +
                        controllers.dump(-1, ' ', false, Json::error_handler_t::replace));
  const Json* own = entry.contains("controller") ? &entry["controller"] : nullptr;
  if (own && own->is_array()) own = own->size() == 1 ? &(*own)[0] : nullptr;
  if (own && *own != controller.json())
    controller.expected(own->dump(-1, ' ', false, Json::error_handler_t::replace) +
                        ", the controller of job.entries[" + std::to_string(index) + "]");
}

// A run: what `simulate --json` prints for it alone.
void suite_run(const JsonField& r, const Json& controllers, const Json& entry, size_t index) {
  r.only_keys({"vehicle", "plant", "controller", "trajectory", "speed", "seed", "period_s", "duration_s",
               "diverged", "message", "configs", "metrics", "compute", "platform", "isa", "energy", "events"});
  for (const char* k : {"vehicle", "plant", "trajectory"}) r.at(k).text();
  suite_controller(r.at("controller"), controllers, entry, index);
  r.at("speed").number(kPositive);
  r.at("seed").count();
  r.at("period_s").number(kPositive);
  r.at("duration_s").number(kNonNegative);
  if (r.at("diverged").boolean() || r.has("message")) r.at("message").text();
  if (r.has("configs")) {  // the configs that flew, by file (parts written before them lack it)
    const JsonField configs = r.at("configs");
    configs.only_keys({"vehicle", "plant", "controller"});
    for (const char* k : {"vehicle", "plant", "controller"}) configs.at(k).text();
  }
  run_metrics(r.at("metrics"));
  run_compute(r.at("compute"));
  r.at("platform").text_or_null();
  if (r.has("isa")) {  // the plugins' instruction-set levels (parts written before them lack it)
    const JsonField isa = r.at("isa");
    isa.only_keys({"vehicle", "plant", "controller"});
    for (const char* k : {"vehicle", "plant", "controller"}) isa.at(k).text_or_null();
  }
  run_energy(r.at("energy"));
  r.at("events").each_member([](const std::string&, const JsonField& v) { v.number(); });
}

// A flight: replay --json of the log (its own schema; the merge reads the figures of the
// header's flight keys and the paper block's reason).
void suite_flight(const JsonField& f, const Json& header, const Json& entry, size_t index) {
  f.only_keys({"controller", "trajectory", "speed", "file", "replay", "twins"});
  suite_controller(f.at("controller"), header["controllers"], entry, index);
  f.at("trajectory").text();
  f.at("speed").number(kPositive);
  f.at("file").text();
  const JsonField paper = f.at("replay").at("paper");
  paper.object();
  if (paper.has("reason")) paper.at("reason").text();
  for (const auto& fig : header["figures"]) {
    const std::string key = fig["flight"].get<std::string>();
    if (!key.empty() && paper.has(key.c_str())) paper.at(key.c_str()).number_or_null(kNonNegative);
  }
  for (const char* k : {"compute_mean_ms", "compute_std_ms"})
    if (paper.has(k)) paper.at(k).number_or_null(kNonNegative);
  if (f.has("twins") != entry.contains("twins"))
    f.expected(std::string(entry.contains("twins") ? "the flight's twins" : "no twins") + ", as job.entries[" +
               std::to_string(index) + "]");
  if (!f.has("twins")) return;
  const JsonField twins = f.at("twins");
  for (size_t i = 0, n = twins.list(64); i < n; ++i) {
    const JsonField t = twins.item(i);
    t.only_keys({"controller", "flown", "paper", "ratio", "reason"});
    const JsonField controller = t.at("controller");
    controller.text();
    const Json& known = header["controllers"];
    if (controller.json() != entry["controller"] && std::find(known.begin(), known.end(), controller.json()) == known.end())
      controller.expected("the flight's controller or one of header.controllers");
    t.at("flown").boolean();
    if (t.has("reason")) t.at("reason").text();
    for (const char* block : {"paper", "ratio"}) {
      if (!t.has(block) || t.at(block).json().is_null()) continue;
      t.at(block).each_member([](const std::string&, const JsonField& v) { v.number_or_null(kNonNegative); });
    }
  }
}

// Entry `index`'s result: a run, or a flight where job.entries[index] is a flight log.
void suite_result(const JsonField& result, const Json& header, const Json& job, size_t index) {
  result.object();
  if (result.json().size() != 1 || !(result.has("run") || result.has("flight")))
    result.expected("{\"run\": {...}} or {\"flight\": {...}}");
  const Json& entry = job["entries"][index];
  if (result.has("flight") != entry.contains("flight"))
    result.expected(std::string(entry.contains("flight") ? "a flight" : "a run") + ", as job.entries[" +
                    std::to_string(index) + "]");
  if (result.has("run"))
    suite_run(result.at("run"), header["controllers"], entry, index);
  else
    suite_flight(result.at("flight"), header, entry, index);
}

// ---- tune parts (cmd_tune.cpp writes them; cli_tune_output.cpp prints the merge) ----

const std::initializer_list<const char*> kStatuses = {"stable", "saturated", "unstable", "diverged",
                                                      "invalid"};

void numbers(const JsonField& f, size_t size, const Range& range) {
  if (f.list() != size) f.expected("a list of " + std::to_string(size) + " numbers");
  for (size_t i = 0; i < size; ++i) f.item(i).number(range);
}

constexpr size_t kMaxGridAxis = 10000;  // tune's --points and --t-points range

void tune_header(const JsonField& h) {
  h.only_keys({"kind", "vehicle", "controller", "config", "trajectories", "seeds", "seed", "objective",
               "platform", "base_alpha", "base_lookahead_s", "alpha_channels", "channel", "options", "grid"});
  h.at("kind").one_of({"alpha", "lookahead", "map"});
  h.at("vehicle").text();
  h.at("controller").text();
  h.at("config").text_or_null();
  const JsonField trajectories = h.at("trajectories");
  if (trajectories.list() == 0) trajectories.expected("a list of at least one trajectory");
  text_list(trajectories);
  if (h.at("seeds").count(1000) == 0) h.at("seeds").expected("a whole number from 1 to 1000");
  h.at("seed").count();
  h.at("objective").one_of({"rmse_position_clipped_m", "rmse_position_m", "rmse_yaw_rad", "rmse_combined"});
  h.at("platform").text_or_null();
  const JsonField channels = h.at("alpha_channels");
  text_list(channels);
  numbers(h.at("base_alpha"), channels.list(), kAnyNumber);
  h.at("base_lookahead_s").number(kPositive);
  h.at("channel").text();
  h.at("options").each_member([](const std::string&, const JsonField& v) { text_list(v); });
  // The grid as tune builds it: at most 10000 values on each axis (the summary's work is the
  // points times the lookaheads).
  const JsonField grid = h.at("grid");
  std::set<double> scales, lookaheads;
  for (size_t i = 0, n = grid.list(); i < n; ++i) {
    numbers(grid.item(i), 2, kPositive);
    scales.insert(grid.json()[i][0].get<double>());
    lookaheads.insert(grid.json()[i][1].get<double>());
  }
  if (grid.list() < 2 || scales.size() > kMaxGridAxis || lookaheads.size() > kMaxGridAxis)
    grid.expected("a sweep's grid: at least 2 points, at most " + std::to_string(kMaxGridAxis) +
                  " alpha scales and lookaheads");
}

size_t tune_entries(const JsonField& header) { return header.at("grid").list(); }

// One run of a point (cli_tune_eval.cpp's evaluate).
void tune_run(const JsonField& r) {
  r.only_keys({"trajectory", "seed", "status", "reason", "rmse_position_m", "rmse_position_clipped_m",
               "rmse_yaw_rad", "rmse_combined", "objective", "duration_s"});
  r.at("trajectory").text();
  r.at("seed").count();
  r.at("status").one_of(kStatuses);
  r.at("reason").text();
  for (const char* k : kFigures)
    if (r.has(k)) r.at(k).number_or_null(kNonNegative);
  if (r.has("objective")) r.at("objective").number_or_null(kNonNegative);
  if (r.has("duration_s")) r.at("duration_s").number(kNonNegative);
}

// A grid point: it must be the header's grid point of its index, with a run per trajectory and seed.
void tune_point(const JsonField& p, const Json& header, size_t index) {
  p.only_keys({"scale", "alpha", "alpha_matrix", "lookahead_s", "status", "reason", "rmse_position_m",
               "rmse_position_clipped_m", "rmse_yaw_rad", "rmse_combined", "objective", "runs"});
  const Json& at_grid = header["grid"][index];
  if (p.at("scale").number(kPositive) != at_grid[0].get<double>())
    p.at("scale").expected("header.grid[" + std::to_string(index) + "][0], " + at_grid[0].dump());
  if (p.at("lookahead_s").number(kPositive) != at_grid[1].get<double>())
    p.at("lookahead_s").expected("header.grid[" + std::to_string(index) + "][1], " + at_grid[1].dump());
  numbers(p.at("alpha"), header["base_alpha"].size(), kAnyNumber);
  if (p.has("alpha_matrix"))
    p.at("alpha_matrix").expected("no alpha_matrix (a sweep scales the alpha vector)");
  const bool stable = p.at("status").one_of(kStatuses) == "stable";
  p.at("reason").text_or_null();
  // Only a stable point has figures (a run shorter than its cushions may still lack one).
  for (const char* k : kFigures)
    if (const JsonField f = p.at(k); f.number_or_null(kNonNegative) && !stable)
      f.expected("null (the point is not stable)");
  p.at("objective").number_or_null(kNonNegative);
  const JsonField runs = p.at("runs");
  const size_t per_point = header["trajectories"].size() * header["seeds"].get<size_t>();
  if (runs.list() != per_point)
    runs.expected("a list of " + std::to_string(per_point) + " runs (trajectories x seeds)");
  for (size_t i = 0; i < per_point; ++i) tune_run(runs.item(i));
}

// ---- the part file ----

// A part nests 7 levels deep (a flight's replay block); room for more, never a stack's worth.
constexpr size_t kMaxDepth = 20;

struct Part {
  Json doc;
  size_t entries = 0;
  std::vector<std::pair<size_t, size_t>> results;  // (entry index, position in doc["results"])
};

// How deep the text's arrays and objects nest, counted before parsing: the parser itself copies
// a member's value when its object grows (ordered_json's pairs have a const key), recursively, so
// a document nested 100000 deep overflows the stack inside it.
size_t nesting_depth(const std::string& text) {
  size_t depth = 0, deepest = 0;
  bool in_string = false, escaped = false;
  for (const char c : text) {
    if (in_string) {
      if (escaped) escaped = false;
      else if (c == '\\') escaped = true;
      else if (c == '"') in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '{' || c == '[') {
      deepest = std::max(deepest, ++depth);
    } else if ((c == '}' || c == ']') && depth > 0) {
      --depth;
    }
  }
  return deepest;
}

Part read_part(const std::string& name, const std::string& text, ShardKind kind) {
  // Real parts nest 7 deep (the top-level object counted).
  if (nesting_depth(text) > kMaxDepth)
    throw Failure(name + ": nested deeper than " + std::to_string(kMaxDepth) + " levels");
  Part part;
  try {
    part.doc = Json::parse(text);
  } catch (const Json::exception&) {
    throw Failure(name + ": not a part file written by --shard ... --out (not JSON)");
  }
  const JsonField root(name, part.doc);
  if (!part.doc.is_object()) root.expected("a part file written by --shard ... --out (an object)");
  // The version first: another version's part has another schema.
  if (!root.has("nrtrack_version"))
    root.fail("no nrtrack_version: written by an nrtrack older than " NRTRACK_VERSION
              " (or not by --shard ... --out); run the shards again with this one");
  const std::string version = root.at("nrtrack_version").text();
  if (version != NRTRACK_VERSION)
    root.at("nrtrack_version")
        .fail("written by nrtrack " + version +
              "; this is nrtrack " NRTRACK_VERSION ": run the shards and the merge with one version");
  root.only_keys({"nrtrack_version", "header", "job", "shard", "entries", "results"});
  const JsonField header = root.at("header"), job = root.at("job");
  size_t entries = 0;
  if (kind == ShardKind::kSuite) {
    suite_header(header);
    entries = suite_job(job);
  } else {
    tune_header(header);
    job.only_keys({});
    entries = tune_entries(header);
  }
  const JsonField shard_field = root.at("shard");
  Shard shard;
  try {
    shard = parse_shard(shard_field.text());
  } catch (const Failure&) {
    shard_field.expected("I/N with 1 <= I <= N");
  }
  if (root.at("entries").count() != entries)
    root.at("entries").expected(std::to_string(entries) + ", the job's entries");
  part.entries = entries;
  const JsonField results = root.at("results");
  for (size_t k = 0, n = results.list(); k < n; ++k) {
    const JsonField r = results.item(k);
    r.only_keys({"index", "result"});
    const JsonField index = r.at("index");
    const size_t i = index.count();
    if (i >= entries) index.expected("an entry index below the job's " + std::to_string(entries));
    if (!shard.covers(i)) index.expected("an entry of shard " + shard.text());
    if (kind == ShardKind::kSuite)
      suite_result(r.at("result"), part.doc["header"], part.doc["job"], i);
    else
      tune_point(r.at("result"), part.doc["header"], i);
    part.results.emplace_back(i, k);
  }
  return part;
}

// The table has one cell per (controller, trajectory, speed): a second result for a cell
// would be lost, so two are refused, naming both.
void check_suite_cells(const std::vector<std::pair<std::string, std::string>>& parts,
                       const std::vector<Part>& read) {
  std::map<std::tuple<std::string, std::string, std::string, double>, std::string> cells;
  for (size_t p = 0; p < read.size(); ++p)
    for (const auto& [i, k] : read[p].results) {
      const Json& result = read[p].doc["results"][k]["result"];
      const std::string kind = result.contains("run") ? "run" : "flight";
      const Json& e = result[kind];
      const auto key = std::make_tuple(kind, e["controller"].get<std::string>(),
                                       e["trajectory"].get<std::string>(), e["speed"].get<double>());
      const std::string where = parts[p].first + ": results[" + std::to_string(k) + "]";
      const auto [it, fresh] = cells.emplace(key, where);
      if (!fresh)
        throw Failure(where + ": a second " + kind + " of " + std::get<1>(key) + " on " + std::get<2>(key) +
                      " at speed " + e["speed"].dump() + " (the first: " + it->second +
                      "); the table has one cell for each");
    }
}

}  // namespace

Json shard_part(const Json& header, const Json& job, const Shard& shard, size_t entries,
                const std::vector<size_t>& indices, const std::vector<Json>& results) {
  Json part;
  part["nrtrack_version"] = NRTRACK_VERSION;
  part["header"] = header;
  part["job"] = job;
  part["shard"] = shard.text();
  part["entries"] = entries;
  part["results"] = Json::array();
  for (size_t k = 0; k < indices.size(); ++k)
    part["results"].push_back({{"index", indices[k]}, {"result", results[k]}});
  return part;
}

Merged merge_shard_texts(const std::vector<std::pair<std::string, std::string>>& parts, ShardKind kind) {
  std::vector<Part> read;
  for (const auto& [name, text] : parts) read.push_back(read_part(name, text, kind));
  Merged m;
  if (read.empty()) return m;
  const Part& first = read[0];
  std::map<size_t, std::pair<size_t, size_t>> by_index;  // entry -> (part, position)
  for (size_t p = 0; p < read.size(); ++p) {
    for (const char* k : {"header", "job"})
      if (const std::string d = first_difference(read[p].doc[k], first.doc[k], k); !d.empty())
        throw Failure(parts[p].first + ": " + d +
                      " differs: from another job (other suite, grid, "
                      "platform or options) than " +
                      parts[0].first);
    for (const auto& [i, k] : read[p].results)
      if (const auto [it, fresh] = by_index.emplace(i, std::make_pair(p, k)); !fresh)
        throw Failure(parts[p].first + ": results[" + std::to_string(k) + "]: entry " + std::to_string(i) +
                      " is in two parts (also in " + parts[it->second.first].first + ")");
  }
  std::string missing;
  size_t absent = 0;
  for (size_t i = 0; i < first.entries; ++i)
    if (!by_index.count(i) && absent++ < 20) missing += (missing.empty() ? "" : ", ") + std::to_string(i);
  if (absent)
    throw Failure("the parts lack entries " + missing + (absent > 20 ? ", ..." : "") + " of " +
                  std::to_string(first.entries) + " (a shard missing?)");
  if (kind == ShardKind::kSuite) check_suite_cells(parts, read);
  m.header = first.doc["header"];
  for (auto& [i, at] : by_index)
    m.results.push_back(std::move(read[at.first].doc["results"][at.second]["result"]));
  return m;
}

Merged merge_shard_parts(const std::vector<std::string>& paths, ShardKind kind) {
  std::vector<std::pair<std::string, std::string>> parts;
  for (const auto& p : paths) parts.emplace_back(p, runlog::read_file_text(p));
  return merge_shard_texts(parts, kind);
}

}  // namespace nrtrack::cli
