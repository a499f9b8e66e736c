#!/usr/bin/env bash
# Counts the golden scene's instructions per bead-step on Cortex-M under
# QEMU (-icount shift=0) and writes docs/data/embedded.json, the file the
# Cortex-M numbers of docs/ports.md and docs/embedded.md quote:
#   Cortex-M4F (thumbv7em-none-eabihf, mps2-an386), release and debug;
#   Cortex-M3 (thumbv7m-none-eabi, lm3s6965evb), release.
# Every run must reproduce the golden digests, or nothing is written.
# Usage: bash ports/embedded-counts.sh [LOG_DIR]  (keeps the firmware's
# output in LOG_DIR as m4f-release.txt, m4f-debug.txt, m3-release.txt).
# Needs qemu-system-arm (apt-get install qemu-system-arm). About 2 minutes
# of QEMU after the builds.
set -euo pipefail
ports="$(cd "$(dirname "$0")" && pwd)"
root="$(dirname "$ports")"
log="${1:-$(mktemp -d)}"
mkdir -p "$log"
rustup target add thumbv7m-none-eabi thumbv7em-none-eabihf >/dev/null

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
python3 "$ports/embedded-json.py" --qemu "$(qemu-system-arm --version | head -1)" \
  "$root/docs/data/embedded.json" \
  release="$log/m4f-release.txt" debug="$log/m4f-debug.txt" release="$log/m3-release.txt"
echo "wrote docs/data/embedded.json"
