#!/usr/bin/env bash
# The FMI 3.0 FMUs on their three platforms (docs/platforms.md): packs them
# with x86_64-linux, x86_64-windows and aarch64-linux binaries (the two
# cross builds with Debian's rustc-web, -Zbuild-std), then runs the C
# importer tests/c/smoke3.c on each: natively, under Wine (built with
# mingw-w64) and under qemu-user (built with aarch64-linux-gnu-gcc). Each
# run prints every value it read as hex bits; the three outputs must be
# identical. Kept out of scripts/test.sh: the aarch64 cross build of std and
# every dependency takes minutes of its own.
#   scripts/fmi3_platforms.sh [PRESET ...]   (default: one_span two_span)
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
PRESETS=("$@")
[ "${#PRESETS[@]}" = 0 ] && PRESETS=(one_span two_span)
for tool in aarch64-linux-gnu-gcc qemu-aarch64 x86_64-w64-mingw32-gcc wine; do
    command -v "$tool" >/dev/null || {
        echo "fmi3_platforms: $tool missing (apt-get install crossbuild-essential-arm64 qemu-user; win64: scripts/setup.sh ensure_windows_toolchain)"
        exit 1
    }
done
TARGET="${CARGO_TARGET_DIR:-$ROOT/target}"
OUT="$TARGET/fmu3-platforms"
start=$SECONDS
cargo run --release -q -p fmu-build -- --fmi 3 --platforms linux64,win64,aarch64-linux --out "$OUT"
echo "fmi3_platforms: FMUs packed in $((SECONDS - start)) s"
HEADERS3="$(dirname "$(find "${CARGO_HOME:-$HOME/.cargo}/registry/src" -path '*fmi-sys*' -name fmi3Functions.h | head -1)")"
WORK="$TARGET/fmi3-platforms-run"
rm -rf "$WORK"; mkdir -p "$WORK"
CFLAGS=(-std=c99 -Wall -Werror -O1 -I "$HEADERS3")
gcc "${CFLAGS[@]}" -o "$WORK/smoke3" tests/c/smoke3.c -ldl
aarch64-linux-gnu-gcc "${CFLAGS[@]}" -o "$WORK/smoke3-aarch64" tests/c/smoke3.c -ldl
x86_64-w64-mingw32-gcc "${CFLAGS[@]}" -o "$WORK/smoke3.exe" tests/c/smoke3.c

# Wine's prefix as tests/fmu_platforms.rs makes it: Rust's std calls
# ProcessPrng, which this Wine lacks (tests/c/wine_process_prng.c).
export WINEPREFIX="$WORK/wine-prefix" WINEARCH=win64 WINEDEBUG=-all WINEDLLOVERRIDES="mscoree,mshtml="
unset DISPLAY
wine wineboot --init >/dev/null 2>&1; wineserver -w
x86_64-w64-mingw32-gcc -O2 -Wall -Werror -shared -s -o "$WINEPREFIX/drive_c/windows/system32/bcryptprimitives.dll" \
    tests/c/wine_process_prng.c -ladvapi32

failed=0
for p in "${PRESETS[@]}"; do
    dir="$WORK/$p"; mkdir -p "$dir"
    (cd "$dir" && python3 -m zipfile -e "$OUT/r2r_$p.fmu" .)
    "$WORK/smoke3" "$dir" "$dir/binaries/x86_64-linux/r2r_$p.so" >"$dir/x86_64-linux.out"
    t=$SECONDS
    qemu-aarch64 -L /usr/aarch64-linux-gnu "$WORK/smoke3-aarch64" "$dir" \
        "$dir/binaries/aarch64-linux/r2r_$p.so" >"$dir/aarch64-linux.out"
    qemu_s=$((SECONDS - t)); t=$SECONDS
    windir="Z:${dir//\//\\}"
    wine "$WORK/smoke3.exe" "$windir" "$windir\\binaries\\x86_64-windows\\r2r_$p.dll" \
        | tr -d '\r' >"$dir/x86_64-windows.out"
    wine_s=$((SECONDS - t))
    for other in aarch64-linux x86_64-windows; do
        if cmp -s "$dir/x86_64-linux.out" "$dir/$other.out"; then
            echo "fmi3_platforms: $p: $other gives x86_64-linux's bits ($(wc -l <"$dir/$other.out") lines)"
        else
            echo "fmi3_platforms: $p: $other differs from x86_64-linux"
            diff "$dir/x86_64-linux.out" "$dir/$other.out" | head -10; failed=1
        fi
    done
    echo "fmi3_platforms: $p: qemu $qemu_s s, Wine $wine_s s"
done
exit "$failed"
