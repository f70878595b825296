#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# A tune sweep spread over GNU parallel jobs: three shards merged with `tune merge` print exactly
# what the unsharded sweep prints (docs/tune.md).
set -euo pipefail
nrtrack="$1"; work="$2"
if ! command -v parallel >/dev/null; then
  echo "SKIP: GNU parallel is not installed (Debian package 'parallel'; scripts/setup.sh --tests installs it)"
  exit 77
fi
rm -rf "$work" && mkdir -p "$work" && cd "$work"
sweep=(tune alpha --vehicle quadrotor -t circle_horz -t helix --from 0.05 --to 20 --points 12)
parallel --will-cite --halt now,fail=1 "$nrtrack" "${sweep[@]}" --shard {}/3 --out part{}.json ::: 1 2 3
"$nrtrack" tune merge part2.json part3.json part1.json --json > merged.json
"$nrtrack" "${sweep[@]}" --json --jobs 1 > whole.json
cmp merged.json whole.json
"$nrtrack" tune merge part1.json part2.json part3.json > merged.txt
"$nrtrack" "${sweep[@]}" > whole.txt
cmp merged.txt whole.txt
echo "3 tune shards through GNU parallel, merged: identical to the unsharded sweep"
