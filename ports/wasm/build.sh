#!/usr/bin/env bash
# Builds the WASM package into pkg/: swirl.wasm (every scalar, what the page
# loads) and swirl-f32.wasm (f32 only), and prints each module's size raw
# and gzipped (-9). Usage: bash ports/wasm/build.sh
set -euo pipefail
cd "$(dirname "$0")"
rustup target add wasm32-unknown-unknown >/dev/null 2>&1 || true
cargo build -q --release --target wasm32-unknown-unknown
cargo build -q --release --target wasm32-unknown-unknown --no-default-features --target-dir target/f32-only
cp target/wasm32-unknown-unknown/release/swirl_wasm.wasm pkg/swirl.wasm
cp target/f32-only/wasm32-unknown-unknown/release/swirl_wasm.wasm pkg/swirl-f32.wasm
for m in swirl-f32 swirl; do
  printf 'wasm module %-9s %7d bytes, %6d gzipped\n' "$m" "$(wc -c <pkg/$m.wasm)" "$(gzip -9c pkg/$m.wasm | wc -c)"
done
