"""Regenerate the golden results: ``python tests/golden/regenerate.py [--keep-numbers]``.

Each golden file is what ``rotorsim modes CASE --speed N --modes M --json``
prints, plus a ``provenance`` record: that command, the versions of
rotorsim, mujoco, numpy and scipy (and Python, and the git commit), the
date, and the paper checks that passed before the file was written.

The golden files are self-regression: they pin the code's own output so
that an unintended change shows. They are not evidence that the output is
right -- the paper is. So before writing anything this script re-checks the
MuJoCo chain against the paper's Tables 7 and 9 (the Princeton blade at 0
and 6 Hz, 32 bodies) with the tolerances of ``rotorsim validate`` (MBS
against SIMPACK: 0.02 % plus half a printed digit at rest, 0.3 % at speed;
never further from GYRBLAD than SIMPACK is, plus 0.05 percentage points).
If one row fails it writes nothing and exits with status 1.

Regenerate only after a deliberate change of the model or the labels, and
say why in the commit. ``--keep-numbers`` re-records the provenance only:
it recomputes every file, refuses if the result differs from the stored
numbers by more than :func:`differences` allows, and keeps the stored
numbers (so their last digits do not churn with a BLAS build).
"""

from __future__ import annotations

import argparse
import datetime
import json
import platform
import shlex
import subprocess
import sys
from importlib.metadata import PackageNotFoundError, version
from pathlib import Path

import numpy as np

GOLDEN = Path(__file__).resolve().parent
ROOT = GOLDEN.parents[1]
#: (case, speed [Hz], modes, extra CLI arguments) of each golden file.
CASES = [("princeton-blade", 6.0, 17, []), ("rotor4-stiff", 6.0, 38, ["--bodies", "8"])]
#: The paper's tables checked before writing (MBS against SIMPACK and GYRBLAD).
PAPER_TABLES = ("table7_blade_n0", "table9_blade_n6")
#: Versions recorded in the provenance.
DISTRIBUTIONS = ("rotorsim", "mujoco", "numpy", "scipy")
#: Keys every provenance record has.
PROVENANCE_KEYS = {"command", "generator", "date", "versions", "git", "paper_checks", "numbers"}
# Across BLAS builds the last digits may move; the physics may not.
FREQUENCY_RTOL = 1e-9
GROWTH_ATOL_PER_S = 1e-6


class PaperCheckError(RuntimeError):
    """The model no longer reproduces the paper's tables: no golden file is written."""


def golden_name(case: str, speed: float, extra: list[str]) -> Path:
    """The golden file of one case."""
    tag = "-".join(a.strip("-") for a in extra)
    return GOLDEN / f"{case}_n{speed:g}{'_' + tag if tag else ''}.json"


def argv(case: str, speed: float, n_modes: int, extra: list[str]) -> list[str]:
    """The ``rotorsim`` arguments that print one golden result."""
    return ["modes", case, "--speed", str(speed), "--modes", str(n_modes), "--json", *extra]


def produce(case: str, speed: float, n_modes: int, extra: list[str]) -> dict:
    """What ``rotorsim modes ... --json`` prints for one case, parsed."""
    import contextlib
    import io

    from rotorsim.cli import main

    buf = io.StringIO()
    with contextlib.redirect_stdout(buf):
        rc = main(argv(case, speed, n_modes, extra))
    if rc != 0:
        raise RuntimeError(f"rotorsim modes {case} failed with {rc}")
    return json.loads(buf.getvalue())


def differences(golden: dict, now: dict) -> list[str]:
    """How ``now`` differs from ``golden`` beyond the golden tolerances ([] if it does not).

    Labels (family, order, nodal diameter) exactly; frequencies within
    :data:`FREQUENCY_RTOL`, growth rates within :data:`GROWTH_ATOL_PER_S` [1/s].
    """
    g, n = golden["modes"], now["modes"]
    if len(g) != len(n):
        return [f"{len(n)} modes, golden has {len(g)}"]
    out = []
    for i, (a, b) in enumerate(zip(g, n, strict=True)):
        la = (a["family"], a["order"], a["nodal_diameter"])
        lb = (b["family"], b["order"], b["nodal_diameter"])
        if la != lb:
            out.append(f"mode {i}: label {lb}, golden {la}")
        fa, fb = a["frequency_hz"], b["frequency_hz"]
        if not np.isclose(fb, fa, rtol=FREQUENCY_RTOL, atol=0.0):
            out.append(f"mode {i}: {fb!r} Hz, golden {fa!r} Hz")
        ga, gb = a["growth_rate_per_s"], b["growth_rate_per_s"]
        if not np.isclose(gb, ga, rtol=0.0, atol=GROWTH_ATOL_PER_S):
            out.append(f"mode {i}: growth {gb!r} 1/s, golden {ga!r} 1/s")
    return out


def paper_checks() -> dict[str, str]:
    """Check the MBS chain against :data:`PAPER_TABLES`; one line of summary per table.

    Raises
    ------
    PaperCheckError
        Naming every row outside its tolerance.
    """
    from rotorsim.validate import check_table

    summary, failed = {}, []
    for name in PAPER_TABLES:
        table = check_table(name, fe=False)
        failed += [f"{name} row {r.index} ({r.mode}): MBS {r.mbs_hz} Hz, SIMPACK "
                   f"{r.simpack_hz} Hz, GYRBLAD {r.gyrblad_hz} Hz"
                   for r in table.rows if r.mbs_ok is not True]
        summary[name] = (f"{len(table.rows)} rows passed (MBS 32 bodies vs SIMPACK, "
                         f"max {table.max_mbs_vs_simpack_pct:.3f} %)")
    if failed:
        raise PaperCheckError("the model no longer reproduces the paper:\n  "
                              + "\n  ".join(failed))
    return summary


def _version(dist: str) -> str:
    try:
        return version(dist)
    except PackageNotFoundError:
        return "unknown"


def _git() -> str:
    """The commit of the working tree, ``+dirty`` when it has uncommitted changes."""
    try:
        head = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=ROOT, check=True,
                              capture_output=True, text=True).stdout.strip()
        dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"],
                               cwd=ROOT, check=True, capture_output=True, text=True).stdout
    except (OSError, subprocess.CalledProcessError):
        return "unknown"
    return head + ("+dirty" if dirty.strip() else "")


def provenance(case: str, speed: float, n_modes: int, extra: list[str], *,
               checks: dict[str, str], kept: bool) -> dict:
    """The provenance record of one golden file."""
    return {
        "command": shlex.join(["rotorsim", *argv(case, speed, n_modes, extra)]),
        "generator": "python tests/golden/regenerate.py" + (" --keep-numbers" if kept else ""),
        "date": datetime.date.today().isoformat(),
        "versions": {**{d: _version(d) for d in DISTRIBUTIONS},
                     "python": platform.python_version()},
        "git": _git(),
        "paper_checks": checks,
        "numbers": ("kept from the previous file; the command reproduced them within "
                    f"rtol {FREQUENCY_RTOL:g} (frequencies) and atol {GROWTH_ATOL_PER_S:g} 1/s "
                    "(growth rates), labels equal" if kept else "computed by the command"),
    }


def regenerate(*, keep_numbers: bool = False) -> list[Path]:
    """Check the paper, then write every golden file; returns the paths written.

    Raises
    ------
    PaperCheckError
        When a paper table fails (nothing written).
    RuntimeError
        With ``keep_numbers``, when a result moved beyond the tolerances
        (nothing written).
    """
    checks = paper_checks()
    texts: dict[Path, str] = {}
    for case, speed, n, extra in CASES:
        path = golden_name(case, speed, extra)
        now = produce(case, speed, n, extra)
        if keep_numbers:
            old = json.loads(path.read_text())
            if diff := differences(old, now):
                raise RuntimeError(f"{path.name} moved; regenerate without --keep-numbers "
                                   "after a deliberate change:\n  " + "\n  ".join(diff))
            now = {k: v for k, v in old.items() if k != "provenance"}
        record = {"provenance": provenance(case, speed, n, extra, checks=checks,
                                           kept=keep_numbers), **now}
        texts[path] = json.dumps(record, indent=1) + "\n"
    # Written only once every case is computed and checked: all or nothing.
    for path, text in texts.items():
        path.write_text(text)
    return list(texts)


def main(args: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--keep-numbers", action="store_true",
                   help="re-record the provenance, keeping the stored numbers")
    opts = p.parse_args(args)
    try:
        paths = regenerate(keep_numbers=opts.keep_numbers)
    except (PaperCheckError, RuntimeError) as exc:
        print(f"regenerate: refused, nothing written: {exc}", file=sys.stderr)
        return 1
    for path in paths:
        print(path, file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
