"""The main job: a chapter-6 style run of the thesis through the packaged FMU.

The one_span line (or any preset, --machine) under speed regulation
(control_mode = 1) ramps v_ref from 0 to 1 m/s in 2 s, with the span set
vibrating at the start (b0 = 0.1 m/s). It runs twice: with fixed span ends,
and with the non-reflecting boundary control g_v = g_c = 1 at the downstream
end, which absorbs the outgoing transverse wave. The plot shows tension,
speed, mid-span displacement and vibration energy of span 1 for both. The
tension is held at its set-point T_init to within nanonewtons under speed
regulation, so its panel shows the deviation T - T_init, in the unit its
size asks for.

    python examples/thesis_scenario.py [--fmu-dir target/fmu] [--out out] [--machine one_span] [--stop 5]
"""

import argparse
import csv
import sys
from pathlib import Path

import numpy as np
from fmpy import read_model_description, simulate_fmu

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))  # the coupling package
from coupling.fmpy_compat import fix_input_derivatives  # noqa: E402

fix_input_derivatives()

RAMP_END, V_END = 2.0, 1.0


def v_ref_signal(stop):
    # fmpy holds the first sample with a zero derivative and gives a
    # breakpoint the slope before it: start the line before t = 0 and repeat
    # the ramp's end, so each step gets the ramp's own value and rate.
    # The torque inputs are ignored under speed regulation and the span is
    # undisturbed; they are given (as 0) so that every input is defined. The
    # rate inputs (for Model Exchange) stay 0: in Co-Simulation the ramp's
    # rate comes as v_ref's input derivative.
    return np.array(
        [(t, v, 0.0, 0.0, 0.0, 0.0, 0.0) for t, v in
         [(-RAMP_END, -V_END), (RAMP_END, V_END), (RAMP_END, V_END), (stop + 1.0, V_END)]],
        dtype=[("time", np.float64), ("v_ref", np.float64), ("unwinder.tau", np.float64),
               ("rewinder.tau", np.float64), ("span[1].disturbance", np.float64),
               ("span[1].disturbance_rate", np.float64), ("v_ref_rate", np.float64)],
    )


def start_value(fmu, name):
    """The FMU's start value of the variable `name` (from its modelDescription.xml)."""
    for v in read_model_description(str(fmu)).modelVariables:
        if v.name == name:
            return float(v.start)
    raise KeyError(f"{fmu} has no variable {name}")


def scaled(values):
    """`values` (N) in the SI unit that puts their largest magnitude between 1 and 1000."""
    largest = float(np.max(np.abs(values)))
    for factor, unit in [(1.0, "N"), (1e-3, "mN"), (1e-6, "µN"), (1e-9, "nN"), (1e-12, "pN")]:
        if largest >= factor:
            return values / factor, unit
    return values / 1e-15, "fN"


def run(fmu, stop, step, boundary_control):
    gain = 1.0 if boundary_control else 0.0
    start = {"control_mode": 1, "span[1].b0": 0.1, "span[1].g_v": gain, "span[1].g_c": gain}
    outputs = ["span[1].T", "span[1].v", "span[1].w_50", "span[1].w_50_rel", "span[1].E"]
    return simulate_fmu(
        str(fmu), fmi_type="CoSimulation", stop_time=stop, output_interval=step,
        relative_tolerance=1e-6, start_values=start, input=v_ref_signal(stop),
        set_input_derivatives=True, output=outputs,
    )


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--fmu-dir", default="target/fmu")
    p.add_argument("--out", default="out")
    p.add_argument("--machine", default="one_span")
    p.add_argument("--stop", type=float, default=5.0)
    p.add_argument("--step", type=float, default=1e-3)
    a = p.parse_args()

    fmu = Path(a.fmu_dir) / f"r2r_{a.machine}.fmu"
    if not fmu.is_file():
        raise SystemExit(f"{fmu} not found: build it with `cargo run --release -p fmu-build`")
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)

    runs = {"fixed ends": run(fmu, a.stop, a.step, False),
            "boundary control g_v = g_c = 1": run(fmu, a.stop, a.step, True)}

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(4, 1, figsize=(9, 11), sharex=True)
    panels = [("span[1].T", "tension T (N)"), ("span[1].v", "speed v (m/s)"),
              ("span[1].w_50_rel", "mid-span w (m)"), ("span[1].E", "energy E (J)")]
    # The tension panel: the deviation from the set-point, both runs in one unit.
    T_init = start_value(fmu, "T_init")
    deviation, unit = scaled(np.concatenate([r["span[1].T"] - T_init for r in runs.values()]))
    for k, (label, r) in enumerate(runs.items()):
        for ax, (name, ylabel) in zip(axes, panels):
            if name == "span[1].T":
                ax.plot(r["time"], deviation[k * len(r):(k + 1) * len(r)], label=label, lw=1)
                ax.set_ylabel(f"T - T_init ({unit})\nT_init = {T_init:g} N")
            else:
                ax.plot(r["time"], r[name], label=label, lw=1)
                ax.set_ylabel(ylabel)
    axes[0].text(0.99, 0.03, f"max |T - T_init| = {np.max(np.abs(deviation)):.2g} {unit}",
                 transform=axes[0].transAxes, ha="right", va="bottom", fontsize=9)
    axes[3].set_yscale("log")
    axes[-1].set_xlabel("time (s)")
    axes[0].legend(loc="best")
    axes[0].set_title(f"r2r_{a.machine}: speed ramp to {V_END} m/s in {RAMP_END} s, b0 = 0.1 m/s on span 1")
    for ax in axes:
        ax.grid(alpha=0.3)
    fig.tight_layout()
    png = out / "thesis_scenario.png"
    fig.savefig(png, dpi=110)

    table = out / "thesis_scenario.csv"
    with open(table, "w", newline="") as f:
        w = csv.writer(f)
        keys = list(runs)
        names = [n for n, _ in panels]
        w.writerow(["time"] + [f"{n} ({'bc' if i else 'fixed'})" for i in range(2) for n in names])
        r0, r1 = runs[keys[0]], runs[keys[1]]
        for k in range(len(r0)):
            w.writerow([r0["time"][k]] + [r0[n][k] for n in names] + [r1[n][k] for n in names])

    for label, r in runs.items():
        e = r["span[1].E"]
        dT = np.max(np.abs(r["span[1].T"] - T_init))
        print(f"{label:32s} T(end) = {r['span[1].T'][-1]:8.3f} N, max |T - T_init| = {dT:.2g} N, v(end) = {r['span[1].v'][-1]:.4f} m/s, "
              f"E(end)/E(0) = {e[-1] / e[0]:.3e}")
    print(f"wrote {png} and {table}")


if __name__ == "__main__":
    main()
