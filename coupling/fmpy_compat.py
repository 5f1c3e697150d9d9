"""A workaround for fmpy, shared by the examples and the tests.

fmpy 0.3.x sizes its buffer of input derivatives for exactly 9 inputs
(`(value_type * 9)()` in `fmpy.simulation.Input.__init__`), so
`simulate_fmu(..., set_input_derivatives=True)` fails for any other number of
continuous inputs (the presets have 4 to 7). `fix_input_derivatives()` resizes
that buffer to the number of inputs and leaves everything else of fmpy's
`Input` as it is; it is idempotent and harmless where fmpy is already right.
"""


def fix_input_derivatives():
    import fmpy.simulation as sim

    if getattr(sim.Input, "_r2r_fixed", False):
        return

    class Input(sim.Input):
        _r2r_fixed = True

        def __init__(self, *args, **kwargs):
            super().__init__(*args, **kwargs)
            # Without input signals fmpy's Input has no `continuous` at all.
            if not hasattr(self, "continuous"):
                return
            self.continuous = [
                ci._replace(derivatives=(ci.values._type_ * len(ci.vrs))()) for ci in self.continuous
            ]

    sim.Input = Input
