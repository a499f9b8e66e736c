#!/usr/bin/env bash
# Refresh the data files docs/reproduction.md quotes: run full
# `swirl reproduce` sections (seed 1) and copy their tables, sidecars,
# summary and images into docs/data/reproduce/ and docs/img/, and their
# CPU and wall time into docs/data/reproduce/times.csv.
#
#   scripts/refresh-reproduce-data.sh [--jobs J] [--runs R] [--periods P]
#                                     [--keep DIR] SECTION...
#   scripts/refresh-reproduce-data.sh --merge-only DIR SECTION...
#
# SECTION is a `swirl reproduce` name (fig1, fig2, fig6, fig7, omega, wall,
# bottom, speed, large, ring, energy) or `fig4,fig5` (one sweep, both
# sections). Each runs niced as `--shard 1/1` under /usr/bin/time, then
# `swirl merge` writes its outputs: the same files as an unsharded run.
# --runs/--periods pass the sizes on (`bottom`'s data is `--runs 23`).
# --keep DIR keeps the runs in DIR/SECTION/ (default: a temporary
# directory, removed at the end). --merge-only DIR merges shards of an
# earlier --keep DIR (DIR/SECTION/shard-1-of-1.json with its time in
# DIR/SECTION.time) instead of running. Full sizes take minutes to an hour
# per section (docs/reproduction.md, "Wall times").
#
# Needs the release binary: cargo build --release -p swirl-cli.
set -euo pipefail

repo=$(cd "$(dirname "$0")/.." && pwd)
swirl=${SWIRL:-$repo/target/release/swirl}
data=$repo/docs/data/reproduce
img=$repo/docs/img
jobs=2
sizes=()
keep=""
merge_only=""
while [[ $# -gt 0 ]]; do
  case $1 in
    --jobs) jobs=$2; shift 2 ;;
    --runs|--periods) sizes+=("$1" "$2"); shift 2 ;;
    --keep) keep=$2; shift 2 ;;
    --merge-only) merge_only=$2; shift 2 ;;
    -h|--help) sed -n '2,22p' "$0"; exit 0 ;;
    -*) echo "refresh-reproduce-data: unknown option $1" >&2; exit 2 ;;
    *) break ;;
  esac
done
[[ $# -gt 0 ]] || { echo "refresh-reproduce-data: name at least one SECTION" >&2; exit 2; }
[[ -x $swirl ]] || { echo "refresh-reproduce-data: $swirl not found (cargo build --release -p swirl-cli)" >&2; exit 2; }

# The tables each section's doc numbers come from (the long per-sample
# paths, fig1.csv and fig2_path.csv, stay out).
tables() {
  case $1 in
    fig1) echo fig1_summary ;;
    fig2) echo fig2_fits fig2_summary ;;
    fig4) echo fig4 fig4_nc fig4_summary ;;
    fig5) echo fig5 fig5_theta fig5_fits fig5_crossings fig5_summary ;;
    fig6) echo fig6 ;;
    fig7) echo fig7_fits fig7_outward fig7_inward ;;
    omega) echo omega omega_nc omega_energy ;;
    wall) echo wall wall_delta wall_rim ;;
    bottom) echo bottom ;;
    speed) echo speed speed_trends ;;
    large) echo large ;;
    ring) echo ring ;;
    energy) echo energy energy_summary ;;
    *) echo "refresh-reproduce-data: unknown section $1" >&2; return 2 ;;
  esac
}
for arg in "$@"; do
  for s in ${arg//,/ }; do tables "$s" > /dev/null; done
done

if [[ -n $merge_only ]]; then
  work=$merge_only
elif [[ -n $keep ]]; then
  work=$keep; mkdir -p "$work"
else
  work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
fi

times=$data/times.csv
[[ -f $times ]] || echo "section,runs,bead_steps,cpu_s,wall_s,jobs,date" > "$times"

for arg in "$@"; do
  shard=$work/$arg
  if [[ -z $merge_only ]]; then
    rm -rf "$shard"
    nice -n 10 /usr/bin/time -f "elapsed=%e user=%U sys=%S" -o "$work/$arg.time" \
      "$swirl" reproduce "$arg" --jobs "$jobs" --seed 1 --shard 1/1 --out "$shard" -q "${sizes[@]}"
  fi
  merged=$work/$arg-merged
  "$swirl" merge "$shard" --out "$merged" --force > /dev/null
  for s in ${arg//,/ }; do
    for t in $(tables "$s"); do
      cp "$merged/$s/$t.csv" "$merged/$s/$t.units.json" "$data/"
    done
    cp "$merged/summary.json" "$data/$s.summary.json"
    for png in "$merged/$s"/repro-*.png; do
      [[ -f $png && -f $img/$(basename "$png") ]] && cp "$png" "$img/"
    done
  done
  # CPU = user + sys of the whole run; wall = elapsed (both s).
  read -r cpu wall < <(sed -n 's/.*elapsed=\([0-9.]*\) user=\([0-9.]*\) sys=\([0-9.]*\).*/\2 \3 \1/p' \
    "$work/$arg.time" | awk '{printf "%.1f %.1f\n", $1 + $2, $3}')
  read -r runs steps < <(python3 -c 'import json,sys; s=json.load(open(sys.argv[1])); print(s["runs"], "%.4g" % s["bead_steps"])' "$merged/summary.json")
  day=$(date -u -r "$work/$arg.time" +%F)
  key=${arg//,/+}
  grep -v "^$key," "$times" > "$times.new" || true
  echo "$key,$runs,$steps,$cpu,$wall,$jobs,$day" >> "$times.new"
  { head -1 "$times.new"; tail -n +2 "$times.new" | sort; } > "$times"
  rm "$times.new"
  echo "refresh-reproduce-data: $arg: $runs runs, $steps bead-steps, $cpu s CPU, $wall s wall"
done
