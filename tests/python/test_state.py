"""FMU state: get/set replay, serialization round trip, refused blobs."""

import numpy as np
import pytest

import r2r

OUTS = ["span[1].T", "span[1].v", "span[1].w_50", "span[1].E", "unwinder.R", "rewinder.omega"]


def _start(slaves, name="one_span"):
    s = slaves(name)
    s.initialize(params=r2r.SPEED_RAMP, tolerance=r2r.SPEED_RAMP_TOL, rates={"v_ref": 0.5})
    return s


def _run(s, t0, n, h=1e-2):
    """n steps of the speed ramp from t0; rows of outputs, bit patterns kept."""
    rows = []
    for k in range(n):
        t = t0 + k * h
        assert s.set({"v_ref": 0.5 * t}) == r2r.OK
        assert s.set_derivatives({"v_ref": 0.5}) == r2r.OK
        assert s.do_step(h, t) in (r2r.OK, r2r.WARNING), s.messages()
        rows.append(s.get(OUTS))
    return np.array(rows)


def test_get_set_state_replays_bit_identically(slaves):
    s = _start(slaves)
    _run(s, 0.0, 50)
    state = s.get_state()
    first = _run(s, 0.5, 50)
    assert s.set_state(state) == r2r.OK, s.messages()
    second = _run(s, 0.5, 50)
    assert first.tobytes() == second.tobytes()
    assert s.free_state(state) == r2r.OK


def test_serialized_state_round_trip_is_bit_identical(slaves):
    s = _start(slaves)
    _run(s, 0.0, 30)
    state = s.get_state()
    blob = s.serialize(state)
    first = _run(s, 0.3, 40)
    # Into a fresh instance of the same FMU: same continuation.
    other = slaves("one_span", instance_name="other")
    other.initialize(params=r2r.SPEED_RAMP, tolerance=r2r.SPEED_RAMP_TOL)
    status, restored = other.deserialize(blob)
    assert status == r2r.OK, other.messages()
    assert other.set_state(restored) == r2r.OK, other.messages()
    again = _run(other, 0.3, 40)
    assert first.tobytes() == again.tobytes()
    # And serializing the restored state gives the same bytes.
    assert other.serialize(restored) == blob


def _blob(slaves, name):
    s = _start(slaves, name)
    _run(s, 0.0, 10)
    return s.serialize(s.get_state())


@pytest.mark.parametrize("damage", ["truncated", "corrupted", "other machine", "empty"])
def test_bad_blobs_are_refused(slaves, damage):
    blob = _blob(slaves, "one_span")
    if damage == "truncated":
        bad = blob[: len(blob) // 2]
    elif damage == "corrupted":
        b = bytearray(blob)
        b[len(b) // 2] ^= 0x5A
        bad = bytes(b)
    elif damage == "other machine":
        bad = _blob(slaves, "two_span")
    else:
        bad = b""
    target = slaves("one_span", instance_name="target")
    target.initialize(params=r2r.SPEED_RAMP, tolerance=r2r.SPEED_RAMP_TOL)
    status, _ = target.deserialize(bad)
    assert status == r2r.ERROR, f"{damage} blob accepted (status {status})"
    assert any("fmi2DeSerializeFMUstate" in m for _, _, m in target.log), target.messages()
