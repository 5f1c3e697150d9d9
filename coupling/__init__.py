"""The fmpy side of the coupled FMUs (docs/coupling.md), shared by the
examples, which a user runs, and the tests, which check what the examples do:

- `fmpy_compat`: the fmpy workaround every fmpy run with input derivatives needs;
- `master`: the fixed-step closed loop of plant, controller and drives
  (examples/closed_loop_fmpy.py);
- `speed_law`: the external speed law FMU against the plant's built-in law
  (examples/speed_law_vs_builtin.py);
- `ssp`: the SSP 1.0 package of the closed loop and its run through fmpy's
  simulate_ssp (examples/make_ssp.py).

The examples put the repository root on sys.path to import it; the tests
(tests/python/r2r.py) do the same. Nothing here imports from examples/.
"""
