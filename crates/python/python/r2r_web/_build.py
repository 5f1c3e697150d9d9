"""Packing FMUs: fmu-build's own code (r2r_web._native.build_fmu) with the
FMU binaries this wheel carries (r2r_web/binaries/<platform>/)."""

from __future__ import annotations

import json
import os
import tempfile
from pathlib import Path
from typing import Any, Mapping, Union

from . import _native
from ._native import BuildError

#: A machine: a TOML path, a preset name (``"uflex"``) or a dict of the TOML's tables.
MachineLike = Union[str, "os.PathLike[str]", Mapping[str, Any]]

_PACKAGE = Path(__file__).resolve().parent
BINARIES = _PACKAGE / "binaries"
# The file each platform's binary has in the wheel: the name cargo gives it
# (fmu_build::Platform::cargo_library_name), in FMI 2.0's platform folder.
_LIBRARY = {"linux64": "libr2r_fmi2.so", "win64": "r2r_fmi2.dll"}


def platforms() -> list[str]:
    """The FMI 2.0 platforms whose binary this wheel carries (each FMU built
    here carries all of them), e.g. ``["linux64", "win64"]``.

    >>> "linux64" in r2r_web.platforms()
    True
    """
    return [p for p, lib in _LIBRARY.items() if (BINARIES / p / lib).is_file()]


def _binaries() -> list[tuple[str, str]]:
    found = [(p, str(BINARIES / p / _LIBRARY[p])) for p in platforms()]
    if not found:
        raise BuildError(
            f"{BINARIES}: this r2r-web install carries no FMU binary "
            "(a wheel not built by scripts/wheel.sh?)"
        )
    return found


def presets() -> dict[str, str]:
    """The preset machines (the thesis's ``one_span``, ``two_span``, ``uflex``
    and the dancer lines ``dancer_line``, ``pendulum_dancer``) with their TOML text.

    >>> sorted(r2r_web.presets())
    ['dancer_line', 'one_span', 'pendulum_dancer', 'two_span', 'uflex']
    """
    return dict(_native.presets())


def machine_source(machine: MachineLike) -> tuple[Path, str | None]:
    """A machine as (path, text): a TOML path as it is (text None: read from
    disk), a preset name or a dict as its TOML text, with the path whose file
    name the FMU's ``resources/`` gets and the messages name."""
    if isinstance(machine, Mapping):
        name = machine.get("name")
        path = Path(f"{name}.toml" if isinstance(name, str) and name else "machine.toml")
        return path, _native.toml_from_json(json.dumps(machine), f"dict for {path}")
    if isinstance(machine, (str, os.PathLike)):
        path = Path(machine)
        known = presets()
        if not path.exists() and str(machine) in known:
            return Path(f"{machine}.toml"), known[str(machine)]
        return path, None
    raise TypeError(
        f"machine {machine!r}: expected a TOML path, a preset name ({', '.join(presets())}) or a dict"
    )


def build(
    machine: MachineLike,
    out: Union[str, "os.PathLike[str]", None] = None,
    *,
    components: bool = False,
) -> Path:
    """Builds the FMI 2.0 FMU (Co-Simulation and Model Exchange) of a machine.

    ``machine`` is a TOML path, a preset name or a dict of the TOML's tables
    (docs/usage.md, "Describing a machine"). ``out`` is the ``.fmu`` file to
    write, or a folder for ``r2r_<name>.fmu`` (default: the current folder). With
    ``components``, the machine's controller FMUs and the drive FMU are
    written beside it, as ``fmu-build`` writes them. The FMU has the same
    bytes as ``fmu-build``'s for the same description and binaries, and a
    description fmu-build refuses raises :class:`BuildError` with its message.

    >>> fmu = r2r_web.build("my_line.toml", "my_line.fmu")
    """
    path, text = machine_source(machine)
    binaries = _binaries()
    target = Path(out) if out is not None else Path.cwd()
    if target.suffix != ".fmu":
        written = _native.build_fmu(str(path), text, binaries, str(target), components, components)
        return Path(written[0])
    # A named file: pack beside it (same filesystem), then rename, so the
    # file appears complete or not at all (as fmu-build's do).
    target.parent.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory(dir=target.parent, prefix=".r2r-build-") as tmp:
        written = _native.build_fmu(str(path), text, binaries, tmp, components, components)
        os.replace(written[0], target)
        for other in written[1:]:
            os.replace(other, target.parent / Path(other).name)
    return target


def cache_dir() -> Path:
    """Where :func:`preset` keeps the preset FMUs it packed:
    ``$R2R_WEB_CACHE`` or ``~/.cache/r2r-web/<version>``."""
    base = os.environ.get("R2R_WEB_CACHE")
    if base:
        return Path(base)
    xdg = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(xdg) / "r2r-web" / _native.__version__


def preset(name: str) -> Path:
    """The path of the FMU of a preset machine (one of :func:`presets`), the
    same bytes as ``fmu-build``'s ``target/fmu/r2r_<name>.fmu``.

    The wheel carries the binaries once, not once per preset: the FMU is
    packed from them on first use (about a second) into :func:`cache_dir`,
    with its controller FMUs (and, for the first preset, the drive FMU), the
    files of ``fmu-build``'s ``target/fmu/``.

    >>> r2r_web.preset("uflex").name
    'r2r_uflex.fmu'
    """
    known = presets()
    if name not in known:
        raise ValueError(f"preset {name!r}: not one of {', '.join(known)}")
    fmu = cache_dir() / f"r2r_{name}.fmu"
    # Packed by this version from these binaries: rebuilt only if missing
    # (or older than a binary: a development install rebuilt in place).
    newest = max((Path(lib).stat().st_mtime for _, lib in _binaries()), default=0.0)
    if not fmu.is_file() or fmu.stat().st_mtime < newest:
        # fmu-build writes the drive from its first machine (one_span).
        drive = name == next(iter(known))
        _native.build_fmu(f"{name}.toml", known[name], _binaries(), str(fmu.parent), True, drive)
    return fmu
