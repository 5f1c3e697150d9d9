"""Model Exchange against Co-Simulation on the benchmark scenario of
docs/PERFORMANCE.md (uflex n = 50, 5 s, control_mode = 1, v_ref ramp 0 -> 1
m/s in 2 s), at relative tolerance 1e-6, against CS at 1e-10 with the ramp's
rate: CS, ME through fmpy's simulate_fmu, ME through tests/python/me_master.py;
then the cost of one fmi2GetDerivatives and of one full Jacobian
(one fmi2GetDirectionalDerivative per state column) on the ME interface.

usage: .venv/bin/python bench/bench_me.py   (after fmu-build)
"""
import ctypes
import sys
import time
from pathlib import Path

import numpy as np
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Model

FMU = str(Path(__file__).resolve().parents[1] / "target" / "fmu" / "r2r_uflex.fmu")
md = read_model_description(FMU)
outs = [v.name for v in md.modelVariables if v.causality == "output" and v.type == "Real"]
ramp = np.array([(0.0, 0.0), (2.0, 1.0), (5.0, 1.0)], dtype=[("time", float), ("v_ref", float)])


sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests" / "python"))
import me_master  # noqa: E402
import r2r  # noqa: E402

# The reference and the CS row: the golden protocol (tests/python/r2r.py),
# v_ref and its rate set at every 1 ms communication point, so CS ramps it.
grid = np.arange(5001) * 1e-3
v_ref = {"v_ref": np.minimum(0.5 * grid, 1.0)}
v_rate = {"v_ref": np.where(grid < 2.0 - 1e-12, 0.5, 0.0)}


def cs(rtol):
    s = r2r.Slave("uflex")
    try:
        t0 = time.perf_counter()
        s.initialize(params={"control_mode": 1}, tolerance=rtol, inputs={"v_ref": 0.0}, rates={"v_ref": 0.5})
        rows = r2r.run_table(s, grid, v_ref, v_rate, outs)
        return rows, time.perf_counter() - t0
    finally:
        s.free()


def error(rows):
    return max(r2r.max_rel_diff(rows[:, i], ref[:, i]) for i, c in enumerate(outs)
               if c.endswith((".T", ".omega", ".v")))


ref, t_ref = cs(1e-10)
print(f"reference CS rtol 1e-10: {t_ref:.2f} s")
rows, t = cs(1e-6)
print(f"CoSimulation rtol 1e-6: {t:.2f} s wall, max rel. error (T, omega, v) {error(rows):.2e}")

# ME through fmpy's simulate_fmu: the ramp as an input table, which fmpy
# applies at output points only (a 1 ms staircase, no rate).
t0 = time.perf_counter()
r = simulate_fmu(FMU, fmi_type="ModelExchange", solver="CVode", relative_tolerance=1e-6, stop_time=5.0,
                 output_interval=1e-3, start_values={"control_mode": 1}, input=ramp, output=outs)
t = time.perf_counter() - t0
r = r[np.searchsorted(r["time"], grid + 1e-12, side="right") - 1]
rows = np.stack([r[c] for c in outs], axis=1)
print(f"ModelExchange (simulate_fmu) rtol 1e-6: {t:.2f} s wall, max rel. error (T, omega, v) {error(rows):.2e}")

# ME through the master of tests/python/me_master.py: v_ref and v_ref_rate
# set at every right-hand-side time, one input event at the ramp's end.
ramp_on = me_master.Segment(0.0, {"v_ref": 0.0}, {"v_ref": 0.5})
held = me_master.Segment(2.0, {"v_ref": 1.0}, {"v_ref": 0.0})
master = me_master.Master("uflex", {"control_mode": 1}, instance_name="bench-master")
t0 = time.perf_counter()
rows = master.run(grid, lambda k, t: ramp_on if t < 2.0 - 1e-12 else held, outs, solver="CVode", rtol=1e-6)
t = time.perf_counter() - t0
print(f"ModelExchange (me_master) rtol 1e-6: {t:.2f} s wall, {master.rhs_evaluations} right-hand sides, "
      f"max rel. error (T, omega, v) {error(rows):.2e}")

fmu = FMU2Model(guid=md.guid, unzipDirectory=extract(FMU),
                modelIdentifier=md.modelExchange.modelIdentifier, instanceName="bench")
fmu.instantiate()
fmu.setupExperiment(startTime=0.0)
fmu.enterInitializationMode()
fmu.exitInitializationMode()
fmu.newDiscreteStates()
fmu.enterContinuousTimeMode()
nx = len(md.derivatives)
dx = (ctypes.c_double * nx)()
N = 2000
t0 = time.perf_counter()
for _ in range(N):
    fmu.getDerivatives(dx, nx)
t_der = (time.perf_counter() - t0) / N
ders = [d.variable.valueReference for d in md.derivatives]
states = [d.variable.derivative.valueReference for d in md.derivatives]
t0 = time.perf_counter()
jac = np.array([fmu.getDirectionalDerivative(ders, [s], [1.0]) for s in states]).T
t_jac = time.perf_counter() - t0
print(f"nx = {nx}; fmi2GetDerivatives {t_der * 1e6:.1f} us (incl. fmpy's ctypes call); "
      f"full Jacobian by {nx} directional derivatives {t_jac * 1e3:.1f} ms, {np.count_nonzero(jac)} nonzeros")
fmu.terminate()
fmu.freeInstance()
sys.exit(0)
