"""The tension PI's winder functions on dancer_line through the FMUs
(docs/coupling.md, "Winder functions"), run by the fmpy master of
coupling/master.py and plotted: the dancer loop on a ramp, the diameter
estimate through a whole unwind, a web break and the stop.
tests/python/test_winder.py checks the same runs.

    python examples/winder_fmpy.py [--fmu-dir target/fmu] [--out docs/img]
"""

import argparse
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))  # the coupling package
from coupling.dancer_line import DANCER_AT_003, s_curve, span1_length, speed_gains  # noqa: E402
from coupling.master import run  # noqa: E402

AREA = 0.1 * 0.000275  # the preset's web section (m2)


def runs(fmu_dir):
    """(title, columns, data, what to plot) of the three runs."""
    common = dict(line_speed="idler1.V")
    plant = {"rewinder.Rc": 0.03}
    ctrl = {"rewinder.mode": 2}
    out = []
    c, d, _ = run(fmu_dir, "dancer_line", "tension_pi", 1e-3, 2.5, ctrl_params=ctrl,
                  plant_params={**plant, "dancer.q_init": 0.03, **DANCER_AT_003}, profile=s_curve(1.0, 2.0),
                  record=["dancer.q", "dancer.F"], **common)
    out.append(("dancer loop: 0 -> 1 m/s from q = 0.03 m", c, d,
                [["span[2].T", "span[3].T", "span[4].T", "span[2].T_set"], ["dancer.q"],
                 ["dancer.F"]]))
    rec = ["unwinder.R_est", "unwinder.R", "rewinder.R_est", "rewinder.R"]
    c, d, _ = run(fmu_dir, "dancer_line", "tension_pi", 1e-3, 2.55,
                  ctrl_params={**ctrl, **speed_gains(0.045), "unwinder.R_est0": 0.045},
                  plant_params={**plant, "unwinder.R0": 0.045, "span[1].L": span1_length(0.045)}, profile=s_curve(2.0, 0.5),
                  record=rec, **common)
    out.append(("diameter estimate through a whole unwind at 2 m/s", c, d,
                [["unwinder.R_est", "unwinder.R"], ["rewinder.R_est", "rewinder.R"],
                 ["unwinder.V"]]))
    step = {f"span[{i}].T_ref": 50.0 for i in range(1, 5)}
    c, d, _ = run(fmu_dir, "dancer_line", "tension_pi", 1e-3, 3.0, ctrl_params=ctrl,
                  plant_params={**plant, "web.sigma_break": 45.0 / AREA},
                  profile=s_curve(1.0, 1.0),
                  record=["web_break", "rewinder.V", "v_line_ref"],
                  events=[(1.5, "ctrl", step)], **common)
    out.append(("web break (T_ref 30 -> 50 N at 1.5 s, breaks at 45 N) and the stop", c, d,
                [["span[1].T", "span[4].T"], ["rewinder.V", "unwinder.V", "v_line_ref"],
                 ["web_break"]]))
    return out


def plot(title, columns, data, panels, path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t = data[:, 0]
    fig, axes = plt.subplots(len(panels), 1, sharex=True, figsize=(8, 2.6 * len(panels)))
    for ax, names in zip(axes, panels):
        for n in names:
            ax.plot(t, data[:, columns.index(n)], lw=1, label=n)
        ax.legend(fontsize=7)
        ax.grid(alpha=0.3)
    axes[0].set_title(title)
    axes[-1].set_xlabel("t (s)")
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--fmu-dir", default="target/fmu")
    ap.add_argument("--out", default="docs/img")
    a = ap.parse_args()
    names = ["winder_dancer.png", "winder_diameter.png", "winder_break.png"]
    for (title, c, d, panels), name in zip(runs(a.fmu_dir), names):
        plot(title, c, d, panels, str(Path(a.out) / name))
        print("wrote", Path(a.out) / name)


if __name__ == "__main__":
    main()
