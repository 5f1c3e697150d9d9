"""Quick start: the same ramp in Model Exchange, integrated by fmpy's CVode.

    python examples/quickstart_me.py [path/to/r2r_one_span.fmu]
"""

import sys

import numpy as np
from fmpy import simulate_fmu

fmu = sys.argv[1] if len(sys.argv) > 1 else "target/fmu/r2r_one_span.fmu"
# ME has no input derivatives: the ramp's rate goes in as the input v_ref_rate
# (1 m/s2 while v_ref ramps, then 0; the repeated time makes the change a step).
ramp = np.array([(0.0, 0.0, 1.0), (1.0, 1.0, 1.0), (1.0, 1.0, 0.0), (2.0, 1.0, 0.0)],
                dtype=[("time", float), ("v_ref", float), ("v_ref_rate", float)])
r = simulate_fmu(fmu, fmi_type="ModelExchange", solver="CVode", relative_tolerance=1e-8,
                 stop_time=2.0, output_interval=1e-3, input=ramp,
                 start_values={"control_mode": 1, "span[1].b0": 0.1},
                 output=["span[1].T", "span[1].v", "span[1].w_50", "span[1].f1"])
T, w = r["span[1].T"], r["span[1].w_50"]
print(f"ME ramp: v = {r['span[1].v'][-1]:.6f} m/s at 2 s, tension within {np.abs(T - 30).max():.2f} N of 30 N")
print(f"         mid-span vibration {np.abs(w).max() * 1e3:.2f} mm at f1 = {r['span[1].f1'][-1]:.3f} Hz")
