#!/usr/bin/env bash
# Builds and runs every port of the golden-digest scene and checks that all
# of them reproduce the digests committed in kernel/src/golden.rs:
#   host x86_64 (test profile with debug assertions, and --release),
#   Cortex-M4F under QEMU mps2-an386 (release and debug),
#   Cortex-M3 under QEMU lm3s6965evb (release; soft-float f32),
#   (those three by ports/embedded-counts.sh, which writes their instruction
#   counts to docs/data/embedded.json),
#   wasm32-unknown-unknown under Node.js (release and debug),
# then checks that the fixed-point step built for thumbv6m-none-eabi (no FPU)
# calls no soft-float routine, and prints flash sizes.
# Exit status: 0 only if everything matched. Run from anywhere.
set -euo pipefail
ports="$(cd "$(dirname "$0")" && pwd)"
root="$(dirname "$ports")"
log="$(mktemp -d)"
trap 'rm -rf "$log"' EXIT
failures=()

step() { printf '\n== %s ==\n' "$*"; }
fail() { echo "FAILED: $*"; failures+=("$*"); }

step "tools"
rustup target add thumbv6m-none-eabi thumbv7m-none-eabi thumbv7em-none-eabihf wasm32-unknown-unknown >/dev/null
rustup component add llvm-tools >/dev/null
if ! command -v qemu-system-arm >/dev/null; then
  if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null; then
    apt-get update -qq && apt-get install -y -qq -o DPkg::Lock::Timeout=900 qemu-system-arm >/dev/null
  else
    echo "qemu-system-arm missing (apt-get install qemu-system-arm)"; exit 1
  fi
fi
bin="$(rustc --print sysroot)/lib/rustlib/$(rustc -vV | sed -n 's/^host: //p')/bin"
qemu-system-arm --version | head -1
node --version

step "host x86_64: test profile (debug assertions) and release"
(cd "$root" && cargo test -q -p swirl-kernel --features fixed --test golden -- --nocapture) \
  | tee "$log/host-debug.txt" || fail "host test profile"
(cd "$root" && cargo test -q --release -p swirl-kernel --features fixed --test golden -- --nocapture) \
  | tee "$log/host-release.txt" || fail "host release"

step "Cortex-M4F (QEMU mps2-an386) release and debug, Cortex-M3 (QEMU lm3s6965evb, 64 KiB RAM) release"
# Also writes docs/data/embedded.json (the instruction counts docs quote).
bash "$ports/embedded-counts.sh" "$log" || fail "Cortex-M firmware"

step "wasm32-unknown-unknown under Node.js, release and debug"
(cd "$ports/wasm" && cargo build -q --release --target wasm32-unknown-unknown && cargo build -q --target wasm32-unknown-unknown) \
  || fail "wasm build"
node "$ports/wasm/run.mjs" "$ports/wasm/target/wasm32-unknown-unknown/release/swirl_wasm.wasm" \
  | tee "$log/wasm-release.txt" || fail "wasm release"
node "$ports/wasm/run.mjs" "$ports/wasm/target/wasm32-unknown-unknown/debug/swirl_wasm.wasm" \
  | tee "$log/wasm-debug.txt" || fail "wasm debug"

step "the same digest lines everywhere"
# Host lines look like `f32     Ok("0x...") expected ...` (maybe after cargo's
# progress dots); normalise all to `NAME 0x...`.
for f in "$log"/*.txt; do
  case "$f" in
    *host-*) sed -nE 's/.*\b([A-Za-z0-9]+) +Ok\("(0x[0-9a-f]+)"\).*/\1 \2/p' "$f" ;;
    *) sed -nE 's/^digest ([A-Za-z0-9]+) (0x[0-9a-f]+) .*/\1 \2/p' "$f" ;;
  esac >"$f.digests"
done
for f in "$log"/*.txt.digests; do
  if [ "$(wc -l <"$f")" -ne 4 ] || ! cmp -s "$f" "$log/host-release.txt.digests"; then
    fail "digests of $(basename "$f" .txt.digests) differ from the host's"
  fi
done
cat "$log/host-release.txt.digests"

step "no floating point in the fixed-point step (thumbv6m-none-eabi, no FPU)"
(cd "$ports/cortex-m" && cargo build -q --release --target thumbv6m-none-eabi) || fail "thumbv6m build"
python3 "$ports/check-no-float.py" "$bin/llvm-objdump" \
  "$ports/cortex-m/target/thumbv6m-none-eabi/release/swirl-cortex-m" || fail "soft-float in the fixed step"

step "flash and RAM (firmware at opt-level s)"
for t in thumbv7em-none-eabihf thumbv7m-none-eabi thumbv6m-none-eabi; do
  elf="$ports/cortex-m/target/$t/release/swirl-cortex-m"
  "$bin/llvm-size" "$elf" | sed "s|$ports/||"
  python3 "$ports/check-no-float.py" --sizes "$bin/llvm-objdump" "$elf" | sed 's/^/    /'
done
ls -l "$ports/wasm/target/wasm32-unknown-unknown/release/swirl_wasm.wasm" | awk '{print "wasm module bytes:", $5}'

step "result"
if [ ${#failures[@]} -ne 0 ]; then
  printf 'FAILED: %s\n' "${failures[@]}"
  exit 1
fi
echo "all ports reproduce the golden digests"
