#!/usr/bin/env bash
# Drives the built `swirl` binary through the shard, statistics, units and
# message cases of issue 26 (items 4-7) from outside the project's own
# tests: damaged, forged and foreign shard files, intervals of a short
# fig7 sweep, the units files and plot labels, and the messages. Prints
# one line per case (ok / FAIL) and exits 1 if any case fails. About 2 min
# on 2 loaded cores with a debug build.
#
#   scripts/shard-faults.sh                 # uses target/debug/swirl
#   SWIRL=target/release/swirl scripts/shard-faults.sh
set -uo pipefail
cd "$(dirname "$0")/.."
SWIRL=${SWIRL:-$PWD/target/debug/swirl}
[ -x "$SWIRL" ] || { echo "shard-faults: $SWIRL not found (cargo build -p swirl-cli)" >&2; exit 1; }
work=$(mktemp -d /tmp/swirl-shard-faults.XXXXXX)
trap 'rm -rf "$work"' EXIT
failures=0
pass() { echo "ok    $1"; }
fail() { echo "FAIL  $1: $2"; failures=$((failures + 1)); }

# Runs swirl; sets $code, $err (stderr) and $out (stdout).
run() {
  out=$("$SWIRL" "$@" 2>"$work/stderr"); code=$?
  err=$(cat "$work/stderr")
}

# expect NAME CODE PATTERN: the last run exited CODE with one stderr line
# matching PATTERN (extended regex), and no panic.
expect() {
  local name=$1 want=$2 pattern=$3
  if [ "$code" != "$want" ]; then fail "$name" "exit $code, want $want: $err"; return; fi
  if grep -q "panicked" <<<"$err"; then fail "$name" "panic: $err"; return; fi
  if [ "$want" != 0 ] && [ "$(wc -l <<<"$err")" != 1 ]; then fail "$name" "not one line: $err"; return; fi
  if ! grep -Eq -- "$pattern" <<<"$err$out"; then fail "$name" "no /$pattern/ in: $err"; return; fi
  pass "$name"
}

# --- Item 4: shards that cannot be mis-merged ---------------------------
cat > "$work/plate.toml" <<'TOML'
N = 16
d = 0.3
m = 0.39
R = 2.2
A = 1.0
w = 7.54
periods = 0.5
sample_every = 0.05

[[intruder]]
D = 0.45
M = 0.5
r0 = 1.0

[sweep]
grid = ["N=12:16:4"]
seeds = 2
TOML
run sweep "$work/plate.toml" --quiet --jobs 2 --out "$work/whole"
expect "unsharded sweep" 0 "sweep: 2 points x 2 seeds = 4 runs"
for k in 1 2 3; do
  run sweep "$work/plate.toml" --quiet --jobs 2 --shard "$k/3" --out "$work/s"
done
run merge "$work/s" --out "$work/merged"
expect "merge of 3 good shards" 0 "4 runs from 3 shards merged"
if diff -r "$work/whole" "$work/merged" >/dev/null; then pass "merged equals unsharded, byte for byte"
else fail "merged equals unsharded" "$(diff -r "$work/whole" "$work/merged" | head -5)"; fi

# A copy of the good shards with shard-1-of-3.json replaced by $1's output
# (a python expression on the parsed file `f`, or a text edit `t`).
tamper() {
  rm -rf "$work/t" && cp -r "$work/s" "$work/t"
  python3 - "$work/t/shard-1-of-3.json" "$1" "$2" <<'PY'
import json, sys
from hashlib import blake2b
path, how, code = sys.argv[1:]
text = open(path).read()
def fnv(b):
    h = 0xcbf29ce484222325
    for x in b:
        h = ((h ^ x) * 0x100000001b3) & 0xFFFFFFFFFFFFFFFF
    return h
if how == "t":          # text edit, digest kept
    text = eval(code)
else:                   # JSON edit; "forge" recomputes the digest
    f = json.loads(text)
    exec(code)
    body = json.dumps(f["body"], separators=(",", ":"))
    if how == "forge":
        f["digest"] = "fnv1a64:%016x" % fnv(body.encode())
    text = '{"format":%s,"digest":%s,"body":%s}\n' % (json.dumps(f["format"]), json.dumps(f["digest"]), body)
open(path, "w").write(text)
PY
  run merge "$work/t" --out "$work/t-out"
}
tamper forge 'f["body"]["shard"] = [1, 0]'
expect "shard [1, 0] (forged digest)" 2 "shard-1-of-3.json: damaged: shard 1/0"
tamper edit 'f["body"]["shard"] = [1, 0]'
expect "shard [1, 0] (digest kept)" 2 "shard-1-of-3.json: damaged: its content digest"
tamper edit 'f["body"]["results"][0]["values"][0] += 0.01'
expect "a value edited" 2 "shard-1-of-3.json: damaged: its content digest"
tamper forge 'f["body"]["results"][0]["values"][0] += 0.01; f["body"]["results"][0]["values"] = []'
expect "values [] (forged)" 2 "shard-1-of-3.json: damaged: run 0: 0 values for 9 observables"
tamper forge 'f["body"]["results"][1]["seed"] += 1'
expect "a wrong seed (forged)" 2 "shard-1-of-3.json: damaged: run 3: seed 3 where the sweep gives 2"
tamper forge 'f["body"]["results"][0]["index"] = 1'
expect "index against K (forged)" 2 "shard-1-of-3.json: damaged: run 1: not in shard 1/3"
tamper forge 'f["body"]["results"].pop()'
expect "a run dropped (forged)" 2 "shard-1-of-3.json: damaged: run 3: missing"
tamper forge 'f["body"]["results"][0]["state_digest"] = "x"'
expect "no state digest (forged)" 2 "shard-1-of-3.json: damaged: run 0: state digest"
tamper forge 'f["body"]["definition"]["seeds"] = 0'
expect "seeds = 0 (forged)" 2 "shard-1-of-3.json: damaged: its sweep: a sweep needs at least 1 seed"
tamper forge 'f["body"]["definition"]["seeds"] = 10**15'
expect "a huge sweep (forged)" 2 "shard-1-of-3.json: damaged: its sweep: the sweep has more than"
tamper t 'text[: len(text) // 2]'
expect "a truncated file" 2 "shard-1-of-3.json: (not a shard file|damaged)"
tamper t '"\x00" * 100'
expect "NUL bytes" 2 "shard-1-of-3.json: not a shard file"
tamper t 'text.replace("swirl-sweep-shard/2", "swirl-reproduce-shard/3")'
expect "another command's tag" 2 "shard-1-of-3.json: damaged"
# A foreign shard: shard 1 of another sweep (other seeds).
sed 's/seeds = 2/seeds = 3/' "$work/plate.toml" > "$work/other.toml"
rm -rf "$work/f" && cp -r "$work/s" "$work/f"
run sweep "$work/other.toml" --quiet --jobs 2 --shard 1/3 --out "$work/f"
run merge "$work/f" --out "$work/f-out"
expect "a foreign shard" 2 "from a different sweep"
rm -rf "$work/m" && cp -r "$work/s" "$work/m" && rm "$work/m/shard-2-of-3.json"
run merge "$work/m" --out "$work/m-out"
expect "a missing shard" 2 "shard-2-of-3.json not found \(rerun with --shard 2/3\)"
for t in t f m; do
  [ -e "$work/$t-out" ] && fail "refused merge leaves no output ($t)" "$work/$t-out exists"
done
pass "no refused merge wrote an output directory"

# --- Item 5: statistics inside physical bounds ---------------------------
run sweep --preset fig7 --grid N=60,120 --seeds 2 --periods 1 --quiet --jobs 2 --out "$work/fig7"
expect "the fig7 sweep of the issue" 0 "2 points x 2 seeds = 4 runs"
python3 - "$work/fig7" <<'PY' && pass "fig7 sweep: theta in (-180, 180], resultant in [0, 1], positive lows >= 0" || fail "fig7 bounds" "see above"
import csv, json, sys
d = sys.argv[1]
rows = list(csv.DictReader(open(d + "/points.csv")))
bad = []
for r in rows:
    for c, v in r.items():
        if v == "" or c in ("N", "runs", "failed"):
            continue
        v = float(v)
        if c.startswith("theta_deg_") and not (-180 < v <= 180): bad.append((c, v))
        if c.startswith("theta_resultant_") and not (0 <= v <= 1): bad.append((c, v))
        if c.split("_")[0] in ("r", "e", "kinetic") and c.endswith("_lo") and v < 0: bad.append((c, v))
doc = json.load(open(d + "/points.json"))
for k in ("theta_deg", "theta_resultant", "r_cm"):
    if k not in doc["intervals"]: bad.append(("intervals", k))
print("bad:", bad) if bad else None
sys.exit(1 if bad else 0)
PY

# --- Item 6: units on every number ---------------------------------------
run run --preset fig7 --set N=20 --periods 1 --out "$work/run" --quiet
expect "a short run" 0 ""
python3 - "$work" <<'PY' && pass "every CSV column has a unit and meaning in its sidecar" || fail "units sidecars" "see above"
import csv, json, sys, os
w = sys.argv[1]
bad = []
for csvf in ["run/timeseries.csv", "fig7/runs.csv", "fig7/points.csv", "whole/runs.csv", "whole/points.csv"]:
    p = os.path.join(w, csvf)
    side = p[:-4] + ".units.json"
    if not os.path.exists(side): bad.append(("missing", side)); continue
    cols = {c["name"]: c for c in json.load(open(side))["columns"]}
    for h in next(csv.reader(open(p))):
        c = cols.get(h)
        if not c or not c.get("unit") or "meaning" not in c: bad.append((csvf, h))
s = json.load(open(os.path.join(w, "fig7/summary.json")))
if not all(isinstance(v, (int, float)) for a in s["axes"] for v in a["values"]): bad.append(("summary axes", s["axes"]))
print("bad:", bad) if bad else None
sys.exit(1 if bad else 0)
PY
svg="$work/fig7/plots/r_cm.svg"
if grep -q "r_cm (cm)" "$svg" && grep -q "95 % t interval over 2 seeds" "$svg" && grep -q 'opacity="0.25"' "$svg"; then
  pass "plot axes in cm, error bars named, seeds drawn faintly"
else fail "plot labels" "$(grep -o '<text[^<]*' "$svg" | head -5)"; fi
grep -q "e_cm (erg)" "$work/fig7/plots/e_cm.svg" && pass "energy axis in erg" || fail "energy axis" "no (erg)"

# --- Item 7: messages -----------------------------------------------------
run run --preset fig7 --set k=10 --periods 0.1 --out "$work/k"
expect "--set k=10 names k" 2 "scenario key \`k\`"
run run --preset fig7 --set dt=1e-12 --periods 100 --out "$work/dt"
expect "--set dt=1e-12 --periods 100 names dt" 2 "scenario key \`dt\`"
# One argument holds at most 128 KiB on Linux: the 1 MB key goes in a file.
python3 -c 'import sys; open(sys.argv[1], "w").write("N = 10\nd = 0.3\nm = 0.39\nR = 6.9\nA = 1.8\nf = 1.2\n" + "x" * 1000000 + " = 1\n")' "$work/key.toml"
run run "$work/key.toml" --out "$work/key"
if [ ${#err} -lt 700 ]; then expect "a 1 MB key in a file is not echoed (${#err} chars)" 2 "1000000 characters"
else fail "a 1 MB key" "message of ${#err} characters"; fi
key=$(python3 -c 'print("x" * 100000)')
run run --preset fig7 --set "$key=1" --out "$work/key2"
if [ ${#err} -lt 400 ]; then expect "a 100 kB --set key is not echoed (${#err} chars)" 2 "100000 characters"
else fail "a 100 kB key" "message of ${#err} characters"; fi
run run --preset fig7 --set R=1e308 --out "$work/R"
if grep -Eq "[0-9]{20}" <<<"$err"; then fail "R = 1e308" "long digits: ${err:0:200}"; else expect "R = 1e308 in 4 digits" 2 "1e308"; fi
run run --preset fig7 --set dt=1 --out "$work/dt1"
expect "dt = 1 to 4 digits" 2 "dt = 1 exceeds t_c/10 = [0-9.]+e-[0-9]+:"
grep -Eq "[0-9]\.[0-9]{5,}" <<<"$err" && fail "dt = 1 digits" "$err"
run run --preset fig7 --set N=20 --periods 1 --out "$work/one"
expect "1 period" 0 "1 period = "
cat > "$work/single.toml" <<'TOML'
N = 12
d = 0.3
m = 0.39
R = 2.2
A = 1.0
w = 7.54
periods = 0.2
[sweep]
grid = ["N=12"]
TOML
run sweep "$work/single.toml" --quiet --out "$work/single"
expect "1 point x 1 seed = 1 run" 0 "sweep: 1 point x 1 seed = 1 run in"
python3 - "$work/big.toml" <<'PY'
import sys
with open(sys.argv[1], "w") as f:
    f.write("N = 10\nd = 0.3\nm = 0.39\nR = 6.9\nA = 1.8\nf = 1.2\n")
    f.write("[[intruder]]\nD = 0.6\nM = 1\nr0 = 0\n" * 1000000)
PY
/usr/bin/time -f "%e %M" -o "$work/time" "$SWIRL" run "$work/big.toml" --out "$work/big" 2>"$work/stderr"; code=$?
err=$(cat "$work/stderr"); read -r secs kb < <(tail -n 1 "$work/time")
if awk "BEGIN{exit !($secs < 2 && $kb < 200000)}"; then
  expect "10^6 [[intruder]] tables refused in $secs s, $((kb / 1024)) MB" 2 "larger than 1024 KiB"
else fail "10^6 intruders" "$secs s, $kb kB: $err"; fi

echo "shard-faults: $failures failed"
[ "$failures" = 0 ]
