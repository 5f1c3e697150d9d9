#!/usr/bin/env bash
# The FMI 3.0 FMUs' aarch64-linux binary: cross-built with Debian's
# rustc-web (-Zbuild-std, as win64's) and aarch64-linux-gnu-gcc
# (crossbuild-essential-arm64), then run under qemu-user with the C
# importer tests/c/smoke3.c built for aarch64, beside the same driver on
# x86_64: both print every value they read as hex bits, and the two
# outputs must be identical. Kept out of scripts/test.sh: the cross build
# of std and every dependency for one more target takes minutes (docs/platforms.md).
#   scripts/aarch64.sh [PRESET ...]   (default: one_span two_span)
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
PRESETS=("$@")
[ "${#PRESETS[@]}" = 0 ] && PRESETS=(one_span two_span)
for tool in aarch64-linux-gnu-gcc qemu-aarch64; do
    command -v "$tool" >/dev/null || {
        echo "aarch64: $tool missing (apt-get install crossbuild-essential-arm64 qemu-user)"; exit 1; }
done
TARGET="${CARGO_TARGET_DIR:-$ROOT/target}"
OUT="$TARGET/fmu3-aarch64"
start=$SECONDS
cargo run --release -q -p fmu-build -- --fmi 3 --platforms linux64,aarch64-linux --out "$OUT"
echo "aarch64: FMUs packed in $((SECONDS - start)) s"
HEADERS3="$(dirname "$(find "${CARGO_HOME:-$HOME/.cargo}/registry/src" -path '*fmi-sys*' -name fmi3Functions.h | head -1)")"
WORK="$TARGET/aarch64-run"
rm -rf "$WORK"; mkdir -p "$WORK"
gcc -std=c99 -Wall -Werror -O1 -o "$WORK/smoke3-x86_64" tests/c/smoke3.c -I "$HEADERS3" -ldl
aarch64-linux-gnu-gcc -std=c99 -Wall -Werror -O1 -o "$WORK/smoke3-aarch64" tests/c/smoke3.c -I "$HEADERS3" -ldl
failed=0
for p in "${PRESETS[@]}"; do
    dir="$WORK/$p"; mkdir -p "$dir"
    (cd "$dir" && python3 -m zipfile -e "$OUT/r2r_$p.fmu" .)
    "$WORK/smoke3-x86_64" "$dir" "$dir/binaries/x86_64-linux/r2r_$p.so" >"$dir/x86_64.out"
    start=$SECONDS
    qemu-aarch64 -L /usr/aarch64-linux-gnu "$WORK/smoke3-aarch64" "$dir" \
        "$dir/binaries/aarch64-linux/r2r_$p.so" >"$dir/aarch64.out"
    if cmp -s "$dir/x86_64.out" "$dir/aarch64.out"; then
        echo "aarch64: $p: the same bits as x86_64 ($(wc -l <"$dir/x86_64.out") lines, $((SECONDS - start)) s under qemu)"
    else
        echo "aarch64: $p: the outputs differ"; diff "$dir/x86_64.out" "$dir/aarch64.out" | head -20; failed=1
    fi
done
exit "$failed"
