#!/bin/sh
# The linker of the win64 cross build (fmu-build/src/cross.rs): mingw's gcc,
# after narrowing rustc's export list. rustc writes a .def file naming every
# `#[no_mangle]` function of the crate and of its dependencies, and fmi-sys
# has one for importers (callback_log); an FMU's DLL exports the FMI
# functions alone (FMI 2.0: all named fmi2*; the FMI 3.0 DLL r2r_fmi3.dll,
# which links r2r-fmi2's rlib, fmi3* alone, told by the output's name: a
# build of r2r-fmi3 links r2r_fmi2.dll too, as a dependency), so every other
# name is removed from the list. tests/fmu_platforms.rs checks the export table.
set -eu
prefix=fmi2
out=
for arg in "$@"; do
    if [ "$out" = next ]; then out="$arg"; fi
    if [ "$arg" = -o ]; then out=next; fi
done
case "$out" in
*r2r_fmi3*) prefix=fmi3 ;;
esac
for arg in "$@"; do
    # rustc passes the list as `-Wl,<dir>/list.def` (or as a plain path).
    case "$arg" in
    -Wl,*.def) def="${arg#-Wl,}" ;;
    *.def) def="$arg" ;;
    *) continue ;;
    esac
    if [ -f "$def" ]; then
        # Keep the header lines (LIBRARY, EXPORTS) and the FMI exports
        # (rustc quotes each name: `  "fmi2DoStep"`).
        awk -v p="$prefix" '/^[ \t]*(LIBRARY|EXPORTS)/ || $0 ~ ("^[ \t]*\"?" p)' "$def" >"$def.fmi"
        mv "$def.fmi" "$def"
    else
        echo "link-win64.sh: export list $def not found" >&2
        exit 1
    fi
done
exec "${R2R_MINGW_GCC:-x86_64-w64-mingw32-gcc}" "$@"
