#!/usr/bin/env bash
# Builds the WASM package and serves the page on http://127.0.0.1:8000/
# (another port: bash ports/wasm/serve.sh 8080). Needs cargo and node.
set -euo pipefail
cd "$(dirname "$0")"
bash build.sh
exec node serve.mjs "${1:-8000}"
