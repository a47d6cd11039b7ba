"""Regenerate the golden results: ``python tests/golden/regenerate.py``.

Each golden file is what ``rotorsim modes CASE --speed N --json`` prints.
Regenerate only after a deliberate change of the model or the labels, and
say why in the commit.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

GOLDEN = Path(__file__).resolve().parent
CASES = [("princeton-blade", 6.0, 17, []), ("rotor4-stiff", 6.0, 38, ["--bodies", "8"])]


def golden_name(case: str, speed: float, extra: list[str]) -> Path:
    tag = "-".join(a.strip("-") for a in extra)
    return GOLDEN / f"{case}_n{speed:g}{'_' + tag if tag else ''}.json"


def produce(case: str, speed: float, n_modes: int, extra: list[str]) -> dict:
    import contextlib
    import io

    from rotorsim.cli import main

    buf = io.StringIO()
    with contextlib.redirect_stdout(buf):
        rc = main(["modes", case, "--speed", str(speed), "--modes", str(n_modes), "--json",
                   *extra])
    if rc != 0:
        raise RuntimeError(f"rotorsim modes {case} failed with {rc}")
    return json.loads(buf.getvalue())


if __name__ == "__main__":
    for case, speed, n, extra in CASES:
        path = golden_name(case, speed, extra)
        path.write_text(json.dumps(produce(case, speed, n, extra), indent=1) + "\n")
        print(path, file=sys.stderr)
