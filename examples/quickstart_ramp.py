"""Quick start: one_span under speed regulation, ramped to 1 m/s, with its span vibrating.

    python examples/quickstart_ramp.py [path/to/r2r_one_span.fmu]
"""

import sys

import numpy as np
from fmpy import read_model_description, simulate_fmu

sys.path.insert(0, ".")  # coupling/ of the repository: fmpy 0.3 sizes its input-derivative buffer for 9 inputs,
from coupling.fmpy_compat import fix_input_derivatives  # noqa: E402  (resized to the FMU's here)

fix_input_derivatives()

fmu = sys.argv[1] if len(sys.argv) > 1 else "target/fmu/r2r_one_span.fmu"
outputs = ["span[1].T", "span[1].v", "span[1].w_50", "span[1].f1", "span[1].slack", "unwinder.V", "rewinder.V"]
# Speed regulation (control_mode = 1); the span starts vibrating (b0 = 0.1 m/s).
start = {"control_mode": 1, "span[1].b0": 0.1}


def run(v_ref):
    return simulate_fmu(fmu, stop_time=2.0, output_interval=1e-3, start_values=start,
                        input=v_ref, set_input_derivatives=True, output=outputs)


# v_ref from 0 to 1 m/s in 1 s, then held. fmpy passes the table's slope as v_ref's
# input derivative (the speed law's feed-forward), but holds the first row with
# slope 0 and gives a row the slope before it: the table starts before t = 0 on
# the ramp's line, and the ramp's end is written twice.
ramp = np.array([(-1.0, -1.0), (1.0, 1.0), (1.0, 1.0), (3.0, 1.0)], dtype=[("time", float), ("v_ref", float)])
r = run(ramp)
T, w = r["span[1].T"], r["span[1].w_50"]
print(f"ramp: v = {r['span[1].v'][-1]:.6f} m/s at 2 s, tension within {np.abs(T - 30).max():.1e} N of 30 N")
print(f"      mid-span vibration {np.abs(w).max() * 1e3:.2f} mm at f1 = {r['span[1].f1'][-1]:.3f} Hz")

# The same 1 m/s as a step at t = 0: both rolls track it, but not equally fast.
step = np.array([(0.0, 1.0), (3.0, 1.0)], dtype=[("time", float), ("v_ref", float)])
s = run(step)
slack = s["time"][np.argmax(s["span[1].slack"] > 0.5)]
dV = np.abs(s["unwinder.V"] - s["rewinder.V"])[s["time"] <= slack].max()
p = {v.name: float(v.start) for v in read_model_description(fmu).modelVariables if v.start is not None
     and v.name in ("T_init", "web.E", "web.h", "web.b", "span[1].L")}
strain = p["T_init"] / (p["web.E"] * p["web.h"] * p["web.b"])
print(f"step: the web's stretch at {p['T_init']:g} N is {strain:.1e} ({strain * p['span[1].L'] * 1e6:.1f} um on the span);")
print(f"      roll surface speeds up to {dV * 1e3:.1f} mm/s apart, slack from t = {slack:.3f} s;")
print(f"      at 2 s v = {s['span[1].v'][-1]:.6f} m/s, T = {s['span[1].T'][-1]:.1f} N")
