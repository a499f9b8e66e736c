#!/usr/bin/env bash
# Are two revisions' outputs byte for byte the same?
#
#   scripts/compare-outputs.sh OLD_REV NEW_REV [SECTIONS...]
#
# Builds `swirl` (release) from a git worktree of each revision, runs in
# each, at fixed seeds:
#
#   swirl run --preset fig1 --periods 1
#   swirl sweep --preset fig1 --grid N=60,80 --grid A=0.8,1.0 --seeds 2 --periods 0.25
#   swirl reproduce SECTION --quick --seed 1     for each SECTION (default: all)
#
# and compares every file the commands write, byte for byte, PNGs
# included. Timing is the only thing allowed to differ, and only these
# fields are blanked before the comparison:
#
#   run/summary.json         "wall_time_s", "ns_per_bead_step", "run_id"
#                            (the run id is drawn from the clock)
#   run/checkpoint.bin       left out: it holds the run id and the
#                            stepping time (the run's kernel state is the
#                            same as timeseries.csv shows)
#   reproduce/summary.json   "run_time_s", "wall_s"
#   reproduce/jobs.csv       the wall_s column
#   reproduce/report.md      the run-time line ("... s summed run time
#                            (N ns/bead-step), ... s wall") and the line
#                            that scales it to full mode ("about N s")
#
# Exit 0 if everything matches, 1 with a diff of what does not.
# Environment: TARGET_DIR (shared cargo target directory, default
# target/compare-outputs), JOBS (worker threads of sweep and reproduce,
# default 2; the outputs do not depend on it), OLD_BIN / NEW_BIN (a `swirl`
# already built from that revision: used instead of building it; any
# profile will do, the kernel's results are the same bits in every one).
set -euo pipefail

[ $# -ge 2 ] || { awk 'NR > 1 && /^#/ { sub(/^# ?/, ""); print; next } NR > 1 { exit }' "$0"; exit 2; }
old=$1 new=$2
shift 2
sections=("${@:-all}")
repo=$(git rev-parse --show-toplevel)
target=${TARGET_DIR:-$repo/target/compare-outputs}
jobs=${JOBS:-2}
work=${KEEP:-$(mktemp -d "${TMPDIR:-/tmp}/compare-outputs.XXXXXX")}
mkdir -p "$work"
trees=()
cleanup() {
  for t in "${trees[@]}"; do git -C "$repo" worktree remove --force "$t" >/dev/null 2>&1 || true; done
  [ -n "${KEEP:-}" ] || rm -rf "$work"
}
trap cleanup EXIT

# build REV NAME: worktree of REV, release `swirl` copied to $work/NAME/swirl.
build() {
  local rev=$1 name=$2 tree=$work/$2-tree prebuilt=$3
  if [ -n "$prebuilt" ]; then
    mkdir -p "$work/$name"
    cp "$prebuilt" "$work/$name/swirl"
    echo "using $prebuilt for $name ($(git -C "$repo" rev-parse --short "$rev"))"
    return
  fi
  git -C "$repo" worktree add --detach --quiet "$tree" "$rev"
  trees+=("$tree")
  (cd "$tree" && cargo build --release --locked --quiet --bin swirl --target-dir "$target")
  mkdir -p "$work/$name"
  cp "$target/release/swirl" "$work/$name/swirl"
  echo "built $name: $(git -C "$repo" rev-parse --short "$rev")"
}

# outputs NAME: every output of the commands above in $work/NAME/out.
outputs() {
  local bin=$work/$1/swirl out=$work/$1/out
  mkdir -p "$out"
  "$bin" run --preset fig1 --periods 1 --out "$out/run" --quiet >/dev/null
  "$bin" sweep --preset fig1 --grid N=60,80 --grid A=0.8,1.0 --seeds 2 --periods 0.25 \
    --jobs "$jobs" --out "$out/sweep" --quiet >/dev/null
  for s in "${sections[@]}"; do
    "$bin" reproduce "$s" --quick --seed 1 --jobs "$jobs" --out "$out/reproduce-$s" --quiet >/dev/null
  done
  # Timing fields (listed above), blanked.
  sed -i -E 's/("(wall_time_s|ns_per_bead_step|run_id)": )[^,}]*/\1T/' "$out/run/summary.json"
  rm -f "$out/run/checkpoint.bin"
  for d in "$out"/reproduce-*; do
    sed -i -E 's/("(run_time_s|wall_s)": )[^,}]*/\1T/' "$d/summary.json"
    python3 - "$d/jobs.csv" <<'PY'
import csv, sys
rows = list(csv.reader(open(sys.argv[1], newline="")))
col = rows[0].index("wall_s")
for r in rows[1:]:
    r[col] = "T"
csv.writer(open(sys.argv[1], "w", newline=""), lineterminator="\n").writerows(rows)
PY
    sed -i -E -e 's/bead-steps, [0-9.]+ s summed run time \([0-9]+ ns\/bead-step\), [0-9.]+ s wall/bead-steps, T s summed run time (T ns\/bead-step), T s wall/' \
      -e 's/about [0-9]+ s of run time at this rate/about T s of run time at this rate/' "$d/report.md"
  done
}

build "$old" old "${OLD_BIN:-}"
build "$new" new "${NEW_BIN:-}"
for n in old new; do outputs "$n"; done
files=$(cd "$work/old/out" && find . -type f | wc -l)
if diff -r "$work/old/out" "$work/new/out" >"$work/diff.txt"; then
  echo "identical: $files files (run, sweep, reproduce ${sections[*]} --quick), timing fields excepted"
else
  cat "$work/diff.txt"
  echo "DIFFERENT (above)" >&2
  exit 1
fi
