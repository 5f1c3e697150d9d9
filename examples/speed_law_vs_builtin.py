"""The external speed law FMU coupled with the plant (control_mode = 0)
against the plant's built-in law (control_mode = 1), on the benchmark ramp,
at several communication steps (docs/coupling.md, "External vs built-in").

    python examples/speed_law_vs_builtin.py [--machine uflex] [--stop 3]

The two runs and their difference are `coupling/speed_law.py`.
"""

import argparse
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))  # the coupling package
from coupling.speed_law import difference  # noqa: E402


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--fmu-dir", default="target/fmu")
    p.add_argument("--machine", default="uflex")
    p.add_argument("--stop", type=float, default=3.0)
    a = p.parse_args()
    prev = None
    for h in (1e-2, 5e-3, 2e-3, 1e-3, 5e-4, 2e-4, 1e-4):
        d = difference(a.fmu_dir, a.machine, h, a.stop)
        order = "" if prev is None else f"  order {np.log(prev[1] / d) / np.log(prev[0] / h):.2f}"
        print(f"{a.machine} h = {h:g} s: max |dT|/T_init = {d:.3e}{order}")
        prev = (h, d)


if __name__ == "__main__":
    main()
