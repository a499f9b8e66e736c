#!/usr/bin/env bash
# Runs every fuzz target for SECONDS seconds each (default 60) from its
# committed seeds (corpus/TARGET/seed-*) and fails on the first crash,
# panic, timeout or out-of-memory. Needs nightly and cargo-fuzz:
#   rustup toolchain install nightly && cargo install cargo-fuzz --locked
# Longer runs: fuzz/run.sh 3600, or one target:
#   cargo +nightly fuzz run --features host TARGET -- -max_total_time=3600
# Crashes land in fuzz/artifacts/TARGET/; replay one with
#   cargo +nightly fuzz run --features host TARGET fuzz/artifacts/TARGET/crash-...
set -euo pipefail
cd "$(dirname "$0")"
seconds="${1:-60}"
targets=(bead_bead bead_wall grid world_step collision snapshot scenario shard)
cargo +nightly fuzz build --features host
for t in "${targets[@]}"; do
  mkdir -p "corpus/$t"
  echo "== fuzz $t for ${seconds}s"
  # -timeout: one input taking over 10 s is a hang, and a failure.
  log="$(mktemp)"
  set +e
  cargo +nightly fuzz run --features host "$t" -- \
    -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 >"$log" 2>&1
  status=$?
  set -e
  grep -E '^(Done|stat::number_of_executed_units)' "$log" || true
  if [ "$status" -ne 0 ]; then
    tail -n 60 "$log" >&2
    echo "fuzz target $t failed (exit $status): see fuzz/artifacts/$t/" >&2
    exit 1
  fi
  rm -f "$log"
done
echo "fuzz: all ${#targets[@]} targets ran ${seconds}s without a crash"
