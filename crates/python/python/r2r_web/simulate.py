"""Simulation of an r2r-web FMU over fmpy, as a pandas DataFrame."""

from __future__ import annotations

import os
import tempfile
import time as _time
from pathlib import Path
from typing import Any, Mapping, Optional, Sequence, Union

import numpy as np
import pandas as pd

from ._build import MachineLike, build, preset, presets

#: Inputs over time: a DataFrame (or mapping of columns) with a ``time``
#: column and one column per FMU input; fmpy holds each value until the next row.
Inputs = Union["pd.DataFrame", Mapping[str, Sequence[float]], np.ndarray, None]

#: Seconds a run may take before its progress bar shows (tqdm's ``delay``).
PROGRESS_DELAY_S = 2.0


def _fmu_of(fmu_or_machine: Union[MachineLike, "os.PathLike[str]"], tmp: str) -> Path:
    if isinstance(fmu_or_machine, (str, os.PathLike)):
        p = Path(fmu_or_machine)
        if p.suffix == ".fmu":
            if not p.is_file():
                raise FileNotFoundError(f"{p}: no such FMU")
            return p
        if not p.exists() and str(fmu_or_machine) in presets():
            return preset(str(fmu_or_machine))
    return build(fmu_or_machine, tmp)


def _input_array(inputs: Inputs) -> Optional[np.ndarray]:
    if inputs is None:
        return None
    if isinstance(inputs, np.ndarray):
        return inputs
    frame = inputs if isinstance(inputs, pd.DataFrame) else pd.DataFrame(dict(inputs))
    if "time" not in frame.columns:
        raise ValueError(f"inputs: no 'time' column (columns: {', '.join(map(str, frame.columns))})")
    names = ["time"] + [c for c in frame.columns if c != "time"]
    dtype = [(str(n), np.float64) for n in names]
    return np.array(list(zip(*(frame[n].to_numpy(dtype=float) for n in names))), dtype=dtype)


def units(fmu: Union[str, "os.PathLike[str]"]) -> dict[str, str]:
    """The unit of every variable of an FMU that has one, by name (``{"v[0]": "m/s"}``).

    >>> r2r_web.units(r2r_web.preset("one_span"))["T[1]"]
    'N'
    """
    from fmpy import read_model_description

    md = read_model_description(str(fmu))
    out = {}
    for v in md.modelVariables:
        unit = getattr(v, "unit", None) or getattr(getattr(v, "declaredType", None), "unit", None)
        if unit:
            out[v.name] = str(unit)
    return out


def simulate(
    fmu_or_machine: Union[MachineLike, "os.PathLike[str]"],
    stop_time: float,
    *,
    inputs: Inputs = None,
    start_values: Optional[Mapping[str, Any]] = None,
    outputs: Optional[Sequence[str]] = None,
    output_interval: Optional[float] = None,
    fmi_type: str = "CoSimulation",
    set_input_derivatives: bool = False,
    progress: Optional[bool] = None,
) -> pd.DataFrame:
    """Runs an FMU from t = 0 to ``stop_time`` with fmpy and returns every
    output at every communication point as a DataFrame indexed by ``time``.

    ``fmu_or_machine`` is an ``.fmu`` path, a preset name, a TOML path or a
    dict (the last two are built first, :func:`build`). ``start_values`` sets
    parameters and inputs by their FMU names; ``inputs`` gives inputs over
    time (a ``time`` column and one column per input; with
    ``set_input_derivatives`` fmpy hands the FMU each input's slope, see
    docs/usage.md "Running"). The unit of each
    column is in ``df.attrs["units"]`` (``{"T[1]": "N", ...}``). A progress
    bar (tqdm) shows on runs that last longer than ``PROGRESS_DELAY_S``
    seconds; ``progress=False`` hides it, ``True`` shows it at once.

    >>> df = r2r_web.simulate("one_span", 2.0, start_values={"T_init": 150.0})
    >>> df["T[1]"].iloc[-1], df.attrs["units"]["T[1]"]
    """
    from fmpy import simulate_fmu
    from tqdm.auto import tqdm

    with tempfile.TemporaryDirectory(prefix="r2r-web-") as tmp:
        fmu = _fmu_of(fmu_or_machine, tmp)
        bar = tqdm(
            total=float(stop_time), unit="s", desc=fmu.stem, disable=progress is False,
            delay=0.0 if progress else PROGRESS_DELAY_S, leave=False,
            bar_format="{l_bar}{bar}| {n:.3g}/{total:.3g} s simulated [{elapsed}<{remaining}]",
        )
        started = _time.perf_counter()

        def step_finished(t: float, _recorder: Any) -> bool:
            bar.update(min(float(t), float(stop_time)) - bar.n)
            return True

        try:
            result = simulate_fmu(
                str(fmu), stop_time=stop_time, start_values=dict(start_values or {}),
                input=_input_array(inputs), output=list(outputs) if outputs else None,
                output_interval=output_interval, fmi_type=fmi_type, step_finished=step_finished,
                set_input_derivatives=set_input_derivatives,
            )
        finally:
            bar.close()
        known = units(fmu)
    frame = pd.DataFrame({name: result[name] for name in result.dtype.names})
    frame = frame.set_index("time")
    frame.attrs["units"] = {"time": "s", **{c: known[c] for c in frame.columns if c in known}}
    frame.attrs["fmu"] = fmu.name
    frame.attrs["wall_time_s"] = _time.perf_counter() - started
    return frame
