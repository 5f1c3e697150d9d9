"""Shared fixtures: every Slave a test creates is freed after it, and a
missing prerequisite (FMU, golden data, core CLI) raises r2r.Missing, whose
message says what to build or where the data is expected."""

import pytest

import r2r


@pytest.fixture
def slaves():
    created = []

    def make(name, **kw):
        try:
            s = r2r.Slave(name, **kw)
        except r2r.Missing as e:
            pytest.fail(str(e), pytrace=False)
        created.append(s)
        return s

    yield make
    for s in created:
        s.free()
