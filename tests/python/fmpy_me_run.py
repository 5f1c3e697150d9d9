"""Runs one_span's Model Exchange interface through fmpy's FMU2Model with the
RK4 of me_master.py and writes every Real output as CSV; tests/fmi_import.rs
runs the same loop through the Rust `fmi` crate's ME import and compares.
Usage: python fmpy_me_run.py OUT.csv

Scenario (test_me_agreement.py's slack episode): span[1].b0 = 0.05 m/s,
both torques 0 for 5 ms, then -4.5 and 1.5 N.m; communication step 0.5 ms to
10 ms; RK4 at 1e-6 s, events located by bisection to 1e-12 s.
"""

import csv
import sys

import me_master
import r2r

STEP, STOP, RELEASE, H = 5e-4, 0.01, 0.005, 1e-6


def main(argv):
    out = argv[0]
    n = round(STOP / STEP)
    times = [k * STEP for k in range(n + 1)]

    def segment_at(k, t):
        on = t >= RELEASE - 1e-12
        return me_master.Segment(t, {"unwinder.tau": -4.5 if on else 0.0,
                                     "rewinder.tau": 1.5 if on else 0.0}, {})

    outs = r2r.real_outputs("one_span")
    master = me_master.Master("one_span", {"span[1].b0": 0.05}, instance_name="fmpy-me")
    rows = master.run(times, segment_at, outs, solver="RK4", h_max=H)
    with open(out, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["time"] + outs)
        for t, row in zip(times, rows):
            w.writerow([repr(t)] + [repr(float(x)) for x in row])
    print("events", [(t, kind) for t, kind, _ in master.events if kind != "input"])


if __name__ == "__main__":
    main(sys.argv[1:])
