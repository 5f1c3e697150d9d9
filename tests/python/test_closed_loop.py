"""Closed loops through the controller and drive FMUs (docs/coupling.md):
plant, tension PI (or speed law) and drives coupled by the fmpy master of
coupling/master.py (examples/closed_loop_fmpy.py runs it)."""

import re

import numpy as np
import pytest
from fmpy.fmi1 import FMICallException

import r2r
from coupling import master as closed_loop, speed_law

FMU_DIR = str(r2r.FMU_DIR)


@pytest.fixture(scope="module")
def master():
    r2r.require_fmus(*r2r.CLOSED_LOOP_FMUS)
    return closed_loop


def col(columns, data, name):
    return data[:, columns.index(name)]


def span4_error(columns, data):
    return np.abs(col(columns, data, "span[4].T") / col(columns, data, "span[4].T_set") - 1)


def test_tension_pi_holds_the_controlled_span_on_the_uflex_ramp(master):
    # The ramp 0 -> 1 m/s at 0.5 m/s2 of the benchmark; the rewinder holds
    # span[4] (the unwinder is the speed master). Asked: within 2 % after
    # 0.5 s. Measured at h = 1 ms with the default acceleration filter
    # T_acc = 10 ms: 0.93 % in the start transient (t = 21 ms), 0.019 % on
    # the ramp (0.5 s <= t < 2 s), 0.52 % at t = 2.021 s just after the
    # ramp's end, 0.041 % from 2.5 s (docs/coupling.md, "Ramp end").
    columns, data, status = master.run(FMU_DIR, "uflex", "tension_pi", 1e-3, 3.0)
    t = data[:, 0]
    rel = span4_error(columns, data)
    assert rel[t >= 0.5].max() < 0.02
    ramp = (t >= 0.5) & (t < 2.0)
    assert rel[ramp].max() < 5e-4, f"on the ramp: {rel[ramp].max():.3%}"
    kink = t >= 2.0
    assert rel[kink].max() < 0.0075, f"after the ramp's end: {rel[kink].max():.3%}"
    assert rel[t >= 2.5].max() < 1e-3
    assert np.all(np.isfinite(data))
    assert abs(col(columns, data, "unwinder.V")[-1] - 1.0) < 0.01
    # Without the filter the inertia compensation steps every torque at the
    # ramp's end and the axial modes ring: measured 2.47 % at t = 2.009 s.
    columns, data, _ = master.run(FMU_DIR, "uflex", "tension_pi", 1e-3, 3.0,
                                  ctrl_params={"T_acc": 0.0})
    t = data[:, 0]
    rel = span4_error(columns, data)
    assert 0.02 < rel[t >= 2.0].max() < 0.03, f"unfiltered: {rel[t >= 2.0].max():.3%}"


def test_a_linear_taper_is_tracked_as_the_rewinder_grows(master):
    # A strong taper over a small radius band so that the set-point moves
    # within the run: the rewinder grows from R0 over the run.
    columns, data, _ = master.run(
        FMU_DIR, "uflex", "tension_pi", 1e-3, 3.0,
        ctrl_params={"taper.mode": 1, "taper.k": 0.5, "taper.R_core": 0.03,
                     "taper.R_max": 0.06})
    # Measured: the set-point falls from 24.97 N (t = 0.5 s) to 23.94 N
    # (3 s); tracked within 0.14 % on the ramp, 0.63 % just after its end
    # (t = 2.021 s; 3.03 % without the acceleration filter), 0.051 % from 2.5 s.
    t = data[:, 0]
    T_set = col(columns, data, "span[4].T_set")
    rel = span4_error(columns, data)
    assert T_set[t >= 0.5][0] - T_set[-1] > 0.5, "the set-point does not fall"
    assert rel[t >= 0.5].max() < 0.02
    ramp = (t >= 0.5) & (t < 2.0)
    assert rel[ramp].max() < 0.0025, f"on the ramp: {rel[ramp].max():.3%}"
    assert rel[t >= 2.0].max() < 0.009, f"after the ramp's end: {rel[t >= 2.0].max():.3%}"
    assert rel[t >= 2.5].max() < 1e-3


def test_a_too_low_torque_limit_warns_and_does_not_crash(master, capfd):
    columns, data, status = master.run(
        FMU_DIR, "uflex", "tension_pi", 1e-3, 0.5,
        ctrl_params={"rewinder.tau_max": 1.0}, logging=True)
    out = capfd.readouterr()
    text = out.out + out.err
    # The rewinder needs 1.2 N.m to hold 30 N at rest.
    assert "rewinder" in text and "tau_max" in text, text[-2000:]
    assert max(status.values()) == 1, status  # fmi2Warning
    assert np.all(np.isfinite(data))


# fmpy's FMICallException names only the FMI function; the variable, its
# value and the reason are in the FMU's log line (printed by fmpy's logger):
# both are asserted.
def test_an_invalid_gain_is_refused_by_name(master, capfd):
    with pytest.raises(FMICallException, match="fmi2SetReal failed"):
        master.run(FMU_DIR, "uflex", "tension_pi", 1e-3, 0.01,
                   ctrl_params={"rewinder.Kp_T": -1.0})
    out = capfd.readouterr().out
    # Measured: "fmi2SetReal: rewinder.Kp_T: must be finite and >= 0 (got -1)".
    assert re.search(r"fmi2SetReal: rewinder\.Kp_T: must be finite and >= 0 \(got -1\)", out), out


def test_a_drive_limit_below_the_holding_torque_is_refused_by_name(master, capfd):
    with pytest.raises(FMICallException, match="fmi2ExitInitializationMode failed"):
        master.run(FMU_DIR, "uflex", "tension_pi", 1e-3, 0.01, drive_params={"tau_max": 0.5})
    out = capfd.readouterr().out
    # Measured: "invalid parameter tau_start: must be finite and within the
    # torque limit +-tau_max (got -4.5, tau_max 0.5)".
    assert re.search(r"invalid parameter tau_start: .*\(got -4\.5, tau_max 0\.5\)", out), out


@pytest.mark.parametrize("machine, low, high", [
    # Measured at h = 1 ms over 3 s: one_span 4.92e-2, uflex 1.03e-1 of
    # T_init (docs/coupling.md, "Through the FMUs"): far above 1e-3.
    ("one_span", 0.035, 0.065),
    ("uflex", 0.07, 0.14),
])
def test_the_external_speed_law_differs_from_the_builtin_by_percents_at_1_ms(
        master, machine, low, high):
    d = speed_law.difference(FMU_DIR, machine, 1e-3, 3.0)
    assert low < d < high, f"{machine}: max |dT|/T_init = {d:.3e}"
