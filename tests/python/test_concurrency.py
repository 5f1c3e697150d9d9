"""Instances share no mutable state: concurrent threads equal sequential
runs, and instantiate/free cycles do not grow the process."""

import threading

import numpy as np

import r2r

OUTS = ["span[1].T", "span[2].T", "span[3].T", "span[4].T", "span[2].w_50", "impression.omega"]


def _run(s, b0):
    s.initialize(params={"control_mode": 1, "span[2].b0": b0}, tolerance=1e-6, rates={"v_ref": 0.5})
    rows = []
    for k in range(100):
        t = k * 1e-2
        s.set({"v_ref": 0.5 * t})
        s.set_derivatives({"v_ref": 0.5})
        assert s.do_step(1e-2, t) in (r2r.OK, r2r.WARNING), s.messages()
        rows.append(s.get(OUTS))
    return np.array(rows)


def test_four_threads_equal_sequential_runs(slaves):
    b0s = [0.02, 0.05, 0.1, 0.2]  # different runs, so cross-talk would show
    sequential = [_run(slaves("uflex", instance_name=f"seq{i}"), b0) for i, b0 in enumerate(b0s)]
    instances = [slaves("uflex", instance_name=f"thread{i}") for i in range(len(b0s))]
    results, errors = [None] * len(b0s), []

    def work(i):
        try:
            results[i] = _run(instances[i], b0s[i])
        except BaseException as e:  # reported below, not lost in the thread
            errors.append(e)

    threads = [threading.Thread(target=work, args=(i,)) for i in range(len(b0s))]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert not errors, errors
    for i in range(len(b0s)):
        assert results[i].tobytes() == sequential[i].tobytes(), f"thread {i} differs"
    assert sequential[0].tobytes() != sequential[3].tobytes()


def _rss_kib() -> int:
    with open("/proc/self/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1])
    raise RuntimeError("no VmRSS in /proc/self/status")


def test_instantiate_free_cycles_do_not_grow_memory(slaves):
    s = slaves("uflex", instantiate=False)

    def cycle():
        assert s.instantiate(), s.messages()
        assert s.setup(tolerance=1e-6) == r2r.OK
        assert s.enter_init() == r2r.OK
        assert s.exit_init() == r2r.OK
        assert s.do_step(1e-3, 0.0) == r2r.OK
        state = s.get_state()
        s.serialize(state)
        s.free_state(state)
        s.fmu.fmi2FreeInstance(s.component)
        s.component = None
        s.log.clear()

    for _ in range(100):  # warm up allocator pools and Python caches
        cycle()
    before = _rss_kib()
    for _ in range(1000):
        cycle()
    grown = _rss_kib() - before
    print(f"RSS growth over 1000 cycles: {grown} KiB")
    # One leaked uflex instance is tens of KiB; 1000 of them would be tens of MiB.
    assert grown < 4096, f"RSS grew by {grown} KiB over 1000 instantiate/free cycles"
