"""Quick start: the uflex line (unwinder, three idlers, rewinder) in fmpy,
driven by motor torques (control_mode = 0, the default).

The torques start at the values that hold the line at rest under T_init =
30 N (unwinder -R0*T_init = -4.5 N.m, rewinder +R0*T_init = 1.2 N.m). At
t = 0.5 s the rewinder torque steps up to 1.5 N.m: the line accelerates and
the tensions rise, each idler adding its friction C/R downstream.

    python examples/quickstart_uflex.py [path/to/r2r_uflex.fmu]
"""

import sys

import numpy as np
from fmpy import simulate_fmu

fmu = sys.argv[1] if len(sys.argv) > 1 else "target/fmu/r2r_uflex.fmu"

# Torque inputs as a table: time, then one column per input (held between rows;
# the repeated time makes a step).
torques = np.array(
    [(0.0, -4.5, 1.2), (0.5, -4.5, 1.2), (0.5, -4.5, 1.5), (2.0, -4.5, 1.5)],
    dtype=[("time", np.float64), ("unwinder.tau", np.float64), ("rewinder.tau", np.float64)],
)

result = simulate_fmu(
    fmu,
    stop_time=2.0,
    output_interval=1e-3,
    input=torques,
    output=["span[1].T", "span[4].T", "span[4].v", "impression.omega", "span[2].w_50"],
)

last = result[-1]
print(f"t = {last['time']:.3f} s: T1 = {last['span[1].T']:.2f} N, T4 = {last['span[4].T']:.2f} N, "
      f"v = {last['span[4].v']:.3f} m/s, impression roll {last['impression.omega']:.2f} rad/s")
