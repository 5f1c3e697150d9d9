#!/usr/bin/env bash
# The main job: build the FMUs and the `r2r` command line, and simulate a
# thesis scenario (chapter 6: one span with and without boundary control)
# through fmpy, writing out/thesis_scenario.png and out/thesis_scenario.csv.
#
#     scripts/main.sh [--host-only] [thesis_scenario.py options]
#
# This machine's platform (linux64) comes first, so the plot is there after
# the first build; then the cross platforms (win64, and aarch64-linux for
# the FMI 3.0 FMUs: their apt packages, the standard library's cross builds,
# minutes on a fresh machine) are added to the same FMUs, unless --host-only. Rerun it at any time: what is done is
# not done again.
set -euo pipefail
. "$(dirname "${BASH_SOURCE[0]}")/setup.sh"
cd "$ROOT"

cross=1
scenario_args=()
for arg in "$@"; do
    case "$arg" in
        --host-only) cross=0 ;;
        *) scenario_args+=("$arg") ;;
    esac
done
target="${CARGO_TARGET_DIR:-$ROOT/target}"

setup_all
echo "== building the FMUs for this machine (linux64)"
cargo run --release -q -p fmu-build -- --platforms linux64
echo "== building the r2r command line"
cargo build --release -q -p r2r-cli --bin r2r
echo "== simulating the thesis scenario with fmpy"
"$VENV/bin/python" examples/thesis_scenario.py --fmu-dir "$target/fmu" --out out ${scenario_args[@]+"${scenario_args[@]}"}
echo "== ready: the plot out/thesis_scenario.png, the FMUs in $target/fmu (linux64),"
echo "   the command line $target/release/r2r (r2r --help, docs/cli.md)"

if [ "$cross" = 0 ]; then
    echo "== --host-only: no win64 binaries (scripts/main.sh without it adds them)"
    exit 0
fi
echo "== now adding win64 (and aarch64-linux) binaries to the same FMUs (cross toolchains from apt and the"
echo "   standard library's cross build: minutes the first time, seconds later; the"
echo "   linux64 FMUs above are usable meanwhile; --host-only skips this)"
if ensure_windows_toolchain; then
    if ensure_aarch64_toolchain; then
        # The FMI 3.0 FMUs (target/fmu3) get aarch64-linux as well.
        cargo run --release -q -p fmu-build -- --platforms linux64,win64,aarch64-linux
        echo "== done: the FMUs in $target/fmu carry linux64 and win64, those in"
        echo "   $target/fmu3 x86_64-linux, x86_64-windows and aarch64-linux"
    else
        cargo run --release -q -p fmu-build -- --platforms linux64,win64
        echo "== done: the FMUs in $target/fmu carry linux64 and win64 (no aarch64-linux)"
    fi
else
    echo "== the win64 cross toolchain could not be installed: the FMUs carry linux64 only"
fi
