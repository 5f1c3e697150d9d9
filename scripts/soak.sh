#!/usr/bin/env bash
# The long run of issue 11 item 3 (bench/src/bin/soak.rs): one simulated hour of
# uflex following a slowly varying v_ref in 1 ms steps through the C ABI
# (RSS, CPU time per step, web-length identity sampled 60 times), then
# 10 000 get/set/free FMU-state cycles. Exits non-zero when a check fails;
# the output is kept in target/soak/. docs/fuzzing.md records a run.
#   scripts/soak.sh [SECONDS] [TOLERANCE] [CYCLES]   (defaults 3600 1e-10 10000)
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
mkdir -p target/soak
export CARGO_BUILD_JOBS="${CARGO_BUILD_JOBS:-2}"
cargo build --release -q -p r2r-bench --bin soak
target/release/soak "${1:-3600}" "${2:-1e-10}" "${3:-10000}" | tee "target/soak/soak-${1:-3600}.log"
