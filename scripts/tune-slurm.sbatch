#!/bin/bash
# SPDX-License-Identifier: BSD-3-Clause
# A tune map spread over a Slurm job array, one shard per task (docs/tune.md):
#   sbatch scripts/tune-slurm.sbatch
#   sbatch --dependency=afterok:<array job id> --wrap "nrtrack tune merge part*.json --plot map.html"
# Every task writes part<ID>.json in the submission folder; the merge prints the whole map.
#SBATCH --job-name=nrtrack-tune
#SBATCH --array=1-16
#SBATCH --cpus-per-task=2
#SBATCH --time=00:30:00
set -euo pipefail
nrtrack tune map --vehicle blimp -t circle_horz --points 40 --t-points 20 \
  --shard "${SLURM_ARRAY_TASK_ID}/16" --jobs "${SLURM_CPUS_PER_TASK}" \
  --out "part${SLURM_ARRAY_TASK_ID}.json"
