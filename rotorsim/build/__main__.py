"""Regenerate the committed models: ``python -m rotorsim.build [DIR]`` (default ``mjcf/``)."""

from __future__ import annotations

import sys
from pathlib import Path

from rotorsim.build.builder import to_xml
from rotorsim.cases import case_names, load_case


def write_all(directory: Path) -> list[Path]:
    """Write ``DIR/<case>.xml`` for every built-in case; returns the paths."""
    directory.mkdir(parents=True, exist_ok=True)
    out = []
    for name in case_names():
        path = directory / f"{name}.xml"
        tmp = path.with_name(path.name + ".tmp")
        tmp.write_text(to_xml(load_case(name)))
        tmp.replace(path)
        out.append(path)
    return out


if __name__ == "__main__":
    for p in write_all(Path(sys.argv[1] if len(sys.argv) > 1 else "mjcf")):
        print(p)
