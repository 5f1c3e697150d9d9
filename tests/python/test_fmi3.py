"""The FMI 3.0 FMUs (target/fmu3, `fmu-build --fmi 3`) through fmpy: its
validation is clean, it simulates Model Exchange (CVode) and
Co-Simulation, the array variables have the structural parameter's size,
and both interfaces give the FMI 2.0 FMU's numbers."""

import os
import zipfile

import numpy as np
import pytest
import fmpy
from fmpy.validation import validate_fmu

import r2r

FMU3_DIR = r2r.ROOT / "target" / "fmu3"


def fmu3_path(name):
    path = FMU3_DIR / f"r2r_{name}.fmu"
    if not path.is_file():
        raise r2r.Missing(f"{path} does not exist: run `cargo run --release -p fmu-build -- --fmi 3`")
    return path


# A thesis line and a real line (dancer, load cell): the XML is written by
# one function for all, and fmpy's FMI 3.0 validation takes 2 to 20 s per
# FMU here (measured, 2 cores under load), so the other presets are left
# to `fmpy validate` by hand (clean on every FMU of target/fmu3 when this
# was written, the components' too).
@pytest.mark.parametrize("name", ["one_span", "dancer_line"])
def test_fmpy_validation_of_the_fmi3_fmu_reports_no_problems(name):
    path = fmu3_path(name)
    problems = validate_fmu(str(path))
    assert problems == [], "\n".join(problems)
    md = fmpy.read_model_description(str(path))
    assert md.fmiVersion == "3.0"
    n = next(v for v in md.modelVariables if v.name == "n")
    assert n.causality == "structuralParameter"
    w = next(v for v in md.modelVariables if v.name == "span[1].w")
    assert [d.variable.name for d in w.dimensions] == ["nodes"]


# CS: a disturbance ramp on span 1 moves the web (and the profiles); ME:
# the span started vibrating (b0), as README's ME quick start (in ME a
# disturbance input needs its rate as span[i].disturbance_rate besides).
def scenario(fmi_type):
    if fmi_type == "ModelExchange":
        return dict(solver="CVode", start_values={"span[1].b0": 0.1})
    ramp = np.array([(0.0, 0.0), (0.05, 1e-4), (1.0, 1e-4)],
                    dtype=[("time", np.float64), ("span[1].disturbance", np.float64)])
    return dict(input=ramp)


@pytest.mark.parametrize("fmi_type", ["ModelExchange", "CoSimulation"])
def test_fmpy_simulates_fmi3_and_agrees_with_fmi2(fmi_type):
    name = "two_span"
    kw = dict(stop_time=0.3, output_interval=0.01, relative_tolerance=1e-8,
              output=["span[1].T", "span[1].w_50", "span[1].w"], fmi_type=fmi_type,
              **scenario(fmi_type))
    r3 = fmpy.simulate_fmu(str(fmu3_path(name)), **kw)
    kw["output"] = ["span[1].T", "span[1].w_50"]
    r2 = fmpy.simulate_fmu(str(r2r.fmu_path(name)), **kw)
    assert len(r3) == len(r2)
    # Measured: the same numbers in both interfaces (the same core, and
    # fmpy's CVode makes the same calls on either version).
    for col in ["span[1].T", "span[1].w_50"]:
        assert np.array_equal(r3[col], r2[col]), col
    w = np.array([list(row) for row in r3["span[1].w"]])
    n = 50  # the preset's grid (modelDescription/two_span.toml)
    assert w.shape == (len(r3), n + 1)
    # The array's mid node is the scalar output w_50 (x = 0.5 L is a node).
    assert np.allclose(w[:, n // 2], r3["span[1].w_50"], rtol=0, atol=1e-15)
    assert np.max(np.abs(w)) > 0


@pytest.mark.parametrize("name", r2r.ALL_PRESETS)
def test_fmi3_archive_layout(name):
    with zipfile.ZipFile(fmu3_path(name)) as zf:
        files = sorted(zf.namelist())
    expected = [
        "modelDescription.xml",
        f"binaries/x86_64-linux/r2r_{name}.so",
        f"binaries/x86_64-windows/r2r_{name}.dll",
        f"binaries/aarch64-linux/r2r_{name}.so",
        f"resources/{name}.toml",
        "documentation/index.html",
    ]
    # As test_validation.py: without a cross toolchain no binary of its
    # platform (R2R_SKIP_WIN64, R2R_SKIP_AARCH64 as in tests/fmi3_platforms.rs).
    for var, binary in [
        ("R2R_SKIP_WIN64", f"binaries/x86_64-windows/r2r_{name}.dll"),
        ("R2R_SKIP_AARCH64", f"binaries/aarch64-linux/r2r_{name}.so"),
    ]:
        if os.environ.get(var, "0") not in ("", "0"):
            files = [f for f in files if f != binary]
            expected.remove(binary)
    assert files == sorted(expected)


def test_fmpy_directional_derivative_of_an_array():
    """fmi3GetDirectionalDerivative with an array unknown (span[1].w)
    through fmpy: nSensitivity counts its elements, the upstream node is
    the disturbance itself (derivative 1), and the scalar count refused."""
    import shutil
    from fmpy.fmi3 import FMU3Slave
    from fmpy.fmi1 import FMICallException
    path = fmu3_path("two_span")
    md = fmpy.read_model_description(str(path))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    unzipdir = fmpy.extract(str(path))
    fmu = FMU3Slave(guid=md.guid, unzipDirectory=unzipdir,
                    modelIdentifier=md.coSimulation.modelIdentifier, instanceName="dd")
    try:
        fmu.instantiate()
        fmu.enterInitializationMode()
        fmu.exitInitializationMode()
        fmu.doStep(0.0, 0.01)
        n = 50  # the preset's grid (modelDescription/two_span.toml)
        d = fmu.getDirectionalDerivative([vr["span[1].w"], vr["span[1].T"]],
                                         [vr["span[1].disturbance"]], [1.0], nSensitivity=n + 2)
        assert len(d) == n + 2
        assert d[0] == 1.0
        assert all(np.isfinite(d))
        with pytest.raises(FMICallException):
            fmu.getDirectionalDerivative([vr["span[1].w"]], [vr["span[1].disturbance"]], [1.0])
    finally:
        fmu.freeInstance()
        shutil.rmtree(unzipdir, ignore_errors=True)
