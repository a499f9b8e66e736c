#!/usr/bin/env bash
#SBATCH --job-name=swirl-shard
#SBATCH --cpus-per-task=1
# One shard of a sharded `swirl reproduce` or `swirl sweep`, as one task of
# a Slurm job array. Task K of an array of N tasks runs
#
#   swirl ARGS... --shard K/N --out OUT --jobs C
#
# (C = the task's --cpus-per-task) and writes OUT/shard-K-of-N.json.
#
#   sbatch --array=1-N cluster/shard.sbatch OUT reproduce fig6
#   sbatch --array=1-N cluster/shard.sbatch OUT sweep plate.toml --seeds 8
#
# N is SWIRL_SHARDS if set, else the array's task count; set it when
# rerunning some shards of a larger array (cluster/submit.sh does):
#
#   sbatch --array=2 --export=ALL,SWIRL_SHARDS=N cluster/shard.sbatch OUT ...
#
# The binary is SWIRL if set, else `swirl` on PATH. ARGS must not contain
# --shard, --out or --jobs.
set -euo pipefail
if [ $# -lt 2 ] || [ -z "${SLURM_ARRAY_TASK_ID:-}" ]; then
  echo "usage: sbatch --array=1-N shard.sbatch OUT reproduce|sweep ARGS..." >&2
  exit 2
fi
out=$1
shift
n=${SWIRL_SHARDS:-$SLURM_ARRAY_TASK_COUNT}
mkdir -p "$out"
exec "${SWIRL:-swirl}" "$@" --quiet --shard "$SLURM_ARRAY_TASK_ID/$n" --out "$out" \
  --jobs "${SLURM_CPUS_PER_TASK:-1}"
