#!/usr/bin/env bash
# Runs every check: formatting, clippy, the Rust tests, the packaged FMUs
# through fmpy (pytest) and through the Rust `fmi` importer. Every step runs
# even after a failure, so one run shows everything that is wrong; the exit
# status is non-zero if any step failed. Set up on a fresh machine by setup.sh.
set -uo pipefail
. "$(dirname "${BASH_SOURCE[0]}")/setup.sh"
cd "$ROOT"
setup_start=$SECONDS
setup_build || { echo "setup failed"; exit 1; }
echo "==== setup: $((SECONDS - setup_start)) s"
# win64 and aarch64-linux are checked too: fmu-build is asked for them below, so a
# missing cross toolchain fails that step (and tests/fmu_platforms.rs,
# tests/fmi3_platforms.rs) rather than passing quietly.
ensure_windows_toolchain || echo "[setup] the win64 cross toolchain is missing"
# aarch64-linux likewise (the FMI 3.0 FMUs, tests/fmi3_platforms.rs).
ensure_aarch64_toolchain || echo "[setup] the aarch64-linux cross toolchain is missing"

# Two cores on CI; do not let one cargo invocation starve the machine.
export CARGO_BUILD_JOBS="${CARGO_BUILD_JOBS:-2}"
export CARGO_TERM_COLOR="${CARGO_TERM_COLOR:-never}"
# Incremental data (about 0.6 GB for the tests) only pays when the same
# clone is rebuilt after small edits; a fresh clone's run gains nothing.
export CARGO_INCREMENTAL="${CARGO_INCREMENTAL:-0}"
LOGS="$ROOT/target/test-logs"
mkdir -p "$LOGS"
rm -f "$LOGS"/*.log

# Disk: CI machines have run out of space here once (the whole run needs
# about 5 GB with the apt packages); say what there is, before and after.
disk_report() {
    echo "[disk] $1: $(df -h --output=avail "$ROOT" | tail -1 | tr -d ' ') free on $ROOT's filesystem;" \
        "target $(du -sh "$ROOT/target" 2>/dev/null | cut -f1)," \
        "cross build $(du -sh "${R2R_CROSS_TARGET_DIR:-/nonexistent}" 2>/dev/null | cut -f1 || echo -)"
}
disk_report start

# The venv (fmpy for tests/fmi_import.rs and pytest) is made while cargo
# compiles: pip mostly waits on downloads and unpacking, cargo on the CPU.
venv_start=$SECONDS
(
    ensure_venv
    rc=$?
    echo "[setup] venv ready after $((SECONDS - venv_start)) s (exit $rc)"
    exit "$rc"
) >"$LOGS/venv.log" 2>&1 &
VENV_PID=$!

# CPU_NOW: CPU seconds (user + system) of every finished child so far; with
# the wall time it tells a slow step from a loaded machine. (`times` must run
# in this shell, not in a $(...) subshell.)
cpu_now() {
    times >"$LOGS/.times"
    CPU_NOW=$(awk 'NR == 2 { s = 0; for (i = 1; i <= 2; i++) { split($i, a, /[ms]/); s += a[1] * 60 + a[2] }; printf "%.0f", s }' "$LOGS/.times")
}

declare -a STEPS=() RESULTS=()
step() {
    local name="$1"; shift
    echo
    echo "==== $name: $*"
    local start=$SECONDS cpu_start
    cpu_now; cpu_start=$CPU_NOW
    "$@" 2>&1 | tee "$LOGS/$name.log"
    local rc=${PIPESTATUS[0]}
    STEPS+=("$name"); RESULTS+=("$rc")
    cpu_now
    echo "==== $name: exit $rc ($((SECONDS - start)) s, CPU $((CPU_NOW - cpu_start)) s)"
}

# A step run beside the next ones: pytest, the wheel's test and memcheck
# each keep one core busy (fmpy runs, pip, valgrind), so on CI's two cores
# two of them side by side take the time of one. Its output goes to its
# log and is printed when collect_step waits for it.
declare -A BG_PIDS=()
bg_step() {
    local name="$1"; shift
    echo
    echo "==== $name: $* (beside the next steps; its output follows when it ends)"
    (
        start=$SECONDS
        "$@" >"$LOGS/$name.log" 2>&1
        rc=$?
        echo "$rc $((SECONDS - start))" >"$LOGS/.$name.status"
    ) </dev/null &
    BG_PIDS[$name]=$!
}
collect_step() {
    local name="$1" rc secs
    wait "${BG_PIDS[$name]}"
    read -r rc secs <"$LOGS/.$name.status" || { rc=1; secs="?"; }
    echo
    echo "==== $name (ran beside the steps above):"
    cat "$LOGS/$name.log"
    STEPS+=("$name"); RESULTS+=("$rc")
    echo "==== $name: exit $rc ($secs s)"
}

pytest_step() {
    "$VENV/bin/python" -m pytest tests/python -q -rfEs "$@"
    local rc=$?
    # Exit 5 means pytest collected no test: that is a failure here.
    if [ "$rc" = 5 ]; then echo "pytest collected no tests"; return 1; fi
    return "$rc"
}

step fmt cargo fmt --all -- --check
# The layers: the core, the interface and fmu-build need no FMI bindings
# (no fmi-sys, no libclang) and build on their own (the release build the
# main job's fmu-build then reuses, made while the venv installs); the core
# forbids unsafe (scripts/check_layers.sh).
step layers scripts/check_layers.sh
wait "$VENV_PID"
venv_rc=$?
cat "$LOGS/venv.log"
echo "==== venv: exit $venv_rc"
STEPS+=(venv); RESULTS+=("$venv_rc")
# The main job as the README gives it, this machine's platform only: the
# FMUs, the r2r command line and the thesis scenario's plot (its cross part
# is the next step, which repacks the same FMUs with win64 too).
step main-job scripts/main.sh --host-only
# The FMUs and the command line (r2r, run_core) first: tests/fmi_import.rs,
# the Python tests and the documentation test (tests/python/test_docs.py) use them.
# (The examples and bench/ are not built here: the tests' build compiles and lints them, and a
# release build of them would compile the dev-dependencies once more.)
step fmu-build cargo run --release -q -p fmu-build -- --platforms linux64,win64,aarch64-linux
# On CI the machine is thrown away after the run: the cross build's target
# directory (about 0.5 GB, kept for later runs elsewhere) only takes the
# space the tests need. Nothing after this step reads it.
if [ "${CI:-}" = true ] && [ -n "${R2R_CROSS_TARGET_DIR:-}" ]; then
    rm -rf "$R2R_CROSS_TARGET_DIR"
    echo "[disk] CI: removed the cross build's target directory after packaging"
fi
step cli cargo build --release -q -p r2r-cli
# Clippy lints the workspace in the tests' own build: clippy-driver is the
# workspace crates' compiler there (RUSTC_WORKSPACE_WRAPPER, as `cargo
# clippy` sets it; the dependencies compile with rustc as before), so the
# workspace is compiled once for both instead of checked once more (a
# separate `cargo clippy --workspace --all-targets` took 230 s of CPU, the
# dependencies' check included). The targets are --all-targets' (lib, bins,
# tests, examples; the workspace has no benches). The tests run whatever the
# lints say; the clippy step after them fails on any warning of that build,
# as `-D warnings` would.
CLIPPY_DRIVER="$(rustup which clippy-driver 2>/dev/null || command -v clippy-driver)"
step cargo-test env RUSTC_WORKSPACE_WRAPPER="$CLIPPY_DRIVER" cargo test --workspace --no-fail-fast
clippy_of_the_test_build() {
    [ -x "$CLIPPY_DRIVER" ] || { echo "clippy-driver not found (rustup component add clippy)"; return 1; }
    # cargo's summary line of each unit with warnings (replayed from its
    # cache when the unit is fresh, so a warm run says the same).
    if grep -E '^warning: .*generated [0-9]+ warnings?|^error: could not compile' "$LOGS/cargo-test.log"; then
        echo "clippy: the lines above (their lints are in cargo-test's log)"
        return 1
    fi
    echo "clippy: no warning in the workspace's build (clippy-driver $("$CLIPPY_DRIVER" --version 2>/dev/null))"
}
step clippy clippy_of_the_test_build
# The Python wheel (docs/python.md): built from the binaries fmu-build packed,
# installed in a fresh venv without Rust, compared with fmu-build and r2r;
# beside pytest and memcheck (nothing of theirs is written by the other).
bg_step wheel bash tests/wheel/test_wheel.sh --no-build
step pytest pytest_step
# Valgrind memcheck of one FMU (C driver and one fmpy run, ~20 s; every
# preset: scripts/memcheck.sh without --ci).
step memcheck scripts/memcheck.sh --ci
collect_step wheel

# Summary: each step, then the tests counted from the runners' own lines.
echo
disk_report end
echo "==== summary"
failed_steps=0
for i in "${!STEPS[@]}"; do
    if [ "${RESULTS[$i]}" = 0 ]; then s=ok; else s="FAILED (exit ${RESULTS[$i]})"; failed_steps=$((failed_steps + 1)); fi
    printf '  %-12s %s\n' "${STEPS[$i]}" "$s"
done
sum_of() { grep -oE "[0-9]+ $1" | awk '{s+=$1} END {print s+0}'; }
cargo_passed=$(grep -hE '^test result:' "$LOGS/cargo-test.log" 2>/dev/null | sum_of passed)
cargo_failed=$(grep -hE '^test result:' "$LOGS/cargo-test.log" 2>/dev/null | sum_of failed)
py_line=$(grep -E '(passed|failed|error|no tests ran).* in [0-9.]+s' "$LOGS/pytest.log" 2>/dev/null | tail -1)
py_passed=$(echo "$py_line" | sum_of passed)
py_failed=$(echo "$py_line" | grep -oE '[0-9]+ (failed|errors?)' | awk '{s+=$1} END {print s+0}')
wheel_line=$(grep -E '(passed|failed|error|no tests ran).* in [0-9.]+s' "$LOGS/wheel.log" 2>/dev/null | tail -1)
wheel_passed=$(echo "$wheel_line" | sum_of passed)
wheel_failed=$(echo "$wheel_line" | grep -oE '[0-9]+ (failed|errors?)' | awk '{s+=$1} END {print s+0}')
echo "  cargo test: $cargo_passed passed, $cargo_failed failed"
echo "  pytest:     ${py_line:-no summary line}"
echo "  wheel:      ${wheel_line:-no summary line}"
total_failed=$((cargo_failed + py_failed + wheel_failed))
# A failed step without a failed test (fmt, clippy, a build) still counts.
if [ "$failed_steps" -gt 0 ] && [ "$total_failed" = 0 ]; then total_failed=$failed_steps; fi
cpu_now
echo "  wall time:  $SECONDS s (setup included), CPU $CPU_NOW s"
echo "total: $((cargo_passed + py_passed + wheel_passed)) passed, $total_failed failed"
[ "$failed_steps" = 0 ]
