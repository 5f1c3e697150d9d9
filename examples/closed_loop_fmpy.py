"""A closed loop in fmpy: plant, tension controller and drives as FMU2Slave
instances, coupled at a fixed communication step (docs/coupling.md), run
and plotted.

    python examples/closed_loop_fmpy.py [--fmu-dir target/fmu] [--machine uflex]
        [--controller tension_pi|speed_law] [--step 1e-3] [--stop 3]
        [--plot closed_loop.png]
    python examples/closed_loop_fmpy.py --csv closed_loop.csv --plot closed_loop.png

(`--csv` plots the output of `cargo run --release --example closed_loop_core`,
the same loop through the Rust core, with the same columns.)

The loop itself (which FMUs, which variable goes where, in which order) is
`coupling/master.py`, which the tests check.
"""

import argparse
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))  # the coupling package
from coupling.master import run  # noqa: E402


def plot(columns, data, path, title=None):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t = data[:, 0]
    fig, axes = plt.subplots(3, 1, sharex=True, figsize=(8, 9))
    for name, ax, unit in (("T", axes[0], "N"), ("V", axes[1], "m/s"), ("tau", axes[2], "N.m")):
        for i, c in enumerate(columns):
            if c.endswith(".T_set") and name == "T":
                ax.plot(t, data[:, i], label=c, lw=1, ls=":")
            elif c.endswith("." + name) or (name == "tau" and c.endswith(".tau_cmd")):
                ax.plot(t, data[:, i], label=c, lw=1, ls="--" if c.endswith("_cmd") else "-")
        ax.set_ylabel(f"{name} [{unit}]")
        ax.legend(fontsize=7, ncol=3)
        ax.grid(True, alpha=0.3)
    axes[1].plot(t, data[:, 1], "k:", lw=1, label="v_ref")
    axes[2].set_xlabel("t [s]")
    if title:
        axes[0].set_title(title)
    fig.tight_layout()
    fig.savefig(path, dpi=120)


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--fmu-dir", default="target/fmu")
    p.add_argument("--machine", default="uflex")
    p.add_argument("--controller", default="tension_pi", choices=["tension_pi", "speed_law"])
    p.add_argument("--step", type=float, default=1e-3)
    p.add_argument("--stop", type=float, default=3.0)
    p.add_argument("--plot", default="closed_loop.png")
    p.add_argument("--title", default=None)
    p.add_argument("--csv", default=None, help="plot this CSV instead of running the FMUs")
    a = p.parse_args()
    if a.csv:
        with open(a.csv) as f:
            columns = f.readline().strip().split(",")
        data = np.loadtxt(a.csv, delimiter=",", skiprows=1)
    else:
        columns, data, _ = run(a.fmu_dir, a.machine, a.controller, a.step, a.stop)
    last = dict(zip(columns, data[-1]))
    print("t = {:.3f} s: ".format(last["time"]) + ", ".join(
        f"{c} = {last[c]:.4f}" for c in columns[2:]))
    if a.plot:
        plot(columns, data, a.plot, a.title)
        print(f"plot: {a.plot}")


if __name__ == "__main__":
    main()
