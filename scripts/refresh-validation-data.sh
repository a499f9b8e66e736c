#!/usr/bin/env bash
# Refresh the data files docs/validation.md quotes ("Results"): run
# `swirl validate --json` for each RUN into docs/data/validation/RUN.json
# and its CPU and wall time into docs/data/validation/RUN.time.json; the
# units of both files' numbers go into
# docs/data/validation/validation.units.json.
#
#   scripts/refresh-validation-data.sh [RUN...]
#   scripts/refresh-validation-data.sh --units   (the units file only)
#
# RUN is one of (default: all of them)
#   swirl375-f64-quick swirl375-f32-quick swirl375-fixed-quick
#   fig7-f64-quick fig7-f32-quick          (1-3 CPU minutes each)
#   fig7-f64-full                          (about 2 CPU minutes)
#   fig7-f64-full-16                       (16 + 16 seeds, about 4 CPU minutes)
#   swirl375-f64-full                      (about 13 CPU minutes)
# The f64 quick runs also redraw docs/img/validation-divergence-PRESET.svg
# (`--plot`). Each run is niced under /usr/bin/time and writes to a
# temporary name in the same directory; the files are renamed into place
# only when the run exits 0 or 1 (1: a check failed, which the file
# records); on any other exit the old files stay and the script fails.
#
# Needs the release binary: cargo build --release -p swirl-cli.
set -euo pipefail

repo=$(cd "$(dirname "$0")/.." && pwd)
swirl=${SWIRL:-$repo/target/release/swirl}
data=$repo/docs/data/validation
img=$repo/docs/img
all=(swirl375-f64-quick swirl375-f32-quick swirl375-fixed-quick
     fig7-f64-quick fig7-f32-quick fig7-f64-full fig7-f64-full-16 swirl375-f64-full)
case ${1:-} in -h|--help) sed -n '2,23p' "$0"; exit 0 ;; esac
[[ -x $swirl ]] || { echo "refresh-validation-data: $swirl not found (cargo build --release -p swirl-cli)" >&2; exit 2; }
[[ $# -gt 0 ]] || set -- "${all[@]}"
mkdir -p "$data"

run() {
  local name=$1 preset scalar mode seeds
  IFS=- read -r preset scalar mode seeds <<<"$name"
  case $name in
    swirl375-f64-quick|swirl375-f32-quick|swirl375-fixed-quick|fig7-f64-quick|fig7-f32-quick|fig7-f64-full|fig7-f64-full-16|swirl375-f64-full) ;;
    *) echo "refresh-validation-data: unknown run $name (one of: ${all[*]})" >&2; return 2 ;;
  esac
  local args=(validate --preset "$preset" --scalar "$scalar" --quiet)
  [[ $mode == quick ]] && args+=(--quick)
  [[ -n $seeds ]] && args+=(--seeds "$seeds")
  local tmp=$data/.$name.$$
  # The command as the time file records it: the final paths.
  local shown="swirl ${args[*]} --json docs/data/validation/$name.json"
  args+=(--json "$tmp.json")
  local plot=""
  if [[ $scalar-$mode == f64-quick ]]; then
    plot=$img/validation-divergence-$preset.svg
    args+=(--plot "$tmp.svg")
    shown+=" --plot docs/img/validation-divergence-$preset.svg"
  fi
  echo "refresh-validation-data: $shown" >&2
  local rc=0
  nice /usr/bin/time -f '%e %U %S' -o "$tmp.time" "$swirl" "${args[@]}" >"$tmp.txt" || rc=$?
  # (`run` is called in an `||` list, where set -e is off: every failure
  # is tested here.)
  if [[ $rc -gt 1 || ! -s $tmp.json || ( -n $plot && ! -s $tmp.svg ) ]]; then
    echo "refresh-validation-data: $name exited $rc; old files kept" >&2
    cat "$tmp.txt" >&2 || true
    rm -f "$tmp.json" "$tmp.svg" "$tmp.time" "$tmp.txt"
    return 1
  fi
  # /usr/bin/time may add a "Command exited with non-zero status" line.
  local wall user sys
  read -r wall user sys < <(tail -n 1 "$tmp.time")
  printf '{\n  "run": "%s",\n  "command": "%s",\n  "exit": %d,\n  "wall_s": %s,\n  "cpu_user_s": %s,\n  "cpu_system_s": %s\n}\n' \
    "$name" "$shown" "$rc" "$wall" "$user" "$sys" >"$tmp.time.json"
  mv "$tmp.json" "$data/$name.json" && mv "$tmp.time.json" "$data/$name.time.json" || return 1
  if [[ -n $plot ]]; then mv "$tmp.svg" "$plot" || return 1; fi
  rm -f "$tmp.time" "$tmp.txt"
  echo "refresh-validation-data: $name: exit $rc, ${wall} s wall, ${user} s CPU (user)" >&2
}

# The units of the reports' numbers (cgs; `d` the background bead's
# diameter), by JSON path, `*` for any index.
units() {
  cat <<'UNITS'
{
  "files": "docs/data/validation/RUN.json (swirl validate --json) and RUN.time.json",
  "unit_system": "cgs",
  "units": {
    "forces/configurations": "1",
    "forces/skipped": "1",
    "forces/refused_beads": "1",
    "forces/contacts": "1",
    "forces/bead_contacts": "1",
    "forces/wall_contacts": "1",
    "forces/intruder_contacts": "1",
    "forces/strong_contacts": "1",
    "forces/touching": "1",
    "forces/borderline_beads": "1",
    "forces/missed": "1",
    "forces/phantom": "1",
    "forces/max_force_error": "1 (relative: |F_kernel - F_reference| / max(|F_reference|, F_typ))",
    "forces/max_bead_error": "1 (relative, as max_force_error)",
    "forces/max_wall_error": "1 (relative, as max_force_error)",
    "forces/max_intruder_error": "1 (relative, as max_force_error)",
    "forces/max_strong_error": "1 (relative, as max_force_error)",
    "forces/max_accel_error": "1 (relative: |a_kernel - a_reference| / max(|a_reference|, F_typ / m_i))",
    "forces/bottom_beads": "1",
    "forces/max_bottom_error": "1 (relative to max(|F|, F_b))",
    "forces/typical_bottom_force": "dyn",
    "forces/typical_force": "dyn",
    "forces/touching_band": "cm",
    "horizon/dt": "s",
    "horizon/warmup_steps": "steps",
    "horizon/curve/*/0": "steps since the common start",
    "horizon/curve/*/1": "d (RMS position difference)",
    "horizon/first_above_close": "steps",
    "horizon/first_above_parted": "steps",
    "horizon/lyapunov": "1/s (growth rate of ln RMS)",
    "horizon/steps": "steps",
    "ledger/steps": "steps",
    "ledger/injected": "erg",
    "ledger/gross": "erg",
    "ledger/parted": "d",
    "ledger/parted_limit": "d",
    "ledger/entries/*/kernel": "erg",
    "ledger/entries/*/reference": "erg",
    "ledger/entries/*/relative": "1 (relative to the injected work)",
    "ledger/worst": "1 (relative to the injected work)",
    "ledger/tolerance": "1 (relative to the injected work)",
    "ledger/closing/*": "1 (relative to the injected work)",
    "ensembles/window/periods": "periods",
    "ensembles/window/from": "periods",
    "ensembles/seeds": "1",
    "ensembles/kernel_runs/*/r_cm": "cm",
    "ensembles/kernel_runs/*/theta": "rad",
    "ensembles/kernel_runs/*/spin": "1/s",
    "ensembles/kernel_runs/*/e_cm": "erg",
    "ensembles/reference_runs/*": "as ensembles/kernel_runs/*",
    "ensembles/kernel_failures": "1",
    "ensembles/compared/*": "the observable's: r_cm cm, theta_deg degrees, w_s 1/s, E_CM erg (mean, half_width, diff); df 1",
    "wall_time_s/*": "s (wall time of the forces, horizon and ensembles phases)",
    "time/exit": "1 (the command's exit status: 0 all checks passed, 1 some failed)",
    "time/wall_s": "s",
    "time/cpu_user_s": "s",
    "time/cpu_system_s": "s"
  }
}
UNITS
}
units >"$data/.validation.units.json.$$" && mv "$data/.validation.units.json.$$" "$data/validation.units.json"
[[ ${1:-} == --units ]] && exit 0

status=0
for name in "$@"; do run "$name" || status=1; done
exit $status
