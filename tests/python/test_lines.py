"""The real line through the packaged FMUs (LINES.md §2, §5): a dancer
driven onto its end stop, in Co-Simulation and through fmpy's CVode on
Model Exchange (a state event that changes continuous states), and a web
break logged once."""

import numpy as np
from fmpy import simulate_fmu

import r2r

NAME = "dancer_line"


def holding_load():
    return float(r2r.variables(NAME)["dancer.F"].start)


def test_dancer_stops_at_q_max_in_cs_and_me():
    """30 N above the holding load (torque-held winders at T_init): the
    dancer runs down onto q_max = 0.05 m in about 0.1 s and stays there,
    in CS and in ME alike."""
    sv = {"dancer.F": holding_load() + 30.0}
    out = ["dancer.q", "dancer.qdot", "span[2].T"]
    runs = {
        kind: simulate_fmu(
            str(r2r.fmu_path(NAME)), fmi_type=kind, solver="CVode", relative_tolerance=1e-8,
            stop_time=0.4, output_interval=1e-3, start_values=sv, output=out + ["dancer.at_stop"],
        )
        for kind in ("CoSimulation", "ModelExchange")
    }
    for kind, r in runs.items():
        end = r[-1]
        assert end["dancer.at_stop"] == 1, kind
        assert end["dancer.q"] == 0.05, (kind, end["dancer.q"])
        assert end["dancer.qdot"] == 0.0, kind
        onset = r["time"][np.argmax(r["dancer.at_stop"] == 1)]
        # Measured: see below; the stop is reached once, near 0.1 s.
        assert 0.02 < onset < 0.3, (kind, onset)
    onsets = [r["time"][np.argmax(r["dancer.at_stop"] == 1)] for r in runs.values()]
    print("onsets", onsets)
    assert abs(onsets[0] - onsets[1]) <= 1e-3 + 1e-12  # the output grid


def test_span_breaks_once_and_the_line_runs_on(slaves):
    """A breaking load of 45 N (sigma_break = 45 N / (b*h)) and the
    rewinder's torque doubled: the last span's tension climbs to 45 N and
    it breaks; it carries nothing afterwards, `span[4].broken` is true and
    the warning is logged once."""
    s = slaves(NAME)
    b, h = 0.1, 0.000275
    tau = float(r2r.variables(NAME)["rewinder.tau"].start)
    s.initialize(params={"web.sigma_break": 45.0 / (b * h)}, inputs={"rewinder.tau": 2.0 * tau})
    broke_at = None
    for k in range(200):
        status = s.do_step(0.005)
        assert status in (r2r.OK, r2r.WARNING), s.messages()
        if broke_at is None and s.get(["span[4].broken"])[0]:
            broke_at = s.t
    assert broke_at is not None, "no break in 1 s"
    assert s.get_real("span[4].T") == 0.0
    log = s.messages()
    breaks = [line for line in log.splitlines() if "broke" in line.lower() or "break" in line.lower()]
    print(log)
    assert len(breaks) == 1, breaks
