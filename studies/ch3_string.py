"""Chapter 3, the isolated axially moving string (thesis Figs. 3.10-3.26):
the one_span FMU with prescribed transport (`r2r_coupled = false`, MODEL.md
§6) at constant v = v*·c, fixed ends (`radius_coupling = false`), the seed's
initial velocity b(x*) = 0.01·exp(x*)·sin(pi x*) (`span[1].b0 = 0.01 c`), or
the seed's boundary excitation w*(0, t*) = 0.01 sin(Omega t*) through the
input `span[1].disturbance`. Dimensionless: x* = x/L, t* = t c/L, w* = w/L.
"""

from __future__ import annotations

import numpy as np

from . import common, fmu
from .common import fmt
from .registry import add

MACHINE = "one_span"
W = None


def _web():
    global W
    if W is None:
        W = common.web(MACHINE)
    return W


def string_run(v_star: float, stop: float, dt: float = 1e-3, n: int = 50, b0: float = 0.01,
               omega: float | None = None, amp: float = 0.0, x_probe: float = 0.5,
               outputs=("span[1].w_25", "span[1].w_50", "span[1].w_75", "span[1].w_probe", "span[1].f1")):
    """One run of the isolated string; `b0` and `amp` relative to c and L, `omega` dimensionless."""
    w = _web()
    c, L = w["c"], w["L1"]
    v = v_star * c
    params = {"r2r_coupled": False, "radius_coupling": False, "v0": v, "span[1].b0": b0 * c, "n": n,
              "span[1].x_probe": x_probe}
    inputs = {"v_ref": fmu.const(v)}
    if omega is not None:
        inputs["span[1].disturbance"] = fmu.sine(amp * L, omega * c / L)
    return fmu.simulate(MACHINE, params, stop=stop, dt=dt, outputs=list(outputs), inputs=inputs)


def thesis_stop(t_star: float) -> float:
    w = _web()
    return t_star * w["L1"] / w["c"]


# -- speeds: Figs. 3.11-3.14 -------------------------------------------------------
SPEEDS = [0.0, 0.3, 0.5, 0.7]
THESIS_F = {0.0: 49.55, 0.3: 39.26, 0.5: 27.48, 0.7: 17.12}  # Hz, thesis section 3.2.2


def speeds_compute(ctx):
    stop = 2.0 if ctx.quick else 4.0
    rows = []
    w = _web()
    for vs in SPEEDS:
        r = string_run(vs, stop, dt=2e-3)
        rows.append(({"v_star": vs}, {"t_s": r.time, "t_star": r.time * w["c"] / w["L1"],
                                      **{f"w{p}_m": r[f"span[1].w_{p}"] for p in ("25", "50", "75")}}))
    return common.stack_runs(rows)


def _runs(table, key="v_star"):
    for val in np.unique(table[key]):
        sel = table[key] == val
        yield float(val), {k: v[sel] for k, v in table.items()}


def speeds_claims(table):
    w = _web()
    out = {"c_m_s": w["c"], "L_m": w["L1"]}
    for vs, r in _runs(table):
        f, a = common.spectrum(r["t_s"], r["w50_m"])
        f1 = common.peaks(f, a, 1, fmin=0.2, rel=0.2)[0]
        out[f"f1_Hz@{vs}"] = f1
        out[f"f1_theory_Hz@{vs}"] = common.string_frequency(1, w["c"], w["L1"], vs)
        out[f"amp_w50_m@{vs}"] = float(np.max(np.abs(r["w50_m"])))
    return out


def speeds_findings(n):
    f0 = n["f1_Hz@0.0"]
    lines = [f"Lowest response frequency at x* = 0.5 (spectrum peak) against Wickert-Mote "
             f"f1 = c/(2L)(1 - v*^2), c = {fmt(n['c_m_s'])} m/s, L = {fmt(n['L_m'])} m:"]
    lines.append("| v* | f1 simulated (Hz) | f1 theory (Hz) | ratio to v* = 0: model | theory 1 - v*^2 | thesis (Hz, ratio) | max abs w(0.5L) (mm) |")
    lines.append("|---|---|---|---|---|---|---|")
    for vs in SPEEDS:
        f1 = n[f"f1_Hz@{vs}"]
        lines.append(f"| {vs} | {f1:.3f} | {n[f'f1_theory_Hz@{vs}']:.3f} | {f1 / f0:.3f} | {1 - vs**2:.3f} | "
                     f"{THESIS_F[vs]} ({THESIS_F[vs] / THESIS_F[0.0]:.3f}) | {1e3 * n[f'amp_w50_m@{vs}']:.2f} |")
    amps = [n[f"amp_w50_m@{v}"] for v in SPEEDS]
    lines.append(f"The frequency falls with speed as the thesis says, and as 1 - v*^2 (within "
                 f"{max(abs(n[f'f1_Hz@{v}'] / n[f'f1_theory_Hz@{v}'] - 1) for v in SPEEDS) * 100:.2f} %). The thesis's own "
                 f"frequencies fall faster than 1 - v*^2 (ratio {THESIS_F[0.7] / THESIS_F[0.0]:.3f} at v* = 0.7 against "
                 f"{1 - 0.49:.3f}); its absolute values imply another tension or length than table 3.1 gives.")
    lower = "not lower" if amps[-1] >= amps[0] else "hardly lower"
    lines.append("Amplitude: the thesis says it is *reduced* at higher speed. With the seed's initial velocity "
                 "(b0 = 0.01 c at every speed) the model's largest mid-span displacement is "
                 + ", ".join(f"{1e3 * a:.2f}" for a in amps) + " mm at v* = " + ", ".join(map(str, SPEEDS))
                 + f": it changes by at most {100 * (max(amps) / min(amps) - 1):.0f} %, not monotonically, and is "
                 f"{lower} at v* = 0.7 than at rest (ratio {amps[-1] / amps[0]:.2f}). A slower mode turns the same initial velocity "
                 f"into a larger modal amplitude (~ b/omega_1), while the travelling mode shape spreads it; the "
                 f"reduction the thesis states is not supported. The *frequency* reduction is.")
    return lines


def speeds_plot(table, path, title):
    fig, ax = common.figure(4, 1, height=1.9)
    for vs, r in _runs(table):
        for i, p in enumerate(("25", "50", "75")):
            ax[i, 0].plot(r["t_star"], r[f"w{p}_m"] / _web()["L1"], label=f"v* = {vs}")
            ax[i, 0].set_ylabel(f"w*(x* = 0.{p})")
        f, a = common.spectrum(r["t_s"], r["w50_m"])
        ax[3, 0].semilogy(f, a / _web()["L1"], label=f"v* = {vs}")
    ax[2, 0].set_xlabel("t* = t c / L (1)")
    ax[3, 0].set_xlim(0, 40)
    ax[3, 0].set_ylim(1e-7, None)
    ax[3, 0].set_xlabel("frequency (Hz)")
    ax[3, 0].set_ylabel("|W*(f)| at x* = 0.5")
    ax[0, 0].legend(ncol=4, loc="upper right")
    common.save(fig, path, title)


add(id="speeds", title="Isolated string: response at x* = 0.25, 0.5, 0.75 and its spectrum, v* = 0 ... 0.7",
    thesis="Figs. 3.11-3.14", scenario="one_span, prescribed transport at v = v*·c (c = sqrt(T/m), T = 30 N), fixed ends, "
    "initial velocity b(x*) = 0.01 exp(x*) sin(pi x*) (span[1].b0 = 0.01 c), 4 s",
    compute=speeds_compute, claims=speeds_claims, findings=speeds_findings, plot=speeds_plot)


# -- frequency_speed: Fig. 3.15 ----------------------------------------------------
def frequency_task(v_star: float, periods: float, n: int) -> dict:
    """First three frequencies read from the spectrum of w(0.25 L) (all three
    modes are non-zero there), and the FMU's own span[1].f1."""
    w = _web()
    f1t = common.string_frequency(1, w["c"], w["L1"], v_star)
    stop = min(periods / f1t, 30.0)
    r = string_run(v_star, stop, dt=2e-3, n=n)
    f, a = common.spectrum(r.time, r["span[1].w_25"])
    row = {"stop_s": stop, "f1_fmu_Hz": float(r["span[1].f1"][-1])}
    for k in (1, 2, 3):
        # Within +-15 % of the theory's line: the neighbouring modes are +-33 % (k = 3) to 100 % away.
        row[f"f{k}_Hz"] = common.peak_near(f, a, k * f1t, 0.15)
        row[f"f{k}_theory_Hz"] = common.string_frequency(k, w["c"], w["L1"], v_star)
    return row


def frequency_speed_compute(ctx):
    grid = [0.0, 0.2, 0.4, 0.6, 0.8, 0.9] if ctx.quick else [round(0.05 * i, 2) for i in range(19)]
    res = ctx.run_grid(frequency_task, [{"v_star": v, "periods": 12 if ctx.quick else 24, "n": 50} for v in grid],
                       "frequency_speed")
    t = res.table
    return {c: t[c].to_numpy() for c in ["v_star", "f1_Hz", "f1_theory_Hz", "f1_fmu_Hz", "f2_Hz", "f2_theory_Hz",
                                          "f3_Hz", "f3_theory_Hz", "stop_s"]}


def frequency_speed_claims(t):
    out = {}
    sel = t["v_star"] <= 0.8 + 1e-9
    for k in (1, 2, 3):
        err = np.abs(t[f"f{k}_Hz"] / t[f"f{k}_theory_Hz"] - 1)
        out[f"f{k}_max_rel_err_vstar_le_0.8"] = float(err[sel].max())
        out[f"f{k}_max_rel_err_all"] = float(err.max())
    out["f1_fmu_max_rel_err"] = float(np.max(np.abs(t["f1_fmu_Hz"] / t["f1_theory_Hz"] - 1)))
    out["v_star_max"] = float(t["v_star"].max())
    out["f1_at_v_star_max_Hz"] = float(t["f1_Hz"][np.argmax(t["v_star"])])
    out["f1_at_0_Hz"] = float(t["f1_Hz"][np.argmin(t["v_star"])])
    return out


def frequency_speed_findings(n):
    return [
        f"First three frequencies read from the spectra of simulations (w at x* = 0.25, runs of 24 periods of mode 1) "
        f"against omega_k = k pi c/L (1 - v*^2): largest relative error for v* <= 0.8: "
        f"{100 * n['f1_max_rel_err_vstar_le_0.8']:.2f} % (f1), {100 * n['f2_max_rel_err_vstar_le_0.8']:.2f} % (f2), "
        f"{100 * n['f3_max_rel_err_vstar_le_0.8']:.2f} % (f3); over the whole grid up to v* = {n['v_star_max']}: "
        f"{100 * n['f1_max_rel_err_all']:.2f} %, {100 * n['f2_max_rel_err_all']:.2f} %, {100 * n['f3_max_rel_err_all']:.2f} %.",
        f"The FMU's output span[1].f1 (the Rust core's Wickert-Mote value) equals the formula to "
        f"{n['f1_fmu_max_rel_err']:.1e}.",
        f"All frequencies fall to 0 as v* -> 1 (f1 = {n['f1_at_0_Hz']:.2f} Hz at rest, {n['f1_at_v_star_max_Hz']:.3f} Hz at "
        f"v* = {n['v_star_max']}): the divergence at v* = 1 the thesis states. The discrete modal analysis of the grid "
        f"(crates/core/src/analysis/modal.rs) will come from the project's CLI; here the theory is the closed form.",
    ]


def frequency_speed_plot(t, path, title):
    fig, ax = common.figure(1, 2, height=3.2, width=9.0)
    v = np.linspace(0, 0.999, 200)
    w = _web()
    for k, col in zip((1, 2, 3), ("C0", "C1", "C2")):
        ax[0, 0].plot(v, [common.string_frequency(k, w["c"], w["L1"], x) for x in v], col, label=f"theory f{k}")
        ax[0, 0].plot(t["v_star"], t[f"f{k}_Hz"], "o", color=col, ms=3, label=f"spectrum f{k}")
        ax[0, 1].plot(t["v_star"], 100 * (t[f"f{k}_Hz"] / t[f"f{k}_theory_Hz"] - 1), "o-", color=col, ms=3, label=f"f{k}")
    ax[0, 0].plot(t["v_star"], t["f1_fmu_Hz"], "k+", label="FMU span[1].f1")
    ax[0, 0].set_xlabel("v* (1)")
    ax[0, 0].set_ylabel("frequency (Hz)")
    ax[0, 0].legend(ncol=2)
    ax[0, 1].set_xlabel("v* (1)")
    ax[0, 1].set_ylabel("spectrum / theory - 1 (%)")
    ax[0, 1].legend()
    common.save(fig, path, title)


add(id="frequency_speed", title="Natural frequencies against transport speed: theory and simulation spectra",
    thesis="Fig. 3.15", scenario="one_span isolated string (as `speeds`) at v* = 0 ... 0.9 in steps of 0.05, "
    "each run 24 periods of mode 1 (at most 30 s), spectrum of w(0.25 L); sweep on Dask",
    compute=frequency_speed_compute, claims=frequency_speed_claims, findings=frequency_speed_findings,
    plot=frequency_speed_plot, grid=True)


# -- wickert_mote: Fig. 3.10 -------------------------------------------------------
def wickert_mote_compute(ctx):
    w = _web()
    t_star_end = 10.0 if ctx.quick else 20.0
    r = string_run(0.1, thesis_stop(t_star_end), dt=1e-3)
    fine = string_run(0.1, thesis_stop(t_star_end), dt=1e-3, n=200, outputs=("span[1].w_50",))
    ts = r.time * w["c"] / w["L1"]
    b = lambda x: 0.01 * np.exp(x) * np.sin(np.pi * x)  # noqa: E731
    return {"t_s": r.time, "t_star": ts, "w50_fmu_star": r["span[1].w_50"] / w["L1"],
            "w50_fmu_n200_star": fine["span[1].w_50"] / w["L1"],
            "w50_series4_star": common.wickert_mote_series(0.1, 0.5, ts, b, 4),
            "w50_series60_star": common.wickert_mote_series(0.1, 0.5, ts, b, 60)}


def wickert_mote_claims(t):
    scale = np.max(np.abs(t["w50_series60_star"]))
    return {"max_abs_w_star": float(scale),
            "max_diff_fmu_vs_60_modes_rel": float(np.max(np.abs(t["w50_fmu_star"] - t["w50_series60_star"])) / scale),
            "max_diff_fmu_vs_4_modes_rel": float(np.max(np.abs(t["w50_fmu_star"] - t["w50_series4_star"])) / scale),
            "max_diff_fmu_n200_vs_60_modes_rel":
                float(np.max(np.abs(t["w50_fmu_n200_star"] - t["w50_series60_star"])) / scale),
            "max_diff_series4_vs_60_rel": float(np.max(np.abs(t["w50_series4_star"] - t["w50_series60_star"])) / scale),
            "t_star_end": float(t["t_star"][-1])}


def wickert_mote_findings(n):
    return [f"At v* = 0.1, x* = 0.5, over t* = 0 ... {n['t_star_end']:.0f}: the FMU (n = 50) and the modal series of "
            f"Wickert & Mote (MODEL.md §10) differ by at most {100 * n['max_diff_fmu_vs_60_modes_rel']:.2f} % of the "
            f"amplitude ({n['max_abs_w_star']:.2e}) with 60 modes, and by {100 * n['max_diff_fmu_vs_4_modes_rel']:.2f} % "
            f"with the first four terms the thesis retains (the 4-term and 60-term series differ by "
            f"{100 * n['max_diff_series4_vs_60_rel']:.2f} %): the thesis's \"good agreement ... retaining the first four "
            f"terms\" holds. The remaining difference is the grid's: with n = 200 the FMU is within "
            f"{100 * n['max_diff_fmu_n200_vs_60_modes_rel']:.2f} % of the 60-mode series (convergence as n grows, "
            f"MODEL.md §10)."]


def wickert_mote_plot(t, path, title):
    fig, ax = common.figure(2, 1, height=2.4, sharex=True)
    ax[0, 0].plot(t["t_star"], t["w50_fmu_star"], label="FMU (finite differences, n = 50)")
    ax[0, 0].plot(t["t_star"], t["w50_series60_star"], "--", label="Wickert-Mote series, 60 modes")
    ax[0, 0].plot(t["t_star"], t["w50_series4_star"], ":", label="series, 4 modes")
    ax[0, 0].set_ylabel("w*(0.5, t*)")
    ax[0, 0].legend(ncol=3)
    ax[1, 0].plot(t["t_star"], t["w50_fmu_star"] - t["w50_series60_star"], label="FMU - 60 modes")
    ax[1, 0].plot(t["t_star"], t["w50_fmu_star"] - t["w50_series4_star"], label="FMU - 4 modes")
    ax[1, 0].plot(t["t_star"], t["w50_fmu_n200_star"] - t["w50_series60_star"], label="FMU n = 200 - 60 modes")
    ax[1, 0].set_ylabel("difference in w* (1)")
    ax[1, 0].set_xlabel("t* = t c / L (1)")
    ax[1, 0].legend()
    common.save(fig, path, title)


add(id="wickert_mote", title="Validation against the Wickert-Mote modal solution, v* = 0.1, x* = 0.5",
    thesis="Fig. 3.10", scenario="one_span isolated string at v* = 0.1, fixed ends, seed initial velocity "
    "b(x*) = 0.01 exp(x*) sin(pi x*), t* = 0 ... 20",
    compute=wickert_mote_compute, claims=wickert_mote_claims, findings=wickert_mote_findings, plot=wickert_mote_plot)


# -- modes: Fig. 3.16 --------------------------------------------------------------
MODE_SPEEDS = [0.0, 0.3, 0.5, 0.7]
PROBES = [round(0.05 * i, 2) for i in range(1, 20)]


def mode_task(v_star: float, x_probe: float, periods: float) -> dict:
    """Complex amplitude of modes 1-3 at x_probe: the spectrum's complex value at
    each mode's frequency (a long run, so the modes' lines do not overlap)."""
    w = _web()
    f1t = common.string_frequency(1, w["c"], w["L1"], v_star)
    r = string_run(v_star, periods / f1t, dt=2e-3, x_probe=x_probe, outputs=("span[1].w_probe",))
    y = r["span[1].w_probe"] - np.mean(r["span[1].w_probe"])
    row = {}
    for k in (1, 2, 3):
        # Project on exp(-i omega_k t) over a whole number of periods of mode 1.
        z = np.mean(y * np.exp(-2j * np.pi * k * f1t * r.time))
        row[f"re{k}"], row[f"im{k}"] = float(z.real), float(z.imag)
    return row


def modes_compute(ctx):
    probes = PROBES[1::3] if ctx.quick else PROBES
    speeds = [0.0, 0.5] if ctx.quick else MODE_SPEEDS
    res = ctx.run_grid(mode_task, [{"v_star": v, "x_probe": x, "periods": 10 if ctx.quick else 20}
                                   for v in speeds for x in probes], "modes").table
    out = {"v_star": res["v_star"].to_numpy(), "x_star": res["x_probe"].to_numpy()}
    for k in (1, 2, 3):
        z = res[f"re{k}"].to_numpy() + 1j * res[f"im{k}"].to_numpy()
        out[f"mode{k}_sim_re"], out[f"mode{k}_sim_im"] = z.real, z.imag
        th = np.array([common.string_mode(k, v, np.array([x]))[0] for v, x in zip(out["v_star"], out["x_star"])])
        out[f"mode{k}_theory_re"], out[f"mode{k}_theory_im"] = th.real, th.imag
    return out


def _normalised(z, ref):
    """z scaled by the complex least-squares factor that best maps it onto ref."""
    a = np.vdot(z, ref) / np.vdot(z, z)
    return a * z


def modes_claims(t):
    out = {}
    for v, r in _runs(t):
        for k in (1, 2, 3):
            sim = r[f"mode{k}_sim_re"] + 1j * r[f"mode{k}_sim_im"]
            th = r[f"mode{k}_theory_re"] + 1j * r[f"mode{k}_theory_im"]
            out[f"mode{k}_shape_err@{v}"] = float(np.max(np.abs(_normalised(sim, th) - th)) / np.max(np.abs(th)))
        # Phase of mode 1 across the span: k pi v* x* (the travelling part of the complex mode).
        sim1 = _normalised(r["mode1_sim_re"] + 1j * r["mode1_sim_im"], r["mode1_theory_re"] + 1j * r["mode1_theory_im"])
        x = r["x_star"]
        i0, i1 = np.argmin(np.abs(x - 0.25)), np.argmin(np.abs(x - 0.75))
        out[f"mode1_phase_25_75_deg@{v}"] = float(np.degrees(np.angle(sim1[i1] / sim1[i0])))
    return out


def modes_findings(n):
    speeds = sorted({float(k.split("@")[1]) for k in n if k.startswith("mode1_shape_err@")})
    lines = ["Complex mode shapes phi_k(x*) = exp(i k pi v* x*) sin(k pi x*) (Wickert & Mote 1990; MODEL.md §10) against "
             "the shapes measured in simulations: the complex amplitude of each mode's line in the response at 19 sensor "
             "positions x_probe (one run per position), fitted to the theory by one complex factor.",
             "| v* | mode 1 shape error | mode 2 | mode 3 | phase of mode 1 from x* = 0.25 to 0.75: simulated | theory 90 v* |",
             "|---|---|---|---|---|---|"]
    for v in speeds:
        lines.append(f"| {v} | {100 * n[f'mode1_shape_err@{v}']:.1f} % | {100 * n[f'mode2_shape_err@{v}']:.1f} % | "
                     f"{100 * n[f'mode3_shape_err@{v}']:.1f} % | {n[f'mode1_phase_25_75_deg@{v}']:.1f} deg | {90 * v:.1f} deg |")
    lines.append("The thesis's \"mode shapes are strongly dependent on the axial speed\" holds in this sense: the modulus "
                 "|sin(k pi x*)| does not change with speed, the phase along the span does (k pi v* x*). The shape at "
                 "one instant is no longer symmetric (Re phi_1 at v* = 0.7 has its crest near x* = 0.35), its crest "
                 "travels downstream during each cycle, and for v* > 0 the higher modes have no fixed nodes.")
    return lines


def modes_plot(t, path, title):
    fig, ax = common.figure(1, 3, height=3.0, width=10.0)
    xs = np.linspace(0, 1, 201)
    for v, r in _runs(t):
        for k in (1, 2, 3):
            th = common.string_mode(k, v, xs)
            line, = ax[0, k - 1].plot(xs, th.real, label=f"v* = {v}")
            sim = _normalised(r[f"mode{k}_sim_re"] + 1j * r[f"mode{k}_sim_im"],
                              r[f"mode{k}_theory_re"] + 1j * r[f"mode{k}_theory_im"])
            ax[0, k - 1].plot(r["x_star"], sim.real, "o", ms=3, color=line.get_color())
            ax[0, k - 1].set_title(f"mode {k} (lines: theory, dots: simulation)")
            ax[0, k - 1].set_xlabel("x* = x / L (1)")
    ax[0, 0].set_ylabel("Re phi_k(x*) (1)")
    ax[0, 0].legend()
    common.save(fig, path, title)


add(id="modes", title="Mode shapes of the axially moving string at several speeds: theory and simulation",
    thesis="Fig. 3.16", scenario="one_span isolated string as `speeds`, v* = 0, 0.3, 0.5, 0.7; sensor span[1].x_probe "
    "at 19 positions, 20 periods of mode 1 each; sweep on Dask",
    compute=modes_compute, claims=modes_claims, findings=modes_findings, plot=modes_plot, grid=True)


# -- excitation: Figs. 3.17-3.26 and a resonance map ----------------------------------
OMEGAS = [0.6, 1.2, 1.4, 1.7, 3.4]
EXC_SPEEDS = [0.3, 0.5, 0.7]
THESIS_UNSTABLE = {(1.2, 0.7), (1.4, 0.5), (1.7, 0.3)}


def excitation_compute(ctx):
    w = _web()
    t_star = 30.0 if ctx.quick else 60.0
    rows = []
    cases = [(om, vs) for om in OMEGAS for vs in EXC_SPEEDS]
    if ctx.quick:  # what the tests check: every Omega at v* = 0.7, and the thesis's pair (1.7, 0.3)
        cases = [(om, 0.7) for om in OMEGAS] + [(1.7, 0.3)]
    for om, vs in cases:
        r = string_run(vs, thesis_stop(t_star), dt=2e-3, b0=0.0, omega=om, amp=0.01, outputs=("span[1].w_50",))
        keep = slice(None, None, 2)
        rows.append(({"Omega": om, "v_star": vs}, {"t_star": (r.time * w["c"] / w["L1"])[keep],
                                                    "w50_star": (r["span[1].w_50"] / w["L1"])[keep]}))
    return common.stack_runs(rows)


def _cases(t):
    for om in np.unique(t["Omega"]):
        for vs in np.unique(t["v_star"]):
            sel = (t["Omega"] == om) & (t["v_star"] == vs)
            if sel.any():
                yield float(om), float(vs), {k: v[sel] for k, v in t.items()}


def growth(w: np.ndarray) -> float:
    """Largest |w| in the second half of the run over that in the first half:
    ~1 for a bounded (beating) response, ~2 or more for resonant linear growth."""
    h = len(w) // 2
    return float(np.max(np.abs(w[h:])) / max(np.max(np.abs(w[:h])), 1e-300))


def excitation_claims(t):
    out = {}
    for om, vs, r in _cases(t):
        out[f"amp@{om},{vs}"] = float(np.max(np.abs(r["w50_star"])))
        out[f"growth@{om},{vs}"] = growth(r["w50_star"])
        f, a = common.spectrum(r["t_star"], r["w50_star"])
        pk = common.peaks(2 * np.pi * f, a, 2, fmin=0.1, rel=0.05)
        out[f"peak1@{om},{vs}"] = pk[0] if pk else float("nan")
        out[f"peak2@{om},{vs}"] = pk[1] if len(pk) > 1 else float("nan")
    return out


def excitation_findings(n):
    lines = ["Forced response at x* = 0.5, zero initial conditions. Largest |w*| over t* = 0 ... 60 and its growth "
             "(largest |w*| in the second half over the first half; about 1 = bounded beating, 2 = linear resonant "
             "growth); omega_1 = pi (1 - v*^2) is the first natural frequency (t* units). Cells the thesis calls "
             "unstable are marked **bold**.",
             "| Omega | " + " | ".join(f"v* = {v} (omega_1 = {np.pi * (1 - v * v):.2f})" for v in EXC_SPEEDS) + " |",
             "|---|" + "---|" * len(EXC_SPEEDS)]
    for om in OMEGAS:
        cells = []
        for vs in EXC_SPEEDS:
            if f"amp@{om},{vs}" not in n:  # not in the tests' reduced run
                cells.append("-")
                continue
            c = f"{n[f'amp@{om},{vs}']:.3f}, x{n[f'growth@{om},{vs}']:.2f}"
            cells.append(f"**{c}**" if (om, vs) in THESIS_UNSTABLE else c)
        lines.append(f"| {om} | " + " | ".join(cells) + " |")
    lines.append("Two readings of the thesis's \"becomes unstable\": (a) growth without bound: the model has none at "
                 "any of these cells (a linear string at constant speed with a bounded boundary motion is stable; only "
                 "exact resonance grows, linearly); (b) a large, resonant response: that happens where Omega is near "
                 "omega_k(v*) (see `resonance_map`), e.g. Omega = 1.7 at v* = 0.7 (omega_1 = 1.60), not at the thesis's "
                 "pairs (1.2, 0.7), (1.4, 0.5), (1.7, 0.3), whose Omega lies at 0.59 to 0.75 of omega_1. Neither reading "
                 "supports the thesis's pairs.")
    pk = "; ".join(f"({o}, {v}): {n[f'peak1@{o},{v}']:.2f} and {n[f'peak2@{o},{v}']:.2f}"
                   for o, v in sorted(THESIS_UNSTABLE) if f"peak1@{o},{v}" in n)
    lines.append("The thesis's criterion, \"the first and second frequency of the oscillation converge\", read on the "
                 "spectra: the two lowest lines are the excitation Omega and omega_1, at the thesis's pairs " + pk
                 + " (t* units): they are apart. They converge only as Omega approaches omega_1, which is resonance.")
    return lines


def excitation_plot(t, path, title):
    fig, ax = common.figure(len(OMEGAS), 2, height=1.6, width=10.0)
    for i, om in enumerate(OMEGAS):
        for _, vs, r in [c for c in _cases(t) if c[0] == om]:
            ax[i, 0].plot(r["t_star"], r["w50_star"], label=f"v* = {vs}")
            f, a = common.spectrum(r["t_star"], r["w50_star"])
            ax[i, 1].semilogy(2 * np.pi * f, a, label=f"v* = {vs}")
        ax[i, 0].set_ylabel(f"w*(0.5), Omega = {om}")
        ax[i, 1].set_xlim(0, 8)
        ax[i, 1].set_ylim(1e-6, None)
        ax[i, 1].axvline(om, color="k", lw=0.5, ls=":")
        ax[i, 1].set_ylabel("|W*| (1)")
    ax[0, 0].legend(ncol=3)
    ax[-1, 0].set_xlabel("t* (1)")
    ax[-1, 1].set_xlabel("angular frequency in t* units (1); dotted: Omega")
    common.save(fig, path, title)


add(id="excitation", title="Boundary excitation 0.01 sin(Omega t*) at Omega = 0.6 ... 3.4, v* = 0.3, 0.5, 0.7",
    thesis="Figs. 3.17-3.26", scenario="one_span isolated string, fixed ends, zero initial conditions, "
    "span[1].disturbance = 0.01 L sin(Omega c t / L), t* = 0 ... 60, response at x* = 0.5",
    compute=excitation_compute, claims=excitation_claims, findings=excitation_findings, plot=excitation_plot)


def resonance_task(v_star: float, Omega: float, t_star: float, n: int) -> dict:
    r = string_run(v_star, thesis_stop(t_star), dt=4e-3, n=n, b0=0.0, omega=Omega, amp=0.01,
                   outputs=("span[1].w_25", "span[1].w_50"))
    L = _web()["L1"]
    return {"amp50": float(np.max(np.abs(r["span[1].w_50"]))) / L,
            "amp25": float(np.max(np.abs(r["span[1].w_25"]))) / L,
            "growth50": growth(r["span[1].w_50"])}


def resonance_map_compute(ctx):
    if ctx.quick:
        omegas, speeds, t_star, n = np.round(np.arange(0.8, 3.41, 0.2), 2), [0.3, 0.7], 30.0, 20
    else:
        omegas, speeds, t_star, n = np.round(np.arange(0.2, 6.01, 0.1), 2), np.round(np.arange(0.0, 0.91, 0.1), 2), 40.0, 20
    res = ctx.run_grid(resonance_task, [{"v_star": float(v), "Omega": float(o), "t_star": t_star, "n": n}
                                        for v in speeds for o in omegas], "resonance_map").table
    return {"v_star": res["v_star"].to_numpy(), "Omega": res["Omega"].to_numpy(),
            "amp_x25_star": res["amp25"].to_numpy(), "amp_x50_star": res["amp50"].to_numpy(),
            "growth_x50": res["growth50"].to_numpy()}


def resonance_map_claims(t):
    out = {}
    worst = 0.0
    for vs in np.unique(t["v_star"]):
        sel = t["v_star"] == vs
        om, a = t["Omega"][sel], t["amp_x25_star"][sel]
        w1 = np.pi * (1 - vs**2)
        near = np.abs(om - w1) < 0.5 * w1
        peak = float(om[near][np.argmax(a[near])])
        out[f"ridge1@{vs}"] = peak
        worst = max(worst, abs(peak - w1))
        for (o, v) in THESIS_UNSTABLE:
            if abs(v - vs) < 1e-9:
                j = np.argmin(np.abs(om - o))
                out[f"amp_thesis_pair@{o},{v}"] = float(a[j])
                out[f"amp_at_ridge@{v}"] = float(a[near].max())
    out["ridge1_max_abs_dev_from_omega1"] = worst
    out["omega_step"] = float(np.min(np.diff(np.unique(t["Omega"]))))
    return out


def resonance_map_findings(n):
    speeds = sorted(float(k.split("@")[1]) for k in n if k.startswith("ridge1@"))
    lines = [f"Largest |w*| at x* = 0.25 over the run, on a grid of Omega (step {n['omega_step']:.2g}) and v*: the first "
             f"resonance ridge (the Omega of largest response within +-50 % of omega_1) lies within "
             f"{n['ridge1_max_abs_dev_from_omega1']:.2f} of omega_1 = pi (1 - v*^2) at every speed; further ridges "
             f"follow omega_k = k omega_1 (white lines).",
             "| v* | ridge Omega | omega_1 |", "|---|---|---|"]
    lines += [f"| {v} | {n[f'ridge1@{v}']:.2f} | {np.pi * (1 - v * v):.2f} |" for v in speeds]
    pairs = [k for k in n if k.startswith("amp_thesis_pair@")]
    for k in sorted(pairs):
        o, v = k.split("@")[1].split(",")
        lines.append(f"At the thesis's unstable pair Omega = {o}, v* = {v}: |w*| = {n[k]:.3f}, against "
                     f"{n[f'amp_at_ridge@{v}']:.3f} on the resonance ridge of that speed.")
    return lines


def resonance_map_plot(t, path, title):
    fig, ax = common.figure(1, 1, height=4.0, width=7.5)
    oms, vs = np.unique(t["Omega"]), np.unique(t["v_star"])
    grid = np.full((len(vs), len(oms)), np.nan)
    for o, v, a in zip(t["Omega"], t["v_star"], t["amp_x25_star"]):
        grid[np.searchsorted(vs, v), np.searchsorted(oms, o)] = a
    m = ax[0, 0].pcolormesh(oms, vs, np.log10(grid), shading="nearest", cmap="viridis")
    fig.colorbar(m, ax=ax[0, 0], label="log10 max |w*(0.25)| (1)")
    v = np.linspace(0, vs.max(), 100)
    for k in (1, 2, 3):
        ax[0, 0].plot(k * np.pi * (1 - v**2), v, "w--", lw=0.8)
    for o, vv in THESIS_UNSTABLE:
        ax[0, 0].plot(o, vv, "rx", ms=8, mew=2)
    ax[0, 0].set_xlim(oms.min(), oms.max())
    ax[0, 0].set_xlabel("Omega (excitation, t* units) (1)")
    ax[0, 0].set_ylabel("v* (1)")
    ax[0, 0].set_title("white: omega_k = k pi (1 - v*^2); red x: the thesis's 'unstable' pairs")
    common.save(fig, path, title)


add(id="resonance_map", title="Resonance map: response amplitude over excitation frequency and speed",
    thesis="Figs. 3.17-3.26 (the claim of section 3.2.3.1)", scenario="one_span isolated string as `excitation`, "
    "n = 20, Omega = 0.2 ... 6.0 step 0.1, v* = 0 ... 0.9 step 0.1, t* = 0 ... 40; 590 runs on Dask",
    compute=resonance_map_compute, claims=resonance_map_claims, findings=resonance_map_findings,
    plot=resonance_map_plot, grid=True)
