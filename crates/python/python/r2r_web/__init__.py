"""r2r-web from Python: FMI 2.0 FMUs of any roll-to-roll web-handling line
from its TOML description, without a Rust toolchain, and the line's
analyses as numpy arrays (docs/python.md lists every function).

    import r2r_web
    fmu = r2r_web.build("my_line.toml")          # r2r_my_line.fmu, as fmu-build's
    df = r2r_web.simulate(fmu, 2.0)              # outputs; units in df.attrs["units"]

The FMUs are packed by fmu-build's own code with the binaries the wheel
carries (:func:`platforms`); the analyses run the ``r2r`` command's code.
"""

from ._native import __version__
from ._build import BuildError, MachineLike, build, cache_dir, platforms, preset, presets
from .analysis import (
    AnalysisError,
    Bode,
    Frequencies,
    LinearPlant,
    Modes,
    WickertMote,
    bode,
    frequencies,
    linearise,
    linearize,
    modes,
    run,
    schematic,
    wickert_mote,
)
from .simulate import simulate, units

__all__ = [
    "__version__", "BuildError", "MachineLike", "build", "cache_dir", "platforms", "preset",
    "presets", "AnalysisError", "Bode", "Frequencies", "LinearPlant", "Modes", "WickertMote",
    "bode", "frequencies", "linearise", "linearize", "modes", "run", "schematic",
    "wickert_mote", "simulate", "units",
]
