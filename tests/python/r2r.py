"""Helpers for the FMU tests: locating the packaged FMUs, a thin FMU2Slave
wrapper that returns statuses instead of raising and captures the FMU's log,
the scenarios shared by several tests, and the Rust core reference runs.

Not a test module (no test_ prefix): pytest imports it from the test files.
"""

from __future__ import annotations

import csv
import functools
import itertools
import json
import math
import shutil
import subprocess
import sys
import tempfile
from ctypes import byref, c_double, c_int, c_uint
from pathlib import Path

import numpy as np
import pytest
from fmpy import calloc as fmpy_calloc, free as fmpy_free, read_model_description, simulate_fmu
from fmpy.fmi1 import FMICallException, printLogMessage
from fmpy.fmi2 import (
    FMU2Slave,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
    fmi2CoSimulation,
    fmi2FMUstate,
    fmi2False,
    fmi2True,
)
from fmpy.simulation import Input


ROOT = Path(__file__).resolve().parents[2]
# The coupling package (the fmpy workaround, the closed-loop master, the SSP
# writer) is shared with the examples; nothing here imports from examples/.
sys.path.insert(0, str(ROOT))
from coupling.fmpy_compat import fix_input_derivatives  # noqa: E402

fix_input_derivatives()

FMU_DIR = ROOT / "target" / "fmu"
WORK_DIR = ROOT / "target" / "pytest-work"
PRESETS = ["one_span", "two_span", "uflex"]
# Every preset fmu-build packs (r2r_core::machine::PRESETS: the thesis's
# three, then the real lines of the geometry), for the tests of the archive
# and its XML that hold for any machine.
ALL_PRESETS = PRESETS + ["dancer_line", "pendulum_dancer"]

OK, WARNING, DISCARD, ERROR, FATAL = 0, 1, 2, 3, 4
LAST_SUCCESSFUL_TIME, TERMINATED = 2, 3  # fmi2StatusKind


class Missing(RuntimeError):
    """A prerequisite of the tests (an FMU, the core CLI, the golden data) is absent."""


def fmu_path(name: str) -> Path:
    path = FMU_DIR / f"r2r_{name}.fmu"
    if not path.is_file():
        raise Missing(
            f"{path} does not exist: build the FMUs first with "
            "`cargo run --release -p fmu-build` (or run ./scripts/test.sh)"
        )
    return path


# The uflex closed loop of coupling/master.py: plant, tension PI, drive.
CLOSED_LOOP_FMUS = ("r2r_uflex.fmu", "r2r_uflex_tension_pi.fmu", "r2r_drive.fmu")


def require_fmus(*files: str) -> None:
    """A test failure (not an error) naming the first of `files` missing from target/fmu."""
    for name in files:
        if not (FMU_DIR / name).is_file():
            pytest.fail(f"{name} missing: run `cargo run --release -p fmu-build`", pytrace=False)


DATA_DIR = ROOT / "tests" / "data"


def golden_dir() -> Path:
    """tests/data/golden: the golden runs, kept in the repository (their
    README says where they come from). The one place that knows the layout;
    tests/support/data.rs is its Rust twin."""
    path = DATA_DIR / "golden"
    if not (path / "README.md").is_file():
        raise Missing(f"golden scenarios not found at {path}: the repository's tests/data is incomplete")
    return path


@functools.cache
def unpacked(name: str) -> tuple[Path, object]:
    """The FMU extracted once per test session, and its model description."""
    import zipfile

    fmu = fmu_path(name)
    target = WORK_DIR / "unpacked" / name
    stamp = target / ".source-mtime"
    mtime = str(fmu.stat().st_mtime_ns)
    if not (stamp.is_file() and stamp.read_text() == mtime):
        shutil.rmtree(target, ignore_errors=True)
        target.mkdir(parents=True)
        with zipfile.ZipFile(fmu) as zf:
            zf.extractall(target)
        stamp.write_text(mtime)
    return target, read_model_description(str(fmu))


def variables(name: str) -> dict:
    _, md = unpacked(name)
    return {v.name: v for v in md.modelVariables}


def real_outputs(name: str) -> list[str]:
    return [v.name for v in variables(name).values() if v.causality == "output" and v.type == "Real"]


def real_inputs(name: str) -> list[str]:
    return [v.name for v in variables(name).values() if v.causality == "input" and v.type == "Real"]


# fmpy's logger proxy (fmpy.logging.addLoggerProxy, which formats the
# variadic message in C) keeps ONE logger for the whole process: each
# registration replaces it, also for fmpy's own default callbacks. A
# per-Slave logger registered there would be called after its Slave is gone
# (a crash at the next message any FMU sends through fmpy's defaults, e.g.
# in fmpy.ssp.simulate_ssp). So every Slave registers this one dispatcher,
# which lives as long as the module: a Slave's messages go to its log (by
# the componentEnvironment it instantiates with), every other instance's are
# printed as fmpy prints them.
_LOGS: dict[int, list] = {}
_ENVS = itertools.count(1)


def _dispatch(env, instance, status, category, message):
    log = _LOGS.get(env or 0)
    if log is None:
        printLogMessage(env, instance, status, category, message)
        return
    log.append((
        int(status),
        category.decode("utf-8", "replace") if category else "",
        message.decode("utf-8", "replace") if message else "",
    ))


_DISPATCH = fmi2CallbackLoggerTYPE(_dispatch)


class Slave:
    """One FMU instance driven at the FMI call level.

    Every call returns the fmi2Status instead of raising, and every log
    message the FMU sends is kept in `self.log` as (status, category, text).
    """

    def __init__(self, name: str, instance_name: str | None = None, guid: str | None = None,
                 resource_uri: str | None = None, logging_on: bool = True, instantiate: bool = True):
        self.name = name
        directory, md = unpacked(name)
        self.md = md
        self.vars = {v.name: v for v in md.modelVariables}
        self.log: list[tuple[int, str, str]] = []
        self.t = 0.0
        self.fmu = FMU2Slave(
            guid=md.guid,
            unzipDirectory=str(directory),
            modelIdentifier=md.coSimulation.modelIdentifier,
            instanceName=instance_name or f"{name}-test",
        )
        self.component = None

        self._env = next(_ENVS)
        _LOGS[self._env] = self.log
        # Kept on self: ctypes callbacks must outlive every call that may use them.
        self._calloc = fmi2CallbackAllocateMemoryTYPE(fmpy_calloc)
        self._free = fmi2CallbackFreeMemoryTYPE(fmpy_free)
        self.callbacks = fmi2CallbackFunctions()
        self.callbacks.logger = _DISPATCH
        self.callbacks.componentEnvironment = self._env
        self.callbacks.allocateMemory = self._calloc
        self.callbacks.freeMemory = self._free
        try:
            from fmpy.logging import addLoggerProxy

            addLoggerProxy(byref(self.callbacks))  # formats the variadic message in C
        except Exception:  # pragma: no cover - fmpy without the proxy library
            pass
        self.guid = md.guid if guid is None else guid
        self.resource_uri = (directory / "resources").as_uri() if resource_uri is None else resource_uri
        self.logging_on = logging_on
        if instantiate:
            if not self.instantiate():
                raise RuntimeError(f"fmi2Instantiate returned NULL: {self.messages()}")

    # -- low level -----------------------------------------------------------
    def instantiate(self) -> bool:
        self.component = self.fmu.fmi2Instantiate(
            self.fmu.instanceName.encode(), fmi2CoSimulation, self.guid.encode(),
            self.resource_uri.encode(), byref(self.callbacks), fmi2False,
            fmi2True if self.logging_on else fmi2False,
        )
        self.fmu.component = self.component
        return bool(self.component)

    def status(self, function: str, *args) -> int:
        try:
            return getattr(self.fmu, function)(self.component, *args)
        except FMICallException as e:
            return e.status

    def messages(self) -> str:
        return "\n".join(f"[{s}] {c}: {m}" for s, c, m in self.log)

    def vr(self, name: str) -> int:
        return self.vars[name].valueReference

    def _arrays(self, names, ctype, values=None):
        vrs = (c_uint * len(names))(*[self.vr(n) for n in names])
        vals = (ctype * len(names))(*(values if values is not None else []))
        return vrs, vals

    def set(self, values: dict) -> int:
        """Sets variables of any type; returns the worst status."""
        worst = OK
        by_type: dict[str, list] = {}
        for n, v in values.items():
            by_type.setdefault(self.vars[n].type, []).append((n, v))
        for typ, items in by_type.items():
            names = [n for n, _ in items]
            if typ == "Real":
                vrs, vals = self._arrays(names, c_double, [float(v) for _, v in items])
                s = self.status("fmi2SetReal", vrs, len(names), vals)
            elif typ in ("Integer", "Enumeration"):
                vrs, vals = self._arrays(names, c_int, [int(v) for _, v in items])
                s = self.status("fmi2SetInteger", vrs, len(names), vals)
            elif typ == "Boolean":
                vrs, vals = self._arrays(names, c_int, [1 if v else 0 for _, v in items])
                s = self.status("fmi2SetBoolean", vrs, len(names), vals)
            else:
                raise ValueError(f"{n}: type {typ} not handled")
            worst = max(worst, s)
        return worst

    def set_derivatives(self, rates: dict) -> int:
        names = list(rates)
        if not names:
            return OK
        vrs, vals = self._arrays(names, c_double, [float(rates[n]) for n in names])
        order = (c_int * len(names))(*([1] * len(names)))
        return self.status("fmi2SetRealInputDerivatives", vrs, len(names), order, vals)

    def get(self, names: list[str]) -> np.ndarray:
        """Values of variables of any type, as float64 (Booleans as 0/1)."""
        out = np.empty(len(names))
        by_type: dict[str, list[int]] = {}
        for i, n in enumerate(names):
            by_type.setdefault(self.vars[n].type, []).append(i)
        for typ, idx in by_type.items():
            sub = [names[i] for i in idx]
            ctype = c_double if typ == "Real" else c_int
            vrs, vals = self._arrays(sub, ctype)
            fn = {"Real": "fmi2GetReal", "Integer": "fmi2GetInteger", "Enumeration": "fmi2GetInteger",
                  "Boolean": "fmi2GetBoolean"}[typ]
            s = self.status(fn, vrs, len(sub), vals)
            if s > WARNING:
                raise RuntimeError(f"{fn} failed ({s}): {self.messages()}")
            out[idx] = list(vals)
        return out

    def get_real(self, name: str) -> float:
        return float(self.get([name])[0])

    def setup(self, tolerance: float | None = None, start: float = 0.0, stop: float | None = None) -> int:
        self.t = start
        return self.status(
            "fmi2SetupExperiment",
            fmi2True if tolerance is not None else fmi2False, tolerance or 0.0,
            start, fmi2True if stop is not None else fmi2False, stop or 0.0,
        )

    def enter_init(self) -> int:
        return self.status("fmi2EnterInitializationMode")

    def exit_init(self) -> int:
        return self.status("fmi2ExitInitializationMode")

    def initialize(self, params: dict | None = None, tolerance: float | None = 1e-6,
                   inputs: dict | None = None, rates: dict | None = None, start: float = 0.0) -> None:
        """setupExperiment, parameters, initialization mode with inputs; asserts success."""
        steps = [("fmi2SetupExperiment", lambda: self.setup(tolerance, start))]
        if params:
            steps.append(("set parameters", lambda: self.set(params)))
        steps.append(("fmi2EnterInitializationMode", self.enter_init))
        if inputs:
            steps.append(("set inputs", lambda: self.set(inputs)))
        if rates:
            steps.append(("fmi2SetRealInputDerivatives", lambda: self.set_derivatives(rates)))
        steps.append(("fmi2ExitInitializationMode", self.exit_init))
        for what, f in steps:
            s = f()
            if s > WARNING:
                raise AssertionError(f"{self.name}: {what} returned {s}:\n{self.messages()}")

    def do_step(self, h: float, t: float | None = None) -> int:
        s = self.status("fmi2DoStep", c_double(self.t if t is None else t), c_double(h), fmi2True)
        if s in (OK, WARNING):
            self.t = (self.t if t is None else t) + h
        return s

    def real_status(self, kind: int) -> float:
        v = c_double(math.nan)
        s = self.status("fmi2GetRealStatus", kind, byref(v))
        assert s == OK, f"fmi2GetRealStatus returned {s}: {self.messages()}"
        return v.value

    def boolean_status(self, kind: int) -> bool:
        v = c_int(0)
        s = self.status("fmi2GetBooleanStatus", kind, byref(v))
        assert s == OK, f"fmi2GetBooleanStatus returned {s}: {self.messages()}"
        return bool(v.value)

    def get_state(self):
        state = fmi2FMUstate()
        s = self.status("fmi2GetFMUstate", byref(state))
        assert s == OK, f"fmi2GetFMUstate returned {s}: {self.messages()}"
        return state

    def set_state(self, state) -> int:
        return self.status("fmi2SetFMUstate", state)

    def serialize(self, state) -> bytes:
        from ctypes import c_size_t, create_string_buffer

        size = c_size_t()
        s = self.status("fmi2SerializedFMUstateSize", state, byref(size))
        assert s == OK, f"fmi2SerializedFMUstateSize returned {s}: {self.messages()}"
        buf = create_string_buffer(size.value)
        s = self.status("fmi2SerializeFMUstate", state, buf, size)
        assert s == OK, f"fmi2SerializeFMUstate returned {s}: {self.messages()}"
        return buf.raw

    def deserialize(self, blob: bytes):
        from ctypes import create_string_buffer

        state = fmi2FMUstate()
        buf = create_string_buffer(blob, len(blob))
        s = self.status("fmi2DeSerializeFMUstate", buf, len(blob), byref(state))
        return s, state

    def free_state(self, state) -> int:
        return self.status("fmi2FreeFMUstate", byref(state))

    def reset(self) -> int:
        self.t = 0.0
        return self.status("fmi2Reset")

    def free(self) -> None:
        if self.component:
            self.fmu.fmi2FreeInstance(self.component)
            self.component = None
        self.fmu.freeLibrary()


def run_table(slave: Slave, times, inputs: dict, rates: dict | None, outputs: list[str]) -> np.ndarray:
    """The golden-scenario protocol on an initialized slave: at each
    communication point set inputs (and their rates, if given), step to the
    next point, read the outputs. Returns one row per time (row 0 at start)."""
    rows = [slave.get(outputs)]
    for k in range(len(times) - 1):
        if k > 0:
            assert slave.set({n: v[k] for n, v in inputs.items()}) == OK, slave.messages()
            if rates:
                assert slave.set_derivatives({n: r[k] for n, r in rates.items()}) == OK, slave.messages()
        s = slave.do_step(times[k + 1] - times[k], times[k])
        assert s in (OK, WARNING), f"fmi2DoStep at t = {times[k]} returned {s}:\n{slave.messages()}"
        rows.append(slave.get(outputs))
    return np.array(rows)


# -- the Rust core reference ---------------------------------------------------
RUN_CORE = ROOT / "target" / "release" / "run_core"


@functools.cache
def run_core_binary() -> Path:
    """Builds (or confirms up to date) the core CLI (crates/cli/src/bin/run_core.rs)
    once per session; a release build of it needs no dev-dependency."""
    cargo = shutil.which("cargo") or str(Path.home() / ".cargo" / "bin" / "cargo")
    r = subprocess.run([cargo, "build", "--release", "-q", "-p", "r2r-cli", "--bin", "run_core"], cwd=ROOT,
                       capture_output=True, text=True)
    if r.returncode != 0 or not RUN_CORE.is_file():
        raise Missing(f"cannot build crates/cli/src/bin/run_core.rs:\n{r.stderr}")
    return RUN_CORE


def write_input_csv(path: Path, times, values: dict, rates: dict) -> None:
    names = list(values)
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["time"] + [c for n in names for c in (n, f"{n}:rate")])
        for k, t in enumerate(times):
            w.writerow([repr(float(t))] + [repr(float(x)) for n in names for x in (values[n][k], rates[n][k])])


def read_csv(path: Path) -> dict[str, np.ndarray]:
    with open(path) as f:
        rows = list(csv.reader(f))
    header, data = rows[0], np.array([[float(x) for x in r] for r in rows[1:]])
    return {h: data[:, i] for i, h in enumerate(header)}


def run_core(machine: str, times, values: dict, rates: dict, params: dict, tolerance: float) -> dict:
    """The scenario through the Rust core directly (crates/cli/src/bin/run_core.rs)."""
    binary = run_core_binary()
    WORK_DIR.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory(dir=WORK_DIR) as tmp:
        inp, out = Path(tmp) / "in.csv", Path(tmp) / "out.csv"
        write_input_csv(inp, times, values, rates)
        args = [str(binary), machine, str(inp), str(out), f"tolerance={tolerance!r}"]
        args += [f"{k}={str(v).lower() if isinstance(v, bool) else v!r}" for k, v in params.items()]
        r = subprocess.run(args, capture_output=True, text=True)
        if r.returncode != 0:
            raise RuntimeError(f"run_core failed:\n{r.stderr}")
        return read_csv(out)


# -- scenarios -------------------------------------------------------------------
SPEED_RAMP = {"control_mode": 1, "span[1].b0": 0.1}
SPEED_RAMP_STOP = 5.0
SPEED_RAMP_TOL = 1e-6


def speed_ramp_signal() -> np.ndarray:
    """v_ref: 0 -> 1 m/s in 2 s (rate 0.5 m/s^2), then held, as an fmpy input table.

    fmpy holds the first sample with a zero derivative and gives a breakpoint
    the slope of the segment before it; the table therefore starts before t = 0
    (on the same line) and repeats t = 2 s, so that fmpy's values and rates are
    those of the ramp itself on every step.
    """
    return np.array([(-2.0, -1.0), (2.0, 1.0), (2.0, 1.0), (SPEED_RAMP_STOP + 1.0, 1.0)],
                    dtype=[("time", np.float64), ("v_ref", np.float64)])


def fmpy_schedule(signal: np.ndarray, times) -> tuple[dict, dict]:
    """The values and rates fmpy's Input applies at each communication point
    (its own interpolation routine, so the core run sees the same numbers)."""
    names = [n for n in signal.dtype.names if n != "time"]
    t = signal["time"]
    table = np.stack([signal[n] for n in names])
    values = {n: [] for n in names}
    rates = {n: [] for n in names}
    for time in times:
        v, d = Input.interpolate(time=time, t=t, table=table, discrete=False, after_event=True)
        for i, n in enumerate(names):
            values[n].append(float(v[i]))
            rates[n].append(float(d[i]))
    return values, rates


def speed_ramp_outputs(name: str) -> list[str]:
    v = variables(name)
    return [n for n in v if v[n].causality == "output" and n.endswith((".T", ".v", ".w_50", ".R"))]


@functools.cache
def speed_ramp_fmpy(name: str, step: float):
    """simulate_fmu of the speed-ramp scenario (cached per session)."""
    return simulate_fmu(
        str(fmu_path(name)), fmi_type="CoSimulation", start_time=0.0, stop_time=SPEED_RAMP_STOP,
        output_interval=step, relative_tolerance=SPEED_RAMP_TOL, start_values=dict(SPEED_RAMP),
        input=speed_ramp_signal(), set_input_derivatives=True, output=speed_ramp_outputs(name),
    )


def max_rel_diff(a: np.ndarray, b: np.ndarray) -> float:
    """max |a - b| relative to the signal's largest magnitude (0 for two zero signals)."""
    scale = max(np.max(np.abs(a)), np.max(np.abs(b)))
    if scale == 0.0:
        return 0.0
    return float(np.max(np.abs(a - b)) / scale)


def load_golden(scenario: str):
    d = golden_dir()
    spec = json.loads((d / f"{scenario}.json").read_text())
    return spec, read_csv(d / spec["inputs"]), read_csv(d / spec["outputs"])
