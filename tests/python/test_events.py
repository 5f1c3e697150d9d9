"""End of the run (fmi2Discard at the core radius) and the warnings for
slack and supercritical episodes."""

import math

import pytest

import r2r


def test_unwinder_runs_empty(slaves):
    """Prescribed transport at 40 m/s, T_init = T_unwind = 2000 N (one_span):
    the run stops when the unwinder reaches its core, at pi*(R0^2-Rc^2)/(h*v)."""
    s = slaves("one_span")
    v = 40.0
    s.initialize(params={"r2r_coupled": False, "v0": v, "T_init": 2000.0, "T_unwind": 2000.0},
                 inputs={"v_ref": v}, tolerance=1e-6)
    r0, rc, h = (s.get_real(n) for n in ("unwinder.R0", "unwinder.Rc", "web.h"))
    t_core = math.pi * (r0**2 - rc**2) / (h * v)
    step, status, k = 0.01, r2r.OK, 0
    while status in (r2r.OK, r2r.WARNING) and k * step < 2 * t_core:
        status = s.do_step(step, k * step)
        k += 1
    assert status == r2r.DISCARD, f"no fmi2Discard before {k * step} s (expected at {t_core:.4f} s)"
    assert s.boolean_status(r2r.TERMINATED)
    t_end = s.real_status(r2r.LAST_SUCCESSFUL_TIME)
    r_end = s.get_real("unwinder.R")
    print(f"end of web at {t_end:.6f} s, expected {t_core:.6f} s ({t_end - t_core:.2e} s); "
          f"R - Rc = {r_end - rc:.2e} m")
    # Measured: 2.3e-5 s late, R - Rc = -1.0e-6 m (the run ends 1 um below
    # the core radius, MODEL.md §8, which t_core leaves out).
    assert abs(t_end - t_core) < 2e-4
    assert (k - 1) * step <= t_end <= k * step
    assert r_end == pytest.approx(rc, abs=1e-5)
    # The run is over: another step is refused.
    assert s.do_step(step, t_end) >= r2r.DISCARD


def _run_until_warning(s, steps, h, inputs=None, rates=None):
    for k in range(steps):
        if inputs:
            s.set(inputs(k * h))
        if rates:
            s.set_derivatives(rates)
        status = s.do_step(h, k * h)
        assert status in (r2r.OK, r2r.WARNING), s.messages()
        if status == r2r.WARNING:
            return k * h + h
    return None


def test_slack_web_gives_a_warning_and_a_log_line(slaves):
    """Speed regulation with a step of v_ref from 0 to 1 m/s (no rate): the
    rolls' speed errors decay at different rates and span 1 goes slack within
    about 0.08 s (MODEL.md §5)."""
    s = slaves("one_span")
    s.initialize(params={"control_mode": 1}, tolerance=1e-6)
    t = _run_until_warning(s, 50, 1e-2, inputs=lambda t: {"v_ref": 1.0})
    assert t is not None, f"no fmi2Warning in 0.5 s; log:\n{s.messages()}"
    print(f"span 1 slack at the step ending at {t} s")
    assert t <= 0.1, t  # measured: 0.08 s
    assert s.get_real("span[1].T") == 0.0
    assert s.get(["span[1].slack"])[0] == 1
    assert any(c in ("logStatusWarning", "logEvents") and "slack" in m.lower() for _, c, m in s.log), s.messages()


def test_supercritical_gives_a_warning_and_a_log_line(slaves):
    """Prescribed transport accelerating past the wave speed c = sqrt(T/m)."""
    s = slaves("one_span")
    s.initialize(params={"r2r_coupled": False}, tolerance=1e-6, rates={"v_ref": 10.0})
    rho, h, b, t_init = (s.get_real(n) for n in ("web.rho", "web.h", "web.b", "T_init"))
    c = math.sqrt(t_init / (rho * h * b))
    t = _run_until_warning(s, 300, 1e-2, inputs=lambda t: {"v_ref": 10.0 * t}, rates={"v_ref": 10.0})
    assert t is not None, f"no fmi2Warning up to {3 * 10.0} m/s (c = {c:.2f} m/s); log:\n{s.messages()}"
    print(f"supercritical warning at v_ref = {10.0 * t:.2f} m/s, c = {c:.3f} m/s ({10.0 * t / c:.3f} c)")
    # v* uses the current tension, which moves little from T_init here.
    # Measured: 1.005 c (v_ref grows by 0.009 c per step).
    assert abs(10.0 * t / c - 1.0) < 0.05, (t, c)
    assert s.get_real("span[1].v_star") >= 1.0
    assert any(c_ in ("logStatusWarning", "logEvents") and ("supercritical" in m.lower() or "v*" in m)
               for _, c_, m in s.log), s.messages()
