#!/usr/bin/env bash
# Runs every check: formatting, clippy, the Rust tests, the packaged FMUs
# through fmpy (pytest) and through the Rust `fmi` importer. Every step runs
# even after a failure, so one run shows everything that is wrong; the exit
# status is non-zero if any step failed. Set up on a fresh machine by setup.sh.
set -uo pipefail
. "$(dirname "${BASH_SOURCE[0]}")/setup.sh"
cd "$ROOT"
setup_all || { echo "setup failed"; exit 1; }

# Two cores on CI; do not let one cargo invocation starve the machine.
export CARGO_BUILD_JOBS="${CARGO_BUILD_JOBS:-2}"
export CARGO_TERM_COLOR="${CARGO_TERM_COLOR:-never}"
LOGS="$ROOT/target/test-logs"
mkdir -p "$LOGS"
rm -f "$LOGS"/*.log

declare -a STEPS=() RESULTS=()
step() {
    local name="$1"; shift
    echo
    echo "==== $name: $*"
    local start=$SECONDS
    "$@" 2>&1 | tee "$LOGS/$name.log"
    local rc=${PIPESTATUS[0]}
    STEPS+=("$name"); RESULTS+=("$rc")
    echo "==== $name: exit $rc ($((SECONDS - start)) s)"
}

pytest_step() {
    "$VENV/bin/python" -m pytest tests/python -q -rfEs "$@"
    local rc=$?
    # Exit 5 means pytest collected no test: that is a failure here.
    if [ "$rc" = 5 ]; then echo "pytest collected no tests"; return 1; fi
    return "$rc"
}

step fmt cargo fmt --all -- --check
step clippy cargo clippy --workspace --all-targets -- -D warnings
# The FMUs and the core CLI first: tests/fmi_import.rs and the Python tests use them.
step fmu-build cargo run --release -q -p fmu-build
step examples cargo build --release -q --examples
step cargo-test cargo test --workspace
step pytest pytest_step

# Summary: each step, then the tests counted from the runners' own lines.
echo
echo "==== summary"
failed=0
for i in "${!STEPS[@]}"; do
    if [ "${RESULTS[$i]}" = 0 ]; then s=ok; else s="FAILED (exit ${RESULTS[$i]})"; failed=1; fi
    printf '  %-12s %s\n' "${STEPS[$i]}" "$s"
done
cargo_passed=$(grep -hoE '^test result: .* ([0-9]+) passed' "$LOGS/cargo-test.log" 2>/dev/null \
    | grep -oE '[0-9]+ passed' | awk '{s+=$1} END {print s+0}')
cargo_failed=$(grep -hoE '^test result: .*; ([0-9]+) failed' "$LOGS/cargo-test.log" 2>/dev/null \
    | grep -oE '[0-9]+ failed' | awk '{s+=$1} END {print s+0}')
py_line=$(grep -E '^=*.* in [0-9.]+s' "$LOGS/pytest.log" 2>/dev/null | tail -1)
py_passed=$(echo "$py_line" | grep -oE '[0-9]+ passed' | awk '{print $1+0}'); py_passed=${py_passed:-0}
py_failed=$(echo "$py_line" | grep -oE '[0-9]+ (failed|error|errors)' | awk '{s+=$1} END {print s+0}')
echo "  cargo test:  $cargo_passed passed, $cargo_failed failed"
echo "  pytest:      ${py_line:-no summary line}"
echo "total: $((cargo_passed + py_passed)) passed, $((cargo_failed + py_failed + failed * (cargo_failed + py_failed == 0 ? 1 : 0))) failed"
exit "$failed"
