"""Every fenced Python and shell block of README.md and docs/usage.md runs,
and prints what the text says it prints, so the documentation cannot drift
from the product. Also the two claims of the prose beside README's Model
Exchange quick start that its code does not print (without `v_ref_rate` the
ramp goes slack; with the inputs set inside the right-hand side the tension
is held to nanonewtons).

Each block states its expectation in the markdown, next to it:

- a ```text block right after it (blank lines between allowed) is its
  output, compared line by line (trailing spaces ignored);
- `<!-- doc-test: expect REGEX -->` on a line before it: the output
  (stdout and stderr) must contain a match of REGEX (`re.search`, multiline);
- `<!-- doc-test: same-as FILE -->` on a line before it (besides one of the
  above): the block is FILE's code (its lines, in order, are FILE's lines;
  a `fmu = ` line may differ), so the example a user copies is the one run;
- `<!-- doc-test: skip (why) -->` on a line before it: not run, and the
  reason must be given (used for the commands that set up the machine or
  run the whole suite, which this test is part of).

A block with neither fails the test. fmpy's own `Warning: missing input for
variable ...` lines (an input not in the table keeps its start value) are
left out of the output before comparing, as the README says. Python blocks run in this venv's
interpreter, shell blocks in bash (`set -eo pipefail`) with the venv's bin
first on PATH; both in the repository root, where target/fmu holds the FMUs
the test command packed before pytest.
"""

from __future__ import annotations

import os
import re
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path

import pytest

import r2r

ROOT = Path(__file__).resolve().parents[2]
DOCS = ["README.md", "docs/usage.md"]
PYTHON = {"python", "py"}
SHELL = {"sh", "bash", "shell"}
OUTPUT = {"text", "output"}
DIRECTIVE = re.compile(r"^\s*<!--\s*doc-test:\s*(skip|expect|same-as)\s*(.*?)\s*-->\s*$")
FENCE = re.compile(r"^(\s*)```\s*([\w+-]*)\s*$")
TIMEOUT_S = 300
FMPY_MISSING_INPUT = re.compile(r"^Warning: missing input for variable .*\n?", re.MULTILINE)


@dataclass
class Block:
    doc: str
    line: int  # 1-based line of the opening fence
    lang: str
    code: str
    skip: str | None = None
    expect: str | None = None
    same_as: str | None = None
    output: str | None = None

    @property
    def id(self) -> str:
        return f"{self.doc}:{self.line}"


def blocks(doc: str) -> list[Block]:
    """The fenced blocks of `doc` with their directives and shown outputs."""
    lines = (ROOT / doc).read_text(encoding="utf-8").splitlines()
    found: list[Block] = []
    pending: list[tuple[str, str, int]] = []  # directives since the last block
    last_code: Block | None = None  # a code block still waiting for a shown output
    i = 0
    while i < len(lines):
        m = FENCE.match(lines[i])
        d = DIRECTIVE.match(lines[i])
        if d:
            pending.append((d.group(1), d.group(2), i + 1))
            i += 1
            continue
        if not m:
            if lines[i].strip():
                last_code = None  # text between: a following block is not its output
            i += 1
            continue
        indent, lang = m.group(1), m.group(2).lower()
        start = i
        body = []
        i += 1
        while i < len(lines) and lines[i].strip() != "```":
            body.append(lines[i][len(indent):] if lines[i].startswith(indent) else lines[i])
            i += 1
        if i == len(lines):
            raise AssertionError(f"{doc}:{start + 1}: fence not closed")
        i += 1
        text = "\n".join(body) + "\n"
        if lang in OUTPUT and last_code is not None and not pending:
            last_code.output = text
            last_code = None
            continue
        block = Block(doc, start + 1, lang, text)
        for kind, arg, at in pending:
            if kind == "skip":
                if not re.fullmatch(r"\(.+\)", arg):
                    raise AssertionError(f"{doc}:{at}: doc-test: skip needs its reason in parentheses")
                block.skip = arg[1:-1]
            elif kind == "same-as":
                block.same_as = arg
            else:
                if not arg:
                    raise AssertionError(f"{doc}:{at}: doc-test: expect needs a regular expression")
                block.expect = arg
        pending = []
        found.append(block)
        last_code = block if lang in PYTHON | SHELL else None
    if pending:
        raise AssertionError(f"{doc}:{pending[-1][2]}: doc-test directive without a block after it")
    return found


def runnable() -> list[Block]:
    return [b for doc in DOCS for b in blocks(doc) if b.lang in PYTHON | SHELL]


def test_the_docs_have_blocks_to_run():
    # README's quick starts and usage.md's commands (4 and 4 at the time of writing).
    counts = {doc: sum(1 for b in blocks(doc) if b.lang in PYTHON | SHELL and not b.skip) for doc in DOCS}
    assert all(n >= 3 for n in counts.values()), counts


def test_a_block_without_expectation_is_refused(tmp_path, monkeypatch):
    # The extractor itself: an output block after text is not an output, and
    # a directive must be complete.
    doc = tmp_path / "x.md"
    doc.write_text("```sh\necho hi\n```\n\nsome text\n\n```text\nhi\n```\n"
                   "<!-- doc-test: expect h. -->\n```python\nprint('hi')\n```\n")
    monkeypatch.setattr(sys.modules[__name__], "ROOT", tmp_path)
    sh, text, py = blocks("x.md")
    assert (sh.output, sh.expect, text.lang, py.expect) == (None, None, "text", "h.")
    (tmp_path / "ex.py").write_text("import sys\nfmu = sys.argv[1]\nprint('hi')\n")
    assert is_file_code(Block("x.md", 1, "python", "fmu = 'a.fmu'\nprint('hi')\n"), tmp_path / "ex.py")
    assert not is_file_code(Block("x.md", 1, "python", "print('hi')\nimport sys\n"), tmp_path / "ex.py")
    doc.write_text("<!-- doc-test: skip -->\n```sh\ntrue\n```\n")
    with pytest.raises(AssertionError, match="skip needs its reason"):
        blocks("x.md")


def is_file_code(block: Block, path: Path) -> bool:
    """Whether the block's lines are, in order, lines of the file (the
    example's `fmu = ` line, which reads a command-line argument, aside)."""
    lines = iter(path.read_text(encoding="utf-8").splitlines())
    return all(any(l == f for f in lines) for l in block.code.splitlines() if l.strip() and not l.startswith("fmu = "))


def test_the_examples_shown_are_the_example_files():
    shown = [b for doc in DOCS for b in blocks(doc) if b.same_as]
    assert len(shown) >= 3, [b.id for b in shown]  # the three quick starts of README.md
    for b in shown:
        assert is_file_code(b, ROOT / b.same_as), f"{b.id} is not the code of {b.same_as}"


def _run(block: Block) -> subprocess.CompletedProcess:
    env = dict(os.environ)
    venv_bin = str(Path(sys.executable).parent)
    env["PATH"] = venv_bin + os.pathsep + env.get("PATH", "")
    env.setdefault("MPLBACKEND", "Agg")
    if block.lang in PYTHON:
        cmd = [sys.executable, "-c", block.code]
    else:
        cmd = ["bash", "-c", "set -eo pipefail\n" + block.code]
    return subprocess.run(cmd, cwd=ROOT, env=env, capture_output=True, text=True, timeout=TIMEOUT_S)


@pytest.mark.parametrize("block", runnable(), ids=lambda b: b.id)
def test_block_runs_and_prints_what_the_text_says(block: Block):
    if block.skip:
        pytest.skip(f"{block.id}: {block.skip}")
    assert block.output is not None or block.expect is not None, (
        f"{block.id}: no stated expectation (a ```text output block after it, "
        "or <!-- doc-test: expect REGEX --> / <!-- doc-test: skip (why) --> before it)"
    )
    r = _run(block)
    stdout = FMPY_MISSING_INPUT.sub("", r.stdout)
    out = stdout + r.stderr
    assert r.returncode == 0, f"{block.id} exited {r.returncode}:\n{out}"
    if block.output is not None:
        got = [l.rstrip() for l in stdout.rstrip("\n").splitlines()]
        want = [l.rstrip() for l in block.output.rstrip("\n").splitlines()]
        assert got == want, f"{block.id} printed:\n{stdout}\nthe markdown shows:\n{block.output}"
    if block.expect is not None:
        assert re.search(block.expect, out, re.MULTILINE), (
            f"{block.id}: no match for {block.expect!r} in:\n{out}"
        )


# -- what the README's prose says beside the ME quick start -----------------------

def _me_ramp(rate: float):
    import numpy as np
    from fmpy import simulate_fmu

    ramp = np.array([(0.0, 0.0, rate), (1.0, 1.0, rate), (1.0, 1.0, 0.0), (2.0, 1.0, 0.0)],
                    dtype=[("time", float), ("v_ref", float), ("v_ref_rate", float)])
    return simulate_fmu(str(r2r.fmu_path("one_span")), fmi_type="ModelExchange", solver="CVode",
                        relative_tolerance=1e-8, stop_time=2.0, output_interval=1e-3, input=ramp,
                        start_values={"control_mode": 1, "span[1].b0": 0.1},
                        output=["span[1].T", "span[1].slack"])


def test_without_v_ref_rate_the_me_ramp_goes_slack():
    r = _me_ramp(0.0)
    assert r["span[1].slack"].max() > 0.5 and r["span[1].T"][-1] == 0.0, r["span[1].T"][-1]
    # With the rate (the quick start): measured 0.13 N from 30 N, never slack.
    r = _me_ramp(1.0)
    assert r["span[1].slack"].max() < 0.5 and abs(r["span[1].T"] - 30.0).max() < 1.0


def test_with_inputs_inside_the_rhs_the_me_ramp_holds_the_tension_to_nanonewtons():
    import numpy as np

    import me_master

    m = me_master.Master("one_span", {"control_mode": 1, "span[1].b0": 0.1})
    times = list(np.round(np.arange(0.0, 2.0 + 1e-9, 1e-3), 12))

    def segment_at(k, t):
        if t < 1.0 - 1e-12:
            return me_master.Segment(t, {"v_ref": t}, {"v_ref": 1.0})
        return me_master.Segment(t, {"v_ref": 1.0}, {"v_ref": 0.0})

    rows = m.run(times, segment_at, ["span[1].T", "span[1].v"])
    # Measured 1.15e-9 N (fmpy's simulate_fmu, inputs at the ends of CVode's steps: 0.13 N).
    assert np.abs(rows[:, 0] - 30.0).max() < 1e-8
    assert abs(rows[-1, 1] - 1.0) < 1e-6, rows[-1]
