"""The real lines' studies' machines (docs/contracts/MODEL.md §11-16): the
presets `dancer_line` and `pendulum_dancer` edited into variants (the dancer
locked as an idler, the idlers beside it driven so that speed regulation
holds them) packed as FMUs beside the presets, and the web path of §11 in
Python, for the span lengths a moved roll or a dancer's start offset give
(the FMU refuses a `span[i].L` that disagrees with its geometry by more than
1e-9 relative, so a run that moves a roll sets them too).
"""

from __future__ import annotations

import math
import os
import subprocess
import tomllib
from pathlib import Path

from . import fmu

MODELS = fmu.ROOT / "modelDescription"


# -- variants ----------------------------------------------------------------------
def preset(machine: str) -> dict:
    return tomllib.loads((MODELS / f"{machine}.toml").read_text())


def _value(v) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, (int, float)):
        return repr(v)
    return '"' + str(v).replace("\\", "\\\\").replace('"', '\\"') + '"'


def dumps(d: dict) -> str:
    """TOML of a machine description: scalars, tables and arrays of tables
    of scalars, the shape `Machine::from_toml` reads (no TOML writer is in the
    venv, and this shape needs no more)."""
    head = [f"{k} = {_value(v)}" for k, v in d.items() if not isinstance(v, (dict, list))]
    body = []
    for k, v in d.items():
        if isinstance(v, dict):
            body += ["", f"[{k}]"] + [f"{a} = {_value(b)}" for a, b in v.items()]
        elif isinstance(v, list):
            for item in v:
                body += ["", f"[[{k}]]"] + [f"{a} = {_value(b)}" for a, b in item.items()]
    return "\n".join(head + body) + "\n"


def _library() -> Path:
    target = Path(os.environ.get("CARGO_TARGET_DIR", fmu.ROOT / "target"))
    return target / "release" / "libr2r_fmi2.so"


def variant(name: str, description: dict) -> str:
    """Packs `description` (a preset's dict, edited) as r2r_<name>.fmu beside the
    presets with the library the presets were built with (fmu-build --no-build),
    unless that FMU is newer than both; returns the machine name for fmu.simulate."""
    if fmu.IN_WHEEL:
        raise RuntimeError(f"the variant {name} needs the repository (fmu-build): run the study from a clone")
    description = {**description, "name": name}
    src = fmu.FMU_DIR / "variants" / f"{name}.toml"
    src.parent.mkdir(parents=True, exist_ok=True)
    text = dumps(description)
    if not src.is_file() or src.read_text() != text:
        src.write_text(text)
    out = fmu.FMU_DIR / f"r2r_{name}.fmu"
    lib = _library()
    if out.is_file() and out.stat().st_mtime >= max(src.stat().st_mtime, lib.stat().st_mtime if lib.is_file() else 0):
        return name
    cmd = ["cargo", "run", "--release", "-q", "-p", "fmu-build", "--", "--no-build", "--platforms", "linux64",
           "--out", str(fmu.FMU_DIR), str(src)]
    r = subprocess.run(cmd, cwd=fmu.ROOT, capture_output=True, text=True)
    if r.returncode != 0 or not out.is_file():
        raise RuntimeError(f"fmu-build could not pack {src}: {r.stderr.strip() or r.stdout.strip()}")
    return name


def roll(description: dict, name: str) -> dict:
    return next(r for r in description["roll"] if r["name"] == name)


DANCER_KEYS = ("dancer", "angle", "M", "J_arm", "pivot_x", "pivot_y", "k_d", "q_0", "c_d", "m_g", "q_min", "q_max",
               "q_init")


def locked(machine: str = "dancer_line") -> str:
    """The preset with its dancer an idler where the dancer stands at q = 0
    (no dancer keys; `gravity` goes too: a line without dancers refuses it)."""
    d = preset(machine)
    r = roll(d, "dancer")
    for k in DANCER_KEYS:
        r.pop(k, None)
    r["kind"] = "idler"
    d["parameters"].pop("gravity", None)
    d["description"] = f"{machine} with the dancer locked: an idler at the dancer's place (studies/line_machines.py)"
    return variant(f"{machine}_locked", d)


def held(machine: str = "dancer_line") -> str:
    """The preset with idler1 and idler2 driven: under speed regulation at
    v_ref = 0 (control_mode = 1) every roll but the dancer is held still."""
    d = preset(machine)
    for name in ("idler1", "idler2"):
        roll(d, name)["kind"] = "driven"
    d["description"] = f"{machine} with idler1 and idler2 driven, to hold them (studies/line_machines.py)"
    return variant(f"{machine}_held", d)


# -- the web path of MODEL.md §11 ---------------------------------------------------
def centre(r: dict, q: float) -> tuple[float, float]:
    """A roll's centre, a dancer's at coordinate q (MODEL.md §13)."""
    x, y = r["x"], r["y"]
    if r.get("kind") != "dancer":
        return x, y
    if r["dancer"] == "linear":
        a = math.radians(r["angle"])
        return x + q * math.cos(a), y + q * math.sin(a)
    px, py = r["pivot_x"], r["pivot_y"]
    ax, ay = x - px, y - py
    c, s = math.cos(q), math.sin(q)
    return px + c * ax - s * ay, py + s * ax + c * ay


def tangent_length(a, ra: float, sa: int, b, rb: float, sb: int) -> float:
    """l = sqrt(|D|^2 - Delta^2), Delta = s_b r_b - s_a r_a (MODEL.md §11)."""
    d2 = (b[0] - a[0]) ** 2 + (b[1] - a[1]) ** 2
    delta = sb * rb - sa * ra
    return math.sqrt(d2 - delta * delta)


def span_lengths(description: dict, overrides: dict | None = None, q: dict | None = None) -> list[float]:
    """Span lengths at the start radii with `overrides` (FMU names such as
    `dancer.y`) applied and each dancer at q[name] (default its q_init)."""
    rolls = [dict(r) for r in description["roll"]]
    for k, v in (overrides or {}).items():
        name, _, key = k.partition(".")
        for r in rolls:
            if r["name"] == name:
                r[key] = v
    pos = [centre(r, (q or {}).get(r["name"], r.get("q_init", 0.0))) for r in rolls]
    sense = [1 if r["wrap"] == "ccw" else -1 for r in rolls]
    return [tangent_length(pos[i], rolls[i]["R0"], sense[i], pos[i + 1], rolls[i + 1]["R0"], sense[i + 1])
            for i in range(len(rolls) - 1)]


def length_params(description: dict, overrides: dict) -> dict:
    """`overrides` and the span[i].L they imply (every span: the FMU checks all)."""
    Ls = span_lengths(description, overrides)
    return {**overrides, **{f"span[{i + 1}].L": L for i, L in enumerate(Ls)}}


def stretch_per_q(description: dict, overrides: dict, dancer: str = "dancer", h: float = 1e-7) -> list[float]:
    """dL_i/dq of every span at the dancer's start position, by a central
    difference of the geometry (the dancer's two spans: 1 on dancer_line's
    vertical guide)."""
    r = next(x for x in description["roll"] if x["name"] == dancer)
    q0 = overrides.get(f"{dancer}.q_init", r.get("q_init", 0.0))
    up = span_lengths(description, overrides, {dancer: q0 + h})
    dn = span_lengths(description, overrides, {dancer: q0 - h})
    return [(u - d) / (2 * h) for u, d in zip(up, dn)]


def direction(a, ra: float, sa: int, b, rb: float, sb: int) -> tuple[float, float]:
    """d = (l*D - Delta*R90*D)/|D|^2, the span's unit direction of travel (MODEL.md §11)."""
    Dx, Dy = b[0] - a[0], b[1] - a[1]
    d2 = Dx * Dx + Dy * Dy
    delta = sb * rb - sa * ra
    ell = math.sqrt(d2 - delta * delta)
    return (ell * Dx + delta * Dy) / d2, (ell * Dy - delta * Dx) / d2


def holding_load(description: dict, overrides: dict, T: float, gravity: bool, dancer: str = "dancer") -> float:
    """Q_in(0) = k_d*(q_init - q_0) - F_web(0).dc/dq - m_g*(g.dc/dq) with T in
    both of the dancer's spans (MODEL.md §13), for the description with
    `overrides`: the load that holds it still at the start."""
    rolls = [dict(r) for r in description["roll"]]
    for k, v in overrides.items():
        name, _, key = k.partition(".")
        for r in rolls:
            if r["name"] == name:
                r[key] = v
    i = next(j for j, r in enumerate(rolls) if r["name"] == dancer)
    r = rolls[i]
    q = r.get("q_init", 0.0)
    pos = [centre(x, x.get("q_init", 0.0)) for x in rolls]
    sense = [1 if x["wrap"] == "ccw" else -1 for x in rolls]
    args = lambda j: (pos[j], rolls[j]["R0"], sense[j])  # noqa: E731
    d_in, d_out = direction(*args(i - 1), *args(i)), direction(*args(i), *args(i + 1))
    h = 1e-7
    up, dn = centre(r, q + h), centre(r, q - h)
    dc = ((up[0] - dn[0]) / (2 * h), (up[1] - dn[1]) / (2 * h))
    f_web = T * (d_out[0] - d_in[0]) * dc[0] + T * (d_out[1] - d_in[1]) * dc[1]
    m_g = r.get("m_g", r.get("M", 0.0) if r["dancer"] == "linear" else 0.0) if gravity else 0.0
    return r.get("k_d", 0.0) * (q - r.get("q_0", 0.0)) - f_web + m_g * 9.81 * dc[1]


def tangent_points(description: dict, overrides: dict, q: dict | None = None) -> list[tuple]:
    """Per span (p_a, p_b, n): its tangent points and left normal (MODEL.md §11),
    each dancer at q[name] (default its q_init)."""
    rolls = [dict(r) for r in description["roll"]]
    for k, v in overrides.items():
        name, _, key = k.partition(".")
        for r in rolls:
            if r["name"] == name:
                r[key] = v
    pos = [centre(r, (q or {}).get(r["name"], r.get("q_init", 0.0))) for r in rolls]
    sense = [1 if r["wrap"] == "ccw" else -1 for r in rolls]
    out = []
    for i in range(len(rolls) - 1):
        a, b = pos[i], pos[i + 1]
        ra, rb, sa, sb = rolls[i]["R0"], rolls[i + 1]["R0"], sense[i], sense[i + 1]
        d = direction(a, ra, sa, b, rb, sb)
        n = (-d[1], d[0])
        out.append(((a[0] - sa * ra * n[0], a[1] - sa * ra * n[1]), (b[0] - sb * rb * n[0], b[1] - sb * rb * n[1]), n))
    return out


def end_normal_shift(description: dict, overrides: dict, dancer: str, q: float) -> list[float]:
    """Per span, the displacement along its reference normal (the start's) of
    the end at the dancer when the dancer moves from q_init to q: the string's
    end-node displacement of MODEL.md §12 (0 for spans not touching it)."""
    names = [r["name"] for r in description["roll"]]
    i = names.index(dancer)
    start, moved = tangent_points(description, overrides), tangent_points(description, overrides, {dancer: q})
    out = []
    for k, ((pa0, pb0, n), (pa1, pb1, _)) in enumerate(zip(start, moved)):
        p0, p1 = (pb0, pb1) if k + 1 == i else (pa0, pa1) if k == i else (None, None)
        out.append(0.0 if p0 is None else n[0] * (p1[0] - p0[0]) + n[1] * (p1[1] - p0[1]))
    return out
