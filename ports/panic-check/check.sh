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
echo "panic-check: canary (a deliberate panic path must fail the link)"
if out=$(cargo build --quiet --release --locked --target thumbv7em-none-eabihf --features canary 2>&1); then
  echo "panic-check: the canary linked: the check is broken" >&2
  exit 1
fi
if ! grep -q "undefined symbol: swirl_kernel_panic_path_survived" <<<"$out"; then
  echo "panic-check: the canary failed for another reason:" >&2
  echo "$out" >&2
  exit 1
fi
echo "panic-check: no panic path in set-up, step, observables or snapshots"
