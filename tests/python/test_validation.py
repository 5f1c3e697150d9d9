"""fmpy's own validation of each packaged FMU, and the file layout of FMU.md."""

import zipfile

import pytest
from fmpy.validation import validate_fmu

import r2r


@pytest.mark.parametrize("name", r2r.PRESETS)
def test_fmpy_validation_reports_no_problems(name):
    problems = validate_fmu(str(r2r.fmu_path(name)))
    assert problems == [], "\n".join(problems)


@pytest.mark.parametrize("name", r2r.PRESETS)
def test_archive_layout(name):
    with zipfile.ZipFile(r2r.fmu_path(name)) as zf:
        files = sorted(zf.namelist())
    assert files == sorted([
        "modelDescription.xml",
        f"binaries/linux64/r2r_{name}.so",
        f"resources/{name}.toml",
        "documentation/index.html",
    ])


@pytest.mark.parametrize("name", r2r.PRESETS)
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
