"""Model Exchange through real solvers: fmpy's CVode on the ME interface
against the FMU's own Co-Simulation integrator on the same scenario (and a
tight CS reference); fmpy's validation of the combined modelDescription;
FMU states replayed in ME through fmpy's FMU2Model."""

import ctypes

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Model
from fmpy.validation import validate_fmu

import r2r

PRESETS = ["one_span", "two_span", "uflex"]


def run(name, kind, rtol, stop, start_values):
    return simulate_fmu(
        str(r2r.fmu_path(name)), fmi_type=kind, solver="CVode", relative_tolerance=rtol,
        stop_time=stop, output_interval=1e-3, start_values=start_values,
        output=r2r.real_outputs(name),
    )


def on_grid(result, times):
    """The rows of `result` at `times`: fmpy adds a row before and after
    every event, the later one is the value at the grid time."""
    idx = np.searchsorted(result["time"], times + 1e-12, side="right") - 1
    assert np.allclose(result["time"][idx], times)
    return result[idx]


def rel_errors(result, ref):
    """Largest difference of every signal over its largest magnitude."""
    result = on_grid(result, ref["time"])
    return {
        c: float(np.max(np.abs(result[c] - ref[c])) / max(np.max(np.abs(ref[c])), 1e-300))
        for c in ref.dtype.names[1:]
    }


@pytest.mark.parametrize("name", PRESETS)
def test_validation_is_clean_for_both_kinds(name):
    assert validate_fmu(str(r2r.fmu_path(name))) == []
    md = read_model_description(str(r2r.fmu_path(name)))
    assert md.modelExchange is not None and md.coSimulation is not None
    assert len(md.derivatives) == sum(1 for v in md.modelVariables if v.name.startswith("state."))


def test_me_through_cvode_against_a_tight_cs_reference():
    """A 2 % tension step and an initial string displacement on one_span:
    CVode on ME (rtol 1e-8) and the FMU's CS integrator (rtol 1e-8) against
    CS at rtol 1e-11. Measured: ME tensions 2.5e-6, roll speeds 1.6e-4
    (CS: 4.6e-8 and 3.1e-6): CVode at the same tolerance is looser than the
    FMU's own integrator (fmpy sets atol = rtol * nominal, the FMU's own
    tolerance scales, as CS does), so the bounds are per kind. The roll
    speeds are the loosest because the line is at rest (v0 = 0): they move
    by 1e-4 rad/s against a nominal of 0.23 rad/s, so their error is held by
    the absolute tolerance alone (at rtol 1e-10 they are at 2.6e-6). The
    golden scenarios, at speed, agree to 1e-5: test_me_agreement.py."""
    name = "one_span"
    t_init = float(r2r.variables(name)["T_init"].start)
    sv = {"T_init": 1.02 * t_init, "span[1].a0": 1e-3}
    ref = run(name, "CoSimulation", 1e-11, 0.2, sv)
    me = run(name, "ModelExchange", 1e-8, 0.2, sv)
    d = rel_errors(me, ref)
    tensions = {c: x for c, x in d.items() if c.endswith(".T")}
    assert max(tensions.values()) < 1e-5, tensions
    assert max(d.values()) < 1e-3, d


def test_slack_episode_in_me_matches_cs():
    """Speed regulation with a v_ref step to 1 m/s: span 1 goes slack within
    about 0.08 s (tests/python/test_events.py); in ME the episode is a state
    event (the transmitted tension's indicator), so CVode stops at it."""
    sv = {"control_mode": 1, "v_ref": 1.0}
    cs = run("one_span", "CoSimulation", 1e-10, 0.2, sv)
    me = run("one_span", "ModelExchange", 1e-8, 0.2, sv)
    slack_me = me["span[1].T"] <= 0.0
    assert np.any(slack_me)
    onset = lambda r: r["time"][np.argmax(r["span[1].T"] <= 0.0)]
    assert abs(onset(me) - onset(cs)) <= 1e-3 + 1e-12  # the output grid
    d = rel_errors(me, cs)
    assert d["span[1].T"] < 1e-3, d


def test_fmu_state_replays_in_me():
    """Explicit Euler on the ME interface: a state taken (and serialized)
    mid-run, restored, gives the same continuation bit for bit."""
    path = str(r2r.fmu_path("two_span"))
    md = read_model_description(path)
    fmu = FMU2Model(guid=md.guid, unzipDirectory=extract(path),
                    modelIdentifier=md.modelExchange.modelIdentifier, instanceName="me")
    fmu.instantiate()
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    fmu.newDiscreteStates()
    fmu.enterContinuousTimeMode()
    nx = len(md.derivatives)
    x = (ctypes.c_double * nx)()
    dx = (ctypes.c_double * nx)()
    out = [v.valueReference for v in md.modelVariables if v.name == "span[1].T"]

    def euler(t, steps, h=1e-5):
        for _ in range(steps):
            fmu.getContinuousStates(x, nx)
            fmu.getDerivatives(dx, nx)
            for j in range(nx):
                x[j] += h * dx[j]
            t += h
            fmu.setTime(t)
            fmu.setContinuousStates(x, nx)
            fmu.completedIntegratorStep()
        return t, fmu.getReal(out)[0]

    t, _ = euler(0.0, 50)
    state = fmu.getFMUstate()
    blob = fmu.serializeFMUstate(state)
    _, first = euler(t, 50)
    fmu.setFMUstate(state)
    _, again = euler(t, 50)
    fmu.setFMUstate(fmu.deSerializeFMUstate(blob))
    _, third = euler(t, 50)
    assert first == again == third
    fmu.freeFMUstate(state)
    fmu.terminate()
    fmu.freeInstance()


def test_directional_derivatives_equal_a_high_order_finite_difference():
    """fmi2GetDirectionalDerivative (dual numbers) against a sixth-order
    central difference of fmi2GetDerivatives / fmi2GetReal of the same FMU,
    in a perturbed state (Euler steps from a 2 % tension step)."""
    path = str(r2r.fmu_path("one_span"))
    md = read_model_description(path)
    assert md.modelExchange.providesDirectionalDerivative
    assert md.coSimulation.providesDirectionalDerivative
    fmu = FMU2Model(guid=md.guid, unzipDirectory=extract(path),
                    modelIdentifier=md.modelExchange.modelIdentifier, instanceName="dd")
    fmu.instantiate()
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    vr = {v.name: v.valueReference for v in md.modelVariables}
    fmu.setReal([vr["span[1].a0"]], [1e-3])
    fmu.exitInitializationMode()
    fmu.newDiscreteStates()
    fmu.enterContinuousTimeMode()
    nx = len(md.derivatives)
    x = (ctypes.c_double * nx)()
    dx = (ctypes.c_double * nx)()
    fmu.getContinuousStates(x, nx)
    x0 = np.array(x[:])
    ders = [d.variable.valueReference for d in md.derivatives]
    states = [d.variable.derivative.valueReference for d in md.derivatives]
    outs = [vr[n] for n in r2r.real_outputs("one_span")]
    tau = [vr[n] for n in r2r.real_inputs("one_span") if n.endswith(".tau")]

    def f(xs):
        fmu.setContinuousStates((ctypes.c_double * nx)(*xs), nx)
        fmu.getDerivatives(dx, nx)
        return np.concatenate([np.array(dx[:]), np.array(fmu.getReal(outs))])

    rng = np.random.default_rng(7)
    for trial in range(3):
        seed = rng.standard_normal(nx) * np.maximum(np.abs(x0), 1e-6)
        exact = np.concatenate([
            np.array(fmu.getDirectionalDerivative(ders, states, list(seed))),
            np.array(fmu.getDirectionalDerivative(outs, states, list(seed))),
        ])
        h = 1e-3
        c = [(1, 45 / 60), (2, -9 / 60), (3, 1 / 60)]
        fd = sum(w * (f(x0 + k * h * seed) - f(x0 - k * h * seed)) for k, w in c) / h
        f(x0)
        # Relative to each block's largest entry (derivatives, outputs).
        err = max(
            np.max(np.abs(exact[s] - fd[s])) / np.max(np.abs(exact[s]))
            for s in (slice(0, nx), slice(nx, None))
        )
        print("directional vs FD", trial, err)
        assert err < 1e-7, (trial, err)
    # Inputs too: the torque of the unwinder.
    exact = np.array(fmu.getDirectionalDerivative(ders, tau[:1], [1.0]))
    u0 = fmu.getReal(tau[:1])[0]
    def g(u):
        fmu.setReal(tau[:1], [u])
        fmu.getDerivatives(dx, nx)
        return np.array(dx[:])
    h = 1e-3 * max(abs(u0), 1.0)
    fd = sum(w * (g(u0 + k * h) - g(u0 - k * h)) for k, w in [(1, 45 / 60), (2, -9 / 60), (3, 1 / 60)]) / h
    g(u0)
    err = np.max(np.abs(exact - fd)) / np.max(np.abs(exact))
    print("directional vs FD, tau", err)
    assert err < 1e-7
    fmu.terminate()
    fmu.freeInstance()
