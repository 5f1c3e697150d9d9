"""The importer's tolerance reaches the integrator: FMU.md says the tolerance
of fmi2SetupExperiment, where defined, replaces the `rtol` parameter, which
applies otherwise."""

import numpy as np

import r2r

OUTS = ["span[1].T", "span[1].w_50", "rewinder.omega"]


def _run(s, tolerance, params=None):
    p = {"control_mode": 1, "span[1].b0": 0.1}
    p.update(params or {})
    s.initialize(params=p, tolerance=tolerance, rates={"v_ref": 0.5})
    rows = []
    for k in range(50):
        t = k * 1e-2
        assert s.set({"v_ref": 0.5 * t}) == r2r.OK, s.messages()
        assert s.set_derivatives({"v_ref": 0.5}) == r2r.OK, s.messages()
        assert s.do_step(1e-2, t) in (r2r.OK, r2r.WARNING), s.messages()
        rows.append(s.get(OUTS))
    return np.array(rows)


def test_importer_tolerance_replaces_the_rtol_parameter(slaves):
    tight = _run(slaves("one_span", instance_name="tight"), 1e-10)
    loose = _run(slaves("one_span", instance_name="loose"), 1e-3)
    # With a tolerance from the importer, the parameter has no say.
    loose_param = _run(slaves("one_span", instance_name="loose_param"), 1e-3, {"rtol": 1e-10})
    assert np.array_equal(loose, loose_param)
    # And the tolerance is really used: the loose run differs measurably
    # from the tight one, by no more than a loose tolerance allows.
    err = np.max(np.abs(loose - tight), axis=0) / np.max(np.abs(tight), axis=0)
    print(f"rtol 1e-3 vs 1e-10, relative to each signal's max: {err}")
    # Measured: 9.2e-5 (span[1].w_50), 2.6e-9 (T), 8.8e-13 (omega).
    assert err.max() > 1e-5, err
    assert err.max() < 1e-3, err


def test_rtol_parameter_applies_without_an_importer_tolerance(slaves):
    via_param = _run(slaves("one_span", instance_name="param"), None, {"rtol": 1e-3})
    via_importer = _run(slaves("one_span", instance_name="importer"), 1e-3)
    assert np.array_equal(via_param, via_importer)
    default = _run(slaves("one_span", instance_name="default"), None)
    assert not np.array_equal(default, via_param)


def test_integrator_parameter_chooses_the_method(slaves):
    # FMU.md: `integrator` 0 is RK4(3), the default; 1 is Dormand-Prince 5(4).
    default = _run(slaves("one_span", instance_name="default"), 1e-6)
    rk4 = _run(slaves("one_span", instance_name="rk4"), 1e-6, {"integrator": 0})
    dp5 = _run(slaves("one_span", instance_name="dp5"), 1e-6, {"integrator": 1})
    assert np.array_equal(default, rk4)
    # Another method, the same solution to within the tolerance (measured:
    # 4.2e-7 in w_50, 1.5e-12 in T).
    err = np.max(np.abs(dp5 - rk4), axis=0) / np.max(np.abs(rk4), axis=0)
    print(f"Dormand-Prince vs RK4(3) at rtol 1e-6, relative to each signal's max: {err}")
    assert err.max() > 4e-8, err
    assert err.max() < 4e-6, err
