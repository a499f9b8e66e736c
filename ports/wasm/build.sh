#!/usr/bin/env bash
# Builds the WASM package into pkg/: swirl.wasm (every scalar, what the page
# loads) and swirl-f32.wasm (f32 only), and prints each module's size raw
# and gzipped (-9); with --json FILE also writes them there (what
# docs/web.md and pkg/README.md quote: docs/data/web-size.json).
# Usage: bash ports/wasm/build.sh [--json FILE]
set -euo pipefail
json=
if [ "${1:-}" = --json ]; then
  [ -n "${2:-}" ] || { echo "build.sh: --json needs a file" >&2; exit 2; }
  json=$(realpath -m "$2")
elif [ -n "${1:-}" ]; then
  echo "build.sh: unknown argument $1 (usage: build.sh [--json FILE])" >&2; exit 2
fi
cd "$(dirname "$0")"
rustup target add wasm32-unknown-unknown >/dev/null 2>&1 || true
cargo build -q --release --target wasm32-unknown-unknown
cargo build -q --release --target wasm32-unknown-unknown --no-default-features --target-dir target/f32-only
cp target/wasm32-unknown-unknown/release/swirl_wasm.wasm pkg/swirl.wasm
cp target/f32-only/wasm32-unknown-unknown/release/swirl_wasm.wasm pkg/swirl-f32.wasm
rows=()
for m in swirl-f32 swirl; do
  raw=$(wc -c <pkg/$m.wasm) gz=$(gzip -9c pkg/$m.wasm | wc -c)
  printf 'wasm module %-9s %7d bytes, %6d gzipped\n' "$m" "$raw" "$gz"
  rows+=("    {\"module\": \"$m.wasm\", \"bytes\": $raw, \"gzip9_bytes\": $gz}")
done
if [ -n "$json" ]; then
  rustc=$(rustc --version)
  {
    echo "{"
    echo "  \"command\": \"bash ports/wasm/build.sh --json docs/data/web-size.json\","
    echo "  \"rustc\": \"$rustc\","
    echo "  \"units\": {\"bytes\": \"B\", \"gzip9_bytes\": \"B (gzip -9)\"},"
    echo "  \"modules\": ["
    (IFS=$'\n'; echo "${rows[*]}" | sed '$!s/$/,/')
    echo "  ]"
    echo "}"
  } >"$json"
  echo "wrote $json"
fi
