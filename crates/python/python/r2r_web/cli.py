"""The ``r2r`` console script of the wheel: ``r2r build`` (fmu-build's
packing with the wheel's binaries), ``r2r preset``, ``r2r studies``, and
every command of the Rust ``r2r`` binary (modes, frequencies, wickert-mote,
simulate, linearise, schematic), run in this process by the same code."""

from __future__ import annotations

import argparse
import sys
from typing import Optional, Sequence

from . import _native
from ._build import BuildError, build, platforms, preset, presets

WHEEL_USAGE = """
commands of the Python package (pip install r2r-web):
  build          the FMU of a machine: r2r build MACHINE.toml [-o OUT.fmu] [--components]
  preset         the path of a preset's FMU: r2r preset uflex
  studies        the thesis's studies: r2r studies --help (python -m r2r_web.studies)
  --version      the version (the FMUs' too) and the platforms the FMUs carry
"""


def _error(msg: str) -> None:
    sys.stderr.write(f"r2r: error: {msg}\n")


def _build(argv: Sequence[str]) -> int:
    p = argparse.ArgumentParser(
        prog="r2r build",
        description="Builds the FMI 2.0 FMU of a machine description, with the same bytes as "
        "fmu-build's (the binaries this wheel carries: " + ", ".join(platforms()) + ").",
    )
    p.add_argument("machine", help="a TOML path or a preset name (one_span, two_span, uflex)")
    p.add_argument("-o", "--out", help="the .fmu to write, or a folder (default: the current folder)")
    p.add_argument("--components", action="store_true",
                   help="also the controller FMUs and the drive FMU, beside it")
    a = p.parse_args(argv)
    try:
        print(build(a.machine, a.out, components=a.components))
    except BuildError as e:
        _error(str(e))
        return 1
    return 0


def _preset(argv: Sequence[str]) -> int:
    p = argparse.ArgumentParser(prog="r2r preset", description="Prints the path of a preset's FMU.")
    p.add_argument("name", choices=sorted(presets()))
    print(preset(p.parse_args(argv).name))
    return 0


def main(argv: Optional[Sequence[str]] = None) -> int:
    """``r2r COMMAND ...``: exit 0 on success, 1 for a refused machine or a
    failed analysis, 2 for a usage error (as the Rust binary)."""
    args = list(sys.argv[1:] if argv is None else argv)
    if args[:1] == ["build"]:
        return _build(args[1:])
    if args[:1] == ["preset"]:
        return _preset(args[1:])
    if args[:1] == ["studies"]:
        from .studies.__main__ import main as studies_main

        return studies_main(args[1:])
    if args[:1] == ["--version"]:
        print(f"r2r-web {_native.__version__} (FMU binaries: {', '.join(platforms()) or 'none'})")
        return 0
    code, text = _native.cli(args)
    if code == 0:
        sys.stdout.write(text)
        if not args or args[0] in ("--help", "-h", "help"):
            sys.stdout.write(WHEEL_USAGE)
    elif code == 2:
        _error(f"{text}\n(see r2r --help)")
    else:
        _error(text)
    return code


if __name__ == "__main__":
    sys.exit(main())
