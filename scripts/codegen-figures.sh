#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Measures the figures docs/codegen.md states about generated code and prints them as that
# page's markdown tables, with when, where and with what they were measured: paste the output
# into the page instead of editing numbers by hand. Needs a built tree (scripts/setup.sh);
# the Cortex-M4 and aarch64 rows need their cross compilers and QEMU (a row says "n/a" and
# names the Debian package otherwise). Takes a few minutes.
#   scripts/codegen-figures.sh                  # everything
#   NRTRACK=out/bin/nrtrack scripts/codegen-figures.sh
#   BENCH_RUNS=3 scripts/codegen-figures.sh     # fewer bench runs for the SIL ratio (default 5)
set -euo pipefail
cd "$(dirname "$0")/.."

nrtrack="${NRTRACK:-build/bin/nrtrack}"
bench_runs="${BENCH_RUNS:-5}"
[ -x "$nrtrack" ] || { echo "error: $nrtrack is not built (scripts/setup.sh)" >&2; exit 2; }
work=$(mktemp -d -t nrtrack-figures.XXXXXX)
trap 'rm -rf "$work"' EXIT

have() { command -v "$1" >/dev/null 2>&1; }
m4=0; have arm-none-eabi-gcc && have qemu-system-arm &&
  arm-none-eabi-gcc -print-file-name=librdimon.a | grep -q / && m4=1
a64=0; have aarch64-linux-gnu-gcc && have qemu-aarch64 && aarch64-linux-gnu-gcc -print-file-name=libc.a | grep -q / && a64=1
m4_na="n/a (gcc-arm-none-eabi, libnewlib-arm-none-eabi, qemu-system-arm)"
a64_na="n/a (gcc-aarch64-linux-gnu, libc6-dev-arm64-cross, qemu-user)"

# gen NAME ARGS...: a generated folder.
gen() {
  local dir="$work/$1"
  shift
  "$nrtrack" codegen "$@" --out "$dir" >/dev/null
  echo "$dir"
}
# The number after "$2" in file $1 (first match), e.g. "stack blimp_nr_step " -> 1680.
after() { grep -o -- "$2[0-9.]*" "$1" | head -1 | sed "s/^$2//"; }
# 12345 -> 12,345
commas() { echo "$1" | sed -e ':a' -e 's/\([0-9]\)\([0-9]\{3\}\)\($\|,\)/\1,\2\3/' -e 'ta'; }

cpu=$(grep -m1 'model name' /proc/cpuinfo | sed 's/.*: //')
echo "Measured by \`scripts/codegen-figures.sh\` on $(date -u +%F), $(uname -m) $cpu ($(nproc) cores;" \
     "load average $(cut -d' ' -f1-3 /proc/loadavg)), $("$nrtrack" --version), $(cc --version | head -1)."
echo

# ---- Lines of generated code (double) ----
echo "| vehicle | \`model.c\` (f / jacobian / jvp) | \`model.h\` | \`nr.c\` | \`nr.h\` |"
echo "|---|---|---|---|---|"
for v in blimp quadrotor; do
  d=$(gen "lines_$v" --vehicle $v --controller nr)
  fn_lines() { awk -v f="$1" '$0 ~ "^void " f "\\(" {on = 1} on {n++} on && /^}/ {on = 0} END {print n}' "$d/${v}_model.c"; }
  printf "| %s | %s (%s / %s / %s) | %s | %s | %s |\n" "$v" "$(wc -l < "$d/${v}_model.c")" \
    "$(fn_lines "${v}_f")" "$(fn_lines "${v}_jacobian")" "$(fn_lines "${v}_jvp")" \
    "$(wc -l < "$d/${v}_model.h")" "$(wc -l < "$d/${v}_nr.c")" "$(wc -l < "$d/${v}_nr.h")"
done
echo

# ---- Time per step on this machine (the host self-test, cc -O2; three runs: min-max) ----
echo "| configuration (host \`make test\`, mean per step over the closed loop, 3 runs) | double | float |"
echo "|---|---|---|"
host_time() {  # host_time VEHICLE PRECISION
  local d runs=()
  d=$(gen "time_$1_$2" --vehicle "$1" --controller nr "--$2")
  for _ in 1 2 3; do runs+=("$(make -s -C "$d" test | grep -o 'nr step: [0-9.]* ns' | grep -o '[0-9.]*')"); done
  printf '%s\n' "${runs[@]}" | sort -g | awk 'NR == 1 {lo = $1} {hi = $1} END {printf "%.3g-%.3g us", lo / 1000, hi / 1000}'
}
for v in blimp quadrotor; do
  label="quadrotor: Euler 8 × 0.1 s"
  [ $v = blimp ] && label="blimp paper: RK4 120 × 0.01 s, rate term"
  printf "| %s | %s | %s |\n" "$label" "$(host_time $v double)" "$(host_time $v float)"
done
echo

# ---- Stack of the step, -O2 (make size) ----
stack() {  # stack VEHICLE PRECISION TARGET
  local d
  d=$(gen "stack_$1_$2_$3" --vehicle "$1" --controller nr "--$2" --target "$3")
  make -s -C "$d" size > "$d/size.txt" 2>&1 && echo "$(after "$d/size.txt" "stack ${1}_nr_step ") B"
}
echo "| | host x86-64 double | host float | Cortex-M4 float | aarch64 float |"
echo "|---|---|---|---|---|"
for v in quadrotor blimp; do
  label="quadrotor (Euler 8 × 0.1 s)"
  [ $v = blimp ] && label="blimp paper (RK4 120 × 0.01 s, rate term)"
  printf "| %s | %s | %s | %s | %s |\n" "$label" "$(stack $v double host)" "$(stack $v float host)" \
    "$([ $m4 = 1 ] && stack $v float cortex-m4 || echo "$m4_na")" \
    "$([ $a64 = 1 ] && stack $v float aarch64 || echo "$a64_na")"
done
echo

# ---- Instructions per step on the Cortex-M4 (QEMU -icount), float ----
if [ $m4 = 1 ]; then
  echo "| configuration | instructions per step (mean, max in the self-test) | worst case over extreme states | at 168 MHz, share of the period (worst) | \`.text\` model + nr |"
  echo "|---|---|---|---|---|"
  m4_row() {  # m4_row LABEL VEHICLE ARGS...
    local label="$1" v="$2" d
    shift 2
    d=$(gen "m4_${v}_$#" --vehicle "$v" "$@" --controller nr --float --target cortex-m4)
    make -s -C "$d" test size > "$d/run.txt" 2>&1
    local mean max worst share text_model text_nr
    mean=$(after "$d/run.txt" "nr step: "); max=$(grep -o '[0-9]* at most' "$d/run.txt" | head -1 | cut -d' ' -f1)
    worst=$(after "$d/run.txt" "nr step: worst case "); share=$(grep -o 'extreme states ([0-9.e+-]* %' "$d/run.txt" | grep -o '[0-9.e+-]* %')
    text_model=$(awk -v f="size/${v}_model.o" '$6 == f {print $1}' "$d/run.txt")
    text_nr=$(awk -v f="size/${v}_nr.o" '$6 == f {print $1}' "$d/run.txt")
    printf "| %s | %s, %s | %s | %s | %s + %s B |\n" "$label" "$(commas "${mean%.*}")" "$(commas "$max")" \
      "$(commas "$worst")" "$share" "$text_model" "$text_nr"
  }
  m4_row "quadrotor: Euler 8 × 0.1 s" quadrotor
  m4_row "blimp: RK4 12 × 0.1 s, rate term" blimp --set predictor_step_s=0.1
  m4_row "blimp paper: RK4 120 × 0.01 s, rate term" blimp
  echo

  # ---- PIL on QEMU's Cortex-M4 at 168 MHz ----
  d=$(gen pil_m4 --vehicle quadrotor --controller nr --float --target cortex-m4)
  make -s -C "$d" pil.elf >/dev/null
  echo "| flight (quadrotor, PIL on QEMU's Cortex-M4, --mcu-hz 168e6) | instructions per step, median / max | µs at 168 MHz, mean | position RMSE | nr plugin, no compute delay |"
  echo "|---|---|---|---|---|"
  pil_row() {  # pil_row LABEL SIMULATE-ARGS...
    local label="$1"
    shift
    "$nrtrack" simulate --vehicle quadrotor "$@" --pil "make -s -C $d run-pil" --mcu-hz 168e6 --json > "$work/pil.json"
    "$nrtrack" simulate --vehicle quadrotor "$@" --controller nr --json > "$work/cpp.json"
    python3 - "$label" "$work/pil.json" "$work/cpp.json" <<'PY'
import json, sys
label, pil, cpp = sys.argv[1], json.load(open(sys.argv[2])), json.load(open(sys.argv[3]))
c = pil["compute"]["pil"]
print(f"| {label} | {c['median']:,.0f} / {c['max']:,.0f} | {pil['compute']['mean_us']:.1f} | "
      f"{pil['metrics']['rmse_position_m']:.5f} m | {cpp['metrics']['rmse_position_m']:.5f} m |")
PY
  }
  for t in circle_horz fig8_horz circle_vert; do pil_row "$t" -t $t; done
  pil_row "circle_horz, 3 s without the cushion (tests/pil)" -t circle_horz --cushion 0 --duration 3
  echo
else
  echo "Cortex-M4 instructions, worst case and PIL: $m4_na"
  echo
fi

# ---- Software in the loop: the generated plugin against the C++ nr plugin ----
echo "| vehicle (\`nrtrack bench\`, $bench_runs runs, both in each run) | generated, median µs | nr plugin, median µs | ratio |"
echo "|---|---|---|---|"
for v in blimp quadrotor; do
  d=$(gen "sil_$v" --vehicle $v --controller nr)
  make -s -C "$d" plugin >/dev/null
  for _ in $(seq "$bench_runs"); do
    "$nrtrack" --plugin-dir "$d" bench --vehicle $v --controller nr --controller "${v}_nr" --json
  done > "$work/bench_$v.json"
  python3 - "$v" "$work/bench_$v.json" <<'PY'
import json, sys
v, path = sys.argv[1], sys.argv[2]
runs = [json.loads(line) for line in open(path) if line.strip()]
gen = [next(r["median_us"] for r in run if r["controller"] == v + "_nr") for run in runs]
cpp = [next(r["median_us"] for r in run if r["controller"] == "nr") for run in runs]
ratio = [g / c for g, c in zip(gen, cpp)]
print(f"| {v} | {min(gen):.3g}-{max(gen):.3g} | {min(cpp):.3g}-{max(cpp):.3g} | {min(ratio):.2f}-{max(ratio):.2f}× |")
PY
done
