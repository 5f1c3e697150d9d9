"""A Model Exchange master for the tests: the FMU's ME interface through
fmpy's FMU2Model, integrated by fmpy's CVode (fmpy.sundials.CVodeSolver) or
by a fixed-step classical RK4 written here, with the inputs applied at every
right-hand-side time.

Why not fmpy.simulate_fmu: its ME loop (fmpy/simulation.py, simulateME)
sets inputs only at output points and inside the root function (CVodeSolver.g),
never in the right-hand side (CVodeSolver.f), so a time-varying input (g2's
sine disturbance, g1's ramp) is seen stale by the integrator. Here the
solver's `set_time` callback, which both f and g call first, also sets the
inputs at that time.

Inputs: a schedule of segments, as a Co-Simulation master gives them with
fmi2SetRealInputDerivatives: from each communication point t_k, every input
is `value_k + rate_k*(t - t_k)` until the next point. ME has no input
derivatives, so the rates the model itself needs (the speed law's dv_ref/dt,
the disturbance's rate at the string's end) are given through the rate
inputs `v_ref_rate` and `span[i].disturbance_rate` (docs/model-exchange.md).
A communication point where the inputs jump or change their rate is an
input event: the master enters event mode, sets the new segment and
restarts the integrator there, as a CS step does; where the new segment
only continues the current one (a held input, a ramp), the integrator goes
on.
"""

from __future__ import annotations

import ctypes

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Model

import r2r

# The inputs whose rate the model uses, and the ME input that carries it.
RATE_INPUTS = {"v_ref": "v_ref_rate"}


def rate_input(name: str) -> str | None:
    """The ME input carrying the rate of input `name`, if the model uses one."""
    if name in RATE_INPUTS:
        return RATE_INPUTS[name]
    if name.endswith(".disturbance"):
        return name + "_rate"
    return None


class Segment:
    """Inputs from t0 on: value + rate*(t - t0) for every name."""

    def __init__(self, t0: float, values: dict, rates: dict):
        self.t0 = t0
        self.values = values
        self.rates = rates

    def at(self, t: float) -> dict:
        dt = t - self.t0
        return {n: v + self.rates.get(n, 0.0) * dt for n, v in self.values.items()}


def continues(current: Segment, new: Segment) -> bool:
    """Whether `new` is `current` continued (same inputs, same rates, the
    values where `current` has arrived, to rounding): then no input event is
    needed, and a multistep integrator keeps its history (a restart at every
    communication point doubled CVode's error on g3, measured)."""
    if current is None or set(new.values) != set(current.values) or new.rates != current.rates:
        return False
    here = current.at(new.t0)
    return all(abs(here[n] - v) <= 1e-12 * max(1.0, abs(v)) for n, v in new.values.items())


class RK4:
    """Classical RK4 at a fixed step of at most `h_max`, landing on every
    target time; a sign change of an event indicator within a step is
    located by bisection to `t_tol`, and the step ends just past it: RK4 to
    the last time before the crossing (all four stages on the old side of
    the switch), then one Euler step across (a step ending on the switch
    would sample the new side in its last stage; tests/exchange.rs does the
    same on the ME core). Same interface as fmpy.sundials.CVodeSolver.
    """

    def __init__(self, nx, nz, get_x, set_x, get_dx, get_z, set_time, h_max, t_tol=1e-12):
        self.nx, self.nz = nx, nz
        self.get_x, self.set_x, self.get_dx, self.get_z = get_x, set_x, get_dx, get_z
        self.set_time = set_time
        self.h_max, self.t_tol = h_max, t_tol
        self.cx = (ctypes.c_double * nx)()
        self.cz = (ctypes.c_double * max(nz, 1))()
        # numpy views of the ctypes buffers: copies without a Python loop.
        self.vx = np.ctypeslib.as_array(self.cx)
        self.vz = np.ctypeslib.as_array(self.cz)[:nz]

    def _at(self, t, x):
        """The FMU at time t and states x."""
        self.set_time(t)
        self.vx[:] = x
        self.set_x(self.cx, self.nx)

    def _f(self, t, x):
        self._at(t, x)
        self.get_dx(self.cx, self.nx)
        return self.vx.copy()

    def _z(self, t, x):
        self._at(t, x)
        self.get_z(self.cz, self.nz)
        return self.vz.copy()

    def _rk4(self, t, x, h):
        k1 = self._f(t, x)
        k2 = self._f(t + 0.5 * h, x + 0.5 * h * k1)
        k3 = self._f(t + 0.5 * h, x + 0.5 * h * k2)
        k4 = self._f(t + h, x + h * k3)
        return x + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4)

    def step(self, t, t_next):
        """Integrates from t to t_next or to the first located event; leaves
        the FMU at the end state. Returns (state_event, roots, time)."""
        self.get_x(self.cx, self.nx)
        x = self.vx.copy()
        subs = max(1.0, np.ceil((t_next - t) / self.h_max - 1e-9))
        h = (t_next - t) / subs
        z0 = self._z(t, x)
        while t < t_next:
            hs = t_next - t if t_next - t < 1.5 * h else h
            x1 = self._rk4(t, x, hs)
            z1 = self._z(t + hs, x1)
            crossed = (z0 > 0.0) != (z1 > 0.0)
            if np.any(crossed):
                lo, hi = 0.0, hs
                while hi - lo > self.t_tol:
                    mid = 0.5 * (lo + hi)
                    if np.any((z0 > 0.0) != (self._z(t + mid, self._rk4(t, x, mid)) > 0.0)):
                        hi = mid
                    else:
                        lo = mid
                x_lo = self._rk4(t, x, lo) if lo > 0.0 else x
                x1 = x_lo + (hi - lo) * self._f(t + lo, x_lo)
                t_end = t + hs if hi == hs else t + hi
                z1 = self._z(t_end, x1)
                roots = ((z0 > 0.0) != (z1 > 0.0)).astype(np.int32)
                self._leave(t_end, x1)
                return True, roots, t_end
            t = t_next if t_next - (t + hs) < 1e-12 else t + hs
            x, z0 = x1, z1
        self._leave(t_next, x)
        return False, np.zeros(self.nz, dtype=np.int32), t_next

    def _leave(self, t, x):
        self.set_time(t)
        self.vx[:] = x
        self.set_x(self.cx, self.nx)

    def reset(self, time):
        pass


class Master:
    """One ME instance of a packaged FMU, driven from start to stop."""

    def __init__(self, name: str, params: dict | None = None, instance_name: str = "me-master",
                 path=None):
        path = str(path or r2r.fmu_path(name))
        self.md = read_model_description(path)
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.types = {v.name: v.type for v in self.md.modelVariables}
        self.fmu = FMU2Model(guid=self.md.guid, unzipDirectory=extract(path),
                             modelIdentifier=self.md.modelExchange.modelIdentifier,
                             instanceName=instance_name)
        self.nx = self.md.numberOfContinuousStates
        self.nz = self.md.numberOfEventIndicators
        self.params = dict(params or {})
        self.segment = None
        # Every event handled: (time, kind "state", "step" or "input", the
        # span[i].slack flags after it).
        self.events = []
        self.log = []  # (status, message) of every message the FMU logged
        self.slack_flags = [v.name for v in self.md.modelVariables if v.name.endswith(".slack")]
        self.rhs_evaluations = 0
        self.strict_rates = True

    def _callbacks(self):
        """Callbacks of this instance, kept on it, with a logger that keeps
        the FMU's messages in self.log. fmpy's logger proxy (which formats the
        variadic message) keeps one logger per process, the last one given:
        fmpy's default callbacks would then call the logger of an instance
        freed before (r2r.Slave installs its own), so each master installs
        its own before it runs."""
        from ctypes import byref

        from fmpy import calloc, free
        from fmpy.fmi2 import (fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE,
                               fmi2CallbackFunctions, fmi2CallbackLoggerTYPE)
        from fmpy.logging import addLoggerProxy

        def logger(env, instance, status, category, message):
            self.log.append((int(status), message.decode("utf-8", "replace") if message else ""))

        self._keep = (fmi2CallbackLoggerTYPE(logger), fmi2CallbackAllocateMemoryTYPE(calloc),
                      fmi2CallbackFreeMemoryTYPE(free))
        callbacks = fmi2CallbackFunctions()
        callbacks.logger, callbacks.allocateMemory, callbacks.freeMemory = self._keep
        addLoggerProxy(byref(callbacks))
        self._keep += (callbacks,)
        return callbacks

    # -- variables ---------------------------------------------------------------
    def set(self, values: dict):
        reals = {n: v for n, v in values.items() if self.types[n] == "Real"}
        ints = {n: v for n, v in values.items() if self.types[n] in ("Integer", "Enumeration")}
        bools = {n: v for n, v in values.items() if self.types[n] == "Boolean"}
        if reals:
            self.fmu.setReal([self.vr[n] for n in reals], [float(v) for v in reals.values()])
        if ints:
            self.fmu.setInteger([self.vr[n] for n in ints], [int(v) for v in ints.values()])
        if bools:
            self.fmu.setBoolean([self.vr[n] for n in bools], [bool(v) for v in bools.values()])

    def get(self, names) -> np.ndarray:
        out = np.empty(len(names))
        reals = [i for i, n in enumerate(names) if self.types[n] == "Real"]
        bools = [i for i, n in enumerate(names) if self.types[n] == "Boolean"]
        if reals:
            out[reals] = self.fmu.getReal([self.vr[names[i]] for i in reals])
        if bools:
            out[bools] = self.fmu.getBoolean([self.vr[names[i]] for i in bools])
        return out

    def _inputs_of(self, segment):
        """(value references, values at t0, rates) of a segment's inputs and
        of the rate inputs carrying their rates, as arrays, once per segment."""
        if getattr(self, "_plan", (None,))[0] is not segment:
            names = list(segment.values)
            base = [segment.values[n] for n in names]
            rates = [segment.rates.get(n, 0.0) for n in names]
            for n, rate in segment.rates.items():
                r = rate_input(n)
                if r is None:
                    continue
                if r in self.vr:
                    names.append(r)
                    base.append(rate)
                    rates.append(0.0)
                elif self.strict_rates and rate != 0.0:
                    raise KeyError(f"{n} has rate {rate} but the FMU has no input {r}")
            assert all(self.types[n] == "Real" for n in names), names
            vrs = (ctypes.c_uint * len(names))(*[self.vr[n] for n in names])
            buffer = (ctypes.c_double * len(names))()
            self._plan = (segment, vrs, buffer, np.ctypeslib.as_array(buffer) if names else None,
                          np.array(base), np.array(rates))
        return self._plan

    def _apply_inputs(self, t: float):
        """The segment's inputs at t: value + rate*(t - t0), as Segment.at."""
        _, vrs, buffer, view, base, rates = self._inputs_of(self.segment)
        if view is None:
            return
        view[:] = base + rates * (t - self.segment.t0)
        self.fmu.fmi2SetReal(self.fmu.component, vrs, len(vrs), buffer)

    def set_time(self, t: float):
        self.fmu.setTime(t)
        if self.segment is not None:
            self._apply_inputs(t)

    def _get_dx(self, dx, nx):
        self.rhs_evaluations += 1
        self.fmu.getDerivatives(dx, nx)

    # -- the run -------------------------------------------------------------------
    def _event_iteration(self):
        while True:
            needed, terminate, _, _, _, _ = self.fmu.newDiscreteStates()
            if terminate:
                return True
            if not needed:
                return False

    def _event(self, t, kind):
        """Event mode at t: the event iteration, the slack flags after it."""
        self.fmu.enterEventMode()
        terminated = self._event_iteration()
        self.events.append((t, kind, tuple(self.get(self.slack_flags) > 0.5)))
        self.fmu.enterContinuousTimeMode()
        return terminated

    def run(self, times, segment_at, outputs, solver="CVode", rtol=1e-8, h_max=None):
        """Outputs at `times` (a communication grid from times[0]); the inputs
        over [times[k], times[k+1]) are `segment_at(k, times[k])` (a Segment;
        returning the segment already applied continues it without an event).
        Returns the rows and the events. `solver` is "CVode" (fmpy's, BDF
        with atol = rtol*nominal, as simulate_fmu makes it) or "RK4"."""
        fmu = self.fmu
        fmu.instantiate(callbacks=self._callbacks(), loggingOn=True)
        fmu.setupExperiment(tolerance=rtol, startTime=times[0])
        self.set(self.params)
        fmu.enterInitializationMode()
        self.segment = segment_at(0, times[0])
        self._apply_inputs(times[0])  # fmi2SetTime is not allowed here
        fmu.exitInitializationMode()
        if self._event_iteration():
            raise RuntimeError("terminated in the initial event update")
        fmu.enterContinuousTimeMode()
        args = dict(nx=self.nx, nz=self.nz, get_x=fmu.getContinuousStates, set_x=fmu.setContinuousStates,
                    get_dx=self._get_dx, get_z=fmu.getEventIndicators, set_time=self.set_time)
        if solver == "CVode":
            from fmpy.sundials import CVodeSolver

            class NoInput:  # inputs are set in set_time, at every f and g call
                def apply(self, *a, **k):
                    pass

            integrator = CVodeSolver(get_nominals=fmu.getNominalsOfContinuousStates, input=NoInput(),
                                     startTime=times[0], maxStep=times[-1] - times[0],
                                     relativeTolerance=rtol, maxNumSteps=100000, **args)

        elif solver == "RK4":
            integrator = RK4(h_max=h_max, **args)
        else:
            raise ValueError(solver)
        rows = [self.get(outputs)]
        t = times[0]
        terminated = False
        for k in range(len(times) - 1):
            segment = segment_at(k, times[k]) if k > 0 else self.segment
            if segment is not self.segment and not continues(self.segment, segment):
                # An input event: the new segment from t_k on.
                self.segment = segment
                self.set_time(t)
                terminated = self._event(t, "input")
                integrator.reset(t)
            while not terminated and not np.isclose(t, times[k + 1], rtol=0.0, atol=1e-13):
                state_event, _, t = integrator.step(t, times[k + 1])
                self.set_time(t)
                step_event, terminated = fmu.completedIntegratorStep()
                if terminated:
                    break
                if state_event or step_event:
                    terminated = self._event(t, "state" if state_event else "step")
                    integrator.reset(t)
            if terminated:
                break
            t = times[k + 1]
            rows.append(self.get(outputs))
        fmu.terminate()
        fmu.freeInstance()
        return np.array(rows)


def golden_segments(spec, inputs):
    """The golden scenario's input schedule (tests/data/golden/README.md)."""
    names = [c for c in inputs if c != "time" and not c.endswith(":rate")]

    def segment_at(k, t):
        values = {n: float(inputs[n][k]) for n in names}
        rates = {n: float(inputs[f"{n}:rate"][k]) for n in names if f"{n}:rate" in inputs}
        return Segment(t, values, rates)

    return segment_at


def machine_fmu(preset: str, name: str, parameters: dict):
    """An FMU of `preset` with some TOML parameters changed (those that fix
    the state layout, like n, cannot change in Model Exchange), packed by
    fmu-build from the library already built; cached per session."""
    import re
    import shutil
    import subprocess

    out = r2r.WORK_DIR / "fmu"
    path = out / f"r2r_{name}.fmu"
    lib = r2r.ROOT / "target" / "release" / "libr2r_fmi2.so"
    if path.is_file() and lib.is_file() and path.stat().st_mtime >= lib.stat().st_mtime:
        return path
    text = (r2r.ROOT / "modelDescription" / f"{preset}.toml").read_text()
    text = re.sub(r'^name = ".*"$', f'name = "{name}"', text, count=1, flags=re.M)
    for key, value in parameters.items():
        text, count = re.subn(rf"^{re.escape(key)} = .*$", f"{key} = {value!r}", text, count=1, flags=re.M)
        if count != 1:
            raise KeyError(f"{key} is not a line of {preset}.toml")
    machines = r2r.WORK_DIR / "machines"
    machines.mkdir(parents=True, exist_ok=True)
    toml = machines / f"{name}.toml"
    toml.write_text(text)
    cargo = shutil.which("cargo") or str(r2r.Path.home() / ".cargo" / "bin" / "cargo")
    r = subprocess.run([cargo, "run", "--release", "-q", "-p", "fmu-build", "--", "--no-build",
                        "--platforms", "linux64", "--out", str(out), str(toml)],
                       cwd=r2r.ROOT, capture_output=True, text=True)
    if r.returncode != 0 or not path.is_file():
        raise r2r.Missing(f"fmu-build could not pack {toml}:\n{r.stderr}")
    return path
