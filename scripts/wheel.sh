#!/usr/bin/env bash
# Builds the Python wheel r2r-web (crates/python, docs/python.md):
#
#   scripts/wheel.sh [--platforms linux64,win64] [--no-build] [--out DIR]
#
# 1. fmu-build builds the FMU binaries of each platform (win64 with its cross
#    toolchain, scripts/setup.sh ensure_windows_toolchain) and packs the
#    presets, as always; --no-build packs the binaries already built (CI's
#    test.sh has just built them) and fails if one is missing.
# 2. The binaries go into the package (crates/python/python/r2r_web/binaries/,
#    ignored by git), with the studies (studies/ -> r2r_web/studies/).
# 3. maturin builds the wheel (the pyo3 module r2r_web._native, release) in
#    the workspace's target directory, so nothing is compiled twice, into
#    DIR (default dist/). The last line printed is the wheel's path.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
PLATFORMS=linux64,win64
NO_BUILD=()
OUT=""
while [ $# -gt 0 ]; do
    case "$1" in
        --platforms) PLATFORMS="$2"; shift 2 ;;
        --no-build) NO_BUILD=(--no-build); shift ;;
        --out) OUT="$2"; shift 2 ;;
        -h|--help) sed -n '2,15p' "$0"; exit 0 ;;
        *) echo "wheel.sh: unknown argument $1" >&2; exit 2 ;;
    esac
done
TARGET="${CARGO_TARGET_DIR:-$ROOT/target}"
case "$TARGET" in /*) ;; *) TARGET="$ROOT/$TARGET" ;; esac
export CARGO_TARGET_DIR="$TARGET"
OUT="${OUT:-$ROOT/dist}"
STAGE="$TARGET/wheel"
PKG="$ROOT/crates/python/python/r2r_web"
mkdir -p "$STAGE" "$OUT"

echo "[wheel] FMU binaries: fmu-build --platforms $PLATFORMS ${NO_BUILD[*]}"
cargo run --release -q -p fmu-build -- --platforms "$PLATFORMS" "${NO_BUILD[@]}" \
    --out "$STAGE/fmu-build" >/dev/null

# The library file of each platform where fmu-build leaves it
# (fmu-build/src/main.rs: <target>/release for the host, <target>/win64).
rm -rf "$PKG/binaries" "$PKG/studies"
for p in ${PLATFORMS//,/ }; do
    case "$p" in
        linux64) lib="$TARGET/release/libr2r_fmi2.so" ;;
        win64) lib="$TARGET/win64/r2r_fmi2.dll" ;;
        *) echo "wheel.sh: unknown platform $p" >&2; exit 2 ;;
    esac
    mkdir -p "$PKG/binaries/$p"
    cp "$lib" "$PKG/binaries/$p/"
done
# The studies run from the wheel too (python -m r2r_web.studies).
mkdir -p "$PKG/studies"
cp studies/*.py "$PKG/studies/"

VENV="$STAGE/maturin-venv"
if [ ! -x "$VENV/bin/maturin" ]; then
    echo "[wheel] a venv with maturin: $VENV"
    python3 -m venv "$VENV"
    "$VENV/bin/pip" install -q "maturin>=1.9,<2"
fi
rm -f "$OUT"/r2r_web-*.whl
echo "[wheel] maturin build --release (target $TARGET)"
"$VENV/bin/maturin" build --release -q -m crates/python/Cargo.toml --out "$OUT" >&2
ls "$OUT"/r2r_web-*.whl
