"""Traction (docs/contracts/MODEL.md §16) on the preset `pull_roll`: an
S-wrap of two driven pull rolls with mu between an unwinder and a
rewinder, a nip on the second.

The pull rolls separate two tension zones: the unwinder holds T_up (its
torque -R0*T_up), the rewinder T_down (+R0*T_down), and each pull roll
carries half the difference with its motor (-R*(T_down - T_up)/2: the
tension rises along the web, so both brake). A pull roll sticks while its
half of the difference is within its capstan limit
T_lo*(exp(mu*beta) - 1) + 2*mu*N_nip, the air film (web.sigma_air = 2 µm in
the preset) lowering mu as the line speed rises; a web.sigma_air of 1 m
turns the film off.
"""

from __future__ import annotations

import numpy as np

from . import common, fmu
from .registry import add

MACHINE = "pull_roll"
NO_AIR = 1.0  # web.sigma_air: a film of µm against 1 m of roughness is nothing
SPEEDS = [1.0, 2.0, 4.0, 6.0, 8.0, 12.0, 16.0]
RATIOS = [1.2, 1.5, 2.0, 2.5, 3.0]
T_UP = 30.0
MAP_STOP = 0.3
R_PULL, R_UNWIND, R_REWIND = 0.1, 0.15, 0.04


def zone_inputs(t_up: float, t_down: float) -> dict:
    half = -R_PULL * (t_down - t_up) / 2.0
    return {"unwinder.tau": fmu.const(-R_UNWIND * t_up), "rewinder.tau": fmu.const(R_REWIND * t_down),
            "pull1.tau": fmu.const(half), "pull2.tau": fmu.const(half)}


def one_point(v: float, ratio: float, air: bool, stop: float) -> dict:
    params = {"v0": v, "T_init": T_UP, "T_unwind": T_UP, "n": 4}
    if not air:
        params["web.sigma_air"] = NO_AIR
    # fmu.simulate reads Reals: a roll slips where the web's speed over it is
    # not its surface speed (the two are the same number while it sticks).
    outs = ["pull1.V", "pull1.V_web", "pull2.V", "pull2.V_web", "pull1.mu_eff", "pull2.mu_eff", "pull1.h_air",
            "pull2.h_air", "span[2].T", "span[3].T", "span[4].T"]
    r = fmu.simulate(MACHINE, params, stop=stop, dt=1e-3, outputs=outs, inputs=zone_inputs(T_UP, T_UP * ratio))
    # Slipping at the end of the run (after the start's transient: the
    # zones start at T_init and the torques step), and slipped at any time.
    return {"v_m_s": v, "ratio": ratio, "air": int(air),
            "slip1": float(r["pull1.V_web"][-1] != r["pull1.V"][-1]),
            "slip2": float(r["pull2.V_web"][-1] != r["pull2.V"][-1]),
            "ever1": float(np.any(r["pull1.V_web"] != r["pull1.V"])),
            "ever2": float(np.any(r["pull2.V_web"] != r["pull2.V"])),
            "mu1_end": float(r["pull1.mu_eff"][-1]), "mu2_end": float(r["pull2.mu_eff"][-1]),
            "h1_end_m": float(r["pull1.h_air"][-1]), "T2_end_N": float(r["span[2].T"][-1]),
            "T4_end_N": float(r["span[4].T"][-1])}


def map_compute(ctx):
    speeds = SPEEDS[::3] if ctx.quick else SPEEDS
    ratios = RATIOS[::2] if ctx.quick else RATIOS
    stop = 0.05 if ctx.quick else MAP_STOP
    rows = [one_point(v, q, air, stop) for air in (False, True) for v in speeds for q in ratios]
    return {k: np.array([r[k] for r in rows], float) for k in rows[0]}


def map_claims(t):
    out = {}
    for air in (0, 1):
        sel = t["air"] == air
        slips = (t["slip1"][sel] > 0) | (t["slip2"][sel] > 0)
        out[f"slipping_points_air{air}"] = int(np.sum(slips))
        out[f"transient_points_air{air}"] = int(np.sum((t["ever1"][sel] > 0) | (t["ever2"][sel] > 0)))
        out[f"points_air{air}"] = int(np.sum(sel))
        # The smallest tension ratio that slips at the end, at the lowest speed.
        low_v = sel & (t["v_m_s"] == t["v_m_s"].min()) & ((t["slip1"] > 0) | (t["slip2"] > 0))
        out[f"ratio_slipping_low_speed_air{air}"] = float(t["ratio"][low_v].min()) if low_v.any() else float("nan")
    # The lowest speed at which a roll slips at the smallest ratio, with air.
    low = t["ratio"] == t["ratio"].min()
    with_air = low & (t["air"] == 1) & ((t["slip1"] > 0) | (t["slip2"] > 0))
    out["onset_speed_low_ratio_air_m_s"] = float(t["v_m_s"][with_air].min()) if with_air.any() else float("nan")
    out["mu_min_air"] = float(t["mu1_end"][t["air"] == 1].min())
    return out


def map_findings(n):
    return [
        f"At the end of the {MAP_STOP:g} s runs, without the air film {n['slipping_points_air0']} of "
        f"{n['points_air0']} points (line speed, T_down/T_up) slip, from T_down/T_up = "
        f"{n['ratio_slipping_low_speed_air0']:g} at the lowest speed; with web.sigma_air = 2 µm "
        f"{n['slipping_points_air1']} of {n['points_air1']} slip, and at the smallest ratio from "
        f"{n['onset_speed_low_ratio_air_m_s']:g} m/s on: the film lowers mu to {n['mu_min_air']:.3g} at the top "
        f"speed. The start's transient (both zones at T_init, the torques stepped) makes "
        f"{n['transient_points_air0']} (no film) and {n['transient_points_air1']} (film) points slip at some "
        f"time of the run.",
    ]


def map_plot(t, path, title):
    fig, ax = common.figure(1, 2, height=3.4, width=10.0)
    for a, air in zip(ax.flat, (0, 1)):
        sel = t["air"] == air
        state = np.maximum(t["slip1"][sel], 2 * t["slip2"][sel])
        for s, (c, lab) in enumerate([("tab:green", "both stick"), ("tab:orange", "pull1 slips"),
                                      ("tab:red", "pull2 slips (or both)")]):
            m = (state >= s - 0.5) & (state < s + 0.5) if s < 2 else state >= 1.5
            a.scatter(t["v_m_s"][sel][m], t["ratio"][sel][m], c=c, label=lab, s=40)
        a.set_xlabel("line speed (m/s)")
        a.set_ylabel("T_down/T_up")
        a.set_title("with air film" if air else "without air film", fontsize=9)
        a.legend(fontsize=6)
    common.save(fig, path, title)


add(id="traction_map", title="pull_roll's traction map: where each pull roll sticks or slips, with and without air",
    thesis="MODEL.md §16 (beyond the thesis)",
    scenario=f"pull_roll, control_mode = 0, T_up = {T_UP:g} N held by the unwinder, T_down = ratio*T_up by the "
    f"rewinder, each pull roll's motor carrying half the difference; ratio {RATIOS}, line speed (v0) {SPEEDS} m/s; "
    f"web.sigma_air 2 µm (the preset's) and 1 m (no film); n = 4; {MAP_STOP:g} s; a point slips if either roll "
    f"slips at the end of the run",
    compute=map_compute, claims=map_claims, findings=map_findings, plot=map_plot)


# -- slip_episode: one run through an onset and back ------------------------------------------
EP_V, EP_STOP, EP_PUSH = 2.0, 0.3, 4.0


def episode_compute(ctx):
    stop = 0.1 if ctx.quick else EP_STOP

    def torque(t):
        # pull2's motor pushes EP_PUSH harder for 0.05 s from t = 0.05 s.
        return (EP_PUSH if 0.05 <= t < 0.1 else 0.0), 0.0

    inputs = zone_inputs(T_UP, T_UP)
    inputs["pull2.tau"] = torque
    outs = ["pull2.V", "pull2.V_web", "span[3].T", "span[4].T"]
    r = fmu.simulate(MACHINE, {"v0": EP_V, "n": 4, "web.sigma_air": NO_AIR}, stop=stop, dt=5e-4, outputs=outs,
                     inputs=inputs)
    slip = np.sign(r["pull2.V"] - r["pull2.V_web"])  # +1: the roll faster than the web
    return {"t_s": r.time, "V_roll_m_s": r["pull2.V"], "V_web_m_s": r["pull2.V_web"], "slip": slip,
            "T_up_N": r["span[3].T"], "T_down_N": r["span[4].T"]}


def episode_claims(t):
    slipping = t["slip"] != 0
    ratio = np.where(slipping, np.maximum(t["T_up_N"], t["T_down_N"]) / np.minimum(t["T_up_N"], t["T_down_N"]), np.nan)
    return {"slip_time_s": float(np.sum(slipping) * (t["t_s"][1] - t["t_s"][0])),
            "onset_s": float(t["t_s"][slipping][0]) if slipping.any() else float("nan"),
            "grip_s": float(t["t_s"][slipping][-1]) if slipping.any() else float("nan"),
            "max_speed_gap_m_s": float(np.max(np.abs(t["V_roll_m_s"] - t["V_web_m_s"]))),
            "ratio_in_slip": float(np.nanmedian(ratio)) if slipping.any() else float("nan")}


def episode_findings(n):
    mu_k = 0.15
    return [
        f"A {EP_PUSH:g} N m push on pull2 for 0.05 s makes the web slip on it from {n['onset_s']:.3f} s to "
        f"{n['grip_s']:.3f} s (the roll faster than the web by up to {n['max_speed_gap_m_s']:.3g} m/s); while it "
        f"slips the tension ratio across it sits at {n['ratio_in_slip']:.4f}, the kinetic capstan ratio "
        f"exp(mu_k*beta) (mu_k = {mu_k:g}; no nip load) with the wrap of the current path.",
    ]


def episode_plot(t, path, title):
    fig, axes = common.figure(2, 1, height=2.6, width=8.0)
    ax = axes[:, 0]
    ax[0].plot(t["t_s"], t["V_roll_m_s"], label="pull2 surface speed R*omega")
    ax[0].plot(t["t_s"], t["V_web_m_s"], "--", label="web speed over pull2")
    ax[0].set_ylabel("speed (m/s)")
    ax[1].plot(t["t_s"], t["T_up_N"], label="span[3].T (upstream of pull2)")
    ax[1].plot(t["t_s"], t["T_down_N"], label="span[4].T (downstream)")
    ax[1].set_ylabel("tension (N)")
    for a in ax:
        a.set_xlabel("time (s)")
        a.legend(fontsize=6)
    common.save(fig, path, title)


add(id="slip_episode", title="A slip episode on pull2: roll speed, web speed and both tensions",
    thesis="MODEL.md §16 (beyond the thesis)",
    scenario=f"pull_roll at v0 = {EP_V:g} m/s, T_init = 30 N in both zones (holding torques), no air film; "
    f"pull2's torque {EP_PUSH:g} N m above its holding value from 0.05 to 0.1 s; n = 4; {EP_STOP:g} s",
    compute=episode_compute, claims=episode_claims, findings=episode_findings, plot=episode_plot)

