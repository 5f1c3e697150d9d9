"""An SSP (System Structure and Parameterization 1.0) package that couples
the plant, the tension controller and one drive per motor roll
(docs/coupling.md, "SSP"), and its run with fmpy. examples/make_ssp.py
writes (and runs) it; tests/python/test_ssp.py checks it.

The package holds `SystemStructure.ssd` (valid against the SSP 1.0
schema, tests/python/test_ssp.py) and the FMUs under `resources/`.
Connections are read from the FMUs' own modelDescription.xml: every
controller input that is a plant output of the same name (`<roll>.omega`,
`.R`, `.J`, `span[i].T`), controller `<roll>.tau` -> drive `tau_ref`, drive
`tau` -> plant `<roll>.tau`; `v_ref` and `v_ref_rate` are inputs of the
system. Each drive's `tau_start` is bound to the plant's holding torque
(the start value of the plant's `<roll>.tau`) by a ParameterBinding with
inline values, which system-simulation tools apply. Units carry their SI
exponents, taken from the FMUs' own UnitDefinitions.

fmpy's `simulate_ssp` (0.3.32, fmpy/ssp/simulation.py) differs from an FMI
master in three ways:
  - it does not apply the SSD's ParameterBindings (only a `parameter_set`
    argument): `run` passes the SSD's own bindings as that argument;
  - it sets every connector to 0 before the first step and never
    propagates the FMUs' initial values (SSP 1.0 connectors have no start
    values), so the controller's first inputs are `<roll>.R = 0`,
    `<roll>.J = 0`: a radius of 0 is no measurement. The controller keeps
    its start values then (fmi2Warning, logged once per input; docs/
    coupling.md, "SSP"), so the plain call runs, with a lurch at the start.
    `fmi_initialization()` starts every connector at its FMU's value after
    initialization (inputs: their start values, outputs: the initial
    outputs), which is what an FMI master's initialization of the
    connected system gives here, since the controller's input start values
    are the plant's initial outputs (at rest: `R0`, `J(R0)`, `T_init`);
    `run` uses it unless told not to;
  - it steps the components in document order with the outputs of the
    previous step (Jacobi) and records the outputs after each step under
    the step's start time; the closed loop of coupling/master.py passes
    each output on at once (Gauss-Seidel), so the controller's command
    reaches the drives one step earlier there.
"""

import contextlib
import os
import zipfile
from xml.sax.saxutils import quoteattr

from fmpy import read_model_description

SSD_NS = "http://ssp-standard.org/SSP1/SystemStructureDescription"
SSC_NS = "http://ssp-standard.org/SSP1/SystemStructureCommon"
SSV_NS = "http://ssp-standard.org/SSP1/SystemStructureParameterValues"


def variables(path):
    md = read_model_description(path, validate=False)
    return {v.name: v for v in md.modelVariables}


def unit_definitions(paths):
    """Every unit the FMUs declare, by name, with its SI exponents."""
    units = {}
    for path in paths:
        for u in read_model_description(path, validate=False).unitDefinitions:
            units.setdefault(u.name, u.baseUnit)
    return units


def unit_element(name, base):
    attrs = ""
    if base is not None:
        for k in ("kg", "m", "s", "A", "K", "mol", "cd", "rad"):
            if getattr(base, k):
                attrs += f' {k}="{getattr(base, k)}"'
        if base.factor != 1.0:
            attrs += f' factor="{base.factor!r}"'
        if base.offset != 0.0:
            attrs += f' offset="{base.offset!r}"'
    return f'    <ssc:Unit name={quoteattr(name)}><ssc:BaseUnit{attrs}/></ssc:Unit>'


def connector(v, kind):
    """An SSD connector for FMU variable `v`, typed as the FMU declares it."""
    kind_type = {"Real": "ssc:Real", "Integer": "ssc:Integer", "Boolean": "ssc:Boolean"}[v.type]
    unit = f" unit={quoteattr(v.unit)}" if v.type == "Real" and v.unit else ""
    return f'        <ssd:Connector name={quoteattr(v.name)} kind="{kind}"><{kind_type}{unit}/></ssd:Connector>'


def system(fmu_dir, machine, ctrl_parameters=None, plant_parameters=None, line_speed=None):
    """The SSD text, the FMU files to pack, and the parameters bound.

    `ctrl_parameters` and `plant_parameters` ({name: value}) are bound
    to the controller and the plant; `line_speed` names the plant output
    connected to the controller's `v_line` (the winder functions' line
    speed; without it the system's `v_ref` is). The controller's outputs
    that are plant inputs besides the motor torques (a dancer's loading
    force `<dancer>.F`) are connected to them."""
    plant_file = f"r2r_{machine}.fmu"
    ctrl_file = f"r2r_{machine}_tension_pi.fmu"
    drive_file = "r2r_drive.fmu"
    plant = variables(os.path.join(fmu_dir, plant_file))
    ctrl = variables(os.path.join(fmu_dir, ctrl_file))
    drive = variables(os.path.join(fmu_dir, drive_file))
    motors = [n[: -len(".tau")] for n, v in ctrl.items() if v.causality == "output" and n.endswith(".tau")]
    measured = [n for n, v in ctrl.items() if v.causality == "input" and n in plant
                and plant[n].causality == "output"]
    units = sorted({v.unit for fmu in (plant, ctrl, drive) for v in fmu.values()
                    if v.type == "Real" and v.unit})
    declared = unit_definitions(os.path.join(fmu_dir, f) for f in (plant_file, ctrl_file, drive_file))

    elements, connections, parameters = [], [], {}

    def component(name, source, conns, bindings=None):
        lines = [f'      <ssd:Component name="{name}" type="application/x-fmu-sharedlibrary" '
                 f'source="resources/{source}">', "        <ssd:Connectors>"]
        lines += ["  " + c for c in conns]
        lines.append("        </ssd:Connectors>")
        if bindings:
            lines += ["        <ssd:ParameterBindings>", "          <ssd:ParameterBinding>",
                      "            <ssd:ParameterValues>",
                      f'              <ssv:ParameterSet version="1.0" name="{name}">',
                      "                <ssv:Parameters>"]
            for p, (ty, value) in bindings.items():
                text = str(value).lower() if ty == "Boolean" else repr(value)
                lines.append(f'                  <ssv:Parameter name={quoteattr(p)}>'
                             f'<ssv:{ty} value="{text}"/></ssv:Parameter>')
            lines += ["                </ssv:Parameters>", "              </ssv:ParameterSet>",
                      "            </ssd:ParameterValues>", "          </ssd:ParameterBinding>",
                      "        </ssd:ParameterBindings>"]
        lines.append("      </ssd:Component>")
        elements.append("\n".join(lines))

    def connect(a, ca, b, cb):
        connections.append(f'      <ssd:Connection startElement="{a}" startConnector={quoteattr(ca)} '
                           f'endElement="{b}" endConnector={quoteattr(cb)}/>')

    def typed(fmu, values):
        def cast(ty, v):
            return {"Integer": int, "Boolean": bool}.get(ty, float)(v)
        return {n: (fmu[n].type, cast(fmu[n].type, v)) for n, v in (values or {}).items()}

    torques = {f"{r}.tau" for r in motors}
    loads = [n for n, v in ctrl.items() if v.causality == "output" and n not in torques
             and n in plant and plant[n].causality == "input"]
    line = [line_speed] if line_speed and line_speed not in measured else []
    plant_conns = [connector(plant[f"{r}.tau"], "input") for r in motors]
    plant_conns += [connector(plant[n], "input") for n in loads]
    plant_conns += [connector(plant[n], "output") for n in measured + line]
    component("plant", plant_file, plant_conns, typed(plant, plant_parameters))
    for n, value in (plant_parameters or {}).items():
        parameters[f"plant.{n}"] = value

    has_v_line = "v_line" in ctrl and ctrl["v_line"].causality == "input"
    ctrl_in = measured + ["v_ref", "v_ref_rate"] + (["v_line"] if has_v_line else [])
    ctrl_conns = [connector(ctrl[n], "input") for n in ctrl_in]
    ctrl_conns += [connector(ctrl[f"{r}.tau"], "output") for r in motors]
    ctrl_conns += [connector(ctrl[n], "output") for n in loads]
    component("controller", ctrl_file, ctrl_conns, typed(ctrl, ctrl_parameters))
    for n, value in (ctrl_parameters or {}).items():
        parameters[f"controller.{n}"] = value
    for n in measured:
        connect("plant", n, "controller", n)
    for n in loads:
        connect("controller", n, "plant", n)
    for n in ("v_ref", "v_ref_rate"):
        connections.append(f'      <ssd:Connection startConnector="{n}" endElement="controller" '
                           f'endConnector="{n}"/>')
    if has_v_line and line_speed:
        connect("plant", line_speed, "controller", "v_line")
    elif has_v_line:
        connections.append('      <ssd:Connection startConnector="v_ref" endElement="controller" '
                           'endConnector="v_line"/>')

    for r in motors:
        d = f"drive_{r}"
        hold = float(plant[f"{r}.tau"].start)
        parameters[f"{d}.tau_start"] = hold
        component(d, drive_file, [connector(drive["tau_ref"], "input"), connector(drive["tau"], "output")],
                  {"tau_start": ("Real", hold)})
        connect("controller", f"{r}.tau", d, "tau_ref")
        connect(d, "tau", "plant", f"{r}.tau")

    unit_defs = "\n".join(unit_element(u, declared.get(u)) for u in units)
    ssd = f"""<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssd="{SSD_NS}" xmlns:ssc="{SSC_NS}" xmlns:ssv="{SSV_NS}"
    version="1.0" name="r2r_{machine}_closed_loop">
  <ssd:System name="closed_loop" description="r2r_{machine}: plant, decentralised tension PI, one drive per motor roll">
    <ssd:Connectors>
      <ssd:Connector name="v_ref" kind="input"><ssc:Real unit="m/s"/></ssd:Connector>
      <ssd:Connector name="v_ref_rate" kind="input"><ssc:Real unit="m/s2"/></ssd:Connector>
    </ssd:Connectors>
    <ssd:Elements>
{chr(10).join(elements)}
    </ssd:Elements>
    <ssd:Connections>
{chr(10).join(connections)}
    </ssd:Connections>
  </ssd:System>
  <ssd:Units>
{unit_defs}
  </ssd:Units>
  <ssd:DefaultExperiment startTime="0.0" stopTime="3.0"/>
</ssd:SystemStructureDescription>
"""
    return ssd, [plant_file, ctrl_file, drive_file], parameters


# The dancer line in dancer-position control (docs/coupling.md, "Winder
# functions"): the rewinder's speed trimmed by the dancer's position, the
# radius estimate's line speed idler1's surface speed; `write(...,
# **DANCER_LOOP)`.
DANCER_LOOP = {"ctrl_parameters": {"rewinder.mode": 2}, "line_speed": "idler1.V"}


def write(fmu_dir, machine, out, **kw):
    ssd, files, parameters = system(fmu_dir, machine, **kw)
    with zipfile.ZipFile(out, "w", zipfile.ZIP_DEFLATED) as z:
        z.writestr("SystemStructure.ssd", ssd)
        for f in files:
            z.write(os.path.join(fmu_dir, f), f"resources/{f}")
    return parameters


def bindings(out):
    """The SSD's inline ParameterBindings as fmpy's `parameter_set`
    (names `<component>.<variable>`, values typed by the binding)."""
    from types import SimpleNamespace

    from fmpy.ssp.ssd import find_components, read_ssd

    convert = {"Real": float, "Integer": int, "Boolean": lambda v: v == "true"}
    parameters = []
    for component in find_components(read_ssd(out).system):
        for binding in component.parameterBindings:
            for values in binding.parameterValues:
                for p in values.parameters:
                    value = convert.get(p.type, str)(p.value)
                    parameters.append(SimpleNamespace(name=f"{component.name}.{p.name}", value=value))
    return SimpleNamespace(parameters=parameters)


@contextlib.contextmanager
def fmi_initialization():
    """Within it, fmpy's simulate_ssp starts every connector at its FMU's
    value after fmi2ExitInitializationMode instead of 0 (module docs)."""
    import fmpy.ssp.simulation as simulation

    instantiate = simulation.instantiate_fmu

    def instantiate_and_read(component, *args, **kwargs):
        instantiate(component, *args, **kwargs)
        for connector in component.connectors:
            connector.value = simulation.get_value(component, connector.name)

    simulation.instantiate_fmu = instantiate_and_read
    try:
        yield
    finally:
        simulation.instantiate_fmu = instantiate


def v_ref(t):
    """The benchmark's ramp, 0 to 1 m/s at 0.5 m/s2 (as master.v_ref)."""
    return min(0.5 * t, 1.0)


def v_ref_rate(t):
    return 0.5 if t < 2.0 else 0.0


def run(out, step, stop, initialize=True):
    """fmpy's simulate_ssp on the package with the SSD's bindings, within
    `fmi_initialization()` unless `initialize` is False."""
    from fmpy.ssp.simulation import simulate_ssp

    context = fmi_initialization() if initialize else contextlib.nullcontext()
    with context:
        return simulate_ssp(out, stop_time=stop, step_size=step, parameter_set=bindings(out),
                            input={"v_ref": v_ref, "v_ref_rate": v_ref_rate})
