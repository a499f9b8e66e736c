#!/usr/bin/env bash
# CI of the Python package (a `.ci/run` step): a fresh venv, `pip install
# ./python` (maturin from PyPI as the PEP 517 backend builds the extension),
# then pytest against the release `swirl` binary, and the Fig. 1 example.
# About 6 min on 2 idle cores from a cold cache (the extension's release
# build is most of it), under 2 min with target/ warm.
set -euo pipefail
cd "$(dirname "$0")/.."

PY=${PYTHON:-python3}
if ! "$PY" -c 'import venv, ensurepip' 2>/dev/null; then
  apt-get update -q
  apt-get install -y -q -o DPkg::Lock::Timeout=900 python3-venv
fi
cargo fmt --manifest-path python/Cargo.toml -- --check
CARGO_TARGET_DIR="$PWD/target" cargo clippy --manifest-path python/Cargo.toml --all-targets -- -D warnings
cargo build --release --bin swirl
venv=target/py-venv
rm -rf "$venv"
"$PY" -m venv "$venv"
start=$SECONDS
# The workspace's target dir: the extension reuses the host's release
# artefacts that `cargo build --release` left there.
CARGO_TARGET_DIR="$PWD/target" "$venv/bin/pip" install -q ./python
echo "pip install ./python: $((SECONDS - start)) s"
"$venv/bin/pip" install -q pytest pandas matplotlib
export SWIRL_BIN="$PWD/target/release/swirl"
"$venv/bin/python" -m pytest -q python/tests
"$venv/bin/python" python/examples/fig1.py --periods 1 --out target/py-fig1.png
test -s target/py-fig1.png
