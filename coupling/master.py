"""The closed loop through fmpy: plant, tension controller and drives as
FMU2Slave instances, coupled at a fixed communication step
(docs/coupling.md, "Through the FMUs"). examples/closed_loop_fmpy.py runs
and plots it; tests/python/test_closed_loop.py, test_ssp.py and
test_component_states.py check it.

The FMUs it needs are those `fmu-build` packs: `r2r_<machine>.fmu` (the
plant), `r2r_<machine>_tension_pi.fmu` or `r2r_<machine>_speed_law.fmu`,
and `r2r_drive.fmu` (one instance per motor roll, tension_pi only; the speed
law drives the plant directly, as the built-in `control_mode = 1` does).
Variable names are those of docs/coupling.md and FMU.md; the motor rolls are
found from the controller's `<roll>.tau` outputs, so the same code serves
every machine.

At each communication point t:
  1. the plant's outputs (`<roll>.omega`, `.R`, `.J`, `span[i].T`) go to the
     controller's inputs of the same name, with `v_ref` and `v_ref_rate`;
  2. the controller's `<roll>.tau` go to the drives' `tau_ref`;
  3. the drives' `tau` (the shaft torque, no feed-through) go to the
     plant's `<roll>.tau`;
  4. every FMU steps from t to t + h with its inputs held.
This is the loop of tests/controllers_loop.rs, which runs the same models
through the Rust core.
"""

import os
import shutil

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave


def v_ref(t, rate=0.5, v_final=1.0):
    """Speed reference of the benchmark: 0 to v_final at `rate`, value and rate."""
    if t < v_final / rate:
        return rate * t, rate
    return v_final, 0.0


class Slave:
    """One FMU instance with its variables by name."""

    def __init__(self, path, instance_name, logging=False):
        self.md = read_model_description(path)
        self.dir = extract(path)
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.vars = {v.name: v for v in self.md.modelVariables}
        self.fmu = FMU2Slave(
            guid=self.md.guid,
            unzipDirectory=self.dir,
            modelIdentifier=self.md.coSimulation.modelIdentifier,
            instanceName=instance_name,
        )
        self.fmu.instantiate(loggingOn=logging)

    def names(self, causality):
        return [v.name for v in self.md.modelVariables if v.causality == causality]

    def start(self, name):
        return float(self.vars[name].start)

    def get(self, names):
        return self.fmu.getReal([self.vr[n] for n in names])

    def set(self, names, values):
        self.fmu.setReal([self.vr[n] for n in names], list(values))

    def set_start(self, values):
        """Parameters by name, of any type (before initialization)."""
        for name, value in values.items():
            ty = self.vars[name].type
            if ty == "Integer":
                self.fmu.setInteger([self.vr[name]], [int(value)])
            elif ty == "Boolean":
                self.fmu.setBoolean([self.vr[name]], [bool(value)])
            else:
                self.fmu.setReal([self.vr[name]], [float(value)])

    def get_any(self, name):
        """One variable of any type, as a number."""
        ty, vr = self.vars[name].type, [self.vr[name]]
        if ty == "Integer":
            return self.fmu.getInteger(vr)[0]
        if ty == "Boolean":
            return float(self.fmu.getBoolean(vr)[0])
        return self.fmu.getReal(vr)[0]

    def close(self):
        self.fmu.terminate()
        self.fmu.freeInstance()
        shutil.rmtree(self.dir, ignore_errors=True)


def run(fmu_dir, machine, controller, h, stop, ctrl_params=None, drive_params=None,
        plant_params=None, drives=True, logging=False, profile=None, line_speed=None,
        record=(), events=()):
    """The loop; returns (columns, data, worst status per FMU instance).

    `profile(t)` gives the speed reference and its rate (default `v_ref`);
    `line_speed` names the plant output fed to the controller's `v_line`
    (the winder functions' measured line speed, e.g. "idler1.V"; default
    the reference); `record` names further plant or controller outputs to
    record; `events` are `(t, "plant" or "ctrl", {name: value})` set at the
    first communication point at or after `t`. The controller's outputs
    that are plant inputs besides the motor torques (a dancer's loading
    force `<dancer>.F`) go to the plant at step 3.
    """
    profile = profile or v_ref
    plant = Slave(os.path.join(fmu_dir, f"r2r_{machine}.fmu"), "plant")
    ctrl = Slave(os.path.join(fmu_dir, f"r2r_{machine}_{controller}.fmu"), controller, logging)
    plant.set_start(plant_params or {})
    ctrl.set_start(ctrl_params or {})
    # Motor rolls: the controller's torque outputs.
    motors = [n[: -len(".tau")] for n in ctrl.names("output") if n.endswith(".tau")]
    spans = sorted(
        {n.split(".")[0] for n in plant.names("output") if n.startswith("span[")},
        key=lambda s: int(s[5:-1]),
    )
    use_drives = drives
    drives = {}
    if controller == "tension_pi" and use_drives:
        for roll in motors:
            d = Slave(os.path.join(fmu_dir, "r2r_drive.fmu"), f"drive_{roll}", logging)
            # Start at the torque that holds the plant at rest (FMU.md start values).
            d.set(["tau_start"], [plant.start(f"{roll}.tau")])
            d.set_start(drive_params or {})
            drives[roll] = d

    slaves = [plant, ctrl, *drives.values()]
    for s in slaves:
        s.fmu.setupExperiment(startTime=0.0)
        s.fmu.enterInitializationMode()
        s.fmu.exitInitializationMode()

    ctrl_in = set(ctrl.names("input"))
    measured = [n for n in plant.names("output") if n in ctrl_in]
    plant_in = set(plant.names("input"))
    torques = {f"{r}.tau" for r in motors}
    loads = [n for n in ctrl.names("output") if n in plant_in and n not in torques]
    plant_out = set(plant.names("output"))
    recorded = [(plant if n in plant_out else ctrl, n) for n in record]
    pending = sorted(events, key=lambda e: e[0])
    by_name = {"plant": plant, "ctrl": ctrl}
    t_set = [n for n in ctrl.names("output") if n.endswith(".T_set")]
    status = {id(s): 0 for s in slaves}
    rows = []
    steps = int(round(stop / h))
    for k in range(steps + 1):
        t = k * h
        while pending and pending[0][0] <= t + 1e-9 * h:
            _, who, values = pending.pop(0)
            by_name[who].set_start(values)
        v, rate = profile(t)
        # 1. plant -> controller
        ctrl.set(measured, plant.get(measured))
        ctrl.set(["v_ref", "v_ref_rate"], [v, rate])
        if "v_line" in ctrl_in:
            ctrl.set(["v_line"], plant.get([line_speed]) if line_speed else [v])
        commands = ctrl.get([f"{r}.tau" for r in motors])
        # 2./3. controller -> drives -> plant
        if drives:
            shaft = []
            for roll, cmd in zip(motors, commands):
                drives[roll].set(["tau_ref"], [cmd])
                shaft += drives[roll].get(["tau"])
        else:
            shaft = commands
        plant.set([f"{r}.tau" for r in motors], shaft)
        if loads:
            plant.set(loads, ctrl.get(loads))
        plant.set(["v_ref"], [v])
        tensions = plant.get([f"{s}.T" for s in spans])
        speeds = plant.get([f"{r}.V" for r in motors])
        extra = [float(s.get_any(n)) for s, n in recorded]
        rows.append([t, v, *tensions, *speeds, *commands, *shaft, *ctrl.get(t_set), *extra])
        if k == steps:
            break
        # 4. every FMU steps over [t, t + h]
        for s in slaves:
            st = s.fmu.fmi2DoStep(s.fmu.component, t, h, 1)
            status[id(s)] = max(status[id(s)], st)
            if st > 1:
                raise RuntimeError(f"{s.fmu.instanceName}: fmi2DoStep returned {st} at t = {t}")
    for s in slaves:
        s.close()
    columns = (
        ["time", "v_ref"]
        + [f"{s}.T" for s in spans]
        + [f"{r}.V" for r in motors]
        + [f"{r}.tau_cmd" for r in motors]
        + [f"{r}.tau" for r in motors]
        + t_set
        + list(record)
    )
    names = {id(s): s.fmu.instanceName for s in slaves}
    return columns, np.array(rows), {names[k]: v for k, v in status.items()}
