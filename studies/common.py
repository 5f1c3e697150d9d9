"""What every study shares: the web's constants from the FMU, the closed-form
string theory (docs/contracts/MODEL.md §4, §10), spectra, CSV tables with
units in their column names, the figure style, and the study record that
the gallery (studies/gallery.py) is written from.

Column names carry their unit after the last underscore (`t_s`, `T_N`,
`f1_Hz`, `w_50_m`); dimensionless columns have none (`v_star`, `Omega`).
"""

from __future__ import annotations

import json
import math
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from . import fmu

ROOT = fmu.ROOT
# From the wheel (fmu.IN_WHEEL): ./studies of the folder it is run in.
OUT_DIR = Path("studies").resolve() if fmu.IN_WHEEL else ROOT / "docs" / "studies"
DPI = 100


# -- the web and the string theory -------------------------------------------------
def web(machine: str) -> dict:
    """Web constants from the FMU's start values: m (kg/m), EA (N), T (N), c (m/s)."""
    s = lambda n: fmu.start_value(machine, n)  # noqa: E731
    area = s("web.b") * s("web.h")
    m = s("web.rho") * area
    T = s("T_init")
    return {"m": m, "EA": s("web.E") * area, "T": T, "c": math.sqrt(T / m), "L1": s("span[1].L")}


def wave_speed(m: float, T: float) -> float:
    return math.sqrt(T / m)


def string_frequency(k: int, c: float, L: float, v_star: float) -> float:
    """Wickert & Mote (1990), fixed ends: f_k = k*c/(2L)*(1 - v*^2) Hz (MODEL.md §4)."""
    return k * c / (2.0 * L) * max(1.0 - v_star**2, 0.0)


def string_mode(k: int, v_star: float, x: np.ndarray) -> np.ndarray:
    """Complex mode shape phi_k(x*) = exp(i k pi v* x*) sin(k pi x*) (MODEL.md §10)."""
    return np.exp(1j * k * math.pi * v_star * x) * np.sin(k * math.pi * x)


def wickert_mote_series(v_star: float, x: float, t_star: np.ndarray, b, modes: int, a=None,
                        quad_points: int = 4001) -> np.ndarray:
    """The modal solution of MODEL.md §10 (dimensionless: x, t scaled by L and L/c)
    for initial displacement a(x) and velocity b(x), summed over `modes` modes."""
    xs = np.linspace(0.0, 1.0, quad_points)
    bx = b(xs)
    ax_d = np.gradient(a(xs), xs) if a is not None else np.zeros_like(xs)
    w = np.zeros_like(t_star, dtype=float)
    g = 1.0 - v_star**2
    for k in range(1, modes + 1):
        phi = string_mode(k, v_star, xs)
        dphi = np.gradient(phi, xs)
        om = k * math.pi * g
        ck = (np.trapezoid(np.conj(1j * om * phi) * bx, xs) + g * np.trapezoid(np.conj(dphi) * ax_d, xs)) / (k**2 * math.pi**2 * g)
        w += 2.0 * np.real(ck * string_mode(k, v_star, np.array([x]))[0] * np.exp(1j * om * t_star))
    return w


# -- spectra -----------------------------------------------------------------------
def spectrum(t: np.ndarray, y: np.ndarray, pad: int = 16) -> tuple[np.ndarray, np.ndarray]:
    """One-sided amplitude spectrum (same unit as y) of a uniformly sampled
    signal: mean removed, Hann window, zero-padded `pad` times so that a peak's
    position can be read between the bins."""
    y = np.asarray(y, float) - np.mean(y)
    dt = float(t[1] - t[0])
    win = np.hanning(len(y))
    nfft = int(2 ** math.ceil(math.log2(len(y) * pad)))
    amp = np.abs(np.fft.rfft(y * win, nfft)) * 2.0 / win.sum()
    return np.fft.rfftfreq(nfft, dt), amp


def peaks(f: np.ndarray, a: np.ndarray, count: int, fmin: float = 0.0, rel: float = 0.02) -> list[float]:
    """The `count` lowest local maxima above `fmin` whose amplitude exceeds `rel`
    of the largest one, each refined by a parabola through its three samples."""
    sel = f >= fmin
    top = a[sel].max() if sel.any() else 0.0
    out = []
    for i in range(1, len(a) - 1):
        if f[i] < fmin or a[i] < rel * top or not (a[i] > a[i - 1] and a[i] >= a[i + 1]):
            continue
        y0, y1, y2 = a[i - 1], a[i], a[i + 1]
        den = y0 - 2 * y1 + y2
        shift = 0.5 * (y0 - y2) / den if den != 0 else 0.0
        out.append(float(f[i] + shift * (f[1] - f[0])))
        if len(out) == count:
            break
    return out


def peak_near(f: np.ndarray, a: np.ndarray, f0: float, width: float = 0.25) -> float:
    """The largest spectral peak within +-width*f0 of f0, refined by a parabola."""
    sel = np.where((f > f0 * (1 - width)) & (f < f0 * (1 + width)))[0]
    i = sel[np.argmax(a[sel])]
    y0, y1, y2 = a[i - 1], a[i], a[i + 1]
    den = y0 - 2 * y1 + y2
    return float(f[i] + (0.5 * (y0 - y2) / den if den != 0 else 0.0) * (f[1] - f[0]))


# -- tables ------------------------------------------------------------------------
def write_csv(path: Path, columns: dict[str, np.ndarray], fmt: str = "%.7g") -> None:
    """One column per name (unit in the name), equal lengths."""
    names = list(columns)
    data = np.column_stack([np.asarray(columns[n], float) for n in names])
    path.parent.mkdir(parents=True, exist_ok=True)
    np.savetxt(path, data, delimiter=",", header=",".join(names), comments="", fmt=fmt)


def read_csv(path: Path) -> dict[str, np.ndarray]:
    with open(path) as f:
        header = f.readline().strip().split(",")
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    return {h: data[:, i] for i, h in enumerate(header)}


def stack_runs(runs: list[tuple[dict, dict]]) -> dict[str, np.ndarray]:
    """Long table from (case columns, data columns) pairs: the case values repeated per row."""
    out: dict[str, list] = {}
    for case, data in runs:
        n = len(next(iter(data.values())))
        for k, v in case.items():
            out.setdefault(k, []).append(np.full(n, float(v)))
        for k, v in data.items():
            out.setdefault(k, []).append(np.asarray(v, float))
    return {k: np.concatenate(v) for k, v in out.items()}


# -- figures -----------------------------------------------------------------------
def figure(rows: int, cols: int = 1, height: float = 2.4, width: float = 8.0, **kw):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    plt.rcParams.update({"font.size": 8, "axes.titlesize": 9, "legend.fontsize": 7, "lines.linewidth": 0.9})
    fig, axes = plt.subplots(rows, cols, figsize=(width, height * rows), squeeze=False, **kw)
    for ax in axes.flat:
        ax.grid(alpha=0.3)
    return fig, axes


def save(fig, path: Path, title: str) -> None:
    import matplotlib.pyplot as plt

    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    # A 128-colour palette keeps the PNGs small (lines on white need no more).
    import io

    from PIL import Image

    buf = io.BytesIO()
    fig.savefig(buf, dpi=DPI, format="png")
    plt.close(fig)
    buf.seek(0)
    Image.open(buf).convert("RGB").quantize(128).save(path, optimize=True)


# -- the study record --------------------------------------------------------------
@dataclass
class Study:
    """What a study leaves for the gallery: its id, the thesis figures it
    stands for, the scenario in one line, its findings (Markdown, numbers
    included) and the key numbers the tests check against the CSV."""

    id: str
    title: str
    thesis: str
    scenario: str
    findings: list[str] = field(default_factory=list)
    numbers: dict = field(default_factory=dict)
    seconds: float = 0.0
    cpu_seconds: float = 0.0
    extra_images: list[str] = field(default_factory=list)

    def write(self, out_dir: Path) -> None:
        meta = out_dir / "meta"
        meta.mkdir(parents=True, exist_ok=True)
        (meta / f"{self.id}.json").write_text(json.dumps(self.__dict__, indent=1, default=float) + "\n")


class Timer:
    """Wall time, and CPU time of this process plus that of the sweep's workers:
    on a shared machine the CPU time is the honest measure of a study's cost."""

    def __init__(self, sweep=None):
        self.sweep = sweep

    def _cpu(self):
        extra = self.sweep.worker_cpu_seconds() if self.sweep is not None else 0.0
        return time.process_time() + extra

    def __enter__(self):
        self.t0, self.c0 = time.perf_counter(), self._cpu()
        return self

    def __exit__(self, *exc):
        self.seconds = time.perf_counter() - self.t0
        self.cpu_seconds = self._cpu() - self.c0


def fmt(x: float, digits: int = 3) -> str:
    return f"{x:.{digits}g}"
