#!/usr/bin/env bash
# Builds the panic-check firmware (every scalar: f32, f64, Q16_48, Q32_32)
# for a Cortex-M4F, a Cortex-M3 and a Cortex-M0. A build that links proves
# that no panic path survives in the kernel code it calls; a surviving one
# fails the link with
# "undefined symbol: swirl_kernel_panic_path_survived".
set -euo pipefail
cd "$(dirname "$0")"
for target in thumbv7em-none-eabihf thumbv7m-none-eabi thumbv6m-none-eabi; do
  echo "panic-check: $target"
  cargo build --quiet --release --locked --target "$target"
done
# x86_64 takes another path in the fixed-point roots and quotients
# (kernel/src/fixed/exact.rs: f64 estimates corrected exactly), compiled
# only where f64 is in hardware: link the same proof for the host, without
# libc's start files (`_start` is ours) but with its memcpy/memset.
host=(--target x86_64-unknown-linux-gnu -- -C link-arg=-nostartfiles -C link-arg=-lc)
echo "panic-check: x86_64-unknown-linux-gnu"
cargo rustc --quiet --release --locked "${host[@]}"
# A deliberate panic path must fail the link, on a Cortex-M and on the host.
canary() {
  echo "panic-check: canary on $1 (must fail to link)"
  if out=$("${@:2}" 2>&1); then
    echo "panic-check: the canary linked on $1: the check is broken" >&2
    exit 1
  fi
  if ! grep -q "undefined symbol: swirl_kernel_panic_path_survived" <<<"$out"; then
    echo "panic-check: the canary failed for another reason on $1:" >&2
    echo "$out" >&2
    exit 1
  fi
}
canary thumbv7em cargo build --quiet --release --locked --target thumbv7em-none-eabihf --features canary
canary x86_64 cargo rustc --quiet --release --locked --features canary "${host[@]}"
echo "panic-check: no panic path in set-up, step, observables or snapshots"
