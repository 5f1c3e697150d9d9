"""Writes an SSP (System Structure and Parameterization 1.0) package that
couples the plant, the tension controller and one drive per motor roll
(docs/coupling.md, "SSP"), and optionally runs it with fmpy.

    python examples/make_ssp.py [--fmu-dir target/fmu] [--machine uflex]
        [--out closed_loop_uflex.ssp] [--run --step 1e-3 --stop 3]
    python examples/make_ssp.py --machine dancer_line --dancer-loop --run

The package, its connections and parameter bindings, and how fmpy's
simulate_ssp is made to start from the FMUs' initial values (it runs without, after a lurch at the start) are
`coupling/ssp.py`.
"""

import argparse
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))  # the coupling package
from coupling.ssp import DANCER_LOOP, run, write  # noqa: E402


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--fmu-dir", default="target/fmu")
    p.add_argument("--machine", default="uflex")
    p.add_argument("--out", default=None)
    p.add_argument("--dancer-loop", action="store_true",
                   help="dancer_line: the rewinder in dancer-position control (ssp.DANCER_LOOP)")
    p.add_argument("--run", action="store_true")
    p.add_argument("--step", type=float, default=1e-3)
    p.add_argument("--stop", type=float, default=3.0)
    a = p.parse_args()
    out = a.out or f"closed_loop_{a.machine}.ssp"
    write(a.fmu_dir, a.machine, out, **(DANCER_LOOP if a.dancer_loop else {}))
    print(f"wrote {out}")
    if a.run:
        result = run(out, a.step, a.stop)
        last = result[-1]
        names = [n for n in result.dtype.names if n.endswith(".T") and n.startswith("plant.")]
        print(f"t = {last['time']:.3f} s: " + ", ".join(f"{n} = {last[n]:.3f}" for n in names))


if __name__ == "__main__":
    main()
