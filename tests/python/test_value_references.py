"""The value references of every packed FMU's modelDescription.xml, as fmpy
parses them, checked against what the FMU's own get/set does with them:
not against the variable table that wrote the XML. If the XML and the table
the binary uses disagreed on any name -> valueReference (a row added on one
side only, two rows swapped), a get by the XML's reference would read
another variable's value, and a refused set would name another variable.

docs/fmi.md, "Values": value references are 1, 2, ... in table order
(parameters, inputs, outputs; the ME states and derivatives after them),
unique across types, and a refused set logs the variable's name."""

import math
import re

import pytest

import r2r

FMUS = sorted(p.name[len("r2r_"):-len(".fmu")] for p in r2r.FMU_DIR.glob("r2r_*.fmu"))
# The kinds of FMU fmu-build packs: the three plants, the speed law and the
# tension PI of each, the drive (measured: 10 files).
EXPECTED = {"drive"} | {f"{m}{c}" for m in ("one_span", "two_span", "uflex")
                        for c in ("", "_speed_law", "_tension_pi")}


def test_every_kind_of_fmu_is_packed():
    missing = EXPECTED - set(FMUS)
    assert not missing, f"not in {r2r.FMU_DIR}: {sorted(missing)} (run fmu-build)"


def _md(name):
    try:
        return r2r.unpacked(name)[1]
    except r2r.Missing as e:
        pytest.fail(str(e), pytrace=False)


def _names(message_log, name):
    """Whether the log names `name` as a whole (span[1].L, not span[1].L0)."""
    pattern = re.compile(re.escape(name) + r"(?![\w\[\]])")
    return any(pattern.search(m) for _, _, m in message_log)


@pytest.mark.parametrize("name", FMUS)
def test_references_are_one_to_n_in_the_documented_order(name):
    variables = _md(name).modelVariables
    vrs = [v.valueReference for v in variables]
    assert vrs == list(range(1, len(vrs) + 1)), f"{name}: not 1..{len(vrs)} in file order"
    rank = {"parameter": 0, "calculatedParameter": 0, "input": 1, "output": 2, "local": 3}
    order = [rank[v.causality] for v in variables]
    assert order == sorted(order), f"{name}: parameters, inputs, outputs, locals out of order"
    for v in variables:
        if v.name.startswith("der("):
            # The derivative names its own state: der(<state>).
            assert v.derivative is not None and f"der({v.derivative.name})" == v.name, v.name


@pytest.mark.parametrize("name", FMUS)
def test_a_get_by_the_xml_reference_reads_the_xml_start(slaves, name):
    s = slaves(name)
    assert s.setup() == r2r.OK and s.enter_init() == r2r.OK, s.messages()
    with_start = [v for v in s.md.modelVariables if v.start is not None]
    assert with_start, name
    got = s.get([v.name for v in with_start])
    wrong = []
    for v, x in zip(with_start, got):
        want = {"Real": float, "Integer": int}.get(v.type)
        want = want(v.start) if want else (v.start in ("true", "1", True))
        if float(want) != x:
            wrong.append((v.name, v.valueReference, v.start, x))
    print(f"{name}: {len(with_start)} start values read back by reference")
    assert not wrong, wrong


def _refusable(v):
    """A value the FMU must refuse for `v` (a parameter or an input), or None."""
    if v.type == "Real":
        return math.nan
    if v.type == "Integer" and v.max is not None:
        return int(v.max) + 1
    if v.type == "Integer" and v.min is not None:
        return int(v.min) - 1
    return None


@pytest.mark.parametrize("name", FMUS)
def test_a_refused_set_by_the_xml_reference_names_the_xml_variable(slaves, name):
    s = slaves(name)
    settable = [v for v in s.md.modelVariables if v.causality in ("parameter", "input")]
    checked = 0
    for v in settable:
        bad = _refusable(v)
        if bad is None:
            continue
        s.log.clear()
        assert s.set({v.name: bad}) == r2r.ERROR, f"{v.name} = {bad} accepted"
        assert _names(s.log, v.name), f"{v.name} (vr {v.valueReference}) = {bad}: {s.messages()}"
        # fmi2Error leaves the instance in its error state: back to instantiated.
        assert s.reset() == r2r.OK, s.messages()
        checked += 1
    print(f"{name}: {checked} of {len(settable)} parameters and inputs refused by name")
    # Every Real parameter and input can be refused (NaN), the bounded
    # Integers too; only Booleans are left out (measured: 44 of 47 one_span,
    # 16 of 18 speed law, 5 of 5 drive): an unbounded Integer or a variable
    # of another type would be a row this test cannot reach.
    skipped = [(v.name, v.type) for v in settable if _refusable(v) is None]
    assert all(t == "Boolean" for _, t in skipped), skipped
    assert checked == len(settable) - len(skipped) and checked > 0, (checked, len(settable))


PLANTS = [n for n in FMUS if n in ("one_span", "two_span", "uflex")]


@pytest.mark.parametrize("name", PLANTS)
def test_each_roll_radius_output_follows_its_own_parameter(slaves, name):
    """The outputs' references, by behaviour: each roll's radius output
    `<roll>.R` equals its `<roll>.R0` in initialization mode (MODEL.md: R
    starts at R0); every roll gets its own R0, so an output reference that
    pointed at another roll's R (or at any other output) would read a
    different number."""
    s = slaves(name)
    rolls = [v.name[:-len(".R0")] for v in s.md.modelVariables
             if v.causality == "parameter" and v.name.endswith(".R0")]
    assert rolls, name
    start = {r: float(s.vars[f"{r}.R0"].start) for r in rolls}
    # Winders grow (above their core), idlers too: all stay valid.
    new = {f"{r}.R0": start[r] * (1.0 + 0.01 * (k + 1)) for k, r in enumerate(rolls)}
    assert s.set(new) == r2r.OK, s.messages()
    assert s.setup() == r2r.OK and s.enter_init() == r2r.OK, s.messages()
    got = s.get([f"{r}.R" for r in rolls])
    for r, x in zip(rolls, got):
        assert x == new[f"{r}.R0"], (r, x, new[f"{r}.R0"])
