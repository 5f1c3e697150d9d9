#!/usr/bin/env bash
# The wheel as a user without Rust gets it: builds it (scripts/wheel.sh, the
# arguments passed on, e.g. --no-build after test.sh's fmu-build step),
# installs it into a fresh venv, and runs tests/wheel/test_wheel.py there
# with a PATH of that venv only (no cargo, no rustc) and none of this shell's
# environment. The references it compares with are the Rust tools' own
# binaries (fmu-build, r2r), run by path: built here by cargo, they need no
# toolchain to run.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
cd "$ROOT"
start=$SECONDS
TARGET="${CARGO_TARGET_DIR:-$ROOT/target}"
case "$TARGET" in /*) ;; *) TARGET="$ROOT/$TARGET" ;; esac
export CARGO_TARGET_DIR="$TARGET"

WHEEL="$(bash scripts/wheel.sh --out "$TARGET/wheel/dist" "$@" | tail -1)"
echo "[wheel-test] $WHEEL built after $((SECONDS - start)) s"
cargo build --release -q -p fmu-build -p r2r-cli --bin fmu-build --bin r2r
VERSION="$(cargo metadata --no-deps --format-version 1 \
    | python3 -c 'import json, sys; print(next(p["version"] for p in json.load(sys.stdin)["packages"] if p["name"] == "r2r-python"))')"

VENV="$TARGET/wheel/test-venv"
rm -rf "$TARGET/wheel/cache"
rm -rf "$VENV"
python3 -m venv "$VENV"
# matplotlib: the studies' figures (the wheel's extra "studies" without Dask:
# the test runs them --serial).
"$VENV/bin/pip" install -q --no-compile --disable-pip-version-check "$WHEEL" pytest matplotlib
echo "[wheel-test] installed into a fresh venv after $((SECONDS - start)) s"

rc=0
env -i HOME="$HOME" LANG=C.UTF-8 PATH="$VENV/bin" PYTHONDONTWRITEBYTECODE=1 \
    R2R_FMU_BUILD="$TARGET/release/fmu-build" R2R_CLI="$TARGET/release/r2r" \
    R2R_TARGET="$TARGET" R2R_ROOT="$ROOT" R2R_VERSION="$VERSION" R2R_WEB_CACHE="$TARGET/wheel/cache" \
    MPLCONFIGDIR="$TARGET/wheel/mpl" \
    "$VENV/bin/python" -m pytest tests/wheel -q -rfEs -p no:cacheprovider --rootdir tests/wheel || rc=$?
# Exit 5 means pytest collected no test: that is a failure here.
[ "$rc" = 5 ] && { echo "pytest collected no tests"; rc=1; }
# CI's disk: the venv (pandas, matplotlib: about 0.3 GB) is of no use after.
if [ "${CI:-}" = true ]; then rm -rf "$VENV"; fi
echo "[wheel-test] exit $rc after $((SECONDS - start)) s"
exit "$rc"
