// SPDX-License-Identifier: BSD-3-Clause
// contract_test.cpp — the CLI contract of the README, table-driven: every bad input exits with its
// code and one `error:` line free of control bytes, writes no output file, and leaves its inputs
// as they were; figures computed from nothing are null/n/a, never 0.
#include "run_command.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <sys/stat.h>

#include <filesystem>
#include <functional>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <vector>

namespace {

namespace fs = std::filesystem;

struct BadInput {
  const char* args;     // after the binary; {out} is the output path, {in} the input file,
                        // {log} a flight log (a copy of one of data/), {empty} an empty file,
                        // {dir} a folder, {cfg} an nr config without alpha, {foreign} a folder
                        // with the user's main.c and Makefile
  int code;
  const char* message;  // part of the error line (placeholders expanded)
};

using Placeholders = std::vector<std::pair<std::string, std::string>>;

size_t error_lines(const std::string& err) {
  size_t n = 0;
  for (size_t p = err.find("error: "); p != std::string::npos; p = err.find("error: ", p + 1)) ++n;
  return n;
}

bool has_control_bytes(const std::string& s) {
  for (unsigned char c : s)
    if ((c < 0x20 && c != '\n' && c != '\t') || c == 0x7F) return true;
  return false;
}

std::string expand(std::string s, const Placeholders& values) {
  for (const auto& [key, value] : values)
    for (size_t p; (p = s.find(key)) != std::string::npos;) s.replace(p, key.size(), value);
  return s;
}

// Shard files for the merge rows: real parts of a two-run suite and of a two-point tune sweep,
// and copies with one field damaged each. Returns their folder.
std::string make_shard_files() {
  using Json = nlohmann::ordered_json;
  const std::string dir = scratch_path("contract_shards");
  fs::remove_all(dir);
  fs::create_directories(dir);
  write_text(dir + "/suite.yaml", "name: two\ndefaults: {duration: 1}\nruns:\n  - controllers: [nr, fbl]\n"
                                  "    trajectories: [circle_horz]\n");
  const std::string suite = "simulate --suite " + dir + "/suite.yaml --out " + dir;
  for (const auto& args : {suite + "/part1.json --shard 1/2", suite + "/part2.json --shard 2/2",
                           suite + "/noisy2.json --shard 2/2 --noise 0.05 --seed 7",
                           "tune alpha --vehicle quadrotor --duration 1 --points 2 --out " + dir + "/tune.json --shard 1/1"})
    EXPECT_EQ(nrtrack(args).code, 0) << args;
  auto damaged = [&](const std::string& from, const std::string& name, const std::function<void(Json&)>& edit) {
    Json j = Json::parse(slurp(dir + "/" + from));
    edit(j);
    write_text(dir + "/" + name, j.dump());
  };
  damaged("part1.json", "empty-result.json", [](Json& j) { j["results"][0]["result"] = Json::object(); });
  damaged("part1.json", "run-5.json", [](Json& j) { j["results"][0]["result"]["run"] = 5; });
  damaged("part1.json", "negative-rmse.json",
          [](Json& j) { j["results"][0]["result"]["run"]["metrics"]["rmse_position_m"] = -1; });
  damaged("part1.json", "renamed.json", [](Json& j) { j["results"][0]["result"]["run"]["controller"] = "bogus"; });
  damaged("part1.json", "swapped.json", [](Json& j) { j["results"][0]["result"]["run"]["controller"] = "fbl"; });
  damaged("part1.json", "huge-entries.json", [](Json& j) { j["entries"] = 1000000000000000ull; });
  damaged("part1.json", "old-version.json", [](Json& j) { j["nrtrack_version"] = "0.0.1"; });
  damaged("part1.json", "unversioned.json", [](Json& j) { j.erase("nrtrack_version"); });
  damaged("tune.json", "tune-empty-result.json", [](Json& j) { j["results"][0]["result"] = Json::object(); });
  damaged("tune.json", "tune-off-grid.json", [](Json& j) { j["results"][0]["result"]["scale"] = 3.5; });
  damaged("tune.json", "tune-huge-entries.json", [](Json& j) { j["entries"] = 1000000000000000ull; });
  damaged("tune.json", "tune-negative.json",
          [](Json& j) { j["results"][0]["result"]["runs"][0]["duration_s"] = -1; });
  write_text(dir + "/not-json.json", "{\"header\": ");
  // Deep enough to overflow any recursive printer (written as text: dumping it would, here).
  std::string deep = slurp(dir + "/part1.json");
  deep.replace(deep.find("\"notes\":[]"), 10, "\"notes\":" + std::string(100000, '[') + std::string(100000, ']'));
  write_text(dir + "/deep.json", deep);
  write_text(dir + "/twice.yaml", "name: twice\ndefaults: {duration: 1}\nruns:\n  - controllers: [nr]\n"
                                  "    trajectories: [circle_horz]\n  - controllers: [nr]\n"
                                  "    trajectories: [circle_horz]\n    noise: 0.01\n");
  return dir;
}

TEST(Contract, EveryBadInputExitsWithItsCodeAndOneCleanErrorLine) {
  const std::string in = scratch_path("contract_in.csv");
  write_text(in, "t,x,y,z,yaw\n0,0,0,-1,0\n5,1,0,-1,0\n");
  const std::string log = scratch_path("contract_in.log");
  write_text(log, slurp(std::string(NRTRACK_TEST_DATA_DIR) + "/blimp/official_NR_CH.log"));
  const std::string empty = scratch_path("contract_empty.yaml"), dir = scratch_path("contract_dir");
  const std::string cfg = scratch_path("contract_no_alpha.yaml");
  write_text(empty, "");
  write_text(cfg, "plugin: nr\nrate_hz: 25\n");
  fs::create_directories(dir);
  // #21.2-#21.6: names with terminal controls, another spelling of {out}, oversized inputs.
  const std::string esc_name = scratch_path("contract_esc_name.yaml"), csi_suite = scratch_path("contract_csi_suite.yaml");
  const std::string nl_suite = scratch_path("contract_nl_suite.yaml"), label_suite = scratch_path("contract_label_suite.yaml");
  write_text(esc_name, "name: \"red\\e[31mtext\"\nwaypoints:\n  - {t: 0, x: 0, y: 0, z: -1, yaw: 0}\n"
                       "  - {t: 5, x: 1, y: 0, z: -1, yaw: 0}\n");
  const std::string runs = "runs:\n  - {controllers: [nr], trajectories: [helix]}\n";
  write_text(csi_suite, "name: \"a\\x9b31mb\"\ndefaults: {vehicle: quadrotor}\n" + runs);
  write_text(nl_suite, "name: \"two\\nlines\"\ndefaults: {vehicle: quadrotor}\n" + runs);
  write_text(label_suite, "name: labels\nnotes: [\"fine\", \"\\e]0;title\\a\"]\ndefaults: {vehicle: quadrotor}\n" + runs);
  const std::string huge_suite = scratch_path("contract_huge_suite.yaml");
  {
    std::string t = "name: huge\ndefaults: {vehicle: quadrotor}\nruns:\n  - controllers: [nr]\n    speeds: [";
    for (int i = 1; i <= 1000; ++i) t += (i > 1 ? "," : "") + std::to_string(i);
    t += "]\n    trajectories: [";
    for (int i = 0; i < 1001; ++i) t += std::string(i ? "," : "") + "helix";
    write_text(huge_suite, t + "]\n");
  }
  const std::string big_cfg = scratch_path("contract_big_config.yaml");
  write_text(big_cfg, "plugin: nr\nalpha: [" + std::string(2u << 20, '1') + "]\n");
  const std::string platform_huge = scratch_path("contract_platform_huge.yaml");
  write_text(platform_huge, "name: huge\ncompute:\n  - {model: lognormal, mean_ms: 1, std_ms: 1e300}\n");
  const std::string linked = scratch_path("contract_linked_dir");
  fs::remove(linked);
  fs::create_directory_symlink(fs::path(scratch_path("")).parent_path(), linked);
  const std::string foreign = scratch_path("contract_foreign");
  fs::create_directories(foreign);
  write_text(foreign + "/main.c", "int main(void) { return 0; }\n");
  write_text(foreign + "/Makefile", "all:\n");
  const std::string shards = make_shard_files();
  const std::vector<BadInput> cases = {
      // parse errors: exit 2, never CLI11's own codes
      {"simulate --speed abc", 2, "--speed"},
      {"simulate --bogus", 2, "--bogus"},
      {"nosuchcmd", 2, "unknown command 'nosuchcmd'"},
      {"tune", 2, "nrtrack tune: a command is required"},
      {"codegen --float --double --out {out}", 2, "--float excludes --double"},
      {"codegen --vehicle quadrotor", 2, "--out is required"},
      // tune options
      {"tune alpha --vehicle quadrotor --channel bogus --csv {out}", 2,
       "--channel 'bogus': expected all, a channel name (thrust, p, q, r)"},
      {"tune alpha --vehicle quadrotor --from 2 --to 1 --csv {out}", 2, "need 0 < --from < --to"},
      {"tune alpha --vehicle quadrotor --write {out}", 2, "--write goes with --optimize"},
      {"tune alpha --vehicle quadrotor --optimize --algorithm simplex --write {out}", 2,
       "--algorithm 'simplex'"},
      {"tune alpha --vehicle quadrotor --plot /nonexistent/dir/a.svg", 3, "is not writable"},
      // invalid numbers
      {"simulate --duration 0 --log {out}", 2, "--duration must be a positive, finite time"},
      {"simulate --duration -1 --log {out}", 2, "--duration"},
      {"simulate --duration inf --log {out}", 2, "--duration"},
      {"simulate --duration nan --log {out}", 2, "--duration"},
      {"simulate --plant-step 0 --log {out}", 2, "--plant-step"},
      {"simulate --gust nan --log {out}", 2, "--gust must be a finite force"},
      {"simulate --input-delay nan --log {out}", 2, "--input-delay"},
      {"simulate --speed 0 --log {out}", 2, "--speed"},
      {"simulate --seed -1 --log {out}", 2, "--seed must be a whole number >= 0 (got '-1')"},
      {"simulate --suite paper-blimp --jobs -1 --out {out}", 2, "--jobs must be a whole number from 0 to 1024"},
      {"replay {log} --model-fit --fit-stride 0 --plot {out}", 2, "--fit-stride must be a whole number >= 1 (got '0')"},
      {"replay {log} --model-fit --fit-stride -1 --plot {out}", 2, "--fit-stride must be a whole number >= 1"},
      {"replay {log} --model-fit --lookahead 0 --plot {out}", 2, "--lookahead must be a positive, finite time"},
      {"replay {log} --model-fit --lookahead -1s --plot {out}", 2, "--lookahead must be a positive, finite time"},
      {"replay {log} --model-fit --lookahead nan --plot {out}", 2, "--lookahead: 'nan' is not a finite time"},
      {"tune alpha --points 1 --csv {out}", 2, "--points must be a whole number from 2 to 10000 (got '1')"},
      {"tune alpha --from 0 --csv {out}", 2, "need 0 < --from < --to"},
      {"tune alpha --from nan --csv {out}", 2, "need 0 < --from < --to"},
      {"tune alpha --seeds 0 --csv {out}", 2, "--seeds must be a whole number from 1 to 1000"},
      {"tune alpha --jobs -1 --csv {out}", 2, "--jobs must be a whole number from 0 to 1024"},
      {"tune alpha --optimize --max-evals 1 --write {out}", 2, "--max-evals must be a whole number from 2 to 100000"},
      {"tune lookahead --from 2s --to 900ms --csv {out}", 2, "need 0 < --from < --to"},
      {"tune map --t-points 1 --csv {out}", 2, "--t-points must be a whole number from 2 to 10000"},
      {"tune map --t-from 0 --csv {out}", 2, "need 0 < --t-from < --t-to"},
      {"bench --steps 0", 2, "--steps must be a whole number from 1 to 10000000 (got '0')"},
      {"bench --steps 1e9", 2, "--steps must be a whole number from 1 to 10000000"},
      {"bench --warmup -1", 2, "--warmup must be a whole number from 0 to 10000000"},
      {"model eval --x nan,0,0,0,0,0,0,0,0,0,0,0", 2, "--x: 'nan' is not a number"},
      {"model eval --vehicle quadrotor --u 1,2,3", 2, "--u: expected 4 comma-separated values, got 3"},
      // times: a bare number in the option's documented unit, or a unit suffix; nothing else
      {"simulate --plant-step 5parsec --log {out}", 2, "--plant-step: unknown unit 'parsec' in '5parsec'"},
      {"simulate --duration 2h --log {out}", 2, "--duration: unknown unit 'h'"},
      {"simulate --duration 5m --log {out}", 2, "--duration: unknown unit 'm'"},
      {"simulate --gust-tau fast --log {out}", 2, "--gust-tau: 'fast' is not a time"},
      {"simulate --latency 2xs --log {out}", 2, "--latency: unknown unit 'xs'"},
      {"simulate --input-delay 1e400ms --log {out}", 2, "--input-delay: '1e400ms' is not a"},
      {"simulate --vehicle quadrotor --cushion -1s --log {out}", 2, "--cushion must be a finite time >= 0"},
      {"replay {log} --model-fit --lookahead 1.2parsec --plot {out}", 2, "--lookahead: unknown unit"},
      {"tune alpha --optimize --with-lookahead --t-from 1x --write {out}", 2, "--t-from: unknown unit 'x'"},
      // options that cannot act are refused, not ignored
      {"simulate --cushion 2 --log {out}", 2, "--cushion applies to the quadrotor trajectories"},
      {"simulate --vehicle quadrotor -t {in} --speed 2 --log {out}", 2, "--speed does not apply to a trajectory file"},
      // bounded work
      {"simulate --duration 1e9 --log {out}", 2, "shorten --duration"},
      {"simulate --plant-step 1e-9 --log {out}", 2, "lengthen --plant-step"},
      // files: never an input, never two outputs in one, unwritable is exit 3 before the work
      {"simulate --vehicle quadrotor -t {in} --log {in}", 2, "is one of the inputs"},
      {"simulate --log {out} --plot {out}", 2, "name the same file"},
      {"simulate --log /nonexistent/dir/run.csv", 3, "is not writable"},
      {"replay {in} --commands-csv {in} --controller nr", 2, "is one of the inputs"},
      {"codegen --out {foreign}", 2, "would overwrite Makefile, main.c, which nrtrack codegen did not write"},
      {"codegen --out {in}", 3, "is not a folder"},
      // bounded work
      {"tune map --points 1000 --t-points 1000 --csv {out}", 2, "more than 100000): fewer --points"},
      // options that cannot act are refused, not ignored
      {"replay {log} --lookahead 1s --plot {out}", 2, "--lookahead and --fit-stride go with --model-fit"},
      {"replay {log} --set alpha=1 --plot {out}", 2, "--config and --set go with --controller NAME"},
      {"replay {log} --reset-each-row --plot {out}", 2, "--reset-each-row goes with --controller"},
      {"replay {log} --vehicle blimp --plot {out}", 2, "choose the model of --model-fit or --controller"},
      {"tune alpha --algorithm cobyla --csv {out}", 2, "--algorithm goes with --optimize"},
      {"tune alpha --t-from 1 --csv {out}", 2, "--t-from and --t-to bound T for --optimize --with-lookahead"},
      {"tune alpha --optimize --points 5 --write {out}", 2, "--points and --linear shape a sweep's grid"},
      // one spelling per concept: a vehicle parameter is --vehicle-set everywhere
      {"model eval --set mass=2", 2, "--set"},
      // the right source named: the file the user gave, the override the user typed
      {"simulate --config {empty} --log {out}", 2, "{empty}: has no keys"},
      {"simulate --controller nmpc --config {empty} --log {out}", 2, "{empty}: has no keys"},
      {"simulate --config {dir} --log {out}", 2, "{dir}: is a folder, not a config file"},
      {"simulate --vehicle {dir} --log {out}", 2, "{dir}: is a folder, not a config file"},
      {"simulate --vehicle {empty} --log {out}", 2, "{empty}: has no keys"},
      {"simulate -t {dir} --log {out}", 2, "{dir}: is a folder, not a trajectory file"},
      {"simulate --config {cfg} --log {out}", 2, "{cfg}: key 'alpha' is not set"},
      {"codegen --vehicle quadrotor --config {empty} --out {out}", 2, "{empty}: has no keys"},
      {"replay {log} --controller nr --config {dir} --commands-csv {out}", 2, "{dir}: is a folder"},
      {"tune alpha --config {empty} --csv {out}", 2, "{empty}: has no keys"},
      {"simulate --controller nmpc --set input_lower=1,2,3,4 --log {out}", 2,
       "error: --set input_lower=1,2,3,4: controller 'nmpc' refused its parameters"},
      {"simulate --vehicle-set input_upper=-5,-5,-5,-5 --log {out}", 2,
       "error: --vehicle-set input_upper=-5,-5,-5,-5: vehicle 'blimp' refused its parameters"},
      {"simulate --vehicle quadrotor --plant-set input_upper=-5,-5,-5,-5 --log {out}", 2,
       "error: --plant-set input_upper=-5,-5,-5,-5: vehicle 'quadrotor'"},
      {"model eval --vehicle quadrotor --vehicle-set input_upper=-5,-5,-5,-5", 2,
       "error: --vehicle-set input_upper=-5,-5,-5,-5: vehicle 'quadrotor'"},
      {"simulate --vehicle quadrotor --plant-set mass=-1 --log {out}", 2, "--plant-set: key 'mass'"},
      {"simulate --vehicle-set bogus=1 --log {out}", 2, "--vehicle-set: key 'bogus'"},
      // hostile bytes are escaped
      {"simulate -t \"$(printf 'bad\\033]0;title\\007.csv')\"", 2, "bad\\x1B]0;title\\x07.csv"},
      // #21.2: names read from files are one line of plain text (they are printed in tables)
      {"simulate --vehicle quadrotor -t {esc_name} --log {out}", 2, "{esc_name}:1: name must be one line of plain text"},
      {"simulate --suite {csi_suite} --out {out}", 2, "{csi_suite}:1: key 'name': control character \\u009B"},
      {"simulate --suite {nl_suite} --out {out}", 2, "{nl_suite}:1: key 'name': control character \\x0A"},
      {"simulate --suite {label_suite} --out {out}", 2, "key 'notes': control character \\x1B"},
      // #21.3: one file, one output, by identity, not spelling
      {"simulate --vehicle quadrotor --duration 1 --log {out} --plot {out_dotted}", 2, "name the same file"},
      {"simulate --vehicle quadrotor --duration 1 --log {out} --plot {out_linked}", 2, "name the same file"},
      {"tune alpha --points 2 --csv {out} --plot {out_dotted}", 2, "--csv and --plot name the same file"},
      {"replay {log} --plot {out} --commands-csv {out_linked} --controller nr", 2, "name the same file"},
      // #21.5: bounded work, counted before the work; every reader bounded
      {"tune map --points 10000 --t-points 10000 --csv {out}", 2, "100000000 runs (points x trajectories x seeds"},
      {"tune alpha --optimize --max-evals 100000 --seeds 1000 -t circle_horz -t helix --write {out}", 2,
       "up to 200000000 runs (--max-evals x trajectories x --seeds"},
      {"simulate --suite {huge_suite} --out {out}", 2, "the suite would fly more than 100000 runs"},
      {"simulate --config {big_cfg} --log {out}", 2, "holds more than 1 MiB"},
      {"simulate --config /dev/zero --log {out}", 2, "/dev/zero': it holds more than 1 MiB"},
      {"simulate --platform /dev/zero --log {out}", 2, "/dev/zero': it holds more than 1 MiB"},
      // #21.6: no number from nothing
      {"simulate --duration 10ms --log {out}", 2, "is shorter than one control period of 'nr' (0.025 s)"},
      {"simulate --set rate_hz=0.001 --log {out}", 2, "shorter than one control period of 'nr' (1000 s)"},
      {"simulate --platform {platform_huge} --log {out}", 2, "key 'std_ms': must be a compute time from 0 to 1 h"},
      // #18.4: --start anchors the blimp's built-in paths; nothing else takes it
      {"simulate --vehicle quadrotor --start 0,0,-1,0 --log {out}", 2, "the quadrotor trajectories are fixed in space"},
      {"simulate --vehicle quadrotor -t {in} --start 0,0,-1,0 --log {out}", 2, "--start does not apply to a trajectory file"},
      {"simulate --start 1,2,3 --log {out}", 2, "--start: expected 4 comma-separated values, got 3"},
      {"simulate --start 1,2,3,nan --log {out}", 2, "--start: 'nan' is not a number"},
      // #18.1: the flight twin's options
      {"replay {log} --twin-set gust=0 --plot {out}", 2, "--twin-set goes with --twin"},
      {"replay {qlog} --twin --vehicle blimp --plot {out}", 2, "{qlog}: a quadrotor flight cannot be fitted with vehicle 'blimp'"},
      {"replay {log} --twin --twin-set trajectory=helix --plot {out}", 2, "--twin-set trajectory: the twin flies the log's own reference"},
      {"replay {log} --twin --twin-set bogus=1 --plot {out}", 2, "--twin-set bogus=1: key 'bogus': not a simulate option"},
      {"replay {log} --twin --twin-set gust --plot {out}", 2, "--twin-set 'gust': expected KEY=VALUE"},
      {"replay {log} --twin --commands-csv {out}", 2, "--twin flies it"},
      // #21.8: an empty value names nothing, whichever option it is given to
      {"simulate --log \"\"", 2, "--log: an empty value names nothing"},
      {"simulate --plot \"\"", 2, "--plot: an empty value names nothing"},
      {"simulate --config \"\" --log {out}", 2, "--config: an empty value names nothing"},
      {"tune alpha --csv \"\"", 2, "--csv: an empty value names nothing"},
      {"codegen --prefix \"\" --out {out}", 2, "--prefix: an empty value names nothing"},
      {"replay \"\"", 2, "log: an empty value names nothing"},
      // #21.9: codegen prefixes that would clash with the names codegen writes whatever the prefix
      {"codegen --prefix main --out {out}", 2, "--prefix main: the file main.c, which codegen writes"},
      {"codegen --prefix m --out {out}", 2, "--prefix m: the file main.c"},
      {"codegen --prefix pi --controller nr --out {out}", 2, "--prefix pi: the file pil.c"},
      {"codegen --prefix nrtrack_sincos --out {out}", 2,
       "--prefix nrtrack_sincos: the file nrtrack_sincos.h"},
      {"codegen --prefix i --out {out}", 2, "--prefix i: it makes the name if (from nrtrack_probe_f)"},
      // #21.4: merged inputs are inputs (every field of a shard file checked, one job only)
      {"simulate --merge {shards}/empty-result.json", 2,
       "{shards}/empty-result.json: results[0].result: expected {\"run\": {...}} or {\"flight\": {...}} (got an object)"},
      {"simulate --merge {shards}/run-5.json", 2, "{shards}/run-5.json: results[0].result.run: expected an object (got 5)"},
      {"simulate --merge {shards}/negative-rmse.json", 2,
       "{shards}/negative-rmse.json: results[0].result.run.metrics.rmse_position_m: expected a number >= 0 or null (got -1)"},
      {"simulate --merge {shards}/renamed.json {shards}/part2.json", 2,
       "{shards}/renamed.json: results[0].result.run.controller: expected one of header.controllers [\"nr\",\"fbl\"] (got \"bogus\")"},
      {"simulate --merge {shards}/swapped.json {shards}/part2.json", 2,
       "{shards}/swapped.json: results[0].result.run.controller: expected \"nr\", the controller of job.entries[0]"},
      {"simulate --merge {shards}/huge-entries.json", 2,
       "{shards}/huge-entries.json: entries: expected 2, the job's entries (got 1000000000000000)"},
      {"simulate --merge {shards}/part1.json {shards}/noisy2.json", 2,
       "{shards}/noisy2.json: job.entries[0].seed[0] differs: from another job"},
      {"simulate --merge {shards}/old-version.json {shards}/part2.json", 2,
       "{shards}/old-version.json: nrtrack_version: written by nrtrack 0.0.1; this is nrtrack "},
      {"tune merge {shards}/unversioned.json", 2,
       "{shards}/unversioned.json: no nrtrack_version: written by an nrtrack older than "},
      {"simulate --merge {shards}/not-json.json", 2, "{shards}/not-json.json: not a part file written by --shard"},
      {"simulate --merge {shards}/deep.json {shards}/part2.json --json", 2,
       "{shards}/deep.json: nested deeper than 20 levels"},
      {"tune merge {shards}/tune-empty-result.json", 2, "{shards}/tune-empty-result.json: results[0].result: missing 'scale'"},
      {"tune merge {shards}/tune-off-grid.json", 2,
       "{shards}/tune-off-grid.json: results[0].result.scale: expected header.grid[0][0]"},
      {"tune merge {shards}/tune-huge-entries.json", 2,
       "{shards}/tune-huge-entries.json: entries: expected 2, the job's entries (got 1000000000000000)"},
      {"tune merge {shards}/tune-negative.json", 2,
       "{shards}/tune-negative.json: results[0].result.runs[0].duration_s: expected a number >= 0 (got -1)"},
      {"tune merge {shards}/part1.json", 2, "{shards}/part1.json: header.suite: not a field"},
      // #21.8: options that cannot act are refused; a suite's second entry for one cell is refused
      {"simulate --merge {shards}/part1.json {shards}/part2.json --noise 5", 2, "--noise does not go with --merge"},
      {"simulate --merge {shards}/part1.json {shards}/part2.json --platform paper-blimp-laptop", 2,
       "--platform does not go with --merge"},
      {"simulate --suite {shards}/twice.yaml --out {out}", 2,
       "{shards}/twice.yaml:6: a second run of nr on circle_horz at speed 1 (the first: {shards}/twice.yaml:4)"},
      // #18.3: identify's inputs: flights, a vehicle it can fit, groups to hold out, windows
      {"identify --out {out}", 2, "identify: give flight logs (LOG...) or --suite NAME|FILE"},
      {"identify {log} --vehicle quadrotor --out {out}", 2, "{log}: a blimp flight cannot be fitted with vehicle 'quadrotor'"},
      {"identify {in} --out {out}", 2, "{in}"},
      {"identify {log} --holdout trajectory --out {out}", 2, "{log}: --holdout trajectory needs each flight's trajectory"},
      {"identify {log} --holdout flight --out {out}", 2, "--holdout flight: the flights form one group"},
      {"identify {log} --holdout-out {out} --out {out}", 2, "--holdout-out goes with --holdout"},
      {"identify {log} --window 0 --out {out}", 2, "--window must be a positive time (got 0 s)"},
      {"identify {log} --every -1s --out {out}", 2, "--every must be a positive time (got -1 s)"},
      {"identify {log} --window 100 --out {out}", 2, "{log}: no window of 100 s starts on a measured row"},
      {"identify {log} --out {log}", 2, "is one of the inputs; refusing to overwrite it"},
#if NRTRACK_HAVE_DDS
      // #19.3: fly and plant refuse before any DDS traffic: the link, the geofence, the safety options
      {"fly --dds --vehicle quadrotor --controller bogus --log {out}", 2, "unknown controller 'bogus'"},
      {"fly --vehicle quadrotor --log {out}", 2, "fly talks to the vehicle over DDS: give --dds"},
      {"fly --dds --vehicle quadrotor --cushion 0 --geofence -1,1,-1,1,-3,-1 --log {out}", 2,
       "--geofence excludes the start r(0): z = -0.600 m is outside the geofence's [-3.000, -1.000] m"},
      {"fly --dds --vehicle quadrotor --geofence 1,-1,0,1,0,1 --log {out}", 2,
       "--geofence: each minimum must be below its maximum (1 >= -1)"},
      {"fly --dds --vehicle blimp --thrust-map iris_sitl --log {out}", 2, "--thrust-map is the PX4 link's"},
      {"fly --dds --vehicle quadrotor --thrust-map bogus --log {out}", 2,
       "--thrust-map: 'bogus' is none of iris_sitl, gz_x500_sitl, holybro_x500v2"},
      {"fly --dds --vehicle quadrotor --arm --dry-run --log {out}", 2, "--arm and --dry-run"},
      {"fly --dds --vehicle quadrotor --on-fault crash --log {out}", 2, "--on-fault must be hold or land (got 'crash')"},
      {"fly --dds --vehicle quadrotor --namespace px4_1 --log {out}", 2, "topic name: 'px4_1' must start with '/'"},
      {"fly --dds --vehicle quadrotor --max-start-distance 0 --log {out}", 2, "--max-start-distance must be a positive"},
      {"plant --vehicle quadrotor --log {out}", 2, "plant talks to the vehicle over DDS: give --dds"},
      {"plant --dds --vehicle quadrotor --rate 0 --log {out}", 2, "--rate must be a frequency > 0 and <= 10000 Hz (got 0)"},
      {"plant --dds --vehicle quadrotor --odom-topic /x --log {out}", 2, "--odom-topic and --wrench-topic are the ROS 2 link's"},
#endif
      // #18.2: the plant's actuator lag: a time constant >= 0 that outlasts the plant step
      {"simulate --vehicle quadrotor_hw -t circle_horz --plant-set input_lag=-1,0,0,0 --log {out}", 2, "input_lag"},
      {"simulate --vehicle quadrotor_hw -t circle_horz --plant-step 5 --plant-set input_lag=0.002,0,0,0 --log {out}", 2,
       "vehicle 'quadrotor': input_lag 0.002000 s is shorter than the plant step (0.005000 s)"},
      // #22.1: NRTRACK_ISA names no instruction-set level of this build (a level this CPU lacks: isa_test.cpp)
      {"NRTRACK_ISA=x86-64-v9 plugins", 2, "NRTRACK_ISA=x86-64-v9: no instruction-set level of this "},
      {"NRTRACK_ISA=avx simulate --vehicle quadrotor -t helix --duration 1 --log {out}", 2,
       "NRTRACK_ISA=avx: no instruction-set level of this "},
      {"NRTRACK_ISA=v4\x1b[31m bench --steps 10", 2, "NRTRACK_ISA=v4\\x1B[31m: no instruction-set level"},
  };
  for (const auto& c : cases) {
    const std::string out = scratch_path("contract_out.csv");
    fs::remove(out);
    const std::string before = slurp(in), log_before = slurp(log);
    const std::string out_dotted = fs::path(out).parent_path().string() + "/./" + fs::path(out).filename().string();
    const std::string out_linked = linked + "/" + fs::path(out).filename().string();
    const Placeholders values{{"{out_dotted}", out_dotted}, {"{out_linked}", out_linked}, {"{out}", out},
                              {"{in}", in}, {"{log}", log}, {"{empty}", empty}, {"{dir}", dir}, {"{cfg}", cfg},
                              {"{foreign}", foreign}, {"{esc_name}", esc_name}, {"{csi_suite}", csi_suite},
                              {"{nl_suite}", nl_suite}, {"{label_suite}", label_suite},
                              {"{huge_suite}", huge_suite}, {"{big_cfg}", big_cfg},
                              {"{platform_huge}", platform_huge},
                              {"{qlog}", std::string(NRTRACK_TEST_DATA_DIR) + "/quad/mpc_CH.log"}, {"{shards}", shards}};
    const std::string args = expand(c.args, values);
    const auto r = nrtrack(args);
    EXPECT_EQ(r.code, c.code) << args << "\n" << r.err;
    EXPECT_EQ(error_lines(r.err), 1u) << args << "\n" << r.err;
    EXPECT_NE(r.err.find(expand(c.message, values)), std::string::npos) << args << "\n" << r.err;
    EXPECT_FALSE(has_control_bytes(r.err)) << args;
    EXPECT_FALSE(fs::exists(out)) << args << ": an output appeared";
    EXPECT_EQ(slurp(in), before) << args << ": the input changed";
    EXPECT_EQ(slurp(log), log_before) << args << ": the log changed";
    EXPECT_EQ(slurp(foreign + "/main.c"), "int main(void) { return 0; }\n") << args;
    EXPECT_FALSE(fs::exists(foreign + "/.nrtrack-codegen")) << args;
  }
}

TEST(Contract, HelpStillExitsZero) {
  for (const char* args : {"--help", "simulate --help", "tune alpha --help", "--version"}) {
    const auto r = nrtrack(args);
    EXPECT_EQ(r.code, 0) << args;
    EXPECT_EQ(r.err, "") << args;
  }
}

// README: "each numeric option has a range stated in --help". An option is numeric by its type
// name; its help names a range when it says "> 0", ">= 0", "> --from", "1 to 1000" or "any finite".
TEST(Contract, EveryNumericOptionsHelpNamesItsRange) {
  const std::set<std::string> numeric = {"FLOAT", "INT", "UINT", "N", "TIME", "HZ", "SCALE", "SIGMA[,...]",
                                         "FX,FY,FZ", "X1,...", "U1,...", "TIME|measured"};
  const std::regex range(R"((>=?|<=?) (-?[0-9]|--[a-z])|[0-9] to [0-9]|any finite)");
  std::vector<std::pair<const char*, size_t>> commands{{"simulate --help", 15}, {"tune alpha --help", 15}};
#if NRTRACK_HAVE_DDS
  commands.insert(commands.end(), {{"fly --help", 7}, {"plant --help", 12}});
#endif
  for (const auto& [command, least] : commands) {
    const auto r = nrtrack(command);
    ASSERT_EQ(r.code, 0) << command;
    // One entry per option: its line ("  --speed FLOAT=1  Trajectory ...") and any continuation.
    std::vector<std::string> entries;
    std::istringstream lines(r.out);
    for (std::string line; std::getline(lines, line);) {
      if (line.rfind("  -", 0) == 0) entries.push_back(line);
      else if (!entries.empty() && line.rfind("      ", 0) == 0) entries.back() += " " + line;
    }
    size_t checked = 0;
    for (const auto& e : entries) {
      std::istringstream words(e);
      std::string names, type;
      words >> names >> type;
      if (!numeric.count(type.substr(0, type.find('=')))) continue;
      ++checked;
      EXPECT_TRUE(std::regex_search(e, range)) << command << ": no range in the help of " << names << ":\n" << e;
    }
    EXPECT_GE(checked, least) << command << ": the numeric options were not found in\n" << r.out;
  }
}

TEST(Contract, FiguresFromNothingAreNullNotZero) {
  // A log with only its header: no figure, exit 1.
  const std::string log = scratch_path("contract_header_only.log");
  write_text(log, slurp(std::string(NRTRACK_TEST_DATA_DIR) + "/blimp/official_NR_CH.log").substr(0, 600));
  std::string header = slurp(log);
  header = header.substr(0, header.find('\n') + 1);
  write_text(log, header);
  const auto r = nrtrack("replay " + log + " --json");
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_EQ(r.out.find("\"rmse_blimp\":0"), std::string::npos) << r.out;
  // A diverged run reports no tracking figures (its partial ones are no result).
  const auto d = nrtrack("simulate --vehicle quadrotor --set alpha=2000 --set input_clamp=false --json");
  EXPECT_EQ(d.code, 1);
  EXPECT_NE(d.out.find("\"rmse_position_m\":null"), std::string::npos) << d.out;
  EXPECT_NE(d.out.find("\"reason\":\"the run stopped early"), std::string::npos) << d.out;
  // A run shorter than the cushion has no clipped figure, with the reason.
  const auto s = nrtrack("simulate --vehicle quadrotor --duration 2 --json");
  EXPECT_EQ(s.code, 0) << s.err;
  EXPECT_NE(s.out.find("\"rmse_position_clipped_m\":null"), std::string::npos) << s.out;
  EXPECT_NE(s.out.find("\"clipped_reason\":\"no row in the tracked window"), std::string::npos) << s.out;
  const auto table = nrtrack("simulate --vehicle quadrotor --duration 2");
  EXPECT_NE(table.out.find("n/a (no row in the tracked window"), std::string::npos) << table.out;
}

TEST(Contract, NoTerminalControlReachesStdoutWhicheverPrintForgets) {
  // #21.2: the run is named after its file; the table escapes ESC and the one-byte CSI U+009B,
  // and JSON keeps a valid escape for each.
  const std::string traj = scratch_path("contract_\x1b[31m_\xc2\x9b" "2J.csv");
  write_text(traj, "t,x,y,z,yaw\n0,0,0,-1,0\n5,1,0,-1,0\n");
  const auto table = nrtrack("simulate --vehicle quadrotor -t '" + traj + "'");
  ASSERT_EQ(table.code, 0) << table.err;
  EXPECT_EQ(table.out.find('\x1b'), std::string::npos);
  EXPECT_EQ(table.out.find("\xc2\x9b"), std::string::npos);
  EXPECT_NE(table.out.find("contract_\\x1B[31m_\\u009B2J"), std::string::npos) << table.out;
  const auto json = nrtrack("simulate --vehicle quadrotor -t '" + traj + "' --json");
  ASSERT_EQ(json.code, 0) << json.err;
  EXPECT_FALSE(has_control_bytes(json.out.substr(0, json.out.size() - 1)));
  EXPECT_EQ(json.out.find("\xc2\x9b"), std::string::npos);
  EXPECT_NE(json.out.find("\"trajectory\":\"contract_\\u001b[31m_\\u009B2J\""), std::string::npos) << json.out;
}

TEST(Contract, AStdoutThatCannotBeWrittenIsAnOutputFailure) {
  const std::string err = scratch_path("contract_full.err");
  const std::string cmd = std::string(NRTRACK_BINARY_DIR) + "/bin/nrtrack simulate --vehicle quadrotor "
                          "--duration 1 --json >/dev/full 2>" + err;
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 3);
  EXPECT_NE(slurp(err).find("error: cannot write to standard output"), std::string::npos) << slurp(err);
}

TEST(Contract, JsonIsValidUtf8WhateverTheNames) {
  const std::string traj = scratch_path("contract_\xff.csv");  // the run is named after the file
  write_text(traj, "t,x,y,z,yaw\n0,0,0,-1,0\n5,1,0,-1,0\n");
  const auto r = nrtrack("simulate --vehicle quadrotor -t '" + traj + "' --json");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out.find('\xff'), std::string::npos);
  EXPECT_NE(r.out.find("\xEF\xBF\xBD"), std::string::npos);  // U+FFFD in its place
}

}  // namespace

namespace {

TEST(Contract, WritingToADeviceWritesThroughItAndLeavesItADevice) {
  // Renaming a finished temporary over /dev/null would replace the device with a file.
  const auto s = nrtrack("simulate --vehicle quadrotor --duration 1 --log /dev/null --json");
  EXPECT_EQ(s.code, 0) << s.err;
  EXPECT_TRUE(std::filesystem::is_character_file("/dev/null"));
}

}  // namespace

namespace {

TEST(Contract, ALogRecordsItsOptionsAndRerunRepeatsItByteForByte) {
  // --latency 0 (a deterministic compute model) makes the log byte-identical from run to run.
  const std::string a = scratch_path("contract_rerun_a.csv"), b = scratch_path("contract_rerun_b.csv");
  ASSERT_EQ(nrtrack("simulate --vehicle quadrotor -t helix --duration 12 --noise 0.001 --seed 9 "
                    "--gust 0.05 --set alpha=20,20,20,10 --plant quadrotor_hw --latency 0 --log " + a).code, 0);
  const std::string log = slurp(a);
  for (const char* key : {"# option.noise: [\"0.001\"]", "# option.seed: [\"9\"]", "# option.gust: [\"0.05\"]",
                          "# option.set: [\"alpha=20,20,20,10\"]", "# option.plant: [\"quadrotor_hw\"]"})
    EXPECT_NE(log.find(key), std::string::npos) << key;
  ASSERT_EQ(nrtrack("simulate --rerun " + a + " --log " + b).code, 0);
  EXPECT_EQ(slurp(b), log);
  // Options given with --rerun apply on top.
  ASSERT_EQ(nrtrack("simulate --rerun " + a + " --seed 10 --log " + b).code, 0);
  EXPECT_NE(slurp(b), log);
  EXPECT_NE(slurp(b).find("# option.seed: [\"10\"]"), std::string::npos);
}

// Inserts metadata line `line` ("# key: value") after a log's first line.
std::string with_metadata(const std::string& log, const std::string& line) {
  const auto eol = log.find('\n') + 1;
  return log.substr(0, eol) + line + "\n" + log.substr(eol);
}

TEST(Contract, ALogIsDataAndNeverStartsAProcess) {
  // #21.1: a log that names a PIL command is refused unless the user gives the command here.
  const std::string a = scratch_path("contract_rerun_pil.csv"), b = scratch_path("contract_rerun_pil_b.csv");
  const std::string marker = scratch_path("contract_rerun_pil_ran");
  fs::remove(marker);
  fs::remove(b);
  ASSERT_EQ(nrtrack("simulate --vehicle quadrotor --duration 1 --latency 0 --log " + a).code, 0);
  write_text(a, with_metadata(slurp(a), "# option.pil: [\"touch " + marker + "\"]"));
  const auto r = nrtrack("simulate --rerun " + a + " --log " + b);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(error_lines(r.err), 1u) << r.err;
  EXPECT_NE(r.err.find("a log never starts a process: give the command yourself (--rerun LOG --pil COMMAND)"),
            std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(marker)) << "the log's command ran";
  EXPECT_FALSE(fs::exists(b));
  // Flying a plugin instead drops the process.
  const auto c = nrtrack("simulate --rerun " + a + " --controller nr --log " + b);
  EXPECT_EQ(c.code, 0) << c.err;
  EXPECT_FALSE(fs::exists(marker));
}

TEST(Contract, ARerunRefusesFilesThatChangedSinceTheLogUnlessForced) {
  // #21.1: the trajectory file and the configs a run read are fingerprinted in its log.
  const std::string traj = scratch_path("contract_rerun_traj.csv"), cfg = scratch_path("contract_rerun_cfg.yaml");
  const std::string a = scratch_path("contract_rerun_files.csv"), b = scratch_path("contract_rerun_files_b.csv");
  write_text(traj, "t,x,y,z,yaw\n0,0,0,-1,0\n3,1,0,-1,0\n");
  write_text(cfg, slurp(std::string(NRTRACK_CONFIG_DIR) + "/controllers/nr-quadrotor.yaml"));
  ASSERT_EQ(nrtrack("simulate --vehicle quadrotor -t " + traj + " --config " + cfg + " --latency 0 --log " + a).code, 0);
  const std::string log = slurp(a);
  for (const char* key : {"# trajectory_file_hash: fnv1a64:", "# controller_config_hash: fnv1a64:"})
    EXPECT_NE(log.find(key), std::string::npos) << key;
  ASSERT_EQ(nrtrack("simulate --rerun " + a + " --log " + b).code, 0);
  EXPECT_EQ(slurp(b), log);
  for (const std::string& edited : {traj, cfg}) {
    const std::string before = slurp(edited);
    write_text(edited, edited == traj ? "t,x,y,z,yaw\n0,0,0,-1,0\n3,2,0,-1,0\n" : before + "# edited\n");
    fs::remove(b);
    const auto r = nrtrack("simulate --rerun " + a + " --log " + b);
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_EQ(error_lines(r.err), 1u) << r.err;
    EXPECT_NE(r.err.find(edited + " changed since the run was logged (logged fnv1a64:"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(", now fnv1a64:"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(b));
    const auto forced = nrtrack("simulate --rerun " + a + " --force --log " + b);
    EXPECT_EQ(forced.code, 0) << forced.err;
    EXPECT_NE(forced.err.find("--force"), std::string::npos) << forced.err;  // the warning says so
    write_text(edited, before);
  }
  const auto f = nrtrack("simulate --vehicle quadrotor --force --duration 1");
  EXPECT_EQ(f.code, 2);
  EXPECT_NE(f.err.find("--force goes with --rerun"), std::string::npos) << f.err;
}

}  // namespace

namespace {

// The JSON summary without the measured compute block (this machine's timing).
std::string without_compute(const std::string& json) {
  const auto b = json.find("\"compute\":");
  const auto e = json.find("\"platform\":");
  return b == std::string::npos || e == std::string::npos ? json : json.substr(0, b) + json.substr(e);
}

TEST(Contract, TimesTakeAUnitAndABareNumberKeepsItsDocumentedUnit) {
  // --plant-step and --input-delay are ms bare, --duration and --gust-tau s: every spelling of the
  // same times flies the same run.
  const std::string base = "simulate --vehicle quadrotor -t helix --gust 0.05 --seed 4 --latency 0 --json ";
  const auto bare = nrtrack(base + "--duration 3 --plant-step 0.5 --input-delay 20 --gust-tau 2");
  ASSERT_EQ(bare.code, 0) << bare.err;
  EXPECT_NE(bare.out.find("\"duration_s\":3,"), std::string::npos) << bare.out;
  for (const char* spelled :
       {"--duration 3s --plant-step 0.5ms --input-delay 20ms --gust-tau 2s",
        "--duration 3000ms --plant-step 500us --input-delay 0.02s --gust-tau 2000ms",
        "--duration '3 s' --plant-step '0.5 ms' --input-delay '20 ms' --gust-tau '2 s'",
        "--duration 3000000us --plant-step 0.0005s --input-delay 20000\xC2\xB5s --gust-tau 2.0s"}) {
    const auto r = nrtrack(base + spelled);
    ASSERT_EQ(r.code, 0) << spelled << "\n" << r.err;
    EXPECT_EQ(without_compute(r.out), without_compute(bare.out)) << spelled;
  }
  // A fixed latency too: "2.4" is ms, as are "2400us" and "0.0024s".
  const std::string fixed = "simulate --vehicle quadrotor -t helix --duration 2 --json ";
  const auto ms = nrtrack(fixed + "--latency 2.4");
  for (const char* spelled : {"--latency 2.4ms", "--latency 2400us", "--latency 0.0024s"}) {
    const auto r = nrtrack(fixed + spelled);
    ASSERT_EQ(r.code, 0) << spelled << "\n" << r.err;
    EXPECT_EQ(r.out, ms.out) << spelled;  // the emulated compute times too
  }
  EXPECT_NE(ms.out.find("\"model\":\"fixed 2.4 ms, blocking\""), std::string::npos) << ms.out;
}

TEST(Contract, ALogRecordsTimesInTheOptionsUnitSoARerunIsTheSameRun) {
  const std::string a = scratch_path("contract_units_a.csv"), b = scratch_path("contract_units_b.csv");
  ASSERT_EQ(nrtrack("simulate --vehicle quadrotor -t helix --duration 1500ms --plant-step 500us "
                    "--latency 0 --log " + a).code, 0);
  const std::string log = slurp(a);
  EXPECT_NE(log.find("# option.duration: [\"1.5\"]"), std::string::npos);    // s
  EXPECT_NE(log.find("# option.plant-step: [\"0.5\"]"), std::string::npos);  // ms
  ASSERT_EQ(nrtrack("simulate --rerun " + a + " --log " + b).code, 0);
  EXPECT_EQ(slurp(b), log);
}

TEST(Contract, SuiteAndPlatformFilesTakeTheSameUnits) {
  // A suite's keys are simulate's options, read by the same parser; a platform's *_ms keys are
  // ms bare and take a suffix too.
  const std::string platform = scratch_path("contract_units_platform.yaml");
  write_text(platform, "name: units\ncompute:\n  - {model: fixed, fixed_ms: 2400 us}\n");
  const auto p = nrtrack("simulate --vehicle quadrotor --duration 2 --platform " + platform + " --json");
  ASSERT_EQ(p.code, 0) << p.err;
  EXPECT_NE(p.out.find("\"model\":\"fixed 2.4 ms, blocking\""), std::string::npos) << p.out;
  write_text(platform, "name: units\ncompute:\n  - {model: fixed, fixed_ms: 2.4 parsec}\n");
  const auto bad = nrtrack("simulate --vehicle quadrotor --duration 2 --platform " + platform);
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find(platform + ":3: key 'fixed_ms': unknown unit 'parsec'"), std::string::npos) << bad.err;

  const std::string suite = scratch_path("contract_units_suite.yaml");
  write_text(suite, "name: units\ndefaults: {vehicle: quadrotor, duration: 1500 ms, plant-step: 0.5}\n"
                    "runs:\n  - {controllers: [nr], trajectories: [helix]}\n");
  const auto sr = nrtrack("simulate --suite " + suite + " --json");
  ASSERT_EQ(sr.code, 0) << sr.err;
  EXPECT_NE(sr.out.find("\"duration_s\":1.5"), std::string::npos) << sr.out;
  write_text(suite, "name: units\ndefaults: {vehicle: quadrotor, duration: 1.5 fortnights}\n"
                    "runs:\n  - {controllers: [nr], trajectories: [helix]}\n");
  const auto sb = nrtrack("simulate --suite " + suite);
  EXPECT_EQ(sb.code, 2);
  EXPECT_NE(sb.err.find("key 'duration': unknown unit 'fortnights'"), std::string::npos) << sb.err;
}

}  // namespace

namespace {

// Every file below `dir` (relative name -> bytes), and each one's permission bits.
std::map<std::string, std::string> folder_files(const std::string& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) files[fs::relative(e.path(), dir).string()] = slurp(e.path().string());
  return files;
}

std::string fresh_folder(const std::string& name) {
  const std::string dir = scratch_path(name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(Contract, CodegenNeverOverwritesAFileItDidNotWrite) {
  const std::string dir = fresh_folder("contract_codegen_foreign");
  write_text(dir + "/main.c", "my program\n");
  write_text(dir + "/Makefile", "my build\n");
  write_text(dir + "/README", "my notes\n");
  const auto before = folder_files(dir);
  const auto r = nrtrack("codegen --vehicle quadrotor --controller nr --out " + dir);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("would overwrite Makefile, main.c, which nrtrack codegen did not write"), std::string::npos) << r.err;
  EXPECT_EQ(folder_files(dir), before);  // not one file written, no temporary left
  // --force overwrites them; a file codegen does not generate stays.
  const auto f = nrtrack("codegen --vehicle quadrotor --controller nr --force --out " + dir);
  ASSERT_EQ(f.code, 0) << f.err;
  const auto after = folder_files(dir);
  EXPECT_EQ(after.at("README"), "my notes\n");
  EXPECT_NE(after.at("main.c"), "my program\n");
  EXPECT_NE(after.at(".nrtrack-codegen").find("\nmain.c\n"), std::string::npos);
  EXPECT_EQ(after.at(".nrtrack-codegen").find("README"), std::string::npos);
}

TEST(Contract, CodegenReplacesItsOwnFilesRemovesStaleOnesAndHonoursTheUmask) {
  const std::string dir = fresh_folder("contract_codegen_own");
  write_text(dir + "/notes.txt", "kept\n");
  const mode_t old_mask = ::umask(027);
  const auto first = nrtrack("codegen --vehicle quadrotor --controller nr --out " + dir);
  ::umask(old_mask);
  ASSERT_EQ(first.code, 0) << first.err;
  EXPECT_TRUE(fs::exists(dir + "/nrtrack/abi.h"));
  EXPECT_EQ(fs::status(dir + "/quadrotor_nr.c").permissions() & fs::perms::all,
            fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);  // 0666 & ~027
  // Another prefix, model only: the first run's files that this one does not write are gone.
  const auto second = nrtrack("codegen --vehicle quadrotor --prefix q_ --out " + dir);
  ASSERT_EQ(second.code, 0) << second.err;
  EXPECT_NE(second.out.find("quadrotor_nr.c"), std::string::npos) << second.out;  // reported removed
  std::set<std::string> names;
  for (const auto& [name, text] : folder_files(dir)) names.insert(name);
  const std::set<std::string> expected{".nrtrack-codegen", "CMakeLists.txt", "Makefile", "main.c",
                                       "notes.txt", "nrtrack_sincos.h", "q_counter.h", "q_model.c",
                                       "q_model.h", "stack_usage.awk"};
  EXPECT_EQ(names, expected);
  EXPECT_FALSE(fs::exists(dir + "/nrtrack"));  // the folder it made for abi.h too
}

TEST(Contract, AFailedCodegenLeavesTheFolderAsItWas) {
  // A file named like the folder abi.h goes in: the last file cannot be written, so none is.
  const std::string dir = fresh_folder("contract_codegen_failed");
  ASSERT_EQ(nrtrack("codegen --vehicle quadrotor --out " + dir).code, 0);
  write_text(dir + "/nrtrack", "in the way\n");
  const auto before = folder_files(dir);
  const auto r = nrtrack("codegen --vehicle quadrotor --controller nr --out " + dir);
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_EQ(error_lines(r.err), 1u) << r.err;
  EXPECT_EQ(folder_files(dir), before);  // the earlier run's files, byte for byte, and no temporaries
  // Into a folder that did not exist: it does not appear.
  const std::string parent = fresh_folder("contract_codegen_failed_new");
  write_text(parent + "/nrtrack", "in the way\n");
  const auto n = nrtrack("codegen --vehicle quadrotor --controller nr --out " + parent + "/nrtrack/gen");
  EXPECT_EQ(n.code, 3) << n.err;
  EXPECT_EQ(folder_files(parent).size(), 1u);
}

}  // namespace
