#!/usr/bin/env bash
# Boots the example firmware in QEMU and checks what it prints:
# - Cortex-M4F, f32, text over semihosting: two drive periods of the
#   Fig. 1 plate; the intruder must end closer to the background's centre
#   of mass than it started;
# - Cortex-M3 (64 KiB RAM), Q16_48, defmt over semihosting decoded by
#   defmt-print: two lines of 1000 steps each.
# Both must exit QEMU with status 0 and report a stack peak of at most
# 4 KiB (the world is a static, not on the stack).
# Needs qemu-system-arm and defmt-print (cargo install --locked defmt-print).
set -euo pipefail
cd "$(dirname "$0")"
log="$(mktemp -d)"
trap 'rm -rf "$log"' EXIT
m4f=(qemu-system-arm -cpu cortex-m4 -machine mps2-an386 -nographic
  -semihosting-config enable=on,target=native -icount shift=0 -kernel)
m3=(qemu-system-arm -cpu cortex-m3 -machine lm3s6965evb -nographic
  -semihosting-config enable=on,target=native -icount shift=0 -kernel)
elf() { echo "target/$1/release/swirl-cortex-m-example"; }

# The distance of `intruder-CM X cm` on the first and the last `step` line.
distances() { sed -nE 's/^step .*intruder-CM ([-0-9.e]+) cm.*/\1/p' "$1" | sed -n '1p;$p'; }

# Fails unless $1 has the end line with a stack peak of at most 4096 bytes.
stack_ok() {
  local peak
  peak=$(sed -nE 's/.*stack peak ([0-9]+) bytes.*/\1/p' "$1")
  [ -n "$peak" ] || { echo "no stack peak in $1"; return 1; }
  [ "$peak" -le 4096 ] || { echo "stack peak $peak bytes > 4096"; return 1; }
}

echo "example: Cortex-M4F f32, two drive periods (text)"
SWIRL_REPORTS=2 cargo build -q --release --locked --target thumbv7em-none-eabihf
timeout 600 "${m4f[@]}" "$(elf thumbv7em-none-eabihf)" | tee "$log/m4f.txt"
[ "$(grep -c '^step ' "$log/m4f.txt")" -eq 3 ] || { echo "expected 3 step lines"; exit 1; }
read -r -d '' first last < <(distances "$log/m4f.txt") || true
awk -v a="$first" -v b="$last" 'BEGIN { exit !(b < a) }' \
  || { echo "the intruder did not move inward: $first -> $last cm"; exit 1; }
stack_ok "$log/m4f.txt"

echo "example: Cortex-M3 Q16_48, 2 x 1000 steps (defmt, decoded by defmt-print)"
SWIRL_REPORTS=2 SWIRL_REPORT_STEPS=1000 \
  cargo build -q --release --locked --target thumbv7m-none-eabi --features defmt
timeout 600 "${m3[@]}" "$(elf thumbv7m-none-eabi)" >"$log/m3.bin"
defmt-print -e "$(elf thumbv7m-none-eabi)" <"$log/m3.bin" | tee "$log/m3.txt"
grep -q '^swirl fig1 on lm3s6965evb: 376 beads in I16F48' "$log/m3.txt" \
  || { echo "no start line"; exit 1; }
[ "$(grep -c '^step [0-9]* t .* cycles/bead-step$' "$log/m3.txt")" -eq 3 ] \
  || { echo "expected 3 decoded step lines"; exit 1; }
grep -q '^step 2000 ' "$log/m3.txt" || { echo "no line at step 2000"; exit 1; }
stack_ok "$log/m3.txt"
echo "example: ok (intruder-CM $first -> $last cm on the Cortex-M4F)"
