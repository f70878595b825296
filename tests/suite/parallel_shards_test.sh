#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# A suite spread over GNU parallel jobs (as over machines): three shards, merged, must print
# exactly what one unsharded run prints (docs/suites.md).
set -euo pipefail
nrtrack="$1"; suite="$2"; work="$3"
if ! command -v parallel >/dev/null; then
  echo "SKIP: GNU parallel is not installed (Debian package 'parallel'; scripts/setup.sh installs it)"
  exit 77
fi
rm -rf "$work" && mkdir -p "$work" && cd "$work"
parallel --will-cite --halt now,fail=1 "$nrtrack" simulate --suite "$suite" --shard {}/3 \
  --out part{}.json ::: 1 2 3
"$nrtrack" simulate --merge part1.json part2.json part3.json --json > merged.json
"$nrtrack" simulate --suite "$suite" --json --jobs 1 > whole.json
cmp merged.json whole.json
"$nrtrack" simulate --merge part3.json part1.json part2.json > merged.txt
"$nrtrack" simulate --suite "$suite" > whole.txt
cmp merged.txt whole.txt
echo "3 shards through GNU parallel, merged: identical to the unsharded run"
