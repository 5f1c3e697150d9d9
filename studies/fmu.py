"""Running the packaged FMUs as a user would: fmpy's FMU2Slave, one instance
per run, parameters by their FMU names, inputs as functions of time with
their rates (fmi2SetRealInputDerivatives), outputs sampled at a fixed
communication step.

A run that the FMU ends early (the unwind roll runs empty: fmi2Discard, see
docs/contracts/FMU.md "Behaviour") returns the samples up to that time with
`terminated = True`; a run the FMU refuses (an invalid parameter) raises
`FmuError` with the FMU's own log messages and the parameters of the run.

`start_values` reads what the FMU computes at initialization (a dancer's
holding load, FMU.md); `linearise` takes A, B, C, D of the Model Exchange
FMU at its start state from fmi2GetDirectionalDerivative.
"""

from __future__ import annotations

import os
import shutil
import tempfile
import zipfile
from ctypes import byref
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable

import numpy as np
from fmpy import read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import (
    FMU2Slave,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
)

ROOT = Path(__file__).resolve().parents[1]
FMU_DIR = Path(os.environ.get("R2R_FMU_DIR", ROOT / "target" / "fmu"))
# Run from the wheel (r2r_web.studies: scripts/wheel.sh copies this package
# into it) there is no repository: the FMUs are the wheel's presets, packed
# on first use (r2r_web.preset), unless R2R_FMU_DIR names others.
IN_WHEEL = __name__.startswith("r2r_web.")
WARNING, DISCARD = 1, 2

# An input: t -> (value, rate). The rate is handed to the FMU as the input's
# first derivative over the next step, so the FMU sees u + du*(t - t_k).
InputFn = Callable[[float], tuple[float, float]]


class FmuError(RuntimeError):
    """The FMU refused a run; the message names the parameters and quotes its log."""

    def __init__(self, machine: str, params: dict, function: str, log: list[str]):
        self.machine, self.params, self.function, self.log = machine, dict(params), function, log
        text = "; ".join(log[-5:]) or "no log message"
        super().__init__(f"r2r_{machine}: {function} failed for parameters {self.params}: {text}")


def fmu_path(machine: str) -> Path:
    if IN_WHEEL and "R2R_FMU_DIR" not in os.environ:
        import r2r_web

        return r2r_web.preset(machine)
    path = FMU_DIR / f"r2r_{machine}.fmu"
    if not path.is_file():
        raise FileNotFoundError(f"{path} not found: build it with `cargo run --release -p fmu-build`")
    return path


_UNPACKED: dict[str, tuple[Path, object]] = {}


def unpacked(machine: str):
    """The FMU extracted once per process (each Dask worker has its own copy)."""
    key = f"{machine}:{os.getpid()}"
    if key not in _UNPACKED:
        path = fmu_path(machine)
        target = Path(tempfile.mkdtemp(prefix=f"r2r_{machine}_"))
        with zipfile.ZipFile(path) as zf:
            zf.extractall(target)
        _UNPACKED[key] = (target, read_model_description(str(path)))
    return _UNPACKED[key]


def cleanup() -> None:
    for target, _ in _UNPACKED.values():
        shutil.rmtree(target, ignore_errors=True)
    _UNPACKED.clear()


def variables(machine: str) -> dict:
    _, md = unpacked(machine)
    return {v.name: v for v in md.modelVariables}


def start_value(machine: str, name: str) -> float:
    return float(variables(machine)[name].start)


@dataclass
class Run:
    """Samples of one run: `time` (s) and one array per output name."""

    machine: str
    params: dict
    time: np.ndarray
    out: dict[str, np.ndarray]
    terminated: bool = False
    warnings: list[str] = field(default_factory=list)

    def __getitem__(self, name: str) -> np.ndarray:
        return self.time if name == "time" else self.out[name]


def simulate(machine: str, params: dict | None = None, stop: float = 1.0, dt: float = 1e-3,
             outputs: list[str] | None = None, inputs: dict[str, InputFn] | None = None,
             tolerance: float = 1e-6) -> Run:
    """One run of `r2r_<machine>.fmu` from t = 0 to `stop`, sampled every `dt`."""
    params = dict(params or {})
    inputs = dict(inputs or {})
    directory, md = unpacked(machine)
    vars_ = {v.name: v for v in md.modelVariables}
    for name in list(params) + list(inputs) + list(outputs or []):
        if name not in vars_:
            raise FmuError(machine, params, "lookup", [f"no variable named {name!r} in r2r_{machine}"])
    outputs = outputs or [v.name for v in md.modelVariables if v.causality == "output" and v.type == "Real"]
    log: list[str] = []

    def logger(env, instance, status, category, message):
        log.append(f"[{category.decode() if category else ''}] {message.decode('utf-8', 'replace') if message else ''}")

    from fmpy import calloc, free

    callbacks = fmi2CallbackFunctions()
    keep = (fmi2CallbackLoggerTYPE(logger), fmi2CallbackAllocateMemoryTYPE(calloc), fmi2CallbackFreeMemoryTYPE(free))
    callbacks.logger, callbacks.allocateMemory, callbacks.freeMemory = keep
    try:
        from fmpy.logging import addLoggerProxy

        addLoggerProxy(byref(callbacks))
    except Exception:  # pragma: no cover - fmpy without its logger proxy
        pass

    fmu = FMU2Slave(guid=md.guid, unzipDirectory=str(directory),
                    modelIdentifier=md.coSimulation.modelIdentifier, instanceName=f"study_{machine}")
    stage = "fmi2Instantiate"
    try:
        fmu.instantiate(callbacks=callbacks, loggingOn=True)
        stage = "fmi2SetupExperiment"
        fmu.setupExperiment(tolerance=tolerance, startTime=0.0)
        stage = "setting parameters"
        _set(fmu, vars_, params)
        stage = "fmi2EnterInitializationMode"
        fmu.enterInitializationMode()
        stage = "setting inputs"
        _set_inputs(fmu, vars_, inputs, 0.0)
        stage = "fmi2ExitInitializationMode"
        fmu.exitInitializationMode()
        out_vrs = [vars_[n].valueReference for n in outputs]
        n_steps = int(round(stop / dt))
        rows = np.empty((n_steps + 1, len(outputs)))
        rows[0] = fmu.getReal(out_vrs)
        times = np.arange(n_steps + 1) * dt
        k_end, terminated = n_steps, False
        stage = "fmi2DoStep"
        for k in range(n_steps):
            t = times[k]
            if k > 0:
                _set_inputs(fmu, vars_, inputs, t)
            try:
                fmu.doStep(currentCommunicationPoint=t, communicationStepSize=dt)
            except FMICallException as e:
                if e.status != DISCARD:
                    raise
                terminated, k_end = True, k
                break
            rows[k + 1] = fmu.getReal(out_vrs)
        try:
            fmu.terminate()
        except FMICallException:
            pass
        return Run(machine, params, times[:k_end + 1], {n: rows[:k_end + 1, i] for i, n in enumerate(outputs)},
                   terminated, [m for m in log if "Warning" in m or "warning" in m])
    except FmuError:
        raise
    except Exception as e:
        raise FmuError(machine, params, stage, log or [str(e)]) from None
    finally:
        try:
            fmu.freeInstance()
        except Exception:
            pass
        del keep


def _set(fmu, vars_, values: dict) -> None:
    for name, value in values.items():
        v = vars_[name]
        vr = [v.valueReference]
        if v.type == "Real":
            fmu.setReal(vr, [float(value)])
        elif v.type in ("Integer", "Enumeration"):
            fmu.setInteger(vr, [int(value)])
        elif v.type == "Boolean":
            fmu.setBoolean(vr, [bool(value)])
        else:  # pragma: no cover - the FMUs have no String variables
            raise TypeError(f"{name}: type {v.type}")


def _set_inputs(fmu, vars_, inputs: dict[str, InputFn], t: float) -> None:
    if not inputs:
        return
    names = list(inputs)
    vrs = [vars_[n].valueReference for n in names]
    vals = [inputs[n](t) for n in names]
    fmu.setReal(vrs, [v for v, _ in vals])
    fmu.setRealInputDerivatives(vrs, [1] * len(vrs), [r for _, r in vals])


def const(value: float) -> InputFn:
    return lambda t: (value, 0.0)


def sine(amplitude: float, omega: float) -> InputFn:
    """amplitude*sin(omega*t) with its rate (omega in rad/s)."""
    return lambda t: (amplitude * np.sin(omega * t), amplitude * omega * np.cos(omega * t))



def _instance(cls, machine: str, params: dict, log: list[str]):
    """An instance of `cls` (FMU2Slave or FMU2Model) with `params` set, in
    initialization mode; returns (fmu, variables, keep-alive callbacks)."""
    from fmpy import calloc, free

    directory, md = unpacked(machine)
    vars_ = {v.name: v for v in md.modelVariables}
    for name in params:
        if name not in vars_:
            raise FmuError(machine, params, "lookup", [f"no variable named {name!r} in r2r_{machine}"])

    def logger(env, instance, status, category, message):
        log.append(f"[{category.decode() if category else ''}] {message.decode('utf-8', 'replace') if message else ''}")

    callbacks = fmi2CallbackFunctions()
    keep = (fmi2CallbackLoggerTYPE(logger), fmi2CallbackAllocateMemoryTYPE(calloc), fmi2CallbackFreeMemoryTYPE(free))
    callbacks.logger, callbacks.allocateMemory, callbacks.freeMemory = keep
    try:
        from fmpy.logging import addLoggerProxy

        addLoggerProxy(byref(callbacks))
    except Exception:  # pragma: no cover - fmpy without its logger proxy
        pass
    ident = (md.modelExchange if cls is not FMU2Slave else md.coSimulation).modelIdentifier
    f = cls(guid=md.guid, unzipDirectory=str(directory), modelIdentifier=ident, instanceName=f"study_{machine}")
    f.instantiate(callbacks=callbacks, loggingOn=True)
    f.setupExperiment(startTime=0.0)
    _set(f, vars_, params)
    f.enterInitializationMode()
    return f, vars_, keep


def start_values(machine: str, params: dict, names: list[str]) -> dict[str, float]:
    """Real values after initialization with `params` and no input set: the
    inputs' starts the FMU computes, e.g. a dancer's holding load (FMU.md)."""
    log: list[str] = []
    try:
        f, vars_, keep = _instance(FMU2Slave, machine, params, log)
        f.exitInitializationMode()
        vals = f.getReal([vars_[n].valueReference for n in names])
        f.terminate()
        f.freeInstance()
        del keep
    except FmuError:
        raise
    except Exception as e:
        raise FmuError(machine, params, "start_values", log or [str(e)]) from None
    return dict(zip(names, vals))


@dataclass
class Linear:
    """dx/dt = A dx + B du, dy = C dx + D du about the start state."""

    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    D: np.ndarray
    inputs: list[str]
    outputs: list[str]

    def response(self, f_hz: np.ndarray) -> np.ndarray:
        """G[k, output, input] at s = 2j*pi*f_hz[k]: through the eigenvectors of
        A (one decomposition for every frequency), checked against a direct solve
        at three frequencies; the direct solve throughout if they disagree (A
        near defective)."""
        f_hz = np.asarray(f_hz, float)
        n = self.A.shape[0]

        def direct(f):
            return self.C @ np.linalg.solve(2j * np.pi * f * np.eye(n) - self.A, self.B) + self.D

        lam, V = np.linalg.eig(self.A)
        CV, WB = self.C @ V, np.linalg.solve(V, self.B.astype(complex))
        s = 2j * np.pi * f_hz
        out = np.einsum("oi,ki,ij->koj", CV, 1.0 / (s[:, None] - lam[None, :]), WB) + self.D[None]
        for k in np.linspace(0, len(f_hz) - 1, 3).astype(int):
            ref = direct(f_hz[k])
            if np.max(np.abs(out[k] - ref)) > 1e-8 * max(np.max(np.abs(ref)), 1e-300):
                return np.array([direct(f) for f in f_hz])
        return out


def linearise(machine: str, params: dict, inputs: list[str], outputs: list[str]) -> Linear:
    """The Jacobians of the Model Exchange FMU at its start state (with
    `params`), one fmi2GetDirectionalDerivative per state and input column:
    the FMU's exact derivatives (docs/linearisation.md), no differencing here."""
    from fmpy.fmi2 import FMU2Model

    log: list[str] = []
    try:
        f, vars_, keep = _instance(FMU2Model, machine, params, log)
        f.exitInitializationMode()
        while f.newDiscreteStates()[0]:
            pass
        f.enterContinuousTimeMode()
        _, md = unpacked(machine)
        ders = [u.variable.valueReference for u in md.derivatives]
        states = [u.variable.derivative.valueReference for u in md.derivatives]
        outs = [vars_[n].valueReference for n in outputs]
        ins = [vars_[n].valueReference for n in inputs]
        cols = [f.getDirectionalDerivative(ders + outs, [k], [1.0]) for k in states + ins]
        J = np.array(cols).T
        f.terminate()
        f.freeInstance()
        del keep
    except FmuError:
        raise
    except Exception as e:
        raise FmuError(machine, params, "linearise", log or [str(e)]) from None
    nx = len(states)
    return Linear(J[:nx, :nx], J[:nx, nx:], J[nx:, :nx], J[nx:, nx:], list(inputs), list(outputs))
