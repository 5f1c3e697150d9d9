"""The SSP package of coupling/ssp.py (plant, tension PI, two drives;
examples/make_ssp.py writes it): valid SSP 1.0, run by
fmpy.ssp.simulate_ssp, compared with the fmpy master of coupling/master.py
(docs/coupling.md, "SSP")."""

import os

import numpy as np
import pytest
from fmpy.fmi1 import FMICallException

import r2r
from coupling import master as closed_loop, ssp as ssp_package

FMU_DIR = str(r2r.FMU_DIR)


@pytest.fixture(scope="module")
def make_ssp():
    r2r.require_fmus(*r2r.CLOSED_LOOP_FMUS)
    return ssp_package


@pytest.fixture(scope="module")
def ssp(make_ssp, tmp_path_factory):
    path = str(tmp_path_factory.mktemp("ssp") / "closed_loop_uflex.ssp")
    make_ssp.write(FMU_DIR, "uflex", path)
    return path


def test_the_ssd_is_valid_ssp_1_0_and_connects_every_input(ssp):
    import zipfile

    import fmpy.ssp
    from fmpy.ssp.ssd import find_components, get_connections, read_ssd
    from lxml import etree

    # The SSP 1.0 schema (Modelica Association) as fmpy ships it.
    schema_dir = os.path.join(os.path.dirname(fmpy.ssp.__file__), "schema")
    schema = etree.XMLSchema(file=os.path.join(schema_dir, "SystemStructureDescription.xsd"))
    with zipfile.ZipFile(ssp) as z:
        root = etree.fromstring(z.read("SystemStructure.ssd"))
        names = set(z.namelist())
    assert schema.validate(root), schema.error_log
    ssd = read_ssd(ssp)
    components = {c.name: c for c in find_components(ssd.system)}
    assert set(components) == {"plant", "controller", "drive_unwinder", "drive_rewinder"}
    for c in components.values():
        assert c.source in names, c.source
    ends = {(b.parent.name, b.name) for _, b in get_connections(ssd.system)}
    for c in components.values():
        for k in c.connectors:
            if k.kind == "input":
                assert (c.name, k.name) in ends, f"{c.name}.{k.name} is not connected"
    # Each drive starts at the plant's holding torque (FMU.md start values).
    bound = {p.name: p.value for p in ssp_package.bindings(ssp).parameters}
    assert bound == {"drive_unwinder.tau_start": -4.5, "drive_rewinder.tau_start": 1.2}, bound


def test_fmpy_simulate_ssp_as_it_is_runs_and_says_what_it_substituted(make_ssp, ssp, capfd):
    # fmpy 0.3's simulate_ssp sets every connector to 0 before the first
    # step (SSP 1.0 connectors have no start values): the controller's first
    # measurements are unwinder.R = 0 and unwinder.J = 0, no measurement at
    # all. The controller takes its start values instead, returns
    # fmi2Warning and logs each such input once.
    r = make_ssp.run(ssp, 1e-3, 0.05, initialize=False)
    out = capfd.readouterr().out
    assert len(r) > 0
    for name in ("unwinder.R", "unwinder.J", "rewinder.R", "rewinder.J"):
        lines = [l for l in out.splitlines() if f"{name} = 0 is outside its range" in l]
        assert len(lines) == 1, (name, lines, out[-2000:])
        assert "[WARNING]" in lines[0] and "its start value" in lines[0], lines[0]
    # The plain call a user types first, with neither bindings nor inputs.
    from fmpy.ssp.simulation import simulate_ssp
    simulate_ssp(ssp, stop_time=0.01, step_size=1e-3)


def test_strict_inputs_refuses_a_measurement_outside_its_range(make_ssp, ssp):
    # The strict behaviour stays a parameter: the same start is an error.
    from fmpy.ssp.simulation import simulate_ssp

    bindings = make_ssp.bindings(ssp)
    bindings.parameters.append(type(bindings.parameters[0])(name="controller.strict_inputs", value=True))
    with pytest.raises(FMICallException, match="fmi2DoStep|fmi2SetReal"):
        simulate_ssp(ssp, stop_time=0.01, step_size=1e-3, parameter_set=bindings,
                     input={"v_ref": make_ssp.v_ref, "v_ref_rate": make_ssp.v_ref_rate})


def test_plain_simulate_ssp_ends_with_the_initialising_runner(make_ssp, ssp):
    # Started from 0 (the plant's torques too: the drives' first commands
    # are 0), the line lurches at first: |T_plain - T_init| up to 1.27 T_ref
    # on span[1], 0.96 on span[4]. Once the controller has real
    # measurements the runs meet: after 1 s within 4.9e-4 T_ref (span[1])
    # and 2.7e-4 (span[4]); at 3 s 1.3e-6 and 3.3e-8 (measured, h = 1 ms).
    plain = make_ssp.run(ssp, 1e-3, 3.0, initialize=False)
    init = make_ssp.run(ssp, 1e-3, 3.0)
    t = plain["time"]
    worst = {}
    for span in ("span[1].T", "span[4].T"):
        d = np.abs(plain["plant." + span] - init["plant." + span]) / 30.0
        worst[span] = (d[t >= 1.0].max(), d[-1])
    for span, (after, end) in worst.items():
        assert after < 5e-3, worst  # the 1 %; measured 4.9e-4 at most
        assert end < 1.3e-5, worst  # measured 1.3e-6 at most
    # The plain run did start elsewhere (1.27 T_ref measured): the
    # agreement above is the controller's doing, not the same start.
    assert max(np.abs(plain["plant.span[1].T"] - init["plant.span[1].T"])) / 30.0 > 0.1


def _difference(make_ssp, ssp, master, h):
    """Largest |T_ssp - T_master| (N) over the run, the final tensions of
    both, and the SSP run's worst |T/T_ref - 1| on span[4] after 0.5 s."""
    r = make_ssp.run(ssp, h, 3.0)
    columns, data, _ = master.run(FMU_DIR, "uflex", "tension_pi", h, 3.0)
    # simulate_ssp records the outputs after each step under the step's
    # start time: its row k is the master's point k + 1. (Its time is a sum
    # of steps, so it may take one step more; those rows are dropped.)
    n = len(data) - 1
    t = data[1:, 0]
    worst, final, ssp_error = 0.0, [], 0.0
    for span in ("span[1].T", "span[4].T"):
        a = r["plant." + span][:n]
        b = data[1:, columns.index(span)]
        worst = max(worst, np.abs(a - b).max())
        final.append((a[-1], b[-1]))
        if span == "span[4].T":
            ssp_error = np.abs(a[t >= 0.5] / 30.0 - 1).max()
    return worst, final, ssp_error


def test_simulate_ssp_with_fmi_initialization_agrees_with_the_fmpy_master(make_ssp, ssp):
    # With the connectors started at the FMUs' initial values
    # (make_ssp.fmi_initialization), simulate_ssp runs. It steps in Jacobi
    # order (the controller's command reaches the drives one step later than
    # in the Gauss-Seidel fmpy master), so the two differ at first order in
    # h: measured 0.771 N at h = 1 ms, 0.390 N at 0.5 ms (both on span[1]
    # at t = 2.006 s / 2.005 s, the ramp's end; observed order 0.98); the
    # tensions at t = 3 s agree within 3.8e-4 N (1 ms) and 6.7e-4 N
    # (0.5 ms); span[4] stays within 0.56 % of its set-point after 0.5 s.
    master = closed_loop
    d1, final, ssp_error = _difference(make_ssp, ssp, master, 1e-3)
    d2, final2, _ = _difference(make_ssp, ssp, master, 5e-4)
    order = np.log2(d1 / d2)
    assert 0.6 < d1 < 1.0, f"h = 1 ms: {d1:.4f} N"
    assert 0.8 < order < 1.2, f"observed order {order:.2f} ({d1:.4f}, {d2:.4f} N)"
    for a, b in final + final2:
        assert abs(a - b) < 2e-3, final + final2
    assert ssp_error < 0.02 * 0.35, f"span[4] through simulate_ssp: {ssp_error:.3%}"
