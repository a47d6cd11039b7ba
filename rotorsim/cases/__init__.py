"""Built-in cases: TOML files shipped with the package, and their loader."""

from __future__ import annotations

from importlib import resources
from pathlib import Path

from rotorsim.spec import RotorSpec, SpecError, load_toml, loads_toml

__all__ = ["case_names", "load_case"]


def case_names() -> list[str]:
    """Names of the built-in cases, sorted."""
    return sorted(
        p.name.removesuffix(".toml")
        for p in resources.files(__name__).iterdir()
        if p.name.endswith(".toml")
    )


def load_case(name_or_path: str | Path) -> RotorSpec:
    """A built-in case by name, or a rotor TOML file by path.

    Raises
    ------
    SpecError
        For an unknown case name, an unreadable file or an invalid value.
    """
    text = str(name_or_path)
    if text in case_names():
        res = resources.files(__name__).joinpath(f"{text}.toml")
        return loads_toml(res.read_text(), source=f"case {text!r}")
    path = Path(text)
    if path.suffix == ".toml" or path.exists():
        return load_toml(path)
    raise SpecError(
        f"unknown case {text!r}: not a built-in case ({', '.join(case_names())}) "
        "and not a TOML file"
    )
