#!/usr/bin/env bash
# Measures the example firmware under QEMU and writes docs/data/firmware.json,
# the file the Numbers of docs/embedded.md quote
# (tests/tests/embedded_numbers.rs checks the doc against it):
# - flash: llvm-size's text of the four release firmwares as shipped (no
#   SWIRL_* variables): Cortex-M4F f32 and Cortex-M3 Q16_48, text and defmt;
# - instructions per step and per bead-step (-icount shift=0, SysTick
#   calibrated, src/cycles.rs): two drive periods on the M4F, the first
#   period on the M3 (text output);
# - the stack peak of set-up, 1000 steps and two `observe` calls
#   (SWIRL_REPORTS=1 SWIRL_REPORT_STEPS=1000) of each of the four.
# Every run must end with QEMU's status 0, or nothing is written.
# Usage: bash ports/cortex-m-example/numbers.sh [LOG_DIR]  (keeps the
# firmware's output in LOG_DIR). Needs qemu-system-arm, defmt-print
# (cargo install --locked defmt-print) and llvm-size (rustup component add
# llvm-tools, or LLVM's). About 6 minutes of QEMU after the builds.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
log="${1:-$(mktemp -d)}"
mkdir -p "$log"
cd "$here"
size="$(rustc --print sysroot)/lib/rustlib/$(rustc -vV | sed -n 's/^host: //p')/bin/llvm-size"
[ -x "$size" ] || size=llvm-size
m4f=(qemu-system-arm -cpu cortex-m4 -machine mps2-an386 -nographic
  -semihosting-config enable=on,target=native -icount shift=0 -kernel)
m3=(qemu-system-arm -cpu cortex-m3 -machine lm3s6965evb -nographic
  -semihosting-config enable=on,target=native -icount shift=0 -kernel)
elf() { echo "target/$1/release/swirl-cortex-m-example"; }

# Firmware $1 (m4f-text, m4f-defmt, m3-text, m3-defmt): its target and features.
target_of() { case $1 in m4f-*) echo thumbv7em-none-eabihf ;; m3-*) echo thumbv7m-none-eabi ;; esac; }
features_of() { case $1 in *-defmt) echo --features defmt ;; esac; }

# Builds firmware $1 with the environment that follows (VAR=value ...).
build() {
  local name=$1
  shift
  # shellcheck disable=SC2046 # the features: a flag and its value, or none
  env -u SWIRL_REPORTS -u SWIRL_REPORT_STEPS "$@" \
    cargo build -q --release --locked --target "$(target_of "$name")" $(features_of "$name")
}

# Runs firmware $1 as last built into $log/$2.txt (decoded if defmt).
run() {
  local name=$1 out=$2 target qemu
  target=$(target_of "$name")
  case $name in m4f-*) qemu=("${m4f[@]}") ;; *) qemu=("${m3[@]}") ;; esac
  case $name in
    *-defmt)
      timeout 900 "${qemu[@]}" "$(elf "$target")" >"$log/$out.bin"
      defmt-print -e "$(elf "$target")" <"$log/$out.bin" >"$log/$out.txt"
      ;;
    *) timeout 900 "${qemu[@]}" "$(elf "$target")" >"$log/$out.txt" ;;
  esac
  echo "$out: $(tail -1 "$log/$out.txt")"
}

sizes=()
for name in m4f-text m4f-defmt m3-text m3-defmt; do
  build "$name"
  text=$("$size" "$(elf "$(target_of "$name")")" | awk 'NR == 2 { print $1 }')
  sizes+=("$name=$text")
  echo "$name: text $text bytes"
  build "$name" SWIRL_REPORTS=1 SWIRL_REPORT_STEPS=1000
  run "$name" "$name-1000"
done
build m4f-text SWIRL_REPORTS=2
run m4f-text m4f-text-periods
build m3-text SWIRL_REPORTS=1
run m3-text m3-text-period

python3 "$here/firmware-json.py" --qemu "$(qemu-system-arm --version | head -1)" \
  --log "$log" "$root/docs/data/firmware.json" "${sizes[@]}"
echo "wrote docs/data/firmware.json"
