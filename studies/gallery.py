"""docs/studies/README.md, the gallery: written from the records the studies
leave in docs/studies/meta/<id>.json, so running some studies again keeps
the others' sections. The machine schematics (SVG) come from the Rust
function crates/interface/src/schematic.rs through examples/schematic.rs.
"""

from __future__ import annotations

import json
import subprocess
from pathlib import Path

from . import fmu
from .fmu import ROOT

HEADER = """# The thesis's studies, reproduced through the FMUs

Every figure here is produced by `scripts/studies.sh [ids...]` (or
`python -m studies`), which runs the packaged FMUs `target/fmu/r2r_*.fmu`
through fmpy as a user would and writes `<id>.png`, `<id>.csv` (named columns,
the unit after the last underscore: `t_s`, `f1_Hz`, `w50_m`; `_star` and
unit-less names are dimensionless) and this page. The numbers below are
computed from the committed CSVs by the studies' own code
(`studies/`), and `tests/python/test_studies.py` checks them against the
CSVs and against a reduced rerun, so this page cannot drift from the model.

The thesis is `dynamics-and-control-of-vibrating-webs.md` (its figures are
lost; captions and discussion remain). Where the model deviates from the
thesis, `docs/contracts/MODEL.md` says so ([erratum], [beyond the seed]).
Dimensionless quantities follow the thesis: x* = x/L, t* = t c/L, w* = w/L,
v* = v/c with c = sqrt(T/m).
"""

USAGE = """## Running

    scripts/studies.sh                      # every study (installs, builds the FMUs if missing)
    scripts/studies.sh speeds resonance_map # some of them
    scripts/studies.sh --scheduler tcp://10.0.0.5:8786   # sweeps on an existing Dask cluster
    scripts/studies.sh --serial             # sweeps in-process, no Dask

The grid studies (`frequency_speed`, `modes`, `resonance_map`, `inertia`,
`frequency_map`, `dancer_frequency`) run one FMU instance per task on Dask (`studies/sweep.py`):
an embedded LocalCluster of worker processes on 127.0.0.1 by default; the
workers of an existing cluster need this repository on their `PYTHONPATH` and
the FMUs at the same path (or `R2R_FMU_DIR`).

The real lines' studies (`dancer_frequency`, `dancer_speed_step`,
`dancer_bode`, `dancer_vibration`: MODEL.md §11-16, beyond the thesis) also
run variants of the dancer presets (the dancer locked as an idler, the idlers
beside it driven), which `studies/line_machines.py` writes as TOML and packs
beside the presets with `fmu-build --no-build`.

## Not in the gallery yet

- **The discrete modal analysis** (`crates/core/src/analysis/modal.rs`: eigenvalues and
  complex mode shapes of the discretised span at any v*, T, n): the studies use
  the closed-form Wickert-Mote theory and the simulations' spectra; the
  project's CLI (`r2r modes`, `r2r frequencies`) is to expose it, as CSV or
  JSON per span and mode (v*, k, f_k in Hz, Re/Im of the shape at the nodes),
  and `frequency_speed`/`modes` will add it as a third source.
"""

#: The presets drawn, in the order of r2r_core::machine::PRESETS.
PRESETS = ("one_span", "two_span", "uflex", "dancer_line", "pendulum_dancer")

MACHINES = """## The machines

Drawn from their descriptions by `crates/interface/src/schematic.rs` (rolls to scale, spans to
the same scale between their tangent points, names as the FMUs use them; the
web travels left to right, unwinder to rewinder; dashed: winder cores). The
lines with geometry (`dancer_line`, `pendulum_dancer`) are drawn where their
rolls stand, the web along its real path at the start (wrap arcs in each
roll's sense); a dancer at `q_init` with its stroke from `q_min` to `q_max`
(dotted: the roll at either stop; a pendulum's arm and pivot), a load cell's
axis as a blue arrow.
"""


def schematics(out_dir: Path) -> list[str]:
    """Writes <preset>.svg with the Rust schematic; returns the file names written."""
    import shutil

    built = ROOT / "target" / "release" / "examples" / "schematic"
    cargo = shutil.which("cargo")
    command = [str(built)] if built.is_file() else (
        [cargo, "run", "--release", "-q", "--example", "schematic", "--"] if cargo else None)
    names = []
    for m in PRESETS:
        target = out_dir / f"{m}.svg"
        if fmu.IN_WHEEL:
            import r2r_web  # the same Rust function, in the wheel's module

            target.write_text(r2r_web.schematic(m))
        elif command:
            r = subprocess.run(command + [m], cwd=ROOT, capture_output=True, text=True)
            if r.returncode == 0 and r.stdout.startswith("<svg"):
                target.write_text(r.stdout)
        if target.is_file():
            names.append(target.name)
    return names


def refresh(out_dir: Path) -> None:
    """Recomputes every recorded study's numbers and findings from its CSV
    (after a change to a study's text or claims), keeping its run times."""
    from . import common
    from .registry import STUDIES

    for p in sorted((out_dir / "meta").glob("*.json")):
        m = json.loads(p.read_text())
        d = STUDIES[m["id"]]
        numbers = d.claims(common.read_csv(out_dir / f"{d.id}.csv"))
        m.update(title=d.title, thesis=d.thesis, scenario=d.scenario, numbers=numbers, findings=d.findings(numbers))
        p.write_text(json.dumps(m, indent=1, default=float) + "\n")


def write(out_dir: Path, ids_run: list[str], total_seconds: float) -> Path:
    from . import ALL

    meta = {}
    for i in ALL:
        p = out_dir / "meta" / f"{i}.json"
        if p.is_file():
            meta[i] = json.loads(p.read_text())
    lines = [HEADER, USAGE, MACHINES]
    for svg in schematics(out_dir):
        lines.append(f"![{svg[:-4]}]({svg})\n")
    lines.append("## Run times\n")
    lines.append("Measured on the development machine, 2 cores shared with other work (so the wall times are "
                 "inflated); sweeps on a 2-worker LocalCluster. CPU time counts this process and the sweep's "
                 "workers: on 2 idle cores a study's wall time is about its CPU time (serial studies) or half of "
                 "it (sweeps), plus ~5 s to start the cluster once.\n")
    lines.append("| study | thesis figures | wall time (s) | CPU time (s) |")
    lines.append("|---|---|---|---|")
    for i, m in meta.items():
        lines.append(f"| [{i}](#{i}) | {m['thesis']} | {m['seconds']:.1f} | {m.get('cpu_seconds', 0):.1f} |")
    lines.append(f"| all | | {sum(m['seconds'] for m in meta.values()):.0f} | "
                 f"{sum(m.get('cpu_seconds', 0) for m in meta.values()):.0f} |")
    lines.append("")
    missing = [i for i in ALL if i not in meta]
    for i, m in meta.items():
        lines.append(f"## {i}\n")
        lines.append(f"**{m['title']}** — stands for thesis {m['thesis']}.\n")
        lines.append(f"Scenario: {m['scenario']}.\n")
        lines.append(f"![{i}]({i}.png)\n")
        lines.append(f"Data: [{i}.csv]({i}.csv).\n")
        prev_table = False
        for f in m["findings"]:
            table = f.startswith("|")
            lines.append(f if table and prev_table else f"\n{f}")
            prev_table = table
        lines.append("")
    if missing:
        lines.append("## Not run yet\n")
        lines.append(", ".join(missing) + "\n")
    path = out_dir / "README.md"
    path.write_text("\n".join(lines).replace("\n\n\n", "\n\n") + "\n")
    return path
