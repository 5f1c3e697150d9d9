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


def test_dancer_stop_events_agree_in_cs_and_me():
    """30 N above the holding load (torque-held winders at T_init; the
    rewinder given 1 cm of web, Rc = 0.03 m, as the preset's starts at its
    core and could give none): the dancer runs down onto q_max = 0.05 m at
    0.243 s, is pulled off as the line's axial oscillation lifts the
    tension, and lands again, several times. While it is at the stop, q is
    q_max exactly and qdot 0; the first landings and releases come at the
    same times in CS and through fmpy's CVode on ME (state events whose
    handling changes continuous states)."""
    sv = {"dancer.F": holding_load() + 30.0, "rewinder.Rc": 0.03}
    runs = {
        kind: simulate_fmu(
            str(r2r.fmu_path(NAME)), fmi_type=kind, solver="CVode", relative_tolerance=1e-8,
            stop_time=0.4, output_interval=1e-3, start_values=sv,
            output=["dancer.q", "dancer.qdot", "dancer.at_stop"],
        )
        for kind in ("CoSimulation", "ModelExchange")
    }
    switches = {}
    for kind, r in runs.items():
        held = r["dancer.at_stop"] == 1
        assert np.any(held), kind
        # CS holds the stop to the bit; CVode's own corrector leaves
        # rounding on a state whose derivative is 0 (measured 2e-22 m/s
        # after a slack event in the line while held).
        exact = kind == "CoSimulation"
        q_off = np.abs(r["dancer.q"][held] - 0.05)
        qdot_off = np.abs(r["dancer.qdot"][held])
        assert np.all(q_off == 0.0) if exact else np.all(q_off < 1e-15), (kind, q_off.max())
        assert np.all(qdot_off == 0.0) if exact else np.all(qdot_off < 1e-15), (kind, qdot_off.max())
        assert np.all(r["dancer.q"] <= 0.05 + 1e-15), kind
        changes = np.flatnonzero(np.diff(r["dancer.at_stop"]) != 0)
        switches[kind] = r["time"][changes + 1]
    cs, me = switches["CoSimulation"], switches["ModelExchange"]
    print("CS", cs[:6], "ME", me[:6])
    # Measured: the first six switches (0.243 to 0.359 s) 0.1 to 0.5 ms apart
    # (the output grid is 1 ms; ME's rows fall on the events themselves).
    assert len(cs) >= 6 and len(me) >= 6, (cs, me)
    assert np.all(np.abs(cs[:6] - me[:6]) < 2e-3), (cs[:6], me[:6])
    assert 0.2 < cs[0] < 0.3, cs[0]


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


def test_pull_roll_slip_onset_agrees_in_cs_and_me():
    """pull_roll (MODEL.md §16) at 2 m/s, pull2 pushed 10 N m beyond its
    holding torque (0): 100 N of tension difference against a capstan limit
    near 21 N, so the web slips on pull2 with the roll faster than the web
    (pull2.slip = +1) and stays slipping; the onset comes at the same time
    in CS and through fmpy's CVode on ME (a state event that changes the
    equations), and while slipping V_web is below the roll's speed."""
    name = "pull_roll"
    sv = {"v0": 2.0, "pull2.tau": 10.0}
    runs = {
        kind: simulate_fmu(
            str(r2r.fmu_path(name)), fmi_type=kind, solver="CVode", relative_tolerance=1e-8,
            stop_time=0.05, output_interval=1e-4, start_values=sv,
            output=["pull2.slip", "pull2.V", "pull2.V_web"],
        )
        for kind in ("CoSimulation", "ModelExchange")
    }
    onsets = {}
    for kind, r in runs.items():
        slipping = r["pull2.slip"] == 1
        assert np.any(slipping), kind
        assert np.all(r["pull2.V_web"][slipping] < r["pull2.V"][slipping]), kind
        onsets[kind] = r["time"][np.flatnonzero(slipping)[0]]
    print("onsets", onsets)
    # Measured: CS's first slipping row at 0.1 ms (the 0.1 ms output grid),
    # ME's event at 0.075 ms.
    assert abs(onsets["CoSimulation"] - onsets["ModelExchange"]) < 3e-4, onsets
