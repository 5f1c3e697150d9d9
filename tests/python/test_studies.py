"""The studies' physics claims, in numbers (studies/, docs/studies/README.md).

For every study: (1) the committed docs/studies/<id>.csv satisfies the claims
the gallery makes, and the gallery's record (docs/studies/meta/<id>.json)
holds the numbers the study's own `claims` compute from that CSV, so the
page cannot drift from its data; (2) a reduced run (shorter, coarser:
`quick=True`) through the FMUs reproduces the claims, so the data cannot
drift from the model. Bounds sit near the measured values (in comments).
"""

import json
import math
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))

import studies  # noqa: E402
from studies import common, fmu  # noqa: E402
from studies.registry import STUDIES, Context, run_study  # noqa: E402

DOCS = ROOT / "docs" / "studies"


def check_speeds(n, quick):
    tol = 0.005 if quick else 0.002  # measured 0.044 % (4 s), 0.049 % (quick)
    for v in (0.0, 0.3, 0.5, 0.7):
        assert abs(n[f"f1_Hz@{v}"] / n[f"f1_theory_Hz@{v}"] - 1) < tol, v
    # The amplitude is not reduced at speed: within 15 % of the resting one (measured 5.37, 5.05, 4.94,
    # 5.57 mm over 4 s; 0.95 of it at v* = 0.7 in the 2 s run) and not falling from v* = 0.5 to 0.7.
    amps = [n[f"amp_w50_m@{v}"] for v in (0.0, 0.3, 0.5, 0.7)]
    assert max(amps) / min(amps) < 1.2 and amps[3] > 0.9 * amps[0]
    if not quick:
        assert amps[3] > amps[2]


def check_frequency_speed(n, quick):
    # Measured (24 periods, and quick): 0.07 %, 0.27 %, 0.61 % for v* <= 0.8.
    assert n["f1_max_rel_err_vstar_le_0.8"] < 0.003
    assert n["f2_max_rel_err_vstar_le_0.8"] < 0.006
    assert n["f3_max_rel_err_vstar_le_0.8"] < 0.012
    assert n["f1_fmu_max_rel_err"] < 1e-12  # measured 0 (the same formula)
    assert n["f1_at_v_star_max_Hz"] < 0.25 * n["f1_at_0_Hz"]  # measured 0.19


def check_wickert_mote(n, quick):
    assert n["max_diff_fmu_vs_60_modes_rel"] < 0.02  # measured 1.4 % (n = 50, t* = 20), 0.72 % (quick)
    assert n["max_diff_fmu_n200_vs_60_modes_rel"] < 0.003  # measured 0.11 %, 0.059 % (quick)
    # measured 0.081, 0.083 (quick)
    assert n["max_diff_fmu_n200_vs_60_modes_rel"] < 0.25 * n["max_diff_fmu_vs_60_modes_rel"]


def check_modes(n, quick):
    for key, val in n.items():
        if key.startswith("mode1_shape_err@"):
            assert val < 0.01, key  # measured <= 0.0023, 0.0011 (quick)
        if key.startswith("mode1_phase_25_75_deg@"):
            v = float(key.split("@")[1])
            # measured <= 0.29 deg, 4.6 deg (quick, at v = 0.5)
            assert abs(val - 90 * v) < (5.0 if quick else 1.0), key


def check_excitation(n, quick):
    # A linear string at constant speed does not blow up: growth stays bounded (measured <= 1.04, 1.46 quick).
    for key, val in n.items():
        if key.startswith("growth@"):
            assert val < 2.0, key
    # Omega = 1.7 is near omega_1(0.7) = 1.60: the largest response of the five at v* = 0.7.
    amps = {o: n[f"amp@{o},0.7"] for o in (0.6, 1.2, 1.4, 1.7, 3.4)}
    assert max(amps, key=amps.get) == 1.7
    # The thesis's pair (1.7, 0.3) is not resonant: smaller than (1.7, 0.7).
    assert n["amp@1.7,0.3"] < 0.5 * n["amp@1.7,0.7"]


def check_resonance_map(n, quick):
    assert n["ridge1_max_abs_dev_from_omega1"] <= 1.5 * n["omega_step"] + 1e-9
    for key, val in n.items():
        if key.startswith("amp_thesis_pair@"):
            v = key.split(",")[1]
            assert val < 0.5 * n[f"amp_at_ridge@{v}"], key


def check_rolls(n, quick):
    assert n["model_early_accel_ratio"] > 2.5  # measured 3.7
    if quick:
        assert n["model_T_max_N"] > 20.0
        return
    assert abs(n["model_R_unwinder_end_m"] - 0.04) < 0.003  # measured 0.0409
    assert abs(n["model_R_rewinder_end_m"] - 0.15) < 0.003  # measured 0.1498
    assert abs(n["model_theta_ratio_end"] - 1) < 0.02  # measured 0.994
    assert 20 < n["model_omega_cross_s"] < 32  # measured 25.7 s, about half the transfer
    assert n["model_T_mid_N"] < 0.7 * n["model_T_at_1s_N"]
    assert n["seed_T_mid_N"] < 0.5 * n["model_T_mid_N"]  # measured 1.8 vs 11.5 N


def check_coupled(n, quick):
    assert abs(n["f_early_Hz"] / n["f_early_theory_Hz"] - 1) < 0.02  # measured 0.33 %, 0.30 % (quick)
    if quick:
        return
    assert abs(n["f_mid_Hz"] / n["f_mid_theory_Hz"] - 1) < 0.1  # measured 1.5 %
    assert n["f_mid_Hz"] < 0.3 * n["f_early_Hz"] and n["f_mid_Hz"] < 0.3 * n["f_late_Hz"]
    assert n["peak_amp_w50_m"] > 1.2 * max(n["peak_amp_w25_m"], n["peak_amp_w75_m"])  # measured 1.41


def check_two_span_rolls(n, quick):
    assert n["early_accel_ratio"] > 2.5  # measured 3.7
    if not quick:
        assert abs(n["R_unwinder_end_m"] - 0.04) < 0.005 and abs(n["R_rewinder_end_m"] - 0.15) < 0.005
        assert n["T1_mid_N"] < 0.7 * n["T1_at_1s_N"]


def check_inertia(n, quick):
    J = [1e-4, 1e-3, 1e-2]
    g = lambda k, j: n[f"{k}@{j:g}"]  # noqa: E731
    # Longer transfer (measured 51.9 -> 57.4 s), lower idler peak speed (-9.5 %), smaller fluctuation (x0.77).
    if not quick:
        assert g("end_s", J[0]) < g("end_s", J[1]) < g("end_s", J[2])
        assert g("peak_omega_idler_rad_s", J[2]) < 0.95 * g("peak_omega_idler_rad_s", J[0])
    assert g("fluct_omega_idler_rad_s", J[2]) < 0.9 * g("fluct_omega_idler_rad_s", J[0])


def check_geometry(n, quick):
    Ls = sorted(float(k.split("@L@")[1]) for k in n if k.startswith("end_s@L@"))
    assert n["T1_mid_spread_over_L_rel"] < 1e-5  # measured 8.8e-7, 2.4e-6 (quick)
    settle = [n[f"T1_settle_s@L@{L:g}"] for L in Ls]
    assert settle == sorted(settle) and settle[0] < 0.7 * settle[-1]  # measured 0.17 vs 0.38 s
    a, b = "R@0.04", "R@0.02"
    assert n[f"omega_rew_at_1s@{b}"] > 2 * n[f"omega_rew_at_1s@{a}"]
    if not quick:
        assert n[f"end_s@{b}"] < 0.8 * n[f"end_s@{a}"]  # measured 36.5 vs 52.4 s
        assert n[f"T1_mid_N@{b}"] > 1.05 * n[f"T1_mid_N@{a}"]  # measured 13.1 vs 11.4 N


def check_two_span_transverse(n, quick):
    if quick:
        assert n["s1_vib_amp_first_fifth_m"] > 1e-3
        return
    assert n["s1_raw_mean_last_fifth_m"] < -0.03 and n["s2_raw_mean_last_fifth_m"] > 0.03  # measured -50, +53 mm
    for i in (1, 2):
        r = n[f"s{i}_vib_amp_last_fifth_m"] / n[f"s{i}_vib_amp_first_fifth_m"]
        assert 0.8 < r < 1.2  # measured 0.98


def check_uflex_rolls(n, quick):
    # R ratio 0.038/0.076; measured 6.5e-8, 5.7e-8 (quick) off: the CSV's 7 digits allow about 5e-7.
    assert abs(n["peak_omega_impression"] / n["peak_omega_idler1"] - 0.5) < 1e-6
    if not quick:
        assert abs(n["theta_ratio_end"] - 1) < 0.05  # measured 0.967


def check_frequency_map(n, quick):
    assert n["fmu_vs_theory_max_rel"] < 1e-12
    assert n["spectrum_vs_theory_max_rel"] < 0.002  # measured 0.026 % (and quick)
    for model in ("string_theory", "membrane", "beam"):
        assert 0 <= n[f"{model}_max_speed_drop_rel"] < 5e-4  # measured 1.4e-4
    # Independent of the Galerkin code: the stationary (1, 1) membrane over the string.
    from studies.ch5 import EXP, POISSON

    # measured 1.2e-5, 2.1e-5 (quick)
    assert abs(n["membrane_over_string"] - math.sqrt(1 + POISSON * (EXP["L"] / EXP["b"]) ** 2)) < 1e-4
    assert n["beam_over_string_max_rel"] < 1e-3  # measured 2.8e-4
    # measured 5.5e-9: the CSV's 7 digits allow about 3e-7
    assert abs(n["string_theory_f_at_Tmax_v0_Hz"] / n["string_theory_f_at_Tmin_v0_Hz"] - math.sqrt(10 / 4)) < 1e-6


def check_uflex_variable_speed(n, quick):
    assert abs(n["f_early_Hz"] / n["f_early_theory_Hz"] - 1) < 0.01  # measured 0.10 %, 0.15 % (quick)
    if not quick:
        assert n["f_mid_Hz"] < 0.5 * n["f_early_Hz"]  # measured 0.21


def check_control(n, quick):
    # Measured: 1.3e7 (g_v = 1) and 2.3e8 (characteristic) times less energy than fixed ends at t* = 20
    # (quick, t* = 10: 5.3e3 and 7.3e7).
    assert n["reduction_seed"] > (1e3 if quick else 2e6)
    assert n["reduction_characteristic"] > n["reduction_seed"]


def check_control_speeds(n, quick):
    assert n["decay_rate_increasing"] == 1.0
    # measured 4.5e-6, 1.1e-3 (quick)
    assert n[f"E_ratio@{0.6:g}"] < (1e-2 if quick else 5e-5) * n[f"E_ratio@{0.1:g}"]


def check_control_both_ends(n, quick):
    # At the clearing time; the Rust core measured 18x .. 37x on the same runs
    # (tests/core/model_both_ends.rs).
    for v in ([0.1, 0.6] if quick else [0.1, 0.3, 0.6]):
        assert n[f"gain_both_over_down@{v:g}"] > 10
        assert n[f"E_ratio@{v:g},1"] < n[f"E_ratio@{v:g},0"]


def check_control_variable_speed(n, quick):
    assert n["E_ratio@0"] / n["E_ratio@1"] > (100 if quick else 1000)  # measured 1e4 (8 s), 190 (3 s)
    assert n["E_ratio@0"] / n["E_ratio@2"] > (20 if quick else 1000)  # measured 6e3 (8 s), 58 (3 s)
    if not quick:
        assert n["v_spread_after_ramp@2"] < 0.01 < n["v_spread_after_ramp@1"]


def check_dancer_frequency(n, quick):
    # Measured 5e-6, and quick: T/(2*EA), the EA - T~ of the span equation against the formula's EA.
    assert n["max_rel_zero_crossings"] < 5e-5
    assert n["max_rel_fft"] < (1e-3 if quick else 1e-4)  # measured 5.5e-6, 9.1e-6 (quick)
    assert n["dL_dq_max_dev"] < 1e-6  # measured 0 (vertical spans)


def check_dancer_speed_step(n, quick):
    # The idlers' inertia makes the peaks, with or without the dancer: measured 0.997 and 0.994.
    assert 0.9 < n["attenuation_T2_peak_dev"] < 1.1
    assert 0.9 < n["attenuation_T3_peak_dev"] < 1.1
    assert n["attenuation_T23_mean_peak_dev"] > 5  # measured 31
    if not quick:
        assert n["attenuation_T2_after_dev"] > 10  # measured 64


def check_dancer_bode(n, quick):
    assert n["attenuation_tau_T2@10"] > 3  # measured 7.0
    assert n["attenuation_tau_T2@100"] > 10  # measured 36
    assert 0.3 < n["F_T2@10"] < 0.5  # measured 0.429
    assert 80 < n["peak_locked_Hz"] < 140  # measured 109
    assert n["max_re_pole_dancer"] < 5e-3  # measured 4.7e-4 (a string mode)


def check_dancer_vibration(n, quick):
    assert n["ratio_pend_over_linear"] > 1e10  # measured 3.9e15: the linear dancer's w is rounding
    assert n["ratio_pend_offset_over_q0"] > 3  # measured 8.3, 42 (quick, 0.2 s)
    assert abs(n["chord_vs_w50_rel@0"]) < 0.1  # measured -1.7 %, -3.1 % (quick)


def check_traction_map(n, quick):
    assert n["points_air0"] == n["points_air1"] == (9 if quick else 35)
    # The film only takes traction away: every point that slips without it slips with it.
    assert n["slipping_points_air1"] >= n["slipping_points_air0"]  # measured 33 >= 18
    assert n["mu_min_air"] < 0.05  # measured 0: at 16 m/s the film is thicker than 3 sigma_air
    if not quick:
        assert 12 <= n["slipping_points_air0"] <= 24  # measured 18 of 35
        assert 1.5 <= n["ratio_slipping_low_speed_air0"] <= 2.5  # measured 2.0
        assert n["onset_speed_low_ratio_air_m_s"] <= 4.0  # measured 2.0


def check_slip_episode(n, quick):
    # While it slips, T_down/T_up = exp(mu_k*beta): mu_k = 0.15 and pull2's 153 degree wrap
    # give 1.4926; measured 1.49246 (the wrap of the current path), both runs.
    assert abs(n["ratio_in_slip"] / 1.4926 - 1) < 1e-3
    assert 0.05 <= n["onset_s"] < 0.06  # measured 0.0505: the push starts at 0.05 s
    assert n["max_speed_gap_m_s"] > 0.05  # measured 0.626
    if not quick:
        assert 0.1 < n["grip_s"] < 0.3  # measured 0.1835: after the push ends at 0.1 s
        assert 0.05 < n["slip_time_s"] < 0.25  # measured 0.1335


CHECKS = {name[len("check_"):]: f for name, f in globals().items() if name.startswith("check_")}


def test_every_study_has_a_check():
    assert set(CHECKS) == set(studies.ALL)


@pytest.mark.parametrize("sid", studies.ALL)
def test_committed_csv_supports_the_gallery(sid):
    csv, meta = DOCS / f"{sid}.csv", DOCS / "meta" / f"{sid}.json"
    if not csv.is_file():
        pytest.fail(f"{csv} missing: run scripts/studies.sh {sid}", pytrace=False)
    numbers = STUDIES[sid].claims(common.read_csv(csv))
    CHECKS[sid](numbers, quick=False)
    recorded = json.loads(meta.read_text())["numbers"]
    assert set(recorded) == set(numbers)
    for k, v in numbers.items():
        assert recorded[k] == pytest.approx(v, rel=1e-9, abs=1e-300, nan_ok=True), k
    gallery = (DOCS / "README.md").read_text()
    assert f"## {sid}" in gallery and f"({sid}.png)" in gallery


@pytest.fixture(scope="module")
def fmus():
    try:
        for m in ("one_span", "two_span", "uflex"):
            fmu.fmu_path(m)
    except FileNotFoundError as e:
        pytest.fail(str(e), pytrace=False)


@pytest.mark.parametrize("sid", studies.ALL)
def test_reduced_study_reproduces_its_claims(sid, fmus, tmp_path):
    _, table = run_study(STUDIES[sid], Context(tmp_path, quick=True))
    numbers = STUDIES[sid].claims(common.read_csv(tmp_path / f"{sid}.csv"))
    assert all(np.isfinite(np.asarray(v, float)).all() for v in table.values())
    CHECKS[sid](numbers, quick=True)
