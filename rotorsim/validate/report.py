"""The report of ``rotorsim validate``: Markdown and CSV tables of every part, and the files.

:func:`write_report` writes the text files of :func:`report_files` and the
figures of :meth:`~rotorsim.validate.results.ValidationReport.plot_files`.
"""

from __future__ import annotations

import csv
import io
import math
from collections.abc import Sequence
from pathlib import Path

from rotorsim.compare.resonance_fe import MBS_FE_RESONANCE_HZ, LocatedResonance, ResonanceRow
from rotorsim.validate.ground import (
    BOUNDARY_RTOL,
    EDGE_RTOL,
    PEAK_RTOL,
    GroundResonanceCheck,
    GroundRow,
)
from rotorsim.validate.real import RealRotorCheck, RealRow
from rotorsim.validate.results import (
    FAN_SPEEDS_HZ,
    FE_ATOL_HZ,
    GYRBLAD_MARGIN_PP,
    MBS_REST_ATOL_HZ,
    MBS_REST_RTOL,
    MBS_SPIN_RTOL,
    RATIO_RANGE,
    STRETCHED_ATOL_HZ,
    TABLE6_ATOL_HZ,
    ConvergenceCase,
    Table6Check,
    TableCheck,
    ValidationReport,
)

__all__ = ["render_markdown", "report_files", "write_report"]


def _f(v: float | None, fmt: str) -> str:
    return "" if v is None or (isinstance(v, float) and math.isnan(v)) else format(v, fmt)


def _ok(v: bool | None) -> str:
    return {None: "-", True: "pass", False: "**FAIL**"}[v]


def _table_rows(t: TableCheck) -> list[list[str]]:
    return [[str(r.index), r.mode, f"{r.gyrblad_hz:.4f}", _f(r.fe_hz, ".5f"),
             _f(None if r.fe_error_hz is None else r.fe_error_hz * 1e4, "+.2f"),
             f"{r.simpack_hz:.4f}", _f(r.mbs_hz, ".5f"), _f(r.mbs_vs_simpack_pct, "+.4f"),
             _f(r.mbs_vs_gyrblad_pct, "+.4f"), f"{r.simpack_vs_gyrblad_pct:+.4f}",
             _ok(r.fe_ok), _ok(r.mbs_ok), r.note] for r in t.rows]


_TABLE_HEAD = ["#", "mode", "GYRBLAD [Hz]", "our FE [Hz]", "FE-G [1e-4 Hz]", "SIMPACK [Hz]",
               "our MBS [Hz]", "MBS-S [%]", "MBS-G [%]", "S-G [%]", "FE", "MBS", "note"]
_T6_HEAD = ["n [Hz]", "#", "ANALYTICAL", "GYRBLAD", "SIMPACK", "analytic (unstretched)",
            "error [1e-4 Hz]", "analytic (stretched)", "MuJoCo", "MuJoCo-stretched [1e-6 Hz]",
            "check"]


def _t6_rows(t6: Table6Check) -> list[list[str]]:
    return [[f"{r.speed_hz:g}", str(r.index), f"{r.analytical_hz:.4f}", f"{r.gyrblad_hz:.4f}",
             f"{r.simpack_hz:.4f}", f"{r.analytic_hz:.5f}",
             f"{(r.analytic_hz - r.analytical_hz) * 1e4:+.2f}", f"{r.stretched_hz:.5f}",
             f"{r.mujoco_hz:.5f}", f"{(r.mujoco_hz - r.stretched_hz) * 1e6:+.2f}",
             _ok(r.analytic_ok and r.mujoco_ok)] for r in t6.rows]


def _conv_rows(c: ConvergenceCase) -> list[list[str]]:
    out = []
    for i, name in enumerate(c.modes):
        row = [name, f"{c.continuum_hz[i]:.5f}", _f(float(c.gyrblad_hz[i]), ".4f")]
        row += [_f(float(v), "+.5f") for v in c.error_pct[:, i]]
        row += [_f(float(v), "+.5f") for v in c.error_vs_gyrblad_pct[:, i]]
        row += [_f(float(v), ".2f") for v in c.ratios[:, i]]
        if c.observed_order is not None:
            row += [_f(float(c.observed_order[i]), ".2f"),
                    _f(float(c.limit_offset_pct[i]), "+.5f")]
        out.append(row)
    return out


def _conv_head(c: ConvergenceCase) -> list[str]:
    head = ["mode", "continuum [Hz]", "GYRBLAD [Hz]"]
    head += [f"N={n} vs cont. [%]" for n in c.bodies]
    head += [f"N={n} vs G [%]" for n in c.bodies]
    head += [f"ratio {a}/{b}" for a, b in zip(c.bodies[:-1], c.bodies[1:], strict=True)]
    if c.observed_order is not None:
        head += ["observed order", "chain limit vs cont. [%]"]
    return head


_RES_HEAD = ["resonance", "paper", "FE speed [Hz]", "FE kind", "FE share", "FE band [Hz]",
             "MBS speed [Hz]", "MBS kind", "MBS share", "MBS band [Hz]", "MBS-FE [Hz]", "FE",
             "MBS"]


def _res_cells(r: LocatedResonance | None) -> list[str]:
    if r is None:
        return ["not found", "", "", ""]
    band = "" if r.band_hz is None else f"{r.band_hz[0]:.2f}-{r.band_hz[1]:.2f}"
    return [f"{r.speed_hz:.3f}", r.kind, f"{r.share:.2f}", band]


def _res_rows(rows: Sequence[ResonanceRow]) -> list[list[str]]:
    out = []
    for r in rows:
        diff = "" if r.fe is None or r.mbs is None else f"{r.mbs.speed_hz - r.fe.speed_hz:+.3f}"
        out.append([r.paper.name, r.paper.paper, *_res_cells(r.fe), *_res_cells(r.mbs), diff,
                    _ok(r.fe_ok), _ok(r.mbs_ok)])
    return out


def _md(head: list[str], rows: list[list[str]]) -> str:
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    lines += ["| " + " | ".join(c.replace("|", "/") for c in r) + " |" for r in rows]
    return "\n".join(lines)


def render_markdown(report: ValidationReport) -> str:
    """The report as Markdown (summary, tables side by side, convergence, resonances)."""
    parts = ["# rotorsim validation against the paper", "",
             f"{'Fast subset (CI)' if report.fast else 'Full run'}, {report.wall_s:.0f} s. "
             f"Overall: **{'PASS' if report.passed else 'FAIL'}**. "
             "Method and tolerances: `docs/validation.md`.", "", "```",
             *report.summary(), "```", "",
             f"Tolerances: FE vs GYRBLAD {FE_ATOL_HZ:g} Hz; MBS vs SIMPACK "
             f"{MBS_REST_RTOL * 100:g} % + {MBS_REST_ATOL_HZ:g} Hz at n = 0, "
             f"{MBS_SPIN_RTOL * 100:g} % at speed; |MBS-G| <= |SIMPACK-G| + "
             f"{GYRBLAD_MARGIN_PP:g} pp. Errors: FE-G in 1e-4 Hz, the others in %.", ""]
    for t in report.tables:
        parts += [f"## {t.name}: {t.case}, n = {t.speed_hz:g} Hz "
                  f"({'pass' if t.passed else 'FAIL'})", "", _md(_TABLE_HEAD, _table_rows(t)),
                  "", f"![errors]({t.name}.png)", ""]
    t6 = report.table6
    st = ", ".join(f"{u1:.2f} / {u2:.2f} m at {s:g} Hz" for s, (u1, u2) in t6.stretch_m.items()
                   if s > 0)
    parts += ["## Table 6: double pendulum", "",
              f"Closed form, c = 1 Hz, linearised about the unstretched geometry vs the "
              f"ANALYTICAL column (tolerance {TABLE6_ATOL_HZ:g} Hz); MuJoCo linearises about "
              f"the stretched equilibrium (slides stretched by {st}) and is checked against "
              f"the closed form about that state ({STRETCHED_ATOL_HZ:g} Hz).", "",
              _md(_T6_HEAD, _t6_rows(t6)), ""]
    parts += ["## Convergence of the chain (princeton-blade)", "",
              "Errors of our MBS against the converged FE continuum (Richardson on 64/128/256 "
              "exact-rule elements) and against the printed GYRBLAD; ratio = error / error "
              f"with twice the bodies (1/N^2: 4; checked within {RATIO_RANGE}). At 6 Hz the "
              "chain converges to its own limit, off the continuum by MuJoCo's centrifugal "
              "stretch of the blade (the FE has none); the EA x 100 control removes it.", ""]
    for c in report.convergence:
        verdict = ("pass" if c.passed else "FAIL") if c.checked else "not checked"
        parts += [f"### {c.label} ({verdict})", "",
                  _md(_conv_head(c), _conv_rows(c)), ""]
    parts += ["![convergence](convergence.png)", "",
              "## Gyroscopic resonances of the single blade (Fig. 5)", "",
              f"Fans 0-10 Hz, step {FAN_SPEEDS_HZ[1]:g} Hz, 17 branches tracked by MAC; "
              "speeds refined to 1e-3 Hz. FE checked against the paper's range, MBS within "
              f"{MBS_FE_RESONANCE_HZ:g} Hz of the FE.", "", _md(_RES_HEAD, _res_rows(
                  report.resonances)), "", "All resonances located on the FE fan:", ""]
    parts += [f"- {r.speed_hz:.3f} Hz: {r.branch} x {r.partner} ({r.kind}, share "
              f"{r.share:.2f}, {r.source})" for r in report.fe_resonances]
    if report.mbs_resonances is not None:
        parts += ["", "On the MBS fan:", ""]
        parts += [f"- {r.speed_hz:.3f} Hz: {r.branch} x {r.partner} ({r.kind}, share "
                  f"{r.share:.2f}, {r.source})" for r in report.mbs_resonances]
    parts += ["", "![fan](fan_fe.png)", ""]
    if report.ground is not None:
        parts += _ground_markdown(report.ground)
    if report.real is not None:
        parts += _real_markdown(report.real)
    return "\n".join(parts)


_GROUND_HEAD = ["case", "quantity", "reference", "route", "MuJoCo", "analysis", "error [%]",
                "tolerance [%]", "check"]


def _compared_rows(rows: Sequence[GroundRow | RealRow], note: bool = False) -> list[list[str]]:
    """The ground-resonance and real-rotor rows: ours against a reference, a tolerance."""
    return [[r.case, r.quantity, f"{r.reference:.7g}", r.source, _f(r.value, ".7g"), r.method,
             _f(None if r.error is None else r.error * 100, "+.4f"),
             _f(None if r.rtol is None else r.rtol * 100, "g"), _ok(r.ok),
             *([r.note] if note and isinstance(r, RealRow) else [])] for r in rows]


def _section(title: str, text: str, table: str) -> list[str]:
    """A report section: its heading, a paragraph and a table."""
    return [f"## {title}", "", text, "", table, ""]


def _ground_markdown(g: GroundResonanceCheck) -> list[str]:
    return _section(
        "Ground resonance: Hammond (1974) rotor vs Coleman-Feingold and Deutsch",
        "MuJoCo models of the Hammond cases (fixed-frame support, lag dampers); "
        "`rotorsim.stability` picks the analysis (multiblade, rotating frame, Floquet; "
        "`docs/linearisation.md`). References: Coleman and Feingold's model "
        "(`reference/coleman_feingold.py`) and the exact damping boundary of its whirl "
        f"quartic (`reference/deutsch.py`); band edges within {EDGE_RTOL * 100:g} %, "
        f"peaks within {PEAK_RTOL * 100:g} %, the boundary within "
        f"{BOUNDARY_RTOL * 100:g} %. Hammond's own figures were not found: the "
        "references are the models (`docs/ground-resonance.md`).",
        _md(_GROUND_HEAD, _compared_rows(g.rows)))


_REAL_HEAD = ["case", "quantity", "reference", "source", "rotorsim", "method", "error [%]",
              "tolerance [%]", "check", "note"]


def _real_markdown(r: RealRotorCheck) -> list[str]:
    return _section(
        "Real rotors: the non-uniform and hinged fixtures, the FEMBS columns",
        "Wright et al.'s rotating cantilever (FE and chain), the tapered table with a tip mass "
        "(chain against the FE continuum, and its order), the rigid hinged blade with a lag "
        "damper (closed forms), and the paper's FEMBS columns by the FE with `FEMBS_OPTIONS`. "
        "Table 7's tolerance is what that assumption set reaches; the note says which rows "
        "match the printed digit (the others need FEMBS's own section inputs, "
        "`docs/fe-reference.md`).", _md(_REAL_HEAD, _compared_rows(r.rows, True)))


def _csv(head: list[str], rows: list[list[str]]) -> str:
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(head)
    w.writerows(rows)
    return buf.getvalue()


def report_files(report: ValidationReport) -> dict[str, str]:
    """File name -> text of the report: ``report.md`` and one CSV per part."""
    files = {"report.md": render_markdown(report),
             "table6_double_pendulum.csv": _csv(_T6_HEAD, _t6_rows(report.table6)),
             "resonances.csv": _csv(_RES_HEAD, _res_rows(report.resonances))}
    for t in report.tables:
        files[f"{t.name}.csv"] = _csv(_TABLE_HEAD, _table_rows(t))
    if report.ground is not None:
        files["ground_resonance.csv"] = _csv(_GROUND_HEAD, _compared_rows(report.ground.rows))
    if report.real is not None:
        files["real_rotors.csv"] = _csv(_REAL_HEAD, _compared_rows(report.real.rows, True))
    files["convergence.csv"] = "".join(
        f"# {c.label}\n" + _csv(_conv_head(c), _conv_rows(c)) for c in report.convergence)
    return files


def write_report(report: ValidationReport, out: str | Path, *, plots: bool = True
                 ) -> list[Path]:
    """Write ``report.md``, one CSV per part and the PNG plots into ``out``; returns the paths."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    paths = []
    for name, text in report_files(report).items():
        (out / name).write_text(text)
        paths.append(out / name)
    return paths + (report.plot_files(out) if plots else [])
