"""The core's analyses as numpy arrays: each function runs the ``r2r``
command's own code (r2r_cli::commands through r2r_web._native.cli) with
``--format json`` and reads its numbers, written in their shortest exact
form, so the arrays equal the CLI's numbers bit for bit (docs/cli.md says
what each command computes)."""

from __future__ import annotations

import json
import os
import tempfile
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Iterator, Mapping, Optional, Sequence, Union

import numpy as np

from . import _native
from ._build import MachineLike

#: Parameters set by their FMU variable names (``{"span[1].L": 1.5, "n": 40}``), as ``--set``.
Settings = Optional[Mapping[str, Union[float, int, str, bool]]]


class AnalysisError(RuntimeError):
    """The machine was refused or the analysis failed; the message is the CLI's."""


@contextmanager
def _machine_arg(machine: MachineLike) -> Iterator[str]:
    """The machine as the CLI's MACHINE argument: a preset name or a TOML
    path as they are, a dict written to a temporary TOML file."""
    if isinstance(machine, Mapping):
        text = _native.toml_from_json(json.dumps(machine), "machine dict")
        with tempfile.TemporaryDirectory(prefix="r2r-web-") as tmp:
            path = Path(tmp) / "machine.toml"
            path.write_text(text)
            yield str(path)
    elif isinstance(machine, (str, os.PathLike)):
        yield os.fspath(machine)
    else:
        raise TypeError(f"machine {machine!r}: expected a TOML path, a preset name or a dict")


def _flag_value(value: Any) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    # repr: the shortest text that reads back as the same float.
    return repr(value) if isinstance(value, float) else str(value)


def run(argv: Sequence[str]) -> str:
    """Runs one ``r2r`` command (``["modes", "uflex", "--format", "json"]``)
    in this process and returns what it prints; a usage error raises
    ``ValueError``, a refused machine or failed analysis :class:`AnalysisError`.

    >>> print(r2r_web.run(["frequencies", "one_span", "--points", "2"]))
    """
    code, text = _native.cli([str(a) for a in argv])
    if code == 2:
        raise ValueError(text)
    if code != 0:
        raise AnalysisError(text)
    return text


def _json(command: str, machine: Optional[MachineLike], settings: Settings, **flags: Any) -> Any:
    argv = [command]
    extra = []
    for name, value in (settings or {}).items():
        extra += ["--set", f"{name}={_flag_value(value)}"]
    for name, value in flags.items():
        if value is not None:
            extra += [f"--{name.replace('_', '-')}", _flag_value(value)]
    extra += ["--format", "json"]
    if machine is None:
        return json.loads(run(argv + extra))
    with _machine_arg(machine) as m:
        return json.loads(run(argv + [m] + extra))


def _floats(values: Any) -> np.ndarray:
    # The CLI writes a number JSON cannot hold (NaN, an infinity) as null.
    return np.array([np.nan if v is None else v for v in values], dtype=float)


def _table(doc: Mapping[str, Any]) -> tuple[list[str], np.ndarray]:
    columns = list(doc["columns"])
    rows = np.array(
        [[np.nan if v is None else v for v in r] for r in doc["rows"]], dtype=float
    ).reshape(len(doc["rows"]), len(columns))
    return columns, rows


@dataclass(frozen=True)
class Modes:
    """Mode shapes of one span (``r2r modes``)."""

    v: float
    """Transport speed (m/s)."""
    T: float
    """Tension (N)."""
    v_star: float
    """v/c, c the string's wave speed."""
    x: np.ndarray
    """Grid positions along the span (m), the fixed ends included: shape (n+1,)."""
    shapes: np.ndarray
    """Complex mode shapes at x, largest modulus 1: shape (count, n+1)."""
    hz: np.ndarray
    """Natural frequencies of the discretised string (Hz): shape (count,)."""
    theory_hz: np.ndarray
    """Continuum theory's frequencies (Hz): shape (count,)."""
    eigenvalues: np.ndarray
    """Complex eigenvalues (1/s): shape (count,)."""


def modes(
    machine: MachineLike,
    *,
    span: int = 1,
    v: Optional[float] = None,
    v_star: Optional[float] = None,
    T: Optional[float] = None,
    count: int = 3,
    settings: Settings = None,
) -> Modes:
    """Mode shapes and frequencies of span ``span`` (1-based) at speed ``v``
    (or ``v_star`` = v/c; default the machine's v0) and tension ``T``
    (default T_init), from the eigen-analysis of the model's discretised string.

    >>> m = r2r_web.modes("one_span", count=2)
    >>> m.hz, m.shapes.shape
    """
    doc = _json("modes", machine, settings, span=span, v=v, v_star=v_star, T=T, count=count)
    columns, rows = _table(doc["shapes"])
    k = (len(columns) - 1) // 2
    shapes = np.array([rows[:, 1 + 2 * j] + 1j * rows[:, 2 + 2 * j] for j in range(k)]).reshape(
        k, rows.shape[0]
    )
    return Modes(
        v=float(doc["v_m_s"]),
        T=float(doc["T_N"]),
        v_star=float(doc["v_star"]),
        x=rows[:, 0].copy(),
        shapes=shapes,
        hz=_floats(doc["hz"]),
        theory_hz=_floats(doc["theory_hz"]),
        eigenvalues=_floats(doc["eigenvalue_re"]) + 1j * _floats(doc["eigenvalue_im"]),
    )


@dataclass(frozen=True)
class Frequencies:
    """Natural frequencies over speed (``r2r frequencies``)."""

    v_star: np.ndarray
    """v/c at each point: shape (points,)."""
    v: np.ndarray
    """Transport speed (m/s): shape (points,)."""
    modal_hz: np.ndarray
    """Discrete modal analysis (Hz), NaN where a mode was not found: shape (points, count)."""
    theory_hz: np.ndarray
    """Continuum theory k*c/(2L)*(1 - v*^2) (Hz): shape (points, count)."""


def frequencies(
    machine: MachineLike,
    *,
    span: int = 1,
    T: Optional[float] = None,
    count: int = 3,
    points: int = 20,
    v_star_max: float = 0.95,
    settings: Settings = None,
) -> Frequencies:
    """The first ``count`` natural frequencies of span ``span`` at tension
    ``T`` over ``points`` speeds 0 <= v* <= ``v_star_max``, from the discrete
    modal analysis and from the continuum theory.

    >>> f = r2r_web.frequencies("one_span", points=5)
    >>> f.modal_hz[:, 0]
    """
    doc = _json(
        "frequencies", machine, settings, span=span, T=T, count=count, points=points,
        v_star_max=v_star_max,
    )
    _, rows = _table(doc)
    return Frequencies(
        v_star=rows[:, 0].copy(),
        v=rows[:, 1].copy(),
        modal_hz=rows[:, 2::2].copy(),
        theory_hz=rows[:, 3::2].copy(),
    )


@dataclass(frozen=True)
class WickertMote:
    """The Wickert–Mote free response of the axially moving string, dimensionless."""

    t_star: np.ndarray
    """t*c/L at each step: shape (steps+1,)."""
    x_star: np.ndarray
    """The probe positions x/L: (0.25, 0.5, 0.75)."""
    w_star: np.ndarray
    """Displacement w/L at each time and probe: shape (steps+1, 3)."""


def wickert_mote(
    *,
    v_star: float = 0.5,
    modes: int = 20,
    a0: float = 0.01,
    mode: int = 1,
    b0: float = 0.0,
    t_end: float = 4.0,
    steps: int = 200,
) -> WickertMote:
    """The closed-form free response of the axially moving string at speed
    ``v_star`` over ``modes`` modes, from the initial displacement
    ``a0*sin(mode*pi*x*)`` and velocity ``b0*sin(pi*x*)``, at ``steps`` steps
    to t* = ``t_end``. No machine: the solution is dimensionless.

    >>> r2r_web.wickert_mote(v_star=0.3).w_star[:, 1]
    """
    doc = _json(
        "wickert-mote", None, None, v_star=v_star, modes=modes, a0=a0, mode=mode, b0=b0,
        t_end=t_end, steps=steps,
    )
    columns, rows = _table(doc)
    return WickertMote(
        t_star=rows[:, 0].copy(),
        x_star=np.array([float(c.removeprefix("w_x")) for c in columns[1:]]),
        w_star=rows[:, 1:].copy(),
    )


@dataclass(frozen=True)
class LinearPlant:
    """The linearised open-loop plant dx/dt = A x + B u, y = C x + D u at steady running."""

    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    D: np.ndarray
    poles: np.ndarray
    """Eigenvalues of A (1/s), complex."""
    inputs: list[str]
    """u: the FMU names of the torque inputs."""
    outputs: list[str]
    """y: the FMU names of the outputs."""


def linearise(
    machine: MachineLike,
    *,
    v: Optional[float] = None,
    T: Optional[float] = None,
    settings: Settings = None,
) -> LinearPlant:
    """The linearised plant (exact derivatives) at steady running at surface
    speed ``v`` (default v0) and span 1's tension ``T`` (default T_init).

    >>> p = r2r_web.linearise("two_span")
    >>> p.A.shape, p.poles.real.max()
    """
    doc = _json("linearise", machine, settings, v=v, T=T, what="A")
    poles = _json("linearise", machine, settings, v=v, T=T, what="poles")
    _, p = _table(poles)
    mat = lambda key: np.array(  # noqa: E731
        [[np.nan if x is None else x for x in r] for r in doc[key]], dtype=float
    )
    return LinearPlant(
        A=mat("A"), B=mat("B"), C=mat("C"), D=mat("D"),
        poles=p[:, 0] + 1j * p[:, 1],
        inputs=list(doc["inputs"]), outputs=list(doc["outputs"]),
    )


linearize = linearise


@dataclass(frozen=True)
class Bode:
    """Gain and phase of one input-output pair of the linearised plant."""

    omega: np.ndarray
    """rad/s."""
    f_hz: np.ndarray
    gain: np.ndarray
    gain_db: np.ndarray
    phase_deg: np.ndarray


def bode(
    machine: MachineLike,
    *,
    input: Optional[str] = None,
    output: Optional[str] = None,
    omega_min: float = 0.1,
    omega_max: float = 1000.0,
    points: int = 100,
    v: Optional[float] = None,
    T: Optional[float] = None,
    settings: Settings = None,
) -> Bode:
    """The frequency response of the linearised plant from ``input`` to
    ``output`` (FMU names; default the first of each) at ``points``
    frequencies log-spaced from ``omega_min`` to ``omega_max`` rad/s.

    >>> b = r2r_web.bode("one_span", points=50)
    >>> b.gain_db.max()
    """
    doc = _json(
        "linearise", machine, settings, v=v, T=T, what="bode", input=input, output=output,
        omega_min=omega_min, omega_max=omega_max, points=points,
    )
    _, rows = _table(doc)
    return Bode(*(rows[:, j].copy() for j in range(5)))


def schematic(machine: MachineLike, *, settings: Settings = None) -> str:
    """The SVG drawing of the line (rolls to scale, spans with their lengths).

    >>> Path("uflex.svg").write_text(r2r_web.schematic("uflex"))
    """
    return str(_json("schematic", machine, settings)["svg"])
