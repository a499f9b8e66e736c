#!/usr/bin/env bash
# Submits a sharded `swirl reproduce` or `swirl sweep` to Slurm: an array of
# N shard tasks (cluster/shard.sbatch) and a merge job that runs when all of
# them succeeded (cluster/merge.sbatch). Prints both job ids.
#
#   cluster/submit.sh N OUT MERGED reproduce fig6
#   cluster/submit.sh N OUT MERGED sweep plate.toml --seeds 8
#   cluster/submit.sh --only 2,5 N OUT MERGED sweep ...   # rerun shards 2 and 5
#
# Shards go to OUT/shard-K-of-N.json, logs to OUT/logs/, the merged outputs
# to MERGED. sbatch options come from the environment (SBATCH_PARTITION,
# SBATCH_TIMELIMIT, SBATCH_ACCOUNT, ...); the binary is SWIRL if set, else
# `swirl` on PATH. If a shard fails the merge is cancelled; rerun the
# failed shards with --only and the same arguments.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
only=
if [ "${1:-}" = --only ]; then
  only=$2
  shift 2
fi
if [ $# -lt 4 ]; then
  echo "usage: $0 [--only K,...] N OUT MERGED reproduce|sweep ARGS..." >&2
  exit 2
fi
n=$1 out=$2 merged=$3
shift 3
mkdir -p "$out/logs"
array=$(sbatch --parsable --array="${only:-1-$n}" --export=ALL,SWIRL_SHARDS="$n" \
  --output="$out/logs/shard-%a.out" "$here/shard.sbatch" "$out" "$@")
array=${array%%;*}
merge=$(sbatch --parsable --dependency=afterok:"$array" --kill-on-invalid-dep=yes \
  --output="$out/logs/merge-%j.out" "$here/merge.sbatch" "$out" "$merged" "$n")
merge=${merge%%;*}
echo "array $array merge $merge"
