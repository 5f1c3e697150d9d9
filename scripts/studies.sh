#!/usr/bin/env bash
# Regenerates the thesis's studies through the packaged FMUs:
# docs/studies/<id>.png, <id>.csv and the gallery docs/studies/README.md.
#
#   scripts/studies.sh [ids...] [--scheduler tcp://host:port | --serial] [--workers N]
#
# Without ids every study runs (list: .venv/bin/python -m studies --help).
# Installs what it needs (scripts/setup.sh), builds the FMUs if they are
# missing, and runs the grid studies' sweeps on Dask (an embedded
# LocalCluster on 127.0.0.1 unless --scheduler is given). The real lines'
# studies (studies/lines.py) pack their variants of the dancer presets
# beside them (target/fmu/r2r_dancer_line_held.fmu, ..._locked.fmu) with
# `fmu-build --no-build`, from the library this build leaves.
set -euo pipefail
. "$(dirname "${BASH_SOURCE[0]}")/setup.sh"
cd "$ROOT"
setup_all
export CARGO_BUILD_JOBS="${CARGO_BUILD_JOBS:-2}"
for m in one_span two_span uflex dancer_line pendulum_dancer; do
    if [ ! -f "target/fmu/r2r_$m.fmu" ]; then
        log "building the FMUs (target/fmu)"
        cargo run --release -q -p fmu-build
        break
    fi
done
# The gallery draws the machines with the Rust schematic (examples/schematic.rs).
cargo build --release -q --example schematic
export PYTHONPATH="$ROOT${PYTHONPATH:+:$PYTHONPATH}"
exec "$VENV/bin/python" -m studies "$@"
