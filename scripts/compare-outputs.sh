#!/usr/bin/env bash
# Are two revisions' outputs byte for byte the same, but for the changes
# made on purpose?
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
# included. Timing is the only thing allowed to differ by itself, and only
# these fields are blanked before the comparison:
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
# Changes made on purpose since an older revision are listed, each with
# its commit and reason, in scripts/compare-outputs.allow: fields and
# columns a newer revision added (left out of both trees' files before the
# comparison) and whole files (a file listed there may differ, or exist
# only in the newer tree). Anything else that differs fails.
#
# Since 46c1f73 the kernel's cells are at least 2.4 scaled units wide (was
# 2.0): in the worlds whose cell grid that changes (Fig. 1 at N = 512
# capacity, so every command above) the pairs are visited in another order
# and every number after the first few samples differs in its last bits,
# then chaotically. To compare a revision before it, build the new tree
# with the old cell side: CELL_SIDE=2.0 (the script edits the constant in
# its worktree of NEW_REV before building; with NEW_BIN, build that binary
# so yourself).
#
# Exit 0 if everything matches (allowed differences named), 1 with a diff
# of what does not. Environment: TARGET_DIR (cargo target directories,
# TARGET_DIR/old and TARGET_DIR/new, default target/compare-outputs: one
# directory for both trees would let cargo take the first tree's build of
# a path crate as fresh for the second), JOBS (worker threads of
# sweep and reproduce, default 2; the outputs do not depend on it),
# OLD_BIN / NEW_BIN (a `swirl` already built from that revision: used
# instead of building it; any profile will do, the kernel's results are
# the same bits in every one), CELL_SIDE (above), KEEP=DIR (write the
# outputs to DIR/old and DIR/new and keep them).
set -euo pipefail

[ $# -ge 2 ] || { awk 'NR > 1 && /^#/ { sub(/^# ?/, ""); print; next } NR > 1 { exit }' "$0"; exit 2; }
old=$1 new=$2
shift 2
sections=("${@:-all}")
repo=$(git rev-parse --show-toplevel)
target=${TARGET_DIR:-$repo/target/compare-outputs}
jobs=${JOBS:-2}
allow=$repo/scripts/compare-outputs.allow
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
  if [ "$name" = new ] && [ -n "${CELL_SIDE:-}" ]; then
    sed -i -E "s/^const MIN_CELL_SIDE: f64 = [0-9.]+;/const MIN_CELL_SIDE: f64 = $CELL_SIDE;/" "$tree/kernel/src/world/mod.rs"
    grep -q "^const MIN_CELL_SIDE: f64 = $CELL_SIDE;" "$tree/kernel/src/world/mod.rs" || { echo "cannot set MIN_CELL_SIDE" >&2; exit 2; }
  fi
  (cd "$tree" && cargo build --release --locked --quiet --bin swirl --target-dir "$target/$name")
  mkdir -p "$work/$name"
  cp "$target/$name/release/swirl" "$work/$name/swirl"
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
  sed -i -E 's/("(wall_time_s|ns_per_bead_step|run_id)": )[^,}]*/\1"T"/' "$out/run/summary.json"
  rm -f "$out/run/checkpoint.bin"
  # Fields and columns added on purpose (the allow list's "field" and
  # "column" lines), left out of both trees.
  python3 - "$out" "$allow" <<'PY'
import csv, json, os, sys
out, allow = sys.argv[1], sys.argv[2]
rules = [l.split(None, 3) for l in open(allow) if l.strip() and not l.startswith("#")]
for kind, path, name, *_ in rules:
    if kind not in ("field", "column"):
        continue
    f = os.path.join(out, path)
    if not os.path.exists(f):
        continue
    if kind == "field":
        doc = json.load(open(f), object_pairs_hook=lambda kv: dict(kv))
        doc.pop(name, None)
        json.dump(doc, open(f, "w"), indent=2)
    else:
        rows = list(csv.reader(open(f, newline="")))
        if name in rows[0]:
            k = rows[0].index(name)
            rows = [r[:k] + r[k + 1:] for r in rows]
        csv.writer(open(f, "w", newline=""), lineterminator="\n").writerows(rows)
PY
  for d in "$out"/reproduce-*; do
    sed -i -E 's/("(run_time_s|wall_s)": )[^,}]*/\1"T"/' "$d/summary.json"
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
# Each differing file: allowed by a "file" line of the allow list (named
# with its reason), or a failure (its diff shown).
python3 - "$work/old/out" "$work/new/out" "$allow" <<'PY'
import filecmp, fnmatch, os, subprocess, sys
old, new, allow = sys.argv[1:4]
rules = [l.rstrip("\n").split(None, 2) for l in open(allow) if l.strip() and not l.startswith("#")]
files = [(r[1], r[2]) for r in rules if r[0] == "file"]
def tree(d):
    return {os.path.relpath(os.path.join(p, f), d) for p, _, fs in os.walk(d) for f in fs}
a, b = tree(old), tree(new)
bad, allowed = [], {}
for f in sorted(a | b):
    if f in a and f in b and filecmp.cmp(os.path.join(old, f), os.path.join(new, f), shallow=False):
        continue
    why = next((r for g, r in files if fnmatch.fnmatch(f, g)), None)
    if why is None:
        bad.append(f)
    else:
        allowed.setdefault(why, []).append(f)
for why, fs in allowed.items():
    print(f"allowed, {len(fs)} files: {why}")
for f in bad:
    if f not in b or f not in a:
        print(f"only in {'old' if f in a else 'new'}: {f}")
    else:
        subprocess.run(["diff", os.path.join(old, f), os.path.join(new, f)])
same = len(a & b) - sum(1 for fs in allowed.values() for f in fs if f in a and f in b) - sum(1 for f in bad if f in a and f in b)
print(f"identical: {same} files; allowed: {sum(map(len, allowed.values()))}; not allowed: {len(bad)}")
sys.exit(1 if bad else 0)
PY
