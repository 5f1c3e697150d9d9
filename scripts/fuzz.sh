#!/usr/bin/env bash
# Runs each libFuzzer target of fuzz/ for SECONDS (default 60) on the
# nightly toolchain (cargo install cargo-fuzz), growing the corpus in a
# scratch copy; then minimises it back into fuzz/corpus/<target>/ (what
# tests/fuzz_replay.rs replays on stable). Crashes land in
# fuzz/artifacts/<target>/. docs/fuzzing.md records the runs.
#   scripts/fuzz.sh [SECONDS] [TARGET ...]
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
SECONDS_EACH="${1:-60}"
shift || true
TARGETS=("$@")
if [ "${#TARGETS[@]}" = 0 ]; then TARGETS=(call_sequence call_sequence3 deserialize_state machine_toml); fi
export CARGO_BUILD_JOBS="${CARGO_BUILD_JOBS:-2}"
# Inputs bigger than this mostly repeat themselves; the harness caps scripts anyway.
MAX_LEN=4096
cargo +nightly fuzz build
for t in "${TARGETS[@]}"; do
    work="$ROOT/fuzz/target/corpus-work/$t"
    rm -rf "$work"; mkdir -p "$work" "fuzz/corpus/$t"
    cp -a "fuzz/corpus/$t/." "$work/"
    echo "==== $t: $SECONDS_EACH s"
    # -timeout: a single input taking more than 10 s is a finding (a hang).
    # -len_control=0: long scripts from the start (libFuzzer's slow growth
    # of the length kept call_sequence at 4-byte inputs for minutes).
    cargo +nightly fuzz run "$t" "$work" -- -max_total_time="$SECONDS_EACH" \
        -max_len="$MAX_LEN" -len_control=0 -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
        2>&1 | tee "fuzz/target/$t.log" | grep -E '^#[0-9]+.*(pulse|DONE)|stat::|ERROR|SUMMARY|panicked' || true
    # Keep only the inputs that add an edge (hit counts ignored: small corpora).
    cargo +nightly fuzz cmin "$t" "$work" -- -max_len="$MAX_LEN" -use_counters=0 >/dev/null 2>&1
    rm -f "fuzz/corpus/$t"/*
    cp -a "$work/." "fuzz/corpus/$t/"
    echo "==== $t: corpus $(ls "fuzz/corpus/$t" | wc -l) files, $(du -sk "fuzz/corpus/$t" | cut -f1) kB"
done
