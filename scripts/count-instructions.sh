#!/usr/bin/env bash
# Count the instructions of the kernel's step with callgrind (the counts
# repeat exactly on a loaded machine, unlike seconds) and write them to
# DIR/instructions.csv with its units sidecar (instructions.units.json),
# which docs/performance.md quotes.
#
#   scripts/count-instructions.sh [DIR]      (default: docs/data)
#
# Rows: `swirl-bench worker` on swirl375 (seed 1, 10000 untimed steps) for
# each scalar, plain and with the pair list: the run with --steps 2001 less
# the run with --steps 1, over 2000 x 375 bead-steps; and `swirl-bench
# cores-steps` (the kicked start of N = 5000, the pair-list and the
# threaded world, 1000 counted steps, `--toggle-collect='*counted*'`) over
# 1000 x 5000 bead-steps. About 4 CPU-minutes. Needs valgrind and the
# release binary (cargo build --release -p swirl-bench, done here).
set -euo pipefail

repo=$(cd "$(dirname "$0")/.." && pwd)
case ${1:-} in
  -h|--help) sed -n '2,15p' "$0"; exit 0 ;;
  -*) echo "count-instructions: unknown option $1" >&2; exit 2 ;;
esac
out=${1:-$repo/docs/data}
[[ -d $out ]] || { echo "count-instructions: no directory $out" >&2; exit 2; }
command -v valgrind >/dev/null || {
  echo "count-instructions: valgrind not found (apt-get install valgrind)" >&2
  exit 2
}
(cd "$repo" && cargo build --release -q -p swirl-bench)
bench=$repo/target/release/swirl-bench
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT

# The instructions callgrind counted for the command "$@".
count() {
  valgrind --tool=callgrind --callgrind-out-file="$scratch/cg.out" "$@" \
    >"$scratch/stdout" 2>"$scratch/stderr" || {
    echo "count-instructions: failed: $*" >&2
    cat "$scratch/stderr" >&2
    exit 1
  }
  sed -n 's/^summary: //p' "$scratch/cg.out"
}

csv=$scratch/instructions.csv
echo "run,world,scalar,beads,bead_steps,instructions_per_bead_step" >"$csv"
for scalar in f32 f64 fixed f32-pairs f64-pairs fixed-pairs; do
  worker=("$bench" worker --case swirl375 --scalar "$scalar" --seed 1 --warmup 10000)
  long=$(count "${worker[@]}" --steps 2001)
  short=$(count "${worker[@]}" --steps 1)
  world=plain
  [[ $scalar == *-pairs ]] && world=pairs
  awk -v s="${scalar%-pairs}" -v w=$world -v a="$long" -v b="$short" 'BEGIN {
    printf "worker,%s,%s,375,750000,%.2f\n", w, s, (a - b) / 750000 }' >>"$csv"
  echo "count-instructions: swirl375 $scalar done" >&2
done
for world in pairs threads; do
  n=$(count --toggle-collect='*counted*' "$bench" cores-steps --world $world --beads 5000 --steps 1000)
  awk -v w=$world -v n="$n" 'BEGIN {
    printf "cores-steps,%s,f32,5000,5000000,%.2f\n", w, n / 5000000 }' >>"$csv"
  echo "count-instructions: cores-steps $world done" >&2
done

cat >"$scratch/instructions.units.json" <<'EOF'
{
  "columns": [
    {
      "meaning": "what was counted: swirl-bench worker (swirl375, 2001 steps less 1) or cores-steps (N = 5000, 1000 counted steps)",
      "name": "run",
      "unit": "1"
    },
    {
      "meaning": "the world stepped: plain (World), pairs (PairListWorld) or threads (SpreadWorld's jobs on one thread)",
      "name": "world",
      "unit": "1"
    },
    {
      "meaning": "the scalar type: f32, f64 or fixed (I16F48)",
      "name": "scalar",
      "unit": "1"
    },
    {
      "meaning": "background beads N",
      "name": "beads",
      "unit": "1"
    },
    {
      "meaning": "bead-steps counted (beads times steps)",
      "name": "bead_steps",
      "unit": "1"
    },
    {
      "meaning": "x86_64 instructions callgrind counts per bead and step",
      "name": "instructions_per_bead_step",
      "unit": "1"
    }
  ],
  "file": "instructions.csv",
  "unit_system": "cgs"
}
EOF
cp "$csv" "$scratch/instructions.units.json" "$out/"
echo "count-instructions: wrote $out/instructions.csv" >&2
