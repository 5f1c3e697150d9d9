"""The packaged FMUs against the Rust core run directly, and the
independence of the results from the communication step."""

import numpy as np
import pytest

import r2r


@pytest.mark.parametrize("name", r2r.PRESETS)
def test_simulate_fmu_equals_the_core(name):
    """simulate_fmu (set_input_derivatives=True) of the 5 s speed ramp equals
    the core on the same grid with the same input values and rates."""
    res = r2r.speed_ramp_fmpy(name, 1e-3)
    times = res["time"]
    assert times[-1] == pytest.approx(r2r.SPEED_RAMP_STOP)
    values, rates = r2r.fmpy_schedule(r2r.speed_ramp_signal(), times)
    # Every other input stays at its start value, as it does in the FMU.
    v = r2r.variables(name)
    for n in r2r.real_inputs(name):
        if n not in values:
            values[n] = [float(v[n].start)] * len(times)
            rates[n] = [0.0] * len(times)
    core = r2r.run_core(name, times, values, rates, r2r.SPEED_RAMP, r2r.SPEED_RAMP_TOL)
    assert np.array_equal(core["time"], times) or np.allclose(core["time"], times, rtol=0, atol=1e-12)
    worst = {}
    for n in r2r.speed_ramp_outputs(name):
        worst[n] = r2r.max_rel_diff(res[n], core[n])
    print(f"{name}: worst relative difference FMU vs core: {max(worst.values()):.3e}")
    bad = {n: d for n, d in worst.items() if d > 1e-9}
    assert not bad, f"FMU and core differ (relative to each signal's max magnitude): {bad}"
    # The scenario really ran: the line is at the set speed.
    speeds = [n for n in worst if n.endswith(".v")]
    assert all(abs(res[n][-1] - 1.0) < 1e-2 for n in speeds), {n: res[n][-1] for n in speeds}


@pytest.mark.parametrize("name", r2r.PRESETS)
def test_results_do_not_depend_on_the_communication_step(name):
    fine = r2r.speed_ramp_fmpy(name, 1e-3)
    coarse = r2r.speed_ramp_fmpy(name, 2e-2)
    # Common points: every 20th fine point.
    idx = np.searchsorted(fine["time"], coarse["time"])
    idx = np.clip(idx, 0, len(fine) - 1)
    common = np.abs(fine["time"][idx] - coarse["time"]) < 1e-9
    assert common.sum() == len(coarse), "the 20 ms grid is not a subset of the 1 ms grid"
    limit = 10 * r2r.SPEED_RAMP_TOL
    worst = {n: r2r.max_rel_diff(fine[n][idx], coarse[n]) for n in r2r.speed_ramp_outputs(name)}
    print(f"{name}: worst relative difference 1 ms vs 20 ms: {max(worst.values()):.3e}")
    bad = {n: d for n, d in worst.items() if d > limit}
    assert not bad, f"1 ms and 20 ms steps differ by more than {limit:g}: {bad}"


DISTURBANCE_RATE = 5e-3  # m/s: 5 mm over the 1 s run
RAMP_STOP = 1.0


def _disturbance_ramp(slaves, step, with_rates):
    """one_span at rest; span[1].disturbance ramps at a constant rate, given
    at each communication point as value (+ derivative if with_rates)."""
    s = slaves("one_span")
    s.initialize(tolerance=r2r.SPEED_RAMP_TOL, rates={"span[1].disturbance": DISTURBANCE_RATE} if with_rates else None)
    n = round(RAMP_STOP / step)
    times = [k * step for k in range(n + 1)]
    inputs = {"span[1].disturbance": [DISTURBANCE_RATE * t for t in times]}
    rates = {"span[1].disturbance": [DISTURBANCE_RATE] * len(times)} if with_rates else None
    outs = ["span[1].w_25", "span[1].w_50", "span[1].w_75", "span[1].E", "span[1].T"]
    rows = r2r.run_table(s, times, inputs, rates, outs)
    return np.array(times), rows, outs


def test_input_derivatives_are_used(slaves):
    t1, fine, outs = _disturbance_ramp(slaves, 1e-3, True)
    t20, ramp20, _ = _disturbance_ramp(slaves, 2e-2, True)
    _, held20, _ = _disturbance_ramp(slaves, 2e-2, False)
    idx = np.round(t20 / 1e-3).astype(int)
    assert np.allclose(t1[idx], t20, atol=1e-12)
    limit = 10 * r2r.SPEED_RAMP_TOL
    ramp_diff = {n: r2r.max_rel_diff(fine[idx, i], ramp20[:, i]) for i, n in enumerate(outs)}
    held_diff = {n: r2r.max_rel_diff(fine[idx, i], held20[:, i]) for i, n in enumerate(outs)}
    print(f"ramp at 20 ms vs 1 ms: {ramp_diff}\nheld at 20 ms vs 1 ms: {held_diff}")
    assert all(d <= limit for d in ramp_diff.values()), ramp_diff
    # The ramp moves the string: w_50 reaches a good part of the end displacement.
    assert np.max(np.abs(fine[:, 1])) > 0.1 * DISTURBANCE_RATE * RAMP_STOP
    # Held values make a staircase: the string must see the difference.
    assert max(held_diff[n] for n in ("span[1].w_25", "span[1].w_50")) > 100 * limit, held_diff
