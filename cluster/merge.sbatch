#!/usr/bin/env bash
#SBATCH --job-name=swirl-merge
#SBATCH --cpus-per-task=1
# Combines the N shards of a sharded run (cluster/shard.sbatch) with
# `swirl merge OUT --out MERGED`. Submit it after the array:
#
#   sbatch --dependency=afterok:ARRAY_JOB --kill-on-invalid-dep=yes \
#     cluster/merge.sbatch OUT MERGED N
#
# Before merging it checks that every OUT/shard-K-of-N.json exists and
# names the missing ones (exit 1); `swirl merge` then checks that the shards
# belong to one run and are complete. MERGED must not exist yet.
set -euo pipefail
if [ $# -ne 3 ]; then
  echo "usage: sbatch merge.sbatch OUT MERGED N" >&2
  exit 2
fi
out=$1 merged=$2 n=$3
missing=()
for k in $(seq 1 "$n"); do
  [ -s "$out/shard-$k-of-$n.json" ] || missing+=("$k")
done
if [ ${#missing[@]} -gt 0 ]; then
  list=$(IFS=,; echo "${missing[*]}")
  for k in "${missing[@]}"; do
    echo "swirl merge: missing $out/shard-$k-of-$n.json (array task $k failed or did not run)" >&2
  done
  echo "rerun only these with: cluster/submit.sh --only $list $n $out $merged ARGS... (the same ARGS)" >&2
  exit 1
fi
exec "${SWIRL:-swirl}" merge "$out" --out "$merged"
