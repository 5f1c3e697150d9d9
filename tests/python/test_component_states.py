"""FMU states of the component FMUs (speed law, tension PI, drive;
docs/coupling.md): get, set, serialize and deserialize through fmpy, and a
replay from a saved state that repeats the run bit for bit."""

import os
import shutil

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave

import r2r
from coupling import master as closed_loop

FMU_DIR = str(r2r.FMU_DIR)
COMPONENTS = ["r2r_uflex_tension_pi.fmu", "r2r_uflex_speed_law.fmu", "r2r_drive.fmu"]
H = 1e-3


class Component:
    def __init__(self, path, unzipped, name):
        self.md = read_model_description(path)
        self.fmu = FMU2Slave(guid=self.md.guid, unzipDirectory=unzipped,
                             modelIdentifier=self.md.coSimulation.modelIdentifier,
                             instanceName=name)
        self.fmu.instantiate()
        self.fmu.setupExperiment(startTime=0.0)
        self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()
        real = [v for v in self.md.modelVariables if v.type == "Real"]
        self.inputs = [(v.valueReference, float(v.start)) for v in real if v.causality == "input"]
        self.outputs = [v.valueReference for v in real if v.causality == "output"]

    def replay(self, k0, k1):
        """Steps k0..k1 with every input its start perturbed by a few
        percent (additively where it starts at 0); the outputs after each."""
        seen = []
        for k in range(k0, k1):
            values = []
            for i, (_, x0) in enumerate(self.inputs):
                s = np.sin(0.7 * k + i)
                values.append(0.1 * s if x0 == 0.0 else x0 * (1 + 0.05 * s))
            self.fmu.setReal([vr for vr, _ in self.inputs], values)
            self.fmu.doStep(k * H, H)
            seen.append(self.fmu.getReal(self.outputs))
        return np.array(seen)

    def close(self, terminate=True):
        # After an fmi2Error the instance is in state Error: only freed.
        if terminate:
            self.fmu.terminate()
        self.fmu.freeInstance()


@pytest.fixture(params=COMPONENTS)
def fmu(request):
    path = os.path.join(FMU_DIR, request.param)
    if not os.path.exists(path):
        pytest.fail(f"{request.param} missing: run `cargo run --release -p fmu-build`", pytrace=False)
    unzipped = extract(path)
    yield path, unzipped
    shutil.rmtree(unzipped, ignore_errors=True)


def test_component_fmus_declare_fmu_states(fmu):
    cs = read_model_description(fmu[0]).coSimulation
    assert cs.canGetAndSetFMUstate and cs.canSerializeFMUstate


def test_a_saved_state_replays_bit_for_bit(fmu):
    path, unzipped = fmu
    a = Component(path, unzipped, "a")
    a.replay(0, 25)
    state = a.fmu.getFMUstate()
    saved = a.fmu.serializeFMUstate(state)
    first = a.replay(25, 50)
    # The run moves: outputs are not constant.
    assert np.ptp(first, axis=0).max() > 0
    a.fmu.setFMUstate(state)
    assert np.array_equal(a.replay(25, 50), first)
    a.fmu.freeFMUstate(state)
    # Serialized, into another instance: the same outputs, bit for bit.
    b = Component(path, unzipped, "b")
    restored = b.fmu.deSerializeFMUstate(saved)
    b.fmu.setFMUstate(restored)
    assert np.array_equal(b.replay(25, 50), first)
    b.fmu.freeFMUstate(restored)
    # Corrupted bytes are refused (fmi2Error), not read.
    bad = bytearray(saved)
    bad[-2] ^= 0x10
    with pytest.raises(FMICallException):
        b.fmu.deSerializeFMUstate(bytes(bad))
    a.close()
    b.close(terminate=False)


def test_a_plant_state_is_refused_by_a_component(fmu):
    path, unzipped = fmu
    c = Component(path, unzipped, "c")
    plant_path = os.path.join(FMU_DIR, "r2r_uflex.fmu")
    plant_dir = extract(plant_path)
    try:
        md = read_model_description(plant_path)
        plant = FMU2Slave(guid=md.guid, unzipDirectory=plant_dir,
                          modelIdentifier=md.coSimulation.modelIdentifier, instanceName="plant")
        plant.instantiate()
        saved = plant.serializeFMUstate(plant.getFMUstate())
        # Another FMU's bytes: its GUID is not the component's.
        with pytest.raises(FMICallException):
            c.fmu.deSerializeFMUstate(saved)
        plant.freeInstance()
    finally:
        shutil.rmtree(plant_dir, ignore_errors=True)
        c.close(terminate=False)


def test_the_closed_loop_replays_from_saved_states_across_the_ramp_end():
    # Plant, tension PI and two drives (coupling/master.py's loop,
    # h = 1 ms): every instance's state saved at t = 1.9 s, the loop run on
    # to 2.1 s (across the ramp's end), then run again from the states, in
    # the same instances and in fresh ones given nothing but the
    # deserialized states (not even the drives' tau_start): the same
    # tensions and torques bit for bit.
    m = closed_loop
    r2r.require_fmus(*r2r.CLOSED_LOOP_FMUS)

    def instances(configure):
        plant = m.Slave(os.path.join(FMU_DIR, "r2r_uflex.fmu"), "plant")
        ctrl = m.Slave(os.path.join(FMU_DIR, "r2r_uflex_tension_pi.fmu"), "controller")
        motors = [n[: -len(".tau")] for n in ctrl.names("output") if n.endswith(".tau")]
        drives = [m.Slave(os.path.join(FMU_DIR, "r2r_drive.fmu"), f"drive_{r}") for r in motors]
        if configure:
            for r, d in zip(motors, drives):
                d.set(["tau_start"], [plant.start(f"{r}.tau")])
        slaves = [plant, ctrl, *drives]
        for s in slaves:
            s.fmu.setupExperiment(startTime=0.0)
            s.fmu.enterInitializationMode()
            s.fmu.exitInitializationMode()
        return plant, ctrl, motors, drives, slaves

    plant, ctrl, motors, drives, slaves = instances(configure=True)
    measured = [n for n in plant.names("output") if n in set(ctrl.names("input"))]
    spans = [f"span[{i}].T" for i in range(1, 5)]
    h = 1e-3

    def step(k, plant, ctrl, drives, slaves):
        t = k * h
        v, rate = m.v_ref(t)
        ctrl.set(measured, plant.get(measured))
        ctrl.set(["v_ref", "v_ref_rate"], [v, rate])
        commands = ctrl.get([f"{r}.tau" for r in motors])
        shaft = []
        for d, c in zip(drives, commands):
            d.set(["tau_ref"], [c])
            shaft += d.get(["tau"])
        plant.set([f"{r}.tau" for r in motors], shaft)
        plant.set(["v_ref"], [v])
        for s in slaves:
            s.fmu.doStep(t, h)
        return plant.get(spans) + commands + shaft

    for k in range(1900):
        step(k, plant, ctrl, drives, slaves)
    states = [s.fmu.getFMUstate() for s in slaves]
    saved = [s.fmu.serializeFMUstate(st) for s, st in zip(slaves, states)]
    first = np.array([step(k, plant, ctrl, drives, slaves) for k in range(1900, 2100)])
    # The ramp's end is inside: the torques move (measured: the unwinder's
    # command by 2.75 N.m, the rewinder's by 0.043 N.m).
    assert np.ptp(first[:, 4:6], axis=0).min() > 0.02
    for s, st in zip(slaves, states):
        s.fmu.setFMUstate(st)
    again = np.array([step(k, plant, ctrl, drives, slaves) for k in range(1900, 2100)])
    assert np.array_equal(again, first)
    fresh_plant, fresh_ctrl, _, fresh_drives, fresh = instances(configure=False)
    for s, b in zip(fresh, saved):
        s.fmu.setFMUstate(s.fmu.deSerializeFMUstate(b))
    replayed = np.array([step(k, fresh_plant, fresh_ctrl, fresh_drives, fresh)
                         for k in range(1900, 2100)])
    assert np.array_equal(replayed, first)
    for s in slaves + fresh:
        s.close()
