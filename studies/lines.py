"""Real lines (docs/contracts/MODEL.md §11-16): the dancer presets
`dancer_line` (a linear dancer hanging on a vertical guide, 180 degree wrap)
and `pendulum_dancer` (the roll on a 0.3 m arm), and variants of them packed
by studies/line_machines.py: the dancer's natural frequency against the
formula of §13, a line-speed ramp with the dancer and with it locked, the
linearised plant's Bode plots, and the transverse vibration a dancer's
motion excites where its path has a component normal to the spans.

The dancer's spans are span[2] (idler1 to the dancer) and span[3] (the
dancer to idler2). Loads are set as inputs from the holding load of §13
worked out here (line_machines.holding_load): the FMU's input start is the
preset's holding load, so a run that changes M, gravity, q_init or a roll's
place sets the load itself.
"""

from __future__ import annotations

import math

import numpy as np

from . import common, fmu
from . import line_machines as lm
from .registry import add

LINE, PEND = "dancer_line", "pendulum_dancer"
SPANS = (1, 2, 3, 4)


def _by(t, key):
    for val in np.unique(t[key]):
        sel = t[key] == val
        yield float(val), {k: v[sel] for k, v in t.items()}


def web_EA(machine: str = LINE) -> float:
    w = lm.preset(machine)["web"]
    return w["E"] * w["h"] * w["b"]


def zero_crossing_frequency(t: np.ndarray, y: np.ndarray) -> float:
    """Mean frequency from the upward crossings of the signal's mid-level
    ((max + min)/2: an undamped oscillation about its equilibrium), each
    located by linear interpolation."""
    y = np.asarray(y, float) - 0.5 * (np.max(y) + np.min(y))
    k = np.where((y[:-1] < 0) & (y[1:] >= 0))[0]
    tc = t[k] - y[k] * (t[k + 1] - t[k]) / (y[k + 1] - y[k])
    return float((len(tc) - 1) / (tc[-1] - tc[0])) if len(tc) > 1 else float("nan")


# -- dancer_frequency: MODEL.md §13's frequency check through the FMU ---------------------
MASSES = [1.0, 2.0, 5.0, 10.0]
LENGTHS = [0.6, 0.4, 0.2]  # the dancer's spans, set by the dancer's y (idlers at y = 0.6)
FREQ_PERIODS = 40
STEP_N = 1.0  # the loading step that starts the free oscillation


def frequency_formula(M: float, L: float, k_d: float = 0.0) -> tuple[float, list[float]]:
    """sqrt((k_d + sum_i EA*(dL_i/dq)^2/L_i)/M)/(2*pi), dL_i/dq from the geometry."""
    d = lm.preset(LINE)
    over = {"dancer.y": 0.6 - L}
    dLdq = lm.stretch_per_q(d, over)
    Ls = lm.span_lengths(d, over)
    k = k_d + sum(web_EA() * dLdq[i] ** 2 / Ls[i] for i in (1, 2))
    return math.sqrt(k / M) / (2 * math.pi), [dLdq[1], dLdq[2]]


def frequency_task(M: float, L: float, periods: int) -> dict:
    """A free oscillation of the dancer with every other roll held (idlers
    driven, speed regulation at v_ref = 0), no damping (c_d = 0, web.D = 0:
    the formula is the undamped one), started by a step of dancer.F."""
    machine = lm.held(LINE)
    d = lm.preset(LINE)
    f_th, dLdq = frequency_formula(M, L)
    T0 = fmu.start_value(LINE, "T_init")
    params = {**lm.length_params(d, {"dancer.y": 0.6 - L}), "dancer.M": M, "dancer.c_d": 0.0, "web.D": 0.0,
              "gravity": False, "control_mode": 1, "v0": 0.0, "n": 4}
    hold = lm.holding_load(d, {"dancer.y": 0.6 - L}, T0, gravity=False)
    # 80 samples a period: at 40 the zero crossings' linear interpolation reads 5e-6 low.
    dt = 1.0 / (80 * f_th)
    r = fmu.simulate(machine, params, stop=periods / f_th, dt=dt, outputs=["span[2].T", "span[3].T", "dancer.q"],
                     inputs={"v_ref": fmu.const(0.0), "dancer.F": fmu.const(hold + STEP_N)})
    f, a = common.spectrum(r.time, r["span[2].T"])
    sel = f > 0.2 * f_th
    return {"f_formula_Hz": f_th, "f_zero_crossings_Hz": zero_crossing_frequency(r.time, r["span[2].T"]),
            "f_fft_Hz": common.peak_near(f, a, float(f[sel][np.argmax(a[sel])]), 0.1),
            "dL2_dq": dLdq[0], "dL3_dq": dLdq[1], "T2_amp_N": float(np.ptp(r["span[2].T"]) / 2),
            "T3_amp_N": float(np.ptp(r["span[3].T"]) / 2), "q_amp_m": float(np.ptp(r["dancer.q"]) / 2),
            "F_hold_N": hold}


def frequency_compute(ctx):
    Ms = [1.0, 10.0] if ctx.quick else MASSES
    Ls = [0.6, 0.2] if ctx.quick else LENGTHS
    lm.held(LINE)  # packed once, before the workers open it
    res = ctx.run_grid(frequency_task, [{"M": M, "L": L, "periods": 12 if ctx.quick else FREQ_PERIODS}
                                        for M in Ms for L in Ls], "dancer_frequency").table
    out = {"M_kg": res["M"].to_numpy(float), "L_m": res["L"].to_numpy(float)}
    for k in ("f_formula_Hz", "f_zero_crossings_Hz", "f_fft_Hz", "dL2_dq", "dL3_dq", "T2_amp_N", "T3_amp_N",
              "q_amp_m", "F_hold_N"):
        out[k] = res[k].to_numpy(float)
    return out


def frequency_claims(t):
    rel = t["f_zero_crossings_Hz"] / t["f_formula_Hz"] - 1
    rel_fft = t["f_fft_Hz"] / t["f_formula_Hz"] - 1
    i = int(np.argmax(np.abs(rel)))
    return {"max_rel_zero_crossings": float(np.max(np.abs(rel))), "max_rel_fft": float(np.max(np.abs(rel_fft))),
            "mean_rel_zero_crossings": float(np.mean(rel)),
            "worst_M_kg": float(t["M_kg"][i]), "worst_L_m": float(t["L_m"][i]),
            "f_min_Hz": float(t["f_formula_Hz"].min()), "f_max_Hz": float(t["f_formula_Hz"].max()),
            "dL_dq_max_dev": float(max(np.max(np.abs(t["dL2_dq"] - 1)), np.max(np.abs(t["dL3_dq"] - 1)))),
            "T_amp_sym_rel": float(np.max(np.abs(t["T2_amp_N"] / t["T3_amp_N"] - 1))),
            "q_amp_max_m": float(t["q_amp_m"].max())}


def _off(x: float) -> str:
    return "exactly" if x == 0 else f"to {x:.0e}"


def frequency_findings(n):
    return [
        f"The dancer's free oscillation (every other roll held, no damping) against "
        f"f = sqrt((k_d + sum_i EA*(dL_i/dq)^2/L_i)/M)/(2*pi) of MODEL.md §13, EA = E*h*b, k_d = 0, "
        f"{n['f_min_Hz']:.0f} to {n['f_max_Hz']:.0f} Hz over M = 1-10 kg and L = 0.2-0.6 m: the worst relative "
        f"difference is {n['max_rel_zero_crossings']:.1e} (zero crossings of span[2].T; at M = {n['worst_M_kg']:g} kg, "
        f"L = {n['worst_L_m']:g} m), {n['max_rel_fft']:.1e} from the spectrum's peak; the contract asks for 1 %. "
        f"The FMU is below the formula by {-n['mean_rel_zero_crossings']:.2e} on average, alike at every M and L: "
        f"T/(2*EA) = {fmu.start_value(LINE, 'T_init') / (2 * web_EA()):.2e}, the span equation of MODEL.md §12 "
        f"stretching with EA - T~ where the formula has EA (T/L and T/EA neglected).",
        f"dL_i/dq from the geometry is 1 for both spans ({_off(n['dL_dq_max_dev'])}: the vertical 180 degree wrap); "
        f"both spans carry the same oscillation (amplitudes equal, {_off(n['T_amp_sym_rel'])}), the dancer's "
        f"amplitude is at most {1e6 * n['q_amp_max_m']:.2f} µm for the {STEP_N:g} N loading step: the steel web "
        f"makes the dancer a stiff spring (EA/L ~ 5e6 N/m per span).",
    ]


def frequency_plot(t, path, title):
    fig, ax = common.figure(1, 2, height=3.2, width=10.0)
    for L, r in _by(t, "L_m"):
        line, = ax[0, 0].plot(r["M_kg"], r["f_formula_Hz"], "-", label=f"formula, L = {L:g} m")
        ax[0, 0].plot(r["M_kg"], r["f_zero_crossings_Hz"], "o", ms=4, color=line.get_color(),
                      label=f"FMU, L = {L:g} m")
        ax[0, 1].plot(r["M_kg"], r["f_zero_crossings_Hz"] / r["f_formula_Hz"] - 1, "o-", ms=3,
                      color=line.get_color(), label=f"zero crossings, L = {L:g} m")
        ax[0, 1].plot(r["M_kg"], r["f_fft_Hz"] / r["f_formula_Hz"] - 1, "x--", ms=3, color=line.get_color(),
                      label=f"spectrum, L = {L:g} m")
    ax[0, 0].set_xscale("log")
    ax[0, 0].set_yscale("log")
    ax[0, 0].set_xlabel("dancer mass M (kg)")
    ax[0, 0].set_ylabel("natural frequency (Hz)")
    ax[0, 0].legend(ncol=2)
    ax[0, 1].set_xscale("log")
    ax[0, 1].set_xlabel("dancer mass M (kg)")
    ax[0, 1].set_ylabel("measured / formula - 1")
    ax[0, 1].legend(ncol=2)
    common.save(fig, path, title)


add(id="dancer_frequency", title="The dancer's natural frequency: free oscillation through the FMU against the formula",
    thesis="MODEL.md §13 (beyond the thesis)",
    scenario="dancer_line with idler1, idler2 driven and held (control_mode = 1, v_ref = 0, v0 = 0), gravity off, "
    "c_d = 0, web.D = 0, n = 4; dancer.M = 1, 2, 5, 10 kg; the dancer's y moved so that both its spans are "
    "0.6, 0.4, 0.2 m; a 1 N step of dancer.F over the holding load; 40 periods at 80 samples a period; "
    "sweep on Dask",
    compute=frequency_compute, claims=frequency_claims, findings=frequency_findings, plot=frequency_plot, grid=True)


# -- dancer_speed_step: a line-speed ramp with the dancer and with it locked --------------
V1, T_RAMP, T_START, STEP_STOP = 1.0, 0.1, 0.05, 1.0


def ramp(v1: float, t0: float, tr: float) -> fmu.InputFn:
    """0 until t0, then v1 reached at t0 + tr along a straight line, with its rate."""
    def f(t):
        if t < t0:
            return 0.0, 0.0
        if t < t0 + tr:
            return v1 * (t - t0) / tr, v1 / tr
        return v1, 0.0
    return f


def speed_step_compute(ctx):
    stop = 0.4 if ctx.quick else STEP_STOP
    rows = []
    for dancer, machine in ((1, LINE), (0, lm.locked(LINE))):
        outs = [f"span[{i}].T" for i in SPANS] + ["span[1].v"] + (["dancer.q"] if dancer else [])
        r = fmu.simulate(machine, {"control_mode": 1, "v0": 0.0, "n": 4}, stop=stop, dt=1e-3, outputs=outs,
                         inputs={"v_ref": ramp(V1, T_START, T_RAMP)})
        cols = {"t_s": r.time, "v_m_s": r["span[1].v"], **{f"T{i}_N": r[f"span[{i}].T"] for i in SPANS},
                "q_m": r["dancer.q"] if dancer else np.zeros_like(r.time)}
        rows.append(({"dancer": dancer}, cols))
    return common.stack_runs(rows)


def speed_step_claims(t):
    out = {}
    T0 = float(t["T2_N"][0])
    for dancer, r in _by(t, "dancer"):
        tag = "dancer" if dancer else "locked"
        after = r["t_s"] >= T_START + T_RAMP + 0.2
        for i in SPANS:
            out[f"{tag}_T{i}_peak_dev_N"] = float(np.max(np.abs(r[f"T{i}_N"] - T0)))
        mean = 0.5 * (r["T2_N"] + r["T3_N"])
        out[f"{tag}_T23_mean_peak_dev_N"] = float(np.max(np.abs(mean - T0)))
        out[f"{tag}_T23_mean_end_dev_N"] = float(abs(mean[-1] - T0))
        out[f"{tag}_T2_after_dev_N"] = float(np.max(np.abs(r["T2_N"][after] - T0)))
        out[f"{tag}_q_range_m"] = float(np.ptp(r["q_m"]))
        out[f"{tag}_v_end_m_s"] = float(r["v_m_s"][-1])
    # The CSV's 7 digits resolve 1.5e-5 N at 30 N: a smaller deviation counts as that.
    for k in ("T2_peak_dev_N", "T3_peak_dev_N", "T23_mean_peak_dev_N", "T23_mean_end_dev_N", "T2_after_dev_N"):
        out[f"attenuation_{k[:-2]}"] = out[f"locked_{k}"] / max(out[f"dancer_{k}"], 1.5e-5)
    return out


def _jar2(name: str) -> float:
    r = lm.roll(lm.preset(LINE), name)
    return r["J_roll"] * (V1 / T_RAMP) / r["R0"] ** 2


def _within(x: float) -> str:
    return "within the CSV's 1.5e-5 N" if x < 1.5e-5 else f"{x:.1e} N"


def speed_step_findings(n):
    return [
        f"A ramp of v_ref from 0 to {V1:g} m/s in {T_RAMP:g} s under speed regulation: the peak tension disturbance "
        f"in the dancer's spans is {n['dancer_T2_peak_dev_N']:.2f} N (span[2]) and {n['dancer_T3_peak_dev_N']:.2f} N "
        f"(span[3]) with the dancer, {n['locked_T2_peak_dev_N']:.2f} and {n['locked_T3_peak_dev_N']:.2f} N with it "
        f"locked: attenuation factor {n['attenuation_T2_peak_dev']:.3f} and {n['attenuation_T3_peak_dev']:.3f}, "
        f"i.e. none. These peaks are the tension differences that accelerate the rolls, J*a/R^2 across each "
        f"({_jar2('idler1'):.1f} N across an idler, {_jar2('dancer'):.1f} N across the dancer roll at "
        f"{V1 / T_RAMP:g} m/s²), with the axial ringing at the ramp's corners, which a dancer cannot take away; "
        f"the mean of its two spans, which it does set, departs by {n['dancer_T23_mean_peak_dev_N']:.2f} N with it "
        f"and {n['locked_T23_mean_peak_dev_N']:.2f} N without (factor {n['attenuation_T23_mean_peak_dev']:.0f}).",
        f"After the ramp (from {T_START + T_RAMP + 0.2:g} s) the dancer holds its spans at the tension its load "
        f"sets: span[2] stays within {n['dancer_T2_after_dev_N']:.3f} N of the start with it, "
        f"{n['locked_T2_after_dev_N']:.2f} N locked (factor {n['attenuation_T2_after_dev']:.0f}; the mean of "
        f"span[2] and span[3] ends {_within(n['dancer_T23_mean_end_dev_N'])} of the start, against "
        f"{n['locked_T23_mean_end_dev_N']:.2f} N). It moves by only {1e6 * n['dancer_q_range_m']:.2f} µm doing so: "
        f"with both winders held to the same speed the web length between them is fixed, and the steel web's "
        f"stretch is all there is to absorb.",
    ]


def speed_step_plot(t, path, title):
    fig, ax = common.figure(2, 2, height=2.5, width=10.0)
    for dancer, r in _by(t, "dancer"):
        tag, ls = ("with dancer", "-") if dancer else ("dancer locked", "--")
        ts = r["t_s"]
        ax[0, 0].plot(ts, r["T2_N"], "C0" + ls, label=f"span[2].T, {tag}")
        ax[0, 0].plot(ts, r["T3_N"], "C1" + ls, label=f"span[3].T, {tag}")
        ax[0, 1].plot(ts, 0.5 * (r["T2_N"] + r["T3_N"]), "C2" + ls, label=f"(T2 + T3)/2, {tag}")
        ax[1, 0].plot(ts, r["T1_N"], "C3" + ls, label=f"span[1].T, {tag}")
        ax[1, 0].plot(ts, r["T4_N"], "C4" + ls, label=f"span[4].T, {tag}")
        if dancer:
            ax[1, 1].plot(ts, 1e6 * r["q_m"], "C5", label="dancer.q")
            a2 = ax[1, 1].twinx()
            a2.plot(ts, r["v_m_s"], "C2", label="span[1].v")
            a2.set_ylabel("web speed (m/s)", color="C2")
    for a, yl in zip(ax.flat, ["tension (N)", "mean of the dancer's spans (N)", "tension (N)", "dancer.q (µm)"]):
        a.set_xlabel("time (s)")
        a.set_ylabel(yl)
        a.legend(fontsize=6)
    common.save(fig, path, title)


add(id="dancer_speed_step", title="A line-speed ramp on dancer_line: the dancer's spans with the dancer and locked",
    thesis="MODEL.md §13 (beyond the thesis)",
    scenario=f"dancer_line, control_mode = 1, v0 = 0, n = 4; v_ref ramps from 0 to {V1:g} m/s over {T_RAMP:g} s "
    f"from t = {T_START:g} s (with its rate); the same with the dancer locked (an idler at its place, "
    f"dancer_line_locked)",
    compute=speed_step_compute, claims=speed_step_claims, findings=speed_step_findings, plot=speed_step_plot)


# -- dancer_bode: the linearised plant, from the loading force and a motor torque ---------
BODE_V0 = 1.0
BODE_OUT = ["span[1].T", "span[2].T"]


def bode_compute(ctx):
    f = np.logspace(-2, math.log10(2000.0), 60 if ctx.quick else 400)
    out = {"f_Hz": f}
    params = {"control_mode": 0, "v0": BODE_V0}
    for tag, machine, inputs in (("dancer", LINE, ["dancer.F", "rewinder.tau"]),
                                 ("locked", lm.locked(LINE), ["rewinder.tau"])):
        lin = fmu.linearise(machine, params, inputs, BODE_OUT)
        G = lin.response(f)
        lam = np.linalg.eigvals(lin.A)
        worst = lam[np.argmax(lam.real)]
        out[f"max_re_pole_{tag}_1/s"] = np.full(len(f), worst.real)
        out[f"max_re_pole_freq_{tag}_Hz"] = np.full(len(f), abs(worst.imag) / (2 * math.pi))
        for j, u in enumerate(inputs):
            src, unit = ("F", "N/N") if u == "dancer.F" else ("tau", "N/Nm")
            for i, y in enumerate(BODE_OUT):
                key = f"{src}_T{y[5]}_{tag}"
                out[f"mag_{key}_{unit}"] = np.abs(G[:, i, j])
                out[f"phase_{key}_deg"] = np.degrees(np.unwrap(np.angle(G[:, i, j])))
    return out


def bode_claims(t):
    f = t["f_Hz"]
    at = lambda key, fr: float(np.exp(np.interp(math.log(fr), np.log(f), np.log(t[key]))))  # noqa: E731
    out = {"max_re_pole_dancer": float(t["max_re_pole_dancer_1/s"][0]),
           "max_re_pole_locked": float(t["max_re_pole_locked_1/s"][0]),
           "max_re_pole_freq_Hz": float(t["max_re_pole_freq_dancer_Hz"][0])}
    for fr in (0.1, 1.0, 10.0, 100.0):
        for k in ("T1", "T2"):
            d, lk = at(f"mag_tau_{k}_dancer_N/Nm", fr), at(f"mag_tau_{k}_locked_N/Nm", fr)
            out[f"tau_{k}_dancer@{fr:g}"], out[f"tau_{k}_locked@{fr:g}"] = d, lk
            out[f"attenuation_tau_{k}@{fr:g}"] = lk / d
            out[f"F_{k}@{fr:g}"] = at(f"mag_F_{k}_dancer_N/N", fr)
    hi = f > 50
    for key, name in (("mag_tau_T2_locked_N/Nm", "peak_locked"), ("mag_F_T2_dancer_N/N", "peak_F_dancer"),
                      ("mag_tau_T2_dancer_N/Nm", "peak_tau_dancer")):
        i = int(np.argmax(np.where(hi, t[key], 0)))
        out[f"{name}_Hz"], out[f"{name}_mag"] = float(f[i]), float(t[key][i])
    lo = f < 1
    out["lowpeak_locked_Hz"] = float(f[lo][np.argmax(t["mag_tau_T2_locked_N/Nm"][lo])])
    out["lowpeak_dancer_Hz"] = float(f[lo][np.argmax(t["mag_tau_T2_dancer_N/Nm"][lo])])
    out["notch_F_Hz"] = float(f[lo][np.argmin(t["mag_F_T2_dancer_N/N"][lo])])
    band = (f >= 1) & (f <= 30)
    out["attenuation_tau_T2_min_1_30Hz"] = float(np.min(t["mag_tau_T2_locked_N/Nm"][band]
                                                        / t["mag_tau_T2_dancer_N/Nm"][band]))
    return out


def bode_findings(n):
    d = lm.preset(LINE)
    R = lm.roll(d, "rewinder")["R0"]
    w = d["web"]
    f1 = math.sqrt(d["parameters"]["T_init"] / (w["rho"] * w["b"] * w["h"])) / (2 * lm.span_lengths(d)[1])
    return [
        f"Linearised at steady running ({BODE_V0:g} m/s, 30 N, torque mode) from the Model Exchange FMU's exact "
        f"directional derivatives. Rewinder torque to span[2].T (the dancer's first span): locked, the line is "
        f"stiff and the gain is flat, {n['tau_T2_locked@1']:.1f} 1/m at 1 Hz and {n['tau_T2_locked@10']:.1f} at "
        f"10 Hz (about 1/R = {1 / R:.0f} 1/m, the torque's tension at the rewinder's radius: docs/linearisation.md's "
        f"low band), up to the axial resonance at {n['peak_locked_Hz']:.0f} Hz ({n['peak_locked_mag']:.0f} 1/m). "
        f"With the dancer: {n['tau_T2_dancer@1']:.1f} 1/m at 1 Hz, {n['tau_T2_dancer@10']:.2f} at 10 Hz, "
        f"{n['tau_T2_dancer@100']:.2f} at 100 Hz: attenuation {n['attenuation_tau_T2@1']:.1f}, "
        f"{n['attenuation_tau_T2@10']:.1f} and {n['attenuation_tau_T2@100']:.0f}, at least "
        f"{n['attenuation_tau_T2_min_1_30Hz']:.1f} over 1-30 Hz; span[1].T alike "
        f"({n['tau_T1_dancer@10']:.2f} against {n['tau_T1_locked@10']:.1f} 1/m at 10 Hz). Above, the dancer's "
        f"resonance with the free rolls at {n['peak_tau_dancer_Hz']:.0f} Hz. At 0.1 Hz and below the two curves "
        f"meet ({n['tau_T2_dancer@0.1']:.1f} and {n['tau_T2_locked@0.1']:.1f} 1/m), both with a low peak near "
        f"{n['lowpeak_locked_Hz']:.3f} Hz: in torque mode the winders' torques, not the dancer, hold the tension "
        f"there.",
        f"Loading force to tension: {n['F_T2@1']:.3f} N/N at 1 Hz, {n['F_T2@10']:.3f} at 10 Hz, "
        f"{n['F_T2@100']:.3f} at 100 Hz (the static T = F/2 of MODEL.md §13 is 0.5), a peak at the dancer's "
        f"resonance ({n['peak_F_dancer_Hz']:.0f} Hz, {n['peak_F_dancer_mag']:.1f} N/N); below 1 Hz it falls, to a "
        f"notch at {n['notch_F_Hz']:.3f} Hz: in torque mode a slow load moves the dancer and the winders instead "
        f"of the tension. The largest real part among the poles is {n['max_re_pole_dancer']:.1e} 1/s with the "
        f"dancer and {n['max_re_pole_locked']:.1e} locked, a pair at {n['max_re_pole_freq_Hz']:.2f} Hz: the first "
        f"string mode of the dancer's spans (sqrt(T/m)/(2L) = {f1:.2f} Hz at rest), growing slightly at 1 m/s.",
    ]


def bode_plot(t, path, title):
    fig, ax = common.figure(2, 2, height=2.8, width=11.0, sharex=True)
    f = t["f_Hz"]
    for k, c in (("T1", "C0"), ("T2", "C1")):
        ax[0, 0].loglog(f, t[f"mag_tau_{k}_dancer_N/Nm"], c, label=f"span[{k[1]}].T, with dancer")
        ax[0, 0].loglog(f, t[f"mag_tau_{k}_locked_N/Nm"], c + "--", label=f"span[{k[1]}].T, dancer locked")
        ax[1, 0].semilogx(f, t[f"phase_tau_{k}_dancer_deg"], c)
        ax[1, 0].semilogx(f, t[f"phase_tau_{k}_locked_deg"], c + "--")
        ax[0, 1].loglog(f, t[f"mag_F_{k}_dancer_N/N"], c, label=f"span[{k[1]}].T")
        ax[1, 1].semilogx(f, t[f"phase_F_{k}_dancer_deg"], c)
    ax[0, 0].set_title("from rewinder.tau")
    ax[0, 1].set_title("from dancer.F")
    ax[0, 0].set_ylabel("|T / tau| (1/m)")
    ax[0, 1].set_ylabel("|T / F| (N/N)")
    for a in ax[1]:
        a.set_ylabel("phase (deg)")
        a.set_xlabel("frequency (Hz)")
    for a in ax[0]:
        a.legend(fontsize=6)
    common.save(fig, path, title)


add(id="dancer_bode", title="Bode plots of span tension from the dancer's load and from the rewinder's torque",
    thesis="MODEL.md §13 (beyond the thesis)",
    scenario=f"dancer_line and dancer_line_locked (the dancer an idler at its place), control_mode = 0, "
    f"v0 = {BODE_V0:g} m/s, T_init = 30 N, n = 50 as built; A, B, C, D from fmi2GetDirectionalDerivative at the "
    f"start state (studies/fmu.py linearise); inputs dancer.F, rewinder.tau; outputs span[1].T, span[2].T",
    compute=bode_compute, claims=bode_claims, findings=bode_findings, plot=bode_plot)


# -- dancer_vibration: the dancer's motion and the transverse vibration of its spans ------
VIB_CASES = [  # (case, machine, q_init, the roll's travel per unit q at the start)
    (0, PEND, 0.1, "pendulum, q_init = 0.1 rad"),
    (1, PEND, 0.0, "pendulum, q_init = 0"),
    (2, LINE, 0.03, "linear, q_init = 0.03 m"),
]
VIB_STEP, VIB_V0, VIB_STOP = 0.02, 1.0, 0.5
VIB_OUT = ["dancer.q", "span[2].w_50", "span[3].w_50", "span[2].w_50_rel", "span[3].w_50_rel", "span[2].T"]


def vibration_compute(ctx):
    stop = 0.2 if ctx.quick else VIB_STOP
    rows = []
    for case, machine, q0, _ in VIB_CASES:
        d = lm.preset(machine)
        over = {"dancer.q_init": q0}
        load = "dancer.tau" if machine == PEND else "dancer.F"
        hold = lm.holding_load(d, over, fmu.start_value(machine, "T_init"), gravity=True)
        r = fmu.simulate(machine, {**lm.length_params(d, over), "control_mode": 0, "v0": VIB_V0, "n": 20},
                         stop=stop, dt=5e-4, outputs=VIB_OUT, inputs={load: fmu.const(hold * (1 + VIB_STEP))})
        q = r["dancer.q"]
        # The chord's shift at mid-span from the geometry: half the end node's normal displacement (MODEL.md §12).
        shift = np.array([lm.end_normal_shift(d, over, "dancer", float(x))[1:3] for x in q[::20]])
        ts = r.time[::20]
        rows.append(({"case": case}, {
            "t_s": r.time, "q": q, "travel_m": np.array([math.dist(lm.centre(lm.roll(d, "dancer"), x),
                                                                   lm.centre(lm.roll(d, "dancer"), q0)) for x in q]),
            "w50_s2_m": r["span[2].w_50"], "w50_s3_m": r["span[3].w_50"], "w50rel_s2_m": r["span[2].w_50_rel"],
            "w50rel_s3_m": r["span[3].w_50_rel"], "T2_N": r["span[2].T"],
            "chord50_s2_m": 0.5 * np.interp(r.time, ts, shift[:, 0]),
            "chord50_s3_m": 0.5 * np.interp(r.time, ts, shift[:, 1])}))
    return common.stack_runs(rows)


def vibration_claims(t):
    out = {}
    for case, r in _by(t, "case"):
        c = int(case)
        out[f"travel_max_m@{c}"] = float(np.max(r["travel_m"]))
        for s in (2, 3):
            out[f"w50_max_m@{c},{s}"] = float(np.max(np.abs(r[f"w50_s{s}_m"])))
            out[f"w50rel_max_m@{c},{s}"] = float(np.max(np.abs(r[f"w50rel_s{s}_m"])))
            out[f"chord50_max_m@{c},{s}"] = float(np.max(np.abs(r[f"chord50_s{s}_m"])))
        out[f"w50_per_travel@{c}"] = out[f"w50_max_m@{c},2"] / out[f"travel_max_m@{c}"]
    floor = 1e-30  # a linear dancer's w is rounding; the ratio is bounded by the CSV's smallest number
    out["ratio_pend_over_linear"] = out["w50_max_m@0,2"] / max(out["w50_max_m@2,2"], floor)
    out["ratio_pend_q0_over_linear"] = out["w50_max_m@1,2"] / max(out["w50_max_m@2,2"], floor)
    out["ratio_pend_offset_over_q0"] = out["w50_max_m@0,2"] / out["w50_max_m@1,2"]
    out["chord_vs_w50_rel@0"] = out["w50_max_m@0,2"] / out["chord50_max_m@0,2"] - 1
    return out


def vibration_findings(n):
    return [
        f"A {100 * VIB_STEP:g} % step of the dancer's load over its holding value at {VIB_V0:g} m/s in torque mode: "
        f"the dancer travels (its roll's centre) {1e3 * n['travel_max_m@0']:.1f} mm (pendulum from q_init = 0.1 rad), "
        f"{1e3 * n['travel_max_m@1']:.1f} mm (pendulum from 0) and {1e3 * n['travel_max_m@2']:.1f} mm (linear) in "
        f"{VIB_STOP:g} s. Largest |span[2].w_50|: {n['w50_max_m@0,2']:.2e} m, {n['w50_max_m@1,2']:.2e} m and "
        f"{n['w50_max_m@2,2']:.1e} m: the linear dancer moves along its spans and leaves them straight (rounding); "
        f"amplitude ratio pendulum / linear {n['ratio_pend_over_linear']:.1e}, at the pendulum's rest angle "
        f"{n['ratio_pend_q0_over_linear']:.1e}; the 0.1 rad offset gives {n['ratio_pend_offset_over_q0']:.1f} times "
        f"the response from rest (the arc's normal component is first order in q away from rest, second order at it).",
        f"The response is mostly the chord following the moving end: half the end's normal displacement from the "
        f"geometry of MODEL.md §11-12 is {n['chord50_max_m@0,2']:.2e} m against w_50 = {n['w50_max_m@0,2']:.2e} m "
        f"({100 * n['chord_vs_w50_rel@0']:+.1f} %); the vibration about the chord (w_50_rel) is "
        f"{n['w50rel_max_m@0,2']:.1e} m (span[2]) and {n['w50rel_max_m@0,3']:.1e} m (span[3]), "
        f"{n['w50rel_max_m@1,2']:.1e} m from rest, {n['w50rel_max_m@2,2']:.0e} m for the linear dancer.",
    ]


def vibration_plot(t, path, title):
    fig, ax = common.figure(2, 2, height=2.5, width=10.0)
    for case, machine, q0, label in VIB_CASES:
        r = {k: v[t["case"] == case] for k, v in t.items()}
        ts = r["t_s"]
        c = f"C{case}"
        ax[0, 0].plot(ts, 1e3 * r["travel_m"], c, label=label)
        ax[0, 1].plot(ts, 1e3 * r["w50_s2_m"], c, label=f"span[2], {label}")
        ax[0, 1].plot(ts, 1e3 * r["w50_s3_m"], c + "--", label=f"span[3], {label}")
        if case == 0:
            ax[0, 1].plot(ts, 1e3 * r["chord50_s2_m"], "k:", label="half the end's normal shift (geometry)")
        ax[1, 0].plot(ts, 1e6 * r["w50rel_s2_m"], c, label=f"span[2], {label}")
        ax[1, 1].plot(ts, r["T2_N"], c, label=label)
    for a, yl in zip(ax.flat, ["dancer roll's travel (mm)", "w_50 (mm)", "w_50_rel (µm)", "span[2].T (N)"]):
        a.set_xlabel("time (s)")
        a.set_ylabel(yl)
        a.legend(fontsize=6)
    common.save(fig, path, title)


add(id="dancer_vibration", title="A dancer's motion and its spans' transverse vibration: pendulum against linear",
    thesis="MODEL.md §12-13 (beyond the thesis)",
    scenario=f"pendulum_dancer from q_init = 0.1 rad and from 0, dancer_line from q_init = 0.03 m; control_mode = 0, "
    f"v0 = {VIB_V0:g} m/s, n = 20; the dancer's load (dancer.tau, dancer.F) stepped to {1 + VIB_STEP:g} times its "
    f"holding value at t = 0; {VIB_STOP:g} s",
    compute=vibration_compute, claims=vibration_claims, findings=vibration_findings, plot=vibration_plot)
