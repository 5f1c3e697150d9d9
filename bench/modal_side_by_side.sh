#!/usr/bin/env bash
# Issue 22 item 5's speed side by side in one run: uflex, 5 s, 1 ms
# communication steps, rtol 1e-6, v_ref ramp 0 -> 1 m/s in 2 s, b0 = 0.1 m/s.
# First the FMU's own Co-Simulation integrator (RK4(3)) on the grid at
# n = 50, 200 and the modal string at K = 4..32 (`modal speed`: CPU time of
# the stepping thread, best of three, and the work counters), then fmpy's
# CVode on Model Exchange with FMUs packed from modelDescription/uflex.toml
# and from a copy with `string_model = "modal"`, K = 4 (bench/modal_me.py:
# wall time, best of three). Feeds docs/PERFORMANCE.md "Speed side by side".
#
# usage: bash bench/modal_side_by_side.sh   (from the repository root, with
# the venv of scripts/setup.sh: .venv/bin/python has fmpy)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
target="${CARGO_TARGET_DIR:-target}"
work="$target/modal-side-by-side"
mkdir -p "$work"
# The modal copy of uflex: the same machine with the string model's keys
# set under [parameters] (replaced if present, added if not), named
# uflex_modal (the model identifier, so the two FMUs do not collide).
python3 - "$work/uflex_modal.toml" <<'PY'
import re, sys
text = open("modelDescription/uflex.toml").read()
head, sep, rest = text.partition("[parameters]\n")
if not sep:
    sys.exit("modelDescription/uflex.toml has no [parameters] table")
rest = re.sub(r'(?m)^(string_model|K)\s*=.*\n', "", rest)
head = re.sub(r'(?m)^name = "uflex"$', 'name = "uflex_modal"', head)
open(sys.argv[1], "w").write(head + sep + 'string_model = "modal"\nK = 4\n' + rest)
PY
cargo build --release -q -p r2r-bench --bin modal
cargo run --release -q -p fmu-build -- --fmi 2 --platforms linux64 --out "$work" \
    modelDescription/uflex.toml "$work/uflex_modal.toml"
echo "== Co-Simulation, the FMU's RK4(3) (uptime: $(cut -d' ' -f1-3 /proc/loadavg))"
"$target/release/modal" speed
echo "== Model Exchange, fmpy's CVode"
# fmpy warns of every input the table leaves at its start value (the
# torques, the disturbances): by design here, so those lines are dropped.
"${PYTHON:-.venv/bin/python}" bench/modal_me.py "$work/r2r_uflex.fmu" "$work/r2r_uflex_modal.fmu" 2>&1 |
    grep -v '^Warning: missing input for variable'
