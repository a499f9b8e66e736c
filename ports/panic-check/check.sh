#!/usr/bin/env bash
# Builds the panic-check firmware for each Cortex-M target, in f32 and in
# fixed-point. A build that links proves that no panic path survives in the
# kernel code it calls; a surviving one fails the link with
# "undefined symbol: swirl_kernel_panic_path_survived".
set -euo pipefail
cd "$(dirname "$0")"
for target in thumbv7em-none-eabihf thumbv6m-none-eabi; do
  for features in "" "fixed"; do
    echo "panic-check: $target ${features:-f32}"
    cargo build --quiet --release --locked --target "$target" ${features:+--features "$features"}
  done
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
