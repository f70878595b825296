#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Builds the libFuzzer targets of tests/fuzz with clang in their own folder (build-fuzz) and runs
# each for SECONDS (default 10) on a scratch copy of its seed corpus; data/ is only read.
# Exit 1 when any target crashes (the reproducer's path is printed), 0 when all ran clean.
# Without clang or libFuzzer: a SKIP line and exit 0, or 77 with --from-ctest (a ctest test
# registered with SKIP_RETURN_CODE 77 then shows as skipped, not passed).
#   scripts/fuzz.sh                      # 10 s per target: CI's short run
#   scripts/fuzz.sh 3600                 # an hour per target
#   FUZZ_TARGETS="ulog config" scripts/fuzz.sh 600
#   FUZZ_WORK=~/nrtrack-fuzz scripts/fuzz.sh 3600   # keep the corpora between runs
# docs/fuzzing.md has the long runs, crash triage and turning a crash into a regression test.
set -euo pipefail
cd "$(dirname "$0")/.."

skip_code=0
if [ "${1:-}" = "--from-ctest" ]; then
  skip_code=77
  shift
fi
seconds="${1:-10}"
if ! [[ "$seconds" =~ ^[0-9]+$ ]] || [ "$seconds" -eq 0 ] || [ $# -gt 1 ]; then
  echo "usage: scripts/fuzz.sh [--from-ctest] [SECONDS]   (SECONDS per target, default 10)" >&2
  exit 2
fi

skip() {
  echo "SKIP: $1; install the Debian packages clang and libfuzzer-14-dev to fuzz"
  exit "$skip_code"
}
command -v clang >/dev/null && command -v clang++ >/dev/null || skip "clang is not installed"
probe=$(mktemp -d -t nrtrack-fuzz-probe.XXXXXX)
printf '#include <cstddef>\n#include <cstdint>\nextern "C" int LLVMFuzzerTestOneInput(const uint8_t*, size_t) { return 0; }\n' \
  > "$probe/probe.cpp"
if ! clang++ -fsanitize=fuzzer,address,undefined "$probe/probe.cpp" -o "$probe/probe" 2>/dev/null; then
  rm -rf "$probe"
  skip "clang++ cannot link -fsanitize=fuzzer (libFuzzer missing)"
fi
rm -rf "$probe"

build_dir="${FUZZ_BUILD_DIR:-build-fuzz}"
start=$(date +%s)
CC=clang CXX=clang++ cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DNRTRACK_FUZZ=ON -DNRTRACK_BUILD_TESTS=OFF -DNRTRACK_BUILD_BENCHMARKS=OFF > /dev/null
cmake --build "$build_dir" --target nrtrack_fuzzers -j"${FUZZ_JOBS:-2}"
built=$(date +%s)
echo "fuzz targets built in $((built - start)) s ($build_dir/fuzz)"

work="${FUZZ_WORK:-}"
scratch=0
if [ -z "$work" ]; then
  work=$(mktemp -d -t nrtrack-fuzz.XXXXXX)
  scratch=1
fi

# Seeds: the hand-written ones and every past crash (tests/fuzz), plus, per target, the real
# files of data/ and configs/, cut to their first lines or bytes: a short input is mutated many
# more times per second, and the first rows already hold every column and metadata cell.
copy_seed() {  # copy_seed SOURCE NAME CORPUS [head option]: never replaces an evolved entry
  local dest="$3/$2"
  [ -e "$dest" ] && return 0
  if [ $# -gt 3 ]; then head "$4" "$1" > "$dest"; else cp "$1" "$dest"; fi
}
seed_corpus() {  # seed_corpus TARGET CORPUS
  local target="$1" corpus="$2" f
  for f in tests/fuzz/seeds/"$target"/* tests/fuzz/regressions/"$target"/*; do
    [ -f "$f" ] && copy_seed "$f" "seed-$(basename "$f")" "$corpus"
  done
  case "$target" in
    flightlog)
      for f in data/blimp/*.log data/quad/*.log; do copy_seed "$f" "data-$(basename "$f")" "$corpus" -n16; done ;;
    ulog)
      for f in data/ulog/*.ulg; do
        copy_seed "$f" "data-16k-$(basename "$f")" "$corpus" -c16384
        copy_seed "$f" "data-64k-$(basename "$f")" "$corpus" -c65536
      done ;;
    config)
      while IFS= read -r f; do copy_seed "$f" "configs-${f//\//-}" "$corpus"; done \
        < <(find configs -name '*.yaml' | sort) ;;
  esac
}

# Tokens the fuzzer cannot discover by coverage (yaml-cpp is not instrumented; a number only
# matters past a cast's range), per target from the fragments in tests/fuzz/dicts.
write_dict() {  # write_dict TARGET FILE
  local parts
  case "$1" in
    flightlog) parts="csv numbers" ;;
    mapped_csv | trajectory) parts="yaml csv numbers" ;;
    config) parts="yaml numbers" ;;
    ulog) parts="ulog" ;;
    suite_shard | tune_shard) parts="json numbers" ;;
    *) parts="" ;;
  esac
  : > "$2"
  for p in $parts; do cat "tests/fuzz/dicts/$p.dict" >> "$2"; done
}

targets="${FUZZ_TARGETS:-$(cd "$build_dir/fuzz" && ls fuzz_* | sed 's/^fuzz_//' | tr '\n' ' ')}"
failed=()
for target in $targets; do
  exe="$build_dir/fuzz/fuzz_$target"
  [ -x "$exe" ] || { echo "no fuzz target '$target' in $build_dir/fuzz" >&2; exit 2; }
  corpus="$work/$target/corpus" crashes="$work/$target/crashes" log="$work/$target/fuzz.log"
  mkdir -p "$corpus" "$crashes"
  seed_corpus "$target" "$corpus"
  write_dict "$target" "$work/$target/fuzz.dict"
  touch "$work/$target/started"  # crashes newer than this are this run's
  t0=$(date +%s)
  # -timeout: an input running 25 s is a hang and kept as a crash; -rss_limit_mb: so is 2 GB.
  if "$exe" -max_total_time="$seconds" -timeout=25 -rss_limit_mb=2048 -print_final_stats=1 \
       -dict="$work/$target/fuzz.dict" -artifact_prefix="$crashes/" "$corpus" > "$log" 2>&1; then
    runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo '?')
    echo "fuzz_$target: clean, $runs inputs in $(( $(date +%s) - t0 )) s, corpus $(ls "$corpus" | wc -l) files"
  else
    failed+=("$target")
    echo "fuzz_$target: CRASH (log: $log)"
    grep -E '^(==[0-9]+==ERROR|SUMMARY)|runtime error|Assertion|terminate called|what\(\)' "$log" | head -5 | sed 's/^/  /'
    find "$crashes" -type f -newer "$work/$target/started" | sort | while IFS= read -r artifact; do
      echo "  reproducer: $artifact"
      echo "  rerun:      $exe $artifact"
      echo "  minimise:   $exe -minimize_crash=1 -max_total_time=60 -exact_artifact_path=$artifact.min $artifact"
    done
  fi
done

echo "fuzzing took $(( $(date +%s) - start )) s in all (build $((built - start)) s)"
if [ ${#failed[@]} -gt 0 ]; then
  echo "FAILED: ${failed[*]}; the work folder $work is kept. docs/fuzzing.md: turn each reproducer" \
       "into tests/fuzz/regressions/<target>/ and fix the bug where it lives."
  exit 1
fi
[ "$scratch" -eq 1 ] && rm -rf "$work"
exit 0
