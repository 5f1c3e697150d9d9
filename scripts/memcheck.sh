#!/usr/bin/env bash
# Valgrind memcheck of the packaged FMUs in target/fmu (cargo run --release
# -p fmu-build writes them): for each preset, the C driver tests/c/smoke.c
# (instantiate, initialize, 5 steps, get, terminate, free) and one fmpy run
# (tests/python/fmpy_run.py, 1 s in 10 ms steps, with the .venv's fmpy);
# and the FMI 3.0 FMU of the same preset (target/fmu3) through the C driver
# tests/c/smoke3.c (Configuration Mode, CS steps, the arrays, an FMU state
# serialized and set back, reset, Model Exchange).
# Passes when every run has 0 memcheck errors and 0 bytes definitely or
# indirectly lost in allocations made through the FMU's library. Losses
# whose stack does not pass through the FMU (CPython's and ld.so's own,
# e.g. interned objects never freed at exit) are printed but do not count;
# scripts/valgrind-python.supp holds the suppressions for CPython, only
# for it (docs/fuzzing.md says what and why).
#   scripts/memcheck.sh [--ci] [PRESET ...]   --ci: one_span only, C driver and fmpy
set -uo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
PRESETS=()
for a in "$@"; do
    case "$a" in
        --ci) PRESETS=(one_span) ;;
        *) PRESETS+=("$a") ;;
    esac
done
[ "${#PRESETS[@]}" = 0 ] && PRESETS=(one_span two_span uflex)
WORK="$ROOT/target/memcheck"
rm -rf "$WORK"; mkdir -p "$WORK"
PY="$ROOT/.venv/bin/python"
HEADERS="$(dirname "$(find "${CARGO_HOME:-$HOME/.cargo}/registry/src" -path '*fmi-sys*' -name fmi2Functions.h | head -1)")"
HEADERS3="$(dirname "$(find "${CARGO_HOME:-$HOME/.cargo}/registry/src" -path '*fmi-sys*' -name fmi3Functions.h | head -1)")"
VG=(valgrind --tool=memcheck --leak-check=full --show-leak-kinds=definite,indirect
    --errors-for-leak-kinds=definite,indirect --num-callers=40 --xml=yes
    --suppressions="$ROOT/scripts/valgrind-python.supp")

# Counts the errors of one XML report; FMU-own losses are those with a
# frame in the FMU's shared object (r2r_<preset>.so).
report() {
    python3 - "$1" "$2" <<'PY'
import sys, xml.etree.ElementTree as ET
path, label = sys.argv[1], sys.argv[2]
root = ET.parse(path).getroot()
errors, own_lost, other_lost = [], 0, 0
for e in root.iter("error"):
    kind = e.findtext("kind")
    objs = [f.findtext("obj") or "" for f in e.iter("frame")]
    fns = [f.findtext("fn") or "?" for f in e.iter("frame")]
    ours = any("/r2r_" in o or "libr2r_fmi2" in o for o in objs)
    if kind.startswith("Leak_"):
        lost = int(e.find("xwhat/leakedbytes").text)
        if ours:
            own_lost += lost
            errors.append(f"{kind} {lost} B: {' < '.join(fns[:8])}")
        else:
            other_lost += lost
    else:
        errors.append(f"{kind}: {e.findtext('what') or e.findtext('xwhat/text')}: {' < '.join(fns[:8])}")
print(f"  {label}: {len(errors)} errors, {own_lost} B lost by the FMU, {other_lost} B lost elsewhere (not counted)")
for x in errors[:20]:
    print("    " + x)
sys.exit(1 if errors else 0)
PY
}

failed=0
for p in "${PRESETS[@]}"; do
    fmu="$ROOT/target/fmu/r2r_$p.fmu"
    [ -f "$fmu" ] || { echo "memcheck: $fmu missing (cargo run --release -p fmu-build)"; exit 1; }
    dir="$WORK/$p"; mkdir -p "$dir/fmu"
    (cd "$dir/fmu" && python3 -m zipfile -e "$fmu" .)
    guid=$(grep -o 'guid="[^"]*"' "$dir/fmu/modelDescription.xml" | head -1 | cut -d'"' -f2)
    vr=$(grep -o 'name="unwinder.R" valueReference="[0-9]*"' "$dir/fmu/modelDescription.xml" | grep -o '[0-9]*"$' | tr -d '"')
    so="$dir/fmu/binaries/linux64/r2r_$p.so"
    gcc -std=c99 -Wall -Werror -g -o "$dir/smoke" tests/c/smoke.c -I include -I "$HEADERS" "$so" \
        -Wl,-rpath,"$dir/fmu/binaries/linux64" || { echo "memcheck: gcc failed"; exit 1; }
    start=$SECONDS
    "${VG[@]}" --xml-file="$dir/smoke.xml" "$dir/smoke" "file://$dir/fmu/resources" "$guid" "$vr" \
        >"$dir/smoke.out" 2>"$dir/smoke.err"
    rc=$?
    [ "$rc" = 0 ] || { echo "  $p C driver: exit $rc"; cat "$dir/smoke.err"; failed=1; }
    report "$dir/smoke.xml" "$p C driver ($((SECONDS - start)) s)" || failed=1
    start=$SECONDS
    # CPython's own allocator hides buffers from memcheck: plain malloc.
    PYTHONMALLOC=malloc "${VG[@]}" --xml-file="$dir/fmpy.xml" \
        "$PY" tests/python/fmpy_run.py "$p" 1.0 0.01 "$dir/fmpy.csv" >"$dir/fmpy.out" 2>"$dir/fmpy.err"
    rc=$?
    [ "$rc" = 0 ] || { echo "  $p fmpy: exit $rc"; tail -5 "$dir/fmpy.err"; failed=1; }
    report "$dir/fmpy.xml" "$p fmpy ($((SECONDS - start)) s)" || failed=1
    fmu3="$ROOT/target/fmu3/r2r_$p.fmu"
    [ -f "$fmu3" ] || { echo "memcheck: $fmu3 missing (cargo run --release -p fmu-build)"; exit 1; }
    mkdir -p "$dir/fmu3"
    (cd "$dir/fmu3" && python3 -m zipfile -e "$fmu3" .)
    gcc -std=c99 -Wall -Werror -g -o "$dir/smoke3" tests/c/smoke3.c -I "$HEADERS3" -ldl \
        || { echo "memcheck: gcc failed on smoke3.c"; exit 1; }
    start=$SECONDS
    "${VG[@]}" --xml-file="$dir/smoke3.xml" "$dir/smoke3" "$dir/fmu3" \
        "$dir/fmu3/binaries/x86_64-linux/r2r_$p.so" >"$dir/smoke3.out" 2>"$dir/smoke3.err"
    rc=$?
    [ "$rc" = 0 ] || { echo "  $p FMI 3.0 C driver: exit $rc"; cat "$dir/smoke3.err"; failed=1; }
    report "$dir/smoke3.xml" "$p FMI 3.0 C driver ($((SECONDS - start)) s)" || failed=1
done
[ "$failed" = 0 ] && echo "memcheck: ok" || echo "memcheck: FAILED"
exit "$failed"
