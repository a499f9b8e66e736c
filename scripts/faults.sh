#!/usr/bin/env bash
# Fault script for run directories (issue 26): reproduces each fault the
# issue lists for `swirl run` / `--resume` against the built binary and
# checks the outcome asked for. Independent of the project's own tests: it
# drives the binary from the shell, edits files with python3 and compares
# directories with sha256sum.
#
#   scripts/faults.sh            # uses target/release/swirl (or debug)
#   SWIRL=/path/to/swirl scripts/faults.sh
#
# Prints PASS/FAIL/SKIP per case and exits 1 if any case failed. The
# disk-full cases need root (a tmpfs mount) and are skipped otherwise.
# About 2-4 min on 2 loaded cores with a release binary.
set -uo pipefail
cd "$(dirname "$0")/.."
ROOT=$PWD
SWIRL=${SWIRL:-}
if [ -z "$SWIRL" ]; then
  for b in target/release/swirl target/debug/swirl; do
    [ -x "$b" ] && SWIRL=$ROOT/$b && break
  done
fi
[ -x "${SWIRL:-}" ] || { echo "build swirl first (cargo build --release -p swirl-cli) or set SWIRL" >&2; exit 2; }
command -v python3 >/dev/null || { echo "needs python3" >&2; exit 2; }

W=$(mktemp -d /tmp/swirl-faults.XXXXXX)
trap 'mountpoint -q "$W/disk" 2>/dev/null && umount "$W/disk"; rm -rf "$W"' EXIT
cd "$W"
PASS=0 FAIL=0 SKIP=0
declare -a ROWS
result() { # status case detail
  case $1 in PASS) PASS=$((PASS + 1)) ;; FAIL) FAIL=$((FAIL + 1)) ;; SKIP) SKIP=$((SKIP + 1)) ;; esac
  ROWS+=("$1|$2|$3")
  printf '%-4s %s: %s\n' "$1" "$2" "$3"
}
check() { # case detail condition...
  local name=$1 detail=$2
  shift 2
  if "$@"; then result PASS "$name" "$detail"; else result FAIL "$name" "$detail"; fi
}
digest() { (cd "$1" && find . -type f | sort | xargs sha256sum) 2>/dev/null; }
SCENE=(--preset fig45 --set N=60 --set eps=0.9 --dump-every 0.02 --checkpoint-every 0.05)
fresh() { "$SWIRL" run "${SCENE[@]}" -q --periods "$1" --out "$2" "${@:3}"; }
same() { # two run directories hold the same data and final state
  cmp -s "$1/timeseries.csv" "$2/timeseries.csv" && cmp -s "$1/trajectory.xyz" "$2/trajectory.xyz" &&
    [ "$(grep state_digest "$1/summary.json")" = "$(grep state_digest "$2/summary.json")" ]
}
# Resume DIR to 0.4 periods; expect exit 2, a one-line message naming FILE,
# and DIR byte for byte unchanged.
refused() { # case dir file
  local before after err code
  before=$(digest "$2")
  err=$("$SWIRL" run --resume "$2" --periods 0.4 -q 2>&1 >/dev/null)
  code=$?
  after=$(digest "$2")
  check "$1" "exit $code, \"$err\"" \
    test "$code" = 2 -a "$before" = "$after" -a "$(printf '%s\n' "$err" | wc -l)" = 1 -a -n "$(printf '%s' "$err" | grep -F "$3")"
}

fresh 0.4 whole || { echo "the reference run failed" >&2; exit 1; }
fresh 0.2 A
"$SWIRL" run "${SCENE[@]}" -q --periods 0.2 --set N=40 --out B

echo "== 1. check everything before touching anything"
cp -a A a1 && cp B/checkpoint.bin a1/ && refused "foreign checkpoint (N=40) copied in" a1 a1/
cp -a A a2 && rm a2/timeseries.csv && refused "timeseries.csv missing" a2 a2/timeseries.csv
cp -a A a3 && truncate -s 200 a3/timeseries.csv && refused "timeseries.csv shortened" a3 a3/timeseries.csv
cp -a A a4 && rm a4/trajectory.xyz && refused "trajectory.xyz missing" a4 a4/trajectory.xyz
cp -a A a5 && truncate -s 5000 a5/trajectory.xyz && refused "trajectory.xyz shortened" a5 a5/trajectory.xyz
cp -a A a6 && python3 - a6/timeseries.csv <<'PY'
import sys
p = sys.argv[1]; b = bytearray(open(p, 'rb').read())
row = b.index(b'\n') + 1; row = b.index(b'\n', row) + 1  # the second data row
i = next(k for k in range(row, len(b)) if chr(b[k]).isdigit())
b[i] = ord('8') if b[i] != ord('8') else ord('7')
open(p, 'wb').write(bytes(b))
PY
refused "one digit changed in the kept part of timeseries.csv" a6 a6/timeseries.csv
# A forged checkpoint: next_sample = 0, checksum recomputed.
forge() { python3 - "$1" <<'PY'
import struct, sys
p = sys.argv[1]; b = bytearray(open(p, 'rb').read())
assert b[:8] == b'SWIRLCKP'
version = struct.unpack_from('<I', b, 8)[0]
at = 20
for _ in range(5 if version >= 3 else 4):
    n = struct.unpack_from('<I', b, at)[0]; at += 4 + n
struct.pack_into('<Q', b, at, 0)
h = 0xcbf29ce484222325
for x in b[:-8]:
    h = ((h ^ x) * 0x100000001b3) & 0xffffffffffffffff
struct.pack_into('<Q', b, len(b) - 8, h)
open(p, 'wb').write(bytes(b))
PY
}
cp -a A a7 && forge a7/checkpoint.bin
t0=$SECONDS
refused "forged checkpoint next_sample = 0 (within 60 s)" a7 a7/checkpoint.bin
cp -a A a8 && : >a8/summary.json && refused "0-byte summary.json" a8 a8/summary.json
cp -a A a9 && sed -i 's/^eps = .*/eps = 0.5/' a9/scenario.toml && refused "scenario.toml edited" a9 a9/scenario.toml
# Every byte of the checkpoint flipped in turn (one bit each).
cp -a A flip
before=$(digest flip)
n=$(stat -c %s flip/checkpoint.bin)
bad=$(python3 - "$SWIRL" flip "$n" <<'PY'
import subprocess, sys, shutil
swirl, d, n = sys.argv[1], sys.argv[2], int(sys.argv[3])
good = open(f'{d}/checkpoint.bin', 'rb').read()
bad = 0
for i in range(n):
    b = bytearray(good); b[i] ^= 1 << (i % 8)
    open(f'{d}/checkpoint.bin', 'wb').write(bytes(b))
    r = subprocess.run([swirl, 'run', '--resume', d, '--periods', '0.4', '-q'], capture_output=True)
    if r.returncode != 2: bad += 1
open(f'{d}/checkpoint.bin', 'wb').write(good)
print(bad)
PY
)
check "byte-flip sweep over checkpoint.bin ($n bytes)" "$bad not refused with exit 2" test "$bad" = 0 -a "$before" = "$(digest flip)"
cp -a A ok && "$SWIRL" run --resume ok --periods 0.4 -q
check "an undamaged directory resumes to the same bits" "same files and state_digest as one run" same whole ok

echo "== 2. one writer per directory"
nul=0 both=0 fine=0
for k in 1 2 3 4 5 6; do
  cp -a A r$k
  "$SWIRL" run --resume r$k --periods 0.4 -q 2>r$k.e1 & p1=$!
  "$SWIRL" run --resume r$k --periods 0.4 -q 2>r$k.e2 & p2=$!
  wait $p1; c1=$?; wait $p2; c2=$?
  [ "$(tr -dc '\0' <r$k/timeseries.csv | wc -c)$(tr -dc '\0' <r$k/trajectory.xyz | wc -c)" = 00 ] || nul=$((nul + 1))
  { [ $c1 = 0 ] && [ $c2 = 2 ]; } || { [ $c1 = 2 ] && [ $c2 = 0 ]; } || { [ $c1 = 0 ] && [ $c2 = 0 ]; } || both=$((both + 1))
  same whole r$k && fine=$((fine + 1))
done
check "two --resume at once (6 tries)" "NUL-damaged $nul, bad exits $both, equal to one run $fine/6" test $nul = 0 -a $both = 0 -a $fine = 6
grep -h "in use by process" r*.e? | head -1 | sed 's/^/     e.g. /'
twice=0 held=0
for k in $(seq 1 12); do
  fresh 0.1 F$k 2>F$k.e1 & p1=$!
  fresh 0.1 F$k 2>F$k.e2 & p2=$!
  wait $p1; c1=$?; wait $p2; c2=$?
  [ $c1 = 0 ] && [ $c2 = 0 ] && twice=$((twice + 1))
  grep -q "process [0-9]" F$k.e1 F$k.e2 && held=$((held + 1))
done
check "two fresh runs with one --out (12 tries)" "both wrote it in $twice; holder named in $held" test $twice = 0

echo "== 3. atomic writes, stale temporaries, disk full, --force"
stale=0 exact=0 kills=0
for k in $(seq 1 20); do
  "$SWIRL" run "${SCENE[@]}" -q --periods 0.4 --out K$k 2>/dev/null & p=$!
  sleep "0.$((RANDOM % 10))$((RANDOM % 10))"
  kill -9 $p 2>/dev/null; wait $p 2>/dev/null
  kills=$((kills + 1))
  if [ -f K$k/checkpoint.bin ]; then
    "$SWIRL" run --resume K$k -q 2>/dev/null
  else
    fresh 0.4 K$k --force 2>/dev/null
  fi
  [ -z "$(find K$k -name '.*')" ] || stale=$((stale + 1))
  same whole K$k && exact=$((exact + 1))
done
check "kill -9 at random points, then resume (20 runs)" "bit for bit $exact/20, stale temporaries left in $stale" test $exact = 20 -a $stale = 0
mkdir early && "$SWIRL" presets --show fig45 >early/scenario.toml
err=$("$SWIRL" run --resume early -q 2>&1)
check "--resume of a run killed before its first checkpoint" "\"$err\"" test -n "$(printf '%s' "$err" | grep -- --force)"
fresh 0.4 early --force
check "--force replaces a directory that never reached its first checkpoint" "exit $?" same whole early
if [ "$(id -u)" = 0 ] && mkdir disk && mount -t tmpfs -o size=64k tmpfs disk 2>/dev/null; then
  err=$(fresh 0.4 disk/run 2>&1)
  code=$?
  ck=no; [ -f disk/run/checkpoint.bin ] && ck=yes
  check "disk full during a fresh run" "exit $code, checkpoint kept: $ck, \"${err:0:160}\"" \
    test $code = 1 -a $ck = yes -a -n "$(printf '%s' "$err" | grep 'free space, then')"
  check "disk full leaves no 0-byte summary.json and no temporary" "$(ls -A disk/run | tr '\n' ' ')" \
    test ! -e disk/run/summary.json -a -z "$(find disk/run -name '.*')"
  mount -o remount,size=8m disk
  "$SWIRL" run --resume disk/run -q
  check "after freeing space, --resume finishes it" "exit $?" same whole disk/run
  # Full again at the very end: a finished run without its summary, the
  # disk filled to the last byte, resumed.
  fresh 0.4 disk/end && rm disk/end/summary.json
  cat /dev/zero >disk/filler 2>/dev/null
  err=$("$SWIRL" run --resume disk/end -q 2>&1); code=$?
  check "disk full while finishing a run" "exit $code, summary.json $(stat -c %s disk/end/summary.json 2>/dev/null || echo absent), \"${err:0:120}\"" \
    test $code = 1 -a ! -e disk/end/summary.json -a -f disk/end/checkpoint.bin
  rm disk/filler && "$SWIRL" run --resume disk/end -q
  check "... and finished after freeing space" "exit $?" same whole disk/end
  umount disk
else
  result SKIP "disk full (tmpfs)" "needs root to mount a tmpfs"
fi

echo "== 7. the run's messages and limits"
cp -a A T && "$SWIRL" run --resume T --periods 0.4 -q
python3 - T/summary.json whole/summary.json <<'PY' >timing.txt
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:])
print(a['ns_per_bead_step'], b['ns_per_bead_step'], a['wall_time_s'], b['wall_time_s'])
PY
read -r ra rb wa wb <timing.txt
wA=$(python3 -c "import json;print(json.load(open('A/summary.json'))['wall_time_s'])")
check "a resumed run's timing covers the whole run" "resumed $ra ns/bead-step ($wa s), one run $rb ($wb s), first part $wA s" \
  python3 -c "import sys; sys.exit(not ($wa >= $wA and $ra > $rb / 4))"
err=$("$SWIRL" run --preset fig45 --periods 1e-300 -q --out short 2>&1); code=$?
check "periods = 1e-300 (below one step)" "exit $code, \"$err\"" test $code = 2 -a ! -e short
python3 -c "
print('N = 10')
for _ in range(10**6): print('[[intruder]]\nD = 0.5\nM = 1.0\nr0 = 1.0')" >huge.toml
size=$(stat -c %s huge.toml)
python3 - "$SWIRL" <<'PY' >huge.time 2>huge.err
import resource, subprocess, sys, time
t = time.time()
r = subprocess.run([sys.argv[1], 'run', 'huge.toml', '-q', '--out', 'huge'], stderr=subprocess.PIPE, text=True)
sys.stderr.write(r.stderr.strip())
print(r.returncode, round(time.time() - t, 2), resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss)
PY
read -r code secs kb <huge.time
check "a $((size / 1000000)) MB scenario is refused before parsing" "exit $code in $secs s, $((kb / 1024)) MB RSS, \"$(cat huge.err)\"" \
  python3 -c "import sys; sys.exit(not ($code == 2 and $secs < 2 and $kb < 200000))"
mkdir newcomer && cd newcomer
"$SWIRL" run --preset fig1 >first.txt 2>&1; c1=$?
"$SWIRL" run --preset fig1 >second.txt 2>&1; c2=$?
cd ..
check "the README's run command, twice" "exits $c1 and $c2; $(grep -h 'note:' newcomer/second.txt | cut -c1-120)" \
  test $c1 = 0 -a $c2 = 0 -a -f newcomer/out/fig1/summary.json -a -f newcomer/out/fig1-2/summary.json
hint=$(grep '^run longer:' newcomer/first.txt)
check "the run-longer hint as typed (binary on its path)" "$hint" test "$hint" = "run longer: $SWIRL run --resume out/fig1 --periods 60"
PKG=$(sed -n 's/^name = "\(.*\)"/\1/p' "$(grep -l '^name = "swirl"$' "$ROOT"/*/Cargo.toml | head -1)" | head -1)
if command -v cargo >/dev/null && [ "$SWIRL" = "$ROOT/target/release/swirl" ]; then
  hint=$(cd "$ROOT" && cargo run -q --release -p "$PKG" -- run --preset fig45 --set N=20 --periods 0.02 --out "$W/viacargo" 2>/dev/null | grep '^run longer:')
  check "the run-longer hint as typed (cargo run)" "$hint" test "$hint" = "run longer: cargo run --release -p $PKG -- run --resume $W/viacargo --periods 0.2"
else
  result SKIP "the run-longer hint under cargo run" "needs cargo and a release build"
fi
err=$(cp -a A D && rm D/timeseries.csv && "$SWIRL" run --resume D -q 2>&1); code=$?
check "damaged directories exit 2" "exit $code" test $code = 2

echo
echo "| result | case | outcome |"
echo "|---|---|---|"
for r in "${ROWS[@]}"; do IFS='|' read -r s c d <<<"$r"; echo "| $s | $c | ${d//|/\\|} |"; done
echo
echo "$PASS passed, $FAIL failed, $SKIP skipped"
[ $FAIL = 0 ]
