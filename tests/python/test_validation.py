"""fmpy's own validation of each packaged FMU, and the file layout of FMU.md."""

import os
import zipfile

import pytest
from fmpy.validation import validate_fmu

import r2r


@pytest.mark.parametrize("name", r2r.ALL_PRESETS)
def test_fmpy_validation_reports_no_problems(name):
    problems = validate_fmu(str(r2r.fmu_path(name)))
    assert problems == [], "\n".join(problems)


@pytest.mark.parametrize("name", r2r.ALL_PRESETS)
def test_archive_layout(name):
    with zipfile.ZipFile(r2r.fmu_path(name)) as zf:
        files = sorted(zf.namelist())
    expected = [
        "modelDescription.xml",
        f"binaries/linux64/r2r_{name}.so",
        f"binaries/win64/r2r_{name}.dll",
        f"resources/{name}.toml",
        "documentation/index.html",
    ]
    # As tests/fmu_platforms.rs: with R2R_SKIP_WIN64=1 (no cross toolchain)
    # the win64 binary may be missing.
    if os.environ.get("R2R_SKIP_WIN64", "0") not in ("", "0"):
        files = [f for f in files if not f.startswith("binaries/win64/")]
        expected.remove(f"binaries/win64/r2r_{name}.dll")
    assert files == sorted(expected)


@pytest.mark.parametrize("name", r2r.ALL_PRESETS)
def test_capabilities(name):
    _, md = r2r.unpacked(name)
    cs = md.coSimulation
    assert cs.modelIdentifier == f"r2r_{name}"
    assert cs.canHandleVariableCommunicationStepSize
    assert cs.canInterpolateInputs
    assert cs.canGetAndSetFMUstate
    assert cs.canSerializeFMUstate
    assert not cs.needsExecutionTool
    assert not cs.canBeInstantiatedOnlyOncePerProcess
    assert float(md.defaultExperiment.stepSize) == pytest.approx(1e-3)
    assert float(md.defaultExperiment.tolerance) == pytest.approx(1e-6)
