#!/usr/bin/env bash
# CI of the WASM package and page: builds pkg/, holds the f32 module to its
# budget (60 KB gzipped), runs the JavaScript API test under Node.js and the
# page test in headless Chromium (installing Debian's chromium and the
# locked playwright-core when missing), then the npm package test (npm
# pack, install into a fresh project with esbuild from npm, Node.js and an
# esbuild bundle in Chromium; about 40 s). Exit status 0 only if all pass.
# Usage: bash ports/wasm/ci.sh
set -euo pipefail
cd "$(dirname "$0")"
bash build.sh
budget=$((60 * 1024))
gz=$(gzip -9c pkg/swirl-f32.wasm | wc -c)
if [ "$gz" -gt "$budget" ]; then
  echo "swirl-f32.wasm is $gz bytes gzipped, over the budget of $budget"; exit 1
fi
echo "swirl-f32.wasm: $gz of $budget bytes gzipped"
node test/api.mjs
if ! command -v chromium >/dev/null; then
  apt-get update -q
  apt-get install -y -q -o DPkg::Lock::Timeout=900 chromium
fi
[ -d node_modules/playwright-core ] || npm ci --no-audit --no-fund
node test/browser.mjs --screenshot target/web.png
node test/npm.mjs
