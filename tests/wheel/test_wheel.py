"""The installed wheel r2r-web, run by tests/wheel/test_wheel.sh in a fresh
venv whose PATH holds no Rust toolchain: FMUs from a TOML this test writes,
byte for byte as fmu-build's, validated and simulated with fmpy; fmu-build's
refusals; the analyses equal to the r2r binary's numbers.

The references are the Rust binaries themselves (R2R_FMU_BUILD, R2R_CLI),
run by path with the workspace's FMU binaries (R2R_TARGET)."""

from __future__ import annotations

import csv
import io
import json
import os
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import numpy as np
import pytest

import r2r_web

FMU_BUILD = Path(os.environ["R2R_FMU_BUILD"])
CLI = Path(os.environ["R2R_CLI"])
TARGET = Path(os.environ["R2R_TARGET"])
R2R = Path(sys.executable).parent / "r2r"  # the wheel's console script

# A line of our own (not a preset): unwinder, idler, rewinder; two spans.
MY_LINE = """\
name = "my_line"
description = "A test line: unwinder, idler, rewinder; two spans of aluminium foil"

[parameters]
n = 30
T_unwind = 40.0
T_init = 40.0
v0 = 1.5
control_mode = 0
lambda = 10.0
r2r_coupled = true
inertia_rate_term = false
radius_coupling = true
friction_eps = 1e-3
rtol = 1e-6

[web]
E = 70e9
h = 0.0002
b = 0.2
rho = 2700.0
D = 50.0
d = 0.01

[[roll]]
name = "unwinder"
kind = "unwinder"
R0 = 0.2
Rc = 0.05
rho_r = 2700.0
W = 0.2
C = 0.003
b_v = 0.0
e = 0.0

[[roll]]
name = "idler"
kind = "idler"
R0 = 0.05
J_roll = 0.002
C = 0.001
b_v = 0.0
e = 0.0

[[roll]]
name = "rewinder"
kind = "rewinder"
R0 = 0.06
Rc = 0.05
rho_r = 2700.0
W = 0.2
C = 0.003
b_v = 0.0
e = 0.0

[[span]]
L = 0.8
a0 = 0.0
a0_mode = 1
b0 = 0.0
g_v = 0.0
g_c = 0.0
x_probe = 0.5

[[span]]
L = 1.2
a0 = 0.001
a0_mode = 1
b0 = 0.0
g_v = 0.0
g_c = 0.0
x_probe = 0.5
"""


def fmu_build(*args: str) -> subprocess.CompletedProcess:
    """fmu-build packing the workspace's binaries (no cargo run: --no-build)."""
    platforms = ",".join(r2r_web.platforms())
    return subprocess.run(
        [str(FMU_BUILD), "--no-build", "--platforms", platforms, *args],
        env={**os.environ, "CARGO_TARGET_DIR": str(TARGET)}, capture_output=True, text=True,
    )


def cli(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([str(CLI), *args], capture_output=True, text=True)


def console(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([str(R2R), *args], capture_output=True, text=True)


@pytest.fixture(scope="module")
def my_line(tmp_path_factory) -> Path:
    path = tmp_path_factory.mktemp("line") / "my_line.toml"
    path.write_text(MY_LINE)
    return path


@pytest.fixture(scope="module")
def reference(my_line, tmp_path_factory) -> Path:
    """fmu-build's FMUs of my_line (plant, controllers, drive: my_line/) and of
    the presets (presets/)."""
    out = tmp_path_factory.mktemp("fmu-build")
    # Apart: each run writes a drive FMU (carrying its first machine's TOML).
    for sub, args in (("my_line", [str(my_line)]), ("presets", [])):
        r = fmu_build("--out", str(out / sub), *args)
        assert r.returncode == 0, r.stderr
    return out


def test_runs_without_a_rust_toolchain():
    assert shutil.which("cargo") is None and shutil.which("rustc") is None, os.environ["PATH"]
    assert "site-packages" in r2r_web.__file__, r2r_web.__file__
    assert r2r_web.__version__ == os.environ["R2R_VERSION"]
    assert "linux64" in r2r_web.platforms()


def test_build_gives_fmu_builds_bytes(my_line, reference, tmp_path):
    built = r2r_web.build(my_line, tmp_path / "py", components=True)
    assert built.name == "r2r_my_line.fmu"
    names = sorted(p.name for p in (tmp_path / "py").glob("*.fmu"))
    assert names == ["r2r_drive.fmu", "r2r_my_line.fmu", "r2r_my_line_speed_law.fmu",
                     "r2r_my_line_tension_pi.fmu"], names
    for name in names:
        assert (tmp_path / "py" / name).read_bytes() == (reference / "my_line" / name).read_bytes(), name
    # The console script, to a named file.
    r = console("build", str(my_line), "-o", str(tmp_path / "cli" / "line.fmu"))
    assert r.returncode == 0, r.stderr
    assert Path(r.stdout.strip()) == tmp_path / "cli" / "line.fmu"
    assert (tmp_path / "cli" / "line.fmu").read_bytes() == (reference / "my_line" / "r2r_my_line.fmu").read_bytes()


def test_fmu_carries_every_platform_of_the_wheel(reference):
    with zipfile.ZipFile(reference / "my_line" / "r2r_my_line.fmu") as z:
        binaries = sorted(n.split("/")[1] for n in z.namelist() if n.startswith("binaries/"))
    assert binaries == r2r_web.platforms()


def test_build_of_a_dict_is_the_same_machine(my_line, reference, tmp_path):
    import tomllib

    fmu = r2r_web.build(tomllib.loads(MY_LINE), tmp_path)
    with zipfile.ZipFile(fmu) as a, zipfile.ZipFile(reference / "my_line" / "r2r_my_line.fmu") as b:
        # Another TOML text (resources/ keeps it), the same machine: the same XML and GUID.
        assert a.read("modelDescription.xml") == b.read("modelDescription.xml")
        assert tomllib.loads(a.read("resources/my_line.toml").decode()) == tomllib.loads(MY_LINE)


def test_preset_is_fmu_builds(reference):
    for name in r2r_web.presets():
        path = r2r_web.preset(name)
        assert path.read_bytes() == (reference / "presets" / f"r2r_{name}.fmu").read_bytes(), name
    # With the controllers and the drive: every file of fmu-build's target/fmu.
    ours = sorted(p.name for p in r2r_web.cache_dir().glob("*.fmu"))
    theirs = sorted(p.name for p in (reference / "presets").glob("*.fmu"))
    assert ours == theirs and len(theirs) == len(r2r_web.presets()) * 3 + 1, (ours, theirs)  # plant, 2 controllers; drive
    for name in theirs:
        assert (r2r_web.cache_dir() / name).read_bytes() == (reference / "presets" / name).read_bytes(), name


def test_fmu_validates_and_simulates(reference):
    from fmpy import read_model_description
    from fmpy.validation import validate_fmu

    fmu = reference / "my_line" / "r2r_my_line.fmu"
    assert validate_fmu(str(fmu)) == []
    md = read_model_description(str(fmu), validate=True)
    outputs = [v.name for v in md.modelVariables if v.causality == "output"]
    df = r2r_web.simulate(fmu, 0.2, start_values={"T_init": 45.0}, output_interval=0.01)
    assert sorted(df.columns) == sorted(outputs)
    assert df.index[0] == 0.0 and df.index[-1] == pytest.approx(0.2)
    assert np.isfinite(df.astype(float).to_numpy()).all()  # Booleans (slack) as 0/1
    assert df.attrs["units"]["span[1].T"] == "N" and df.attrs["units"]["time"] == "s"
    # The start value reached the FMU: the web starts at the tension set.
    assert df["span[1].T"].iloc[0] == pytest.approx(45.0, rel=1e-6)


def test_simulate_takes_inputs_over_time(reference):
    fmu = reference / "my_line" / "r2r_my_line.fmu"
    run = lambda **kw: r2r_web.simulate(fmu, 0.1, output_interval=0.01, **kw)  # noqa: E731
    table = run(inputs={"time": [0.0, 0.1], "rewinder.tau": [0.5, 0.5]})
    held = run(start_values={"rewinder.tau": 0.5})
    free = run()
    assert table.equals(held), (table - held).abs().max().max()
    assert not table.equals(free)


def test_simulate_builds_a_toml_and_shows_progress(my_line, capfd):
    df = r2r_web.simulate(my_line, 0.05, progress=True)
    assert df.attrs["fmu"] == "r2r_my_line.fmu"
    assert "s simulated" in capfd.readouterr().err


def refusal(r: subprocess.CompletedProcess, prefix: str) -> str:
    assert r.returncode != 0, r
    assert r.stderr.startswith(prefix), r.stderr
    return r.stderr[len(prefix):].rstrip("\n")


@pytest.mark.parametrize("bad", [
    MY_LINE.replace("L = 0.8", "L = -0.8").replace("J_roll = 0.002", "J_roll = -1.0"),  # two invalid fields
    MY_LINE.replace("[web]", "[web"),  # TOML syntax
    MY_LINE.replace('kind = "idler"', 'kind = "pulley"'),  # shape
])
def test_bad_toml_is_refused_as_fmu_build_does(bad, tmp_path):
    path = tmp_path / "bad_line.toml"
    path.write_text(bad)
    expected = refusal(fmu_build("--out", str(tmp_path / "rs"), str(path)), "fmu-build: error: ")
    assert str(path) in expected
    assert refusal(console("build", str(path), "-o", str(tmp_path / "py")), "r2r: error: ") == expected
    with pytest.raises(r2r_web.BuildError) as e:
        r2r_web.build(path, tmp_path / "py")
    assert str(e.value) == expected
    assert not list(tmp_path.glob("**/*.fmu"))


def csv_table(text: str) -> tuple[list[str], np.ndarray]:
    rows = list(csv.reader(io.StringIO(text)))
    return rows[0], np.array([[float(x) for x in r] for r in rows[1:]])


def same(a: np.ndarray, b: np.ndarray) -> None:
    assert a.shape == b.shape and np.array_equal(a, b, equal_nan=True), (a, b)


def test_analyses_equal_the_cli(my_line):
    m = str(my_line)
    # modes: the CLI's CSV (x_m, mode<k>_re, mode<k>_im), read here.
    cols, t = csv_table(cli("modes", m, "--span", "2", "--count", "3").stdout)
    modes = r2r_web.modes(my_line, span=2, count=3)
    same(modes.x, t[:, 0])
    same(modes.shapes.real, t[:, 1::2].T)
    same(modes.shapes.imag, t[:, 2::2].T)
    doc = json.loads(cli("modes", m, "--span", "2", "--count", "3", "--format", "json").stdout)
    same(modes.hz, np.array(doc["hz"]))
    assert modes.hz.shape == (3,) and np.all(np.diff(modes.hz) > 0)

    _, t = csv_table(cli("frequencies", m, "--points", "4", "--count", "2").stdout)
    f = r2r_web.frequencies(my_line, points=4, count=2)
    same(f.v_star, t[:, 0])
    same(f.modal_hz, t[:, [2, 4]])
    same(f.theory_hz, t[:, [3, 5]])

    _, t = csv_table(cli("wickert-mote", "--v-star", "0.3", "--steps", "20").stdout)
    wm = r2r_web.wickert_mote(v_star=0.3, steps=20)
    same(wm.t_star, t[:, 0])
    same(wm.w_star, t[:, 1:])

    plant = r2r_web.linearise(my_line)
    for name in "ABCD":
        cols, t = csv_table(cli("linearise", m, "--what", name).stdout)
        same(getattr(plant, name), t)
        if name == "B":
            assert cols == plant.inputs
    _, t = csv_table(cli("linearise", m).stdout)
    same(plant.poles.real, t[:, 0])
    same(plant.poles.imag, t[:, 1])

    _, t = csv_table(cli("linearise", m, "--what", "bode", "--points", "5").stdout)
    b = r2r_web.bode(my_line, points=5)
    same(b.omega, t[:, 0])
    same(b.gain_db, t[:, 3])

    assert r2r_web.schematic(my_line) == cli("schematic", m).stdout


def test_console_runs_the_cli_commands(my_line):
    for args in (["modes", "one_span", "--count", "2"],
                 ["frequencies", str(my_line), "--points", "3", "--format", "json"],
                 ["simulate", "one_span", "--stop", "0.01"],
                 ["linearise", "two_span", "--v", "1.0", "--what", "poles"],
                 ["schematic", "uflex"]):
        ours, theirs = console(*args), cli(*args)
        assert (ours.returncode, ours.stdout) == (0, theirs.stdout), args
    # Errors: the same message and exit code (2 usage, 1 refused).
    for args in (["modes", "one_span", "--bogus", "1"], ["modes", "no_such_line.toml"],
                 ["frobnicate"]):
        ours, theirs = console(*args), cli(*args)
        assert ours.returncode == theirs.returncode != 0, args
        assert ours.stderr == theirs.stderr, args
    with pytest.raises(r2r_web.AnalysisError, match="no_such_line.toml"):
        r2r_web.modes("no_such_line.toml")


def test_studies_run_from_the_wheel(tmp_path):
    r = subprocess.run([sys.executable, "-m", "r2r_web.studies", "--help"],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert "wickert_mote" in r.stdout
    # Two quick studies (the string theory; a run of the one_span preset
    # FMU) give the committed tables bit for bit.
    r = subprocess.run([R2R, "studies", "wickert_mote", "speeds", "--serial", "--out", tmp_path],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    committed = Path(os.environ["R2R_ROOT"]) / "docs" / "studies"
    for study in ("wickert_mote", "speeds"):
        assert (tmp_path / f"{study}.csv").read_text() == (committed / f"{study}.csv").read_text()
    assert (tmp_path / "uflex.svg").read_text() == r2r_web.schematic("uflex")


def test_the_readme_block_builds_and_simulates_my_line(my_line, reference, tmp_path, monkeypatch):
    """README.md's "Python, without Rust" block, as a user runs it: in a
    directory holding my_line.toml, with the wheel installed and no Rust."""
    readme = (Path(os.environ["R2R_ROOT"]) / "README.md").read_text()
    section = readme[readme.index("## Python, without Rust"):]
    block = section[section.index("```python\n") + len("```python\n"):]
    block = block[:block.index("```\n")]
    assert "r2r_web.build(\"my_line.toml\")" in block, block
    shutil.copy(my_line, tmp_path / "my_line.toml")
    monkeypatch.chdir(tmp_path)
    scope: dict = {}
    exec(compile(block, "README.md", "exec"), scope)
    fmu, df = Path(scope["fmu"]), scope["df"]
    assert fmu.name == "r2r_my_line.fmu"
    assert fmu.read_bytes() == (reference / "my_line" / "r2r_my_line.fmu").read_bytes()
    assert df.index[-1] == pytest.approx(5.0) and df.attrs["units"]["span[1].T"] == "N"
