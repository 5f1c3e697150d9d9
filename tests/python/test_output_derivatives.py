"""fmi2GetRealOutputDerivatives (Co-Simulation, maxOutputDerivativeOrder = 1):
the exact first derivatives of the plant's Real outputs against a central
difference of the FMU's own outputs, and the refused requests."""

from ctypes import c_double, c_int, c_uint

import numpy as np
import pytest
from fmpy.fmi1 import FMICallException

import r2r

TOL = 1e-10  # the integrator's tolerance: its error over 2h stays below the difference's


def _derivatives(s, names, order=1):
    """fmpy's FMU2Slave.getRealOutputDerivatives; (status, values)."""
    try:
        return r2r.OK, np.array(s.fmu.getRealOutputDerivatives([s.vr(n) for n in names],
                                                              [order] * len(names)))
    except FMICallException as e:
        return e.status, None


def _moving(slaves, name, params, rates, t0=0.3, h=1e-2):
    """An instance stepped to t0 with the inputs named in `rates` on a ramp
    from their start values (value at each point, the rate across each
    step): a point where every output moves."""
    s = slaves(name)
    start = {n: float(s.vars[n].start or 0.0) for n in rates}
    at = lambda t: {n: v + rates[n] * t for n, v in start.items()}  # noqa: E731
    s.initialize(params=params, tolerance=TOL, inputs=at(0.0), rates=rates)
    t = 0.0
    while t < t0 - 1e-12:
        assert s.set(at(t)) == r2r.OK, s.messages()
        assert s.set_derivatives(rates) == r2r.OK, s.messages()
        assert s.do_step(h, t) in (r2r.OK, r2r.WARNING), s.messages()
        t += h
    assert s.set(at(t)) == r2r.OK, s.messages()
    assert s.set_derivatives(rates) == r2r.OK, s.messages()
    return s, t


def _central_difference(s, names, t, h):
    """From the point A = (t, inputs and rates set), the outputs at t and
    t + 2h (one step of 2h from the state taken at A) and the derivatives at
    t + h (one step of h from A, the step's ramp continued): the rate there
    and (y(t + 2h) - y(t)) / 2h. Leaves the instance at A."""
    state = s.get_state()
    y0 = s.get(names)
    assert s.do_step(h, t) in (r2r.OK, r2r.WARNING), s.messages()
    status, rate = _derivatives(s, names)
    assert status == r2r.OK, s.messages()
    assert s.set_state(state) == r2r.OK, s.messages()
    assert s.do_step(2 * h, t) in (r2r.OK, r2r.WARNING), s.messages()
    y2 = s.get(names)
    assert s.set_state(state) == r2r.OK, s.messages()  # back at A for the next h
    assert s.free_state(state) == r2r.OK
    return rate, (y2 - y0) / (2 * h)


def _worst(rate, fd, names):
    """Largest error relative to each output's own rate (floored at 1e-6 of
    the largest rate of all, so that an output that hardly moves, like the
    regulated tension under the speed law, is not divided by its round-off)."""
    scale = np.maximum(np.abs(fd), 1e-6 * np.max(np.abs(fd)))
    rel = np.abs(rate - fd) / scale
    k = int(np.argmax(rel))
    return rel[k], names[k]


CASES = {
    # The speed-law ramp of the other tests, v_ref rising at 0.5 m/s2, the
    # string ringing from its initial shape. Measured worst error at
    # h = 2e-5: 4.8e-6 (span[1].E); at 1e-4: 1.2e-4.
    "one_span speed law": ("one_span", dict(r2r.SPEED_RAMP), {"v_ref": 0.5}, 2e-5),
    # Torques and a disturbance moving from their start values
    # (control_mode 0): tau_motor and the end displacements follow their
    # inputs' rates directly. Measured at h = 2e-5: 6.7e-5 (span[1].w_50,
    # next to the moving disturbance); at 1e-4: 1.8e-3.
    "uflex torques": ("uflex", {"control_mode": 0, "span[2].b0": 0.1},
                      {"unwinder.tau": -0.2, "rewinder.tau": 0.3, "span[1].disturbance": 1e-4}, 2e-4),
}


@pytest.mark.parametrize("case", list(CASES))
def test_output_derivatives_match_a_central_difference(slaves, case):
    name, params, rates, bound = CASES[case]
    names = r2r.real_outputs(name)
    s, t = _moving(slaves, name, params, rates)
    errors = {}
    for h in (1e-4, 2e-5):
        rate, fd = _central_difference(s, names, t, h)
        errors[h] = _worst(rate, fd, names)
    (e1, n1), (e2, n2) = errors[1e-4], errors[2e-5]
    assert e2 < bound, f"{case}: {n2} off by {e2:.2e} of its rate (h = 2e-5); at h = 1e-4: {n1} {e1:.2e}"
    # The difference converges to the derivative at O(h^2) (25 for h / 5;
    # measured 24 and 27): the derivative is its limit, not near it by chance.
    assert e1 / e2 > 10, f"{case}: error {e1:.2e} at h = 1e-4, {e2:.2e} at 2e-5: not O(h^2)"


def test_direct_feedthrough_takes_the_rates_set_for_the_next_step(slaves):
    # tau_motor is the torque input in control_mode 0: its rate is the
    # input's rate, first the one of the last step's ramp, then the one set
    # for the next step.
    s, t = _moving(slaves, "one_span", {"control_mode": 0}, {"unwinder.tau": -0.2}, t0=0.05)
    status, d = _derivatives(s, ["unwinder.tau_motor", "rewinder.tau_motor"])
    assert status == r2r.OK, s.messages()
    assert list(d) == [-0.2, 0.0]
    assert s.set_derivatives({"unwinder.tau": 0.7, "rewinder.tau": -1.5}) == r2r.OK
    status, d = _derivatives(s, ["unwinder.tau_motor", "rewinder.tau_motor"])
    assert status == r2r.OK, s.messages()
    assert list(d) == [0.7, -1.5]


def test_a_slack_span_gives_the_rate_of_its_branch(slaves):
    # The unwinder pushed by 30 N.m, the rewinder let go: span 1 goes slack
    # in the first millisecond. T and f1 are 0 on that branch, and so are
    # their rates (one-sided: the rate at which T will leave 0 is not
    # given); the rest is the smooth rate, v_star's with c at its floor.
    s = slaves("one_span")
    s.initialize(params={"control_mode": 0}, tolerance=TOL)
    tau = s.get(["unwinder.tau"])[0]
    assert s.set({"unwinder.tau": tau + 30.0, "rewinder.tau": 0.0}) == r2r.OK
    assert s.do_step(1e-3, 0.0) == r2r.WARNING, s.messages()
    assert s.get(["span[1].slack"])[0] == 1
    names = ["span[1].T", "span[1].f1", "span[1].v_star", "unwinder.omega"]
    status, d = _derivatives(s, names)
    assert status == r2r.OK, s.messages()
    assert d[0] == 0.0 and d[1] == 0.0
    assert np.all(np.isfinite(d)) and d[3] != 0.0


def test_the_description_declares_first_order():
    _, md = r2r.unpacked("one_span")
    assert md.coSimulation.maxOutputDerivativeOrder == 1
    # The component FMUs give none.
    _, md = r2r.unpacked("one_span_speed_law")
    assert md.coSimulation.maxOutputDerivativeOrder == 0


REFUSED = {
    # request (variable, order) -> what the log must say
    "second order": (("span[1].T", 2), ["span[1].T", "order 2", "maxOutputDerivativeOrder = 1"]),
    "order 0": (("unwinder.omega", 0), ["unwinder.omega", "order 0"]),
    "Boolean output": (("span[1].slack", 1), ["span[1].slack", "Boolean output", "Real outputs only"]),
    "input": (("v_ref", 1), ["v_ref is not an output"]),
    "parameter": (("lambda", 1), ["lambda is not an output"]),
}


@pytest.mark.parametrize("case", list(REFUSED))
def test_refused_requests_name_the_variable(slaves, case):
    (name, order), words = REFUSED[case]
    s, _ = _moving(slaves, "one_span", dict(r2r.SPEED_RAMP), {"v_ref": 0.5}, t0=0.02)
    # Beside a good request: the call is refused whole, nothing is written.
    vrs = (c_uint * 2)(s.vr("span[1].w_50"), s.vr(name))
    orders = (c_int * 2)(1, order)
    values = (c_double * 2)(-7.0, -7.0)
    status = s.status("fmi2GetRealOutputDerivatives", vrs, 2, orders, values)
    assert list(values) == [-7.0, -7.0]
    assert status == r2r.ERROR
    log = s.messages()
    assert "fmi2GetRealOutputDerivatives" in log
    for w in words:
        assert w in log, f"{case}: {w!r} not in the log:\n{log}"


def test_unknown_reference_and_call_sequence(slaves):
    s = slaves("one_span")
    s.initialize()
    vrs, orders, values = (c_uint * 1)(10**6), (c_int * 1)(1), (c_double * 1)()
    assert s.status("fmi2GetRealOutputDerivatives", vrs, 1, orders, values) == r2r.ERROR
    assert "unknown value reference 1000000" in s.messages()
    # Before initialization there is no run: the state machine refuses.
    t = slaves("one_span", instance_name="early")
    assert t.setup(1e-6) == r2r.OK and t.enter_init() == r2r.OK
    status, _ = _derivatives(t, ["span[1].T"])
    assert status == r2r.ERROR
    assert "Illegal call sequence" in t.messages()


def test_component_fmus_refuse(slaves):
    s = slaves("one_span_speed_law")
    s.initialize()
    out = next(v.name for v in s.vars.values() if v.causality == "output" and v.type == "Real")
    status, _ = _derivatives(s, [out])
    assert status == r2r.ERROR
    assert "maxOutputDerivativeOrder = 0" in s.messages()
