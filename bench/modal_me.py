"""fmpy's CVode on Model Exchange, the grid FMU against the modal one, on
the benchmark scenario of docs/PERFORMANCE.md (uflex, 5 s, control_mode =
1, v_ref ramp 0 -> 1 m/s in 2 s and its rate as an input table, b0 = 0.1
m/s on span 1, rtol 1e-6, 1 ms output interval): wall time and real-time factor of each. Feeds docs/PERFORMANCE.md
"The modal string".

usage: .venv/bin/python bench/modal_me.py GRID.fmu MODAL.fmu
  (the FMUs from `cargo run --release -p fmu-build -- MACHINE.toml`, the
  modal one from a copy of modelDescription/uflex.toml with
  `string_model = "modal"` and `K = 4` under [parameters])
"""
import sys
import time

import numpy as np
from fmpy import read_model_description, simulate_fmu

# The scenario of bench/src/scenario.rs: v_ref and its rate (the speed law's
# feed-forward) as an input table, the rate stepping to 0 at 2 s (fmpy
# takes a repeated time as a step), and b0 = 0.1 m/s on span 1.
ramp = np.array([(0.0, 0.0, 0.5), (2.0, 1.0, 0.5), (2.0, 1.0, 0.0), (5.0, 1.0, 0.0)],
                dtype=[("time", float), ("v_ref", float), ("v_ref_rate", float)])
START = {"control_mode": 1, "span[1].b0": 0.1}

for fmu in sys.argv[1:]:
    md = read_model_description(fmu)
    best = None
    for _ in range(3):
        t0 = time.perf_counter()
        r = simulate_fmu(fmu, fmi_type="ModelExchange", solver="CVode", relative_tolerance=1e-6,
                         stop_time=5.0, output_interval=1e-3, start_values=START,
                         input=ramp, output=["span[1].w_50"])
        t = time.perf_counter() - t0
        best = t if best is None else min(best, t)
    print(f"{md.modelName}: {len(md.derivatives)} states, ME CVode rtol 1e-6: "
          f"{best:.2f} s wall (best of 3), {5.0 / best:.1f}x real time, "
          f"span[1].w_50(5 s) = {r['span[1].w_50'][-1]:.6e} m")
