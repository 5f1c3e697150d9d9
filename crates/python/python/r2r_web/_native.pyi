# Types of the Rust module r2r_web._native (crates/python/src/lib.rs).
from typing import Optional

__version__: str

class BuildError(ValueError):
    """An FMU fmu-build would not build, with fmu-build's message."""

def build_fmu(
    path: str,
    text: Optional[str],
    binaries: list[tuple[str, str]],
    out_dir: str,
    components: bool = False,
    drive: bool = False,
) -> list[str]: ...
def cli(argv: list[str]) -> tuple[int, str]: ...
def presets() -> list[tuple[str, str]]: ...
def toml_from_json(json: str, what: str) -> str: ...
