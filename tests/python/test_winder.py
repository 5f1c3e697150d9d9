"""The tension PI's winder functions through the FMUs (docs/coupling.md,
"Winder functions"): the dancer_line plant, r2r_dancer_line_tension_pi.fmu
and a drive per motor roll, coupled by coupling/master.py at a fixed 1 ms
step. Each test also runs the controller with its function turned off by a
parameter and shows that it fails the same bound. tests/controllers_winder.rs
runs the same loops through the Rust core (n = 8 there; these keep the
preset's n = 50)."""

import numpy as np
import pytest

import r2r
from coupling import master as closed_loop
from coupling.dancer_line import DANCER_AT_003, s_curve, span1_length, speed_gains

FMU_DIR = str(r2r.FMU_DIR)
H = 1e-3
STROKE = 0.1  # q_max - q_min of the preset's dancer (m)
# The preset's empty rewinder cannot pay web out: a core under its radius
# (crates/core/tests/core/line_events.rs does the same).
PLANT = {"rewinder.Rc": 0.03}
# The rewinder in dancer-position control, the unwinder the speed master.
DANCER_CONTROL = {"rewinder.mode": 2}


@pytest.fixture(scope="module")
def master():
    r2r.require_fmus("r2r_dancer_line.fmu", "r2r_dancer_line_tension_pi.fmu", "r2r_drive.fmu")
    return closed_loop


def col(columns, data, name):
    return data[:, columns.index(name)]


def run(master, stop, profile, ctrl, plant, **kw):
    return master.run(FMU_DIR, "dancer_line", "tension_pi", H, stop, ctrl_params=ctrl,
                      plant_params={**PLANT, **plant}, profile=profile,
                      line_speed="idler1.V", **kw)


def dancer_and_tension(columns, data):
    t = data[:, 0]
    late = t >= 0.5
    q = np.abs(col(columns, data, "dancer.q")[late]) / STROKE
    # The tensions the dancer controls: the spans either side of it.
    err = max(np.abs(col(columns, data, f"span[{i}].T")[late]
                     / col(columns, data, f"span[{i}].T_set")[late] - 1).max() for i in (2, 3))
    return q.max(), err


def test_the_dancer_loop_centres_the_dancer_and_holds_its_tensions(master):
    # 0 -> 1 m/s in 2 s from the dancer 0.03 m (30 % of its stroke) off
    # centre. Asked: within 10 % of the stroke and 2 % of the set-point
    # after 0.5 s. Measured: see the eprint; off (no dancer PI, no loading)
    # the dancer stays off centre and the tension sags to its weight's.
    columns, data, status = run(master, 2.5, s_curve(1.0, 2.0), DANCER_CONTROL,
                                {"dancer.q_init": 0.03, **DANCER_AT_003}, record=["dancer.q", "dancer.F"])
    q, err = dancer_and_tension(columns, data)
    print(f"dancer loop: max |q|/stroke {q:.4f}, max |T/T_set - 1| {err:.4f}")
    assert q < 0.1 and err < 0.02, (q, err)
    off = {**DANCER_CONTROL, "rewinder.Kp_x": 0.0, "rewinder.Ki_x": 0.0,
           "dancer.G": 0.0, "dancer.F_0": 0.0}
    columns, data, _ = run(master, 2.5, s_curve(1.0, 2.0), off, {"dancer.q_init": 0.03, **DANCER_AT_003},
                           record=["dancer.q"])
    q_off, err_off = dancer_and_tension(columns, data)
    print(f"no dancer loop: max |q|/stroke {q_off:.4f}, max |T/T_set - 1| {err_off:.4f}")
    assert q_off >= 0.1 and err_off >= 0.02, (q_off, err_off)


def radius_errors(columns, data):
    t = data[:, 0]
    late = t >= 1.0
    return max(np.abs(col(columns, data, f"{r}.R_est")[late]
                      / col(columns, data, f"{r}.R")[late] - 1).max()
               for r in ("unwinder", "rewinder"))


def test_the_diameter_estimate_follows_a_whole_unwind(master):
    # A 0.045 m unwinder on its 0.04 m core at 2 m/s: unwound in 2.6 s.
    plant = {"unwinder.R0": 0.045, "span[1].L": span1_length(0.045)}
    ctrl = {**DANCER_CONTROL, **speed_gains(0.045), "unwinder.R_est0": 0.045}
    record = ["unwinder.R_est", "unwinder.R", "rewinder.R_est", "rewinder.R"]
    columns, data, _ = run(master, 2.55, s_curve(2.0, 0.5), ctrl, plant, record=record)
    r_end = col(columns, data, "unwinder.R")[-1]
    err = radius_errors(columns, data)
    print(f"diameter: unwinder at {r_end:.5f} m, max |R_est/R - 1| {err:.5f} after 1 s")
    assert r_end < 0.0405, r_end
    assert err < 0.005, err
    columns, data, _ = run(master, 2.55, s_curve(2.0, 0.5), {**ctrl, "diameter.v_min": 10.0},
                           plant, record=record)
    err_held = radius_errors(columns, data)
    print(f"diameter held: max |R_est/R - 1| {err_held:.5f}")
    assert err_held >= 0.005, err_held


def break_run(master, ctrl):
    area = 0.1 * 0.000275
    step = {f"span[{i}].T_ref": 50.0 for i in range(1, 5)}
    return run(master, 3.0, s_curve(1.0, 1.0), ctrl, {"web.sigma_break": 45.0 / area},
               record=["web_break", "rewinder.V", "v_line_ref"]
               + [f"span[{i}].broken" for i in range(1, 5)],
               events=[(1.5, "ctrl", step)], logging=True)


def test_a_web_break_is_detected_and_the_rewinder_stopped(master, capfd):
    # The set-point steps from 30 to 50 N at 1.5 s; the web breaks at 45 N.
    # Asked: detected within 100 ms, the rewinder to rest without its
    # surface speed exceeding 110 % of the line speed (1 m/s).
    columns, data, status = break_run(master, DANCER_CONTROL)
    t = data[:, 0]
    broken = np.zeros_like(t, dtype=bool)
    for i in range(1, 5):
        name = f"span[{i}].broken"
        if name in columns:
            broken |= col(columns, data, name) > 0.5
    detected = col(columns, data, "web_break") > 0.5
    t_break, t_detect = t[broken][0], t[detected][0]
    v = col(columns, data, "rewinder.V")
    peak, end = v[t >= t_break].max(), v[-1]
    logged = capfd.readouterr().out
    print(f"web break at {t_break:.3f} s, detected {1e3 * (t_detect - t_break):.1f} ms later; "
          f"rewinder peak {peak:.4f} m/s, end {end:.5f} m/s")
    assert t_detect - t_break < 0.1
    assert peak < 1.1 and abs(end) < 0.01, (peak, end)
    # The FMI logger's warning, once.
    assert logged.count("web break detected") == 1, logged
    columns, data, _ = break_run(master, {**DANCER_CONTROL, "break.fraction": 0.0})
    v = col(columns, data, "rewinder.V")
    print(f"no detection: rewinder peak {v.max():.4f} m/s, end {v[-1]:.4f} m/s")
    assert not (col(columns, data, "web_break") > 0.5).any()
    assert v.max() >= 1.1 or abs(v[-1]) >= 0.01


def test_an_ssp_of_the_dancer_line_is_valid_and_fmpy_runs_it(master, tmp_path):
    # coupling/ssp.py with DANCER_LOOP: plant, tension PI (rewinder in
    # dancer control), two drives; the dancer's loading force and v_line
    # connected. Valid SSP 1.0, every input connected, and simulate_ssp
    # (with the FMUs' initial values, coupling.ssp.fmi_initialization) runs
    # the benchmark ramp (0 -> 1 m/s at 0.5 m/s2) with the dancer centred.
    # Measured: 0.0007 of the stroke; span[1] and span[4] within 2.31 % of
    # the set-point after 0.5 s (the idlers' inertia on the ramp).
    import os
    import zipfile

    import fmpy.ssp
    from fmpy.ssp.ssd import find_components, get_connections, read_ssd
    from lxml import etree

    from coupling import ssp as ssp_package

    path = str(tmp_path / "closed_loop_dancer_line.ssp")
    bound = ssp_package.write(FMU_DIR, "dancer_line", path, **ssp_package.DANCER_LOOP)
    assert bound["controller.rewinder.mode"] == 2
    schema_dir = os.path.join(os.path.dirname(fmpy.ssp.__file__), "schema")
    schema = etree.XMLSchema(file=os.path.join(schema_dir, "SystemStructureDescription.xsd"))
    with zipfile.ZipFile(path) as z:
        assert schema.validate(etree.fromstring(z.read("SystemStructure.ssd"))), schema.error_log
    ssd = read_ssd(path)
    ends = {(b.parent.name, b.name) for _, b in get_connections(ssd.system)}
    for c in find_components(ssd.system):
        for k in c.connectors:
            if k.kind == "input":
                assert (c.name, k.name) in ends, f"{c.name}.{k.name} is not connected"
    assert ("plant", "dancer.F") in ends and ("controller", "v_line") in ends
    r = ssp_package.run(path, H, 2.5)
    t = r["time"]
    q = np.abs(r["plant.dancer.q"][t >= 0.5]).max() / STROKE
    err = max(np.abs(r[f"plant.span[{i}].T"][t >= 0.5] / 30.0 - 1).max() for i in (1, 4))
    print(f"SSP: max |q|/stroke {q:.4f}, span[1], span[4] max |T/T_ref - 1| {err:.4f}")
    assert q < 0.1 and err < 0.05, (q, err)
