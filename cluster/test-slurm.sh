#!/usr/bin/env bash
# Tests the Slurm scripts on a real single-node cluster on localhost
# (cluster/local-cluster.sh): a sharded `swirl reproduce` and a sharded
# `swirl sweep`, each submitted as a job array with its dependent merge,
# must give the same outputs as the unsharded run, byte for byte; with one shard cancelled the merge must not run, a merge by hand
# must name the missing shard, and rerunning only that shard must complete
# the run. Every wait has a time limit; the daemons are stopped on exit.
#
#   cluster/test-slurm.sh            # uses target/release/swirl
#   SWIRL=/path/to/swirl cluster/test-slurm.sh
set -euo pipefail
cd "$(dirname "$0")/.."
repo=$PWD
export SWIRL=${SWIRL:-$repo/target/release/swirl}
[ -x "$SWIRL" ] || { echo "test-slurm: $SWIRL not found (cargo build --release -p swirl-cli)" >&2; exit 1; }

work=$(mktemp -d /tmp/swirl-slurm.XXXXXX)
cleanup() {
  cluster/local-cluster.sh down "$work/cluster" || true
  rm -rf "$work"
}
trap cleanup EXIT
trap 'exit 1' INT TERM
eval "$(cluster/local-cluster.sh up "$work/cluster")"

fail() {
  echo "test-slurm: FAIL: $*" >&2
  tail -n 30 "$work"/*/logs/* 2>/dev/null >&2 || true
  exit 1
}

# The JobState of a job (one state per line for an array's tasks).
states() { scontrol show job -o "$1" 2>/dev/null | grep -o 'JobState=[A-Z_]*' | cut -d= -f2; }

# Waits (at most $2 s) until job $1 has left the queue, i.e. no task of it
# is pending, configuring or running.
wait_done() {
  local job=$1 limit=$2 t=0
  while states "$job" | grep -qE 'PENDING|CONFIGURING|RUNNING|COMPLETING'; do
    [ "$t" -lt "$((limit * 2))" ] || fail "job $job still queued after $limit s: $(states "$job" | tr '\n' ' ')"
    sleep 0.5
    t=$((t + 1))
  done
}

# Case 1: the figure-4 sweep of `swirl reproduce` (9 short runs), unsharded
# and as 3 shards plus merge. report.md and jobs.csv hold wall times, so the
# figure's directory (tables, plots, section) is compared.
args=(reproduce fig4 --quick --runs 1 --periods 1)
start=$SECONDS
"$SWIRL" "${args[@]}" --quiet --jobs 2 --out "$work/whole" > /dev/null
read -r _ array _ merge < <(cluster/submit.sh 3 "$work/r" "$work/r-merged" "${args[@]}")
wait_done "$array" 120
wait_done "$merge" 60
[ "$(states "$merge")" = COMPLETED ] || fail "merge job $merge: $(states "$merge")"
diff -r "$work/whole/fig4" "$work/r-merged/fig4" || fail "merged reproduce differs from the unsharded run"
echo "test-slurm: reproduce fig4 as 3 shards + merge equals the unsharded run ($((SECONDS - start)) s)"

# Case 2: a sweep (3 x 2 points x 2 seeds of a small plate with an
# intruder), unsharded and as 4 shards plus merge: every output file, plots
# included, must be the same bytes.
cat > "$work/plate.toml" <<'TOML'
N = 16
d = 0.3
m = 0.39
R = 2.2
A = 1.0
w = 7.54
periods = 1
sample_every = 0.05

[[intruder]]
D = 0.45
M = 0.5
r0 = 1.0

[sweep]
grid = ["N=12:20:4", "intruder[0].M=0.5,2"]
seeds = 2
TOML
sargs=(sweep "$work/plate.toml")
start=$SECONDS
"$SWIRL" "${sargs[@]}" --quiet --jobs 2 --out "$work/s-whole" > /dev/null
read -r _ array _ merge < <(cluster/submit.sh 4 "$work/s" "$work/s-merged" "${sargs[@]}")
wait_done "$array" 120
wait_done "$merge" 60
[ "$(states "$merge")" = COMPLETED ] || fail "sweep merge job $merge: $(states "$merge")"
diff -r "$work/s-whole" "$work/s-merged" || fail "merged sweep differs from the unsharded run"
echo "test-slurm: sweep of 12 runs as 4 shards + merge equals the unsharded run, every file ($((SECONDS - start)) s)"

# Case 3: one shard of the sweep lost. Submitted held; task 2 is
# cancelled, tasks 1 and 3 run. The merge job must be cancelled (its
# dependency can never be met), a merge by hand must name shard 2 (both
# merge.sbatch and swirl merge), and rerunning shard 2 alone with its own
# merge must give the unsharded outputs.
start=$SECONDS
read -r _ array _ merge < <(SBATCH_HOLD=1 cluster/submit.sh 3 "$work/f" "$work/f-merged" "${sargs[@]}")
scancel "${array}_2"
scontrol release "${array}_1" "${array}_3" "$merge"
wait_done "$array" 120
wait_done "$merge" 60
[ "$(states "$merge")" = CANCELLED ] || fail "merge job $merge after a lost shard: $(states "$merge"), expected CANCELLED"
[ ! -e "$work/f-merged" ] || fail "a merge with a lost shard wrote $work/f-merged"
if msg=$(bash cluster/merge.sbatch "$work/f" "$work/f-merged" 3 2>&1); then
  fail "merge.sbatch succeeded without shard 2"
fi
grep -q "shard-2-of-3.json" <<< "$msg" || fail "merge.sbatch did not name shard 2: $msg"
echo "test-slurm: without shard 2, merge.sbatch says: $(head -n 1 <<< "$msg")"
if msg=$("$SWIRL" merge "$work/f" --out "$work/f-merged" 2>&1); then
  fail "swirl merge succeeded without shard 2"
fi
grep -q "shard-2-of-3.json" <<< "$msg" || fail "swirl merge did not name shard 2: $msg"
echo "test-slurm: and swirl merge says: $msg"
read -r _ array _ merge < <(cluster/submit.sh --only 2 3 "$work/f" "$work/f-merged" "${sargs[@]}")
wait_done "$array" 120
wait_done "$merge" 60
[ "$(states "$merge")" = COMPLETED ] || fail "merge job $merge after the rerun: $(states "$merge")"
diff -r "$work/s-whole" "$work/f-merged" || fail "merge after the rerun differs from the unsharded run"
echo "test-slurm: shard 2 lost, rerun alone, merged: equals the unsharded run ($((SECONDS - start)) s)"
echo "test-slurm: ok ($SECONDS s)"
