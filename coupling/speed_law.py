"""The external speed law FMU coupled with the plant (control_mode = 0)
against the plant's built-in law (control_mode = 1), on the benchmark ramp
(docs/coupling.md, "External vs built-in"). examples/speed_law_vs_builtin.py
prints it at several communication steps; tests/python/test_closed_loop.py
bounds it at 1 ms.
"""

import os

import numpy as np

from .master import Slave, run, v_ref


def builtin(fmu_dir, machine, h, stop):
    """The plant alone with control_mode = 1, v_ref from the same profile."""
    plant = Slave(os.path.join(fmu_dir, f"r2r_{machine}.fmu"), "plant")
    plant.set_start({"control_mode": 1})
    spans = sorted({n.split(".")[0] for n in plant.names("output") if n.startswith("span[")},
                   key=lambda s: int(s[5:-1]))
    plant.fmu.setupExperiment(startTime=0.0)
    plant.fmu.enterInitializationMode()
    plant.fmu.exitInitializationMode()
    rows = []
    steps = int(round(stop / h))
    for k in range(steps + 1):
        t = k * h
        v, rate = v_ref(t)
        plant.set(["v_ref"], [v])
        # The law reads dv_d/dt from the input derivative (MODEL.md section 5).
        plant.fmu.setRealInputDerivatives([plant.vr["v_ref"]], [1], [rate])
        rows.append(plant.get([f"{s}.T" for s in spans]))
        if k < steps:
            plant.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
    plant.close()
    return np.array(rows)


def difference(fmu_dir, machine, h, stop):
    """max over time and spans of |T_external - T_builtin| / T_init."""
    columns, data, _ = run(fmu_dir, machine, "speed_law", h, stop)
    ext = data[:, [i for i, c in enumerate(columns) if c.startswith("span[") and c.endswith(".T")]]
    ref = builtin(fmu_dir, machine, h, stop)
    return np.max(np.abs(ext - ref)) / 30.0
