"""Runs one preset through fmpy at the FMU2Slave level with held inputs and
writes every Real output as CSV; tests/fmi_import.rs compares the Rust `fmi`
importer against it. Usage: python fmpy_run.py NAME STOP STEP OUT.csv [NAME=VALUE ...]

Scenario: control_mode = 1 and v_ref set at every communication point to
min(0.5 t, 1) m/s, held across the step (the `fmi` crate has no
fmi2SetRealInputDerivatives, so both sides hold their inputs).
"""

import csv
import sys

import r2r


def main(argv):
    name, stop, step, out = argv[0], float(argv[1]), float(argv[2]), argv[3]
    params = {"control_mode": 1}
    for a in argv[4:]:
        k, v = a.split("=", 1)
        params[k] = float(v)
    s = r2r.Slave(name)
    try:
        s.initialize(params=params, tolerance=1e-6)
        n = round(stop / step)
        times = [k * step for k in range(n + 1)]
        outs = r2r.real_outputs(name)
        rows = r2r.run_table(s, times, {"v_ref": [min(0.5 * t, 1.0) for t in times]}, None, outs)
    finally:
        s.free()
    with open(out, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["time"] + outs)
        for t, row in zip(times, rows):
            w.writerow([repr(t)] + [repr(float(x)) for x in row])


if __name__ == "__main__":
    main(sys.argv[1:])
