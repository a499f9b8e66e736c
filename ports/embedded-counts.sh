#!/usr/bin/env bash
# Counts the golden scene's instructions per bead-step on Cortex-M under
# QEMU (-icount shift=0) and writes docs/data/embedded.json, the file the
# Cortex-M numbers of docs/ports.md and docs/embedded.md quote:
#   Cortex-M4F (thumbv7em-none-eabihf, mps2-an386), release and debug;
#   Cortex-M3 (thumbv7m-none-eabi, lm3s6965evb), release.
# Every run must reproduce the golden digests, or nothing is written.
# Also writes there the flash sizes of the release firmware (llvm-size's
# text, and the code reachable from each scalar's step and scene,
# ports/check-no-float.py --sizes) for those two targets and
# thumbv6m-none-eabi (Cortex-M0, built only), and size_of::<World<S, N>>()
# on the host (kernel/examples/world_bytes.rs).
# Usage: bash ports/embedded-counts.sh [LOG_DIR]  (keeps the firmware's
# output in LOG_DIR as m4f-release.txt, m4f-debug.txt, m3-release.txt, and
# the sizes as flash-TARGET.sizes and host-ram.sizes: not .txt, which
# ports/run-all.sh reads as digest logs).
# Needs qemu-system-arm (apt-get install qemu-system-arm) and llvm-tools
# (rustup component add llvm-tools). About 2 minutes of QEMU after the
# builds.
set -euo pipefail
ports="$(cd "$(dirname "$0")" && pwd)"
root="$(dirname "$ports")"
log="${1:-$(mktemp -d)}"
mkdir -p "$log"
rustup target add thumbv6m-none-eabi thumbv7m-none-eabi thumbv7em-none-eabihf >/dev/null
bin="$(rustc --print sysroot)/lib/rustlib/$(rustc -vV | sed -n 's/^host: //p')/bin"

# Builds and runs the firmware for target $1 in profile $2 into $log/$3.txt.
run() {
  local target=$1 profile=$2 name=$3 flag=()
  [ "$profile" = release ] && flag=(--release)
  (cd "$ports/cortex-m" && cargo build -q "${flag[@]}" --target "$target")
  (cd "$ports/cortex-m" && timeout 900 cargo run -q "${flag[@]}" --target "$target") \
    | tee "$log/$name.txt"
}

run thumbv7em-none-eabihf release m4f-release
run thumbv7em-none-eabihf dev m4f-debug
run thumbv7m-none-eabi release m3-release
(cd "$ports/cortex-m" && cargo build -q --release --target thumbv6m-none-eabi)
flash=()
for t in thumbv7em-none-eabihf thumbv7m-none-eabi thumbv6m-none-eabi; do
  elf="$ports/cortex-m/target/$t/release/swirl-cortex-m"
  {
    echo "flash $t text $("$bin/llvm-size" "$elf" | awk 'NR == 2 { print $1 }')"
    python3 "$ports/check-no-float.py" --sizes "$bin/llvm-objdump" "$elf"
  } | tee "$log/flash-$t.sizes"
  flash+=(flash="$log/flash-$t.sizes")
done
(cd "$root" && cargo run -q -p swirl-kernel --features fixed --example world_bytes) \
  | tee "$log/host-ram.sizes"
python3 "$ports/embedded-json.py" --qemu "$(qemu-system-arm --version | head -1)" \
  "$root/docs/data/embedded.json" \
  release="$log/m4f-release.txt" debug="$log/m4f-debug.txt" release="$log/m3-release.txt" \
  "${flash[@]}" host="$log/host-ram.sizes"
echo "wrote docs/data/embedded.json"
