"""``rotorsim validate``: our FE, MuJoCo chain and analytic models against the paper's tables.

For Tables 7-10 each row is matched by label (:func:`rotorsim.reference.tables.match_modes`)
to our FE (32 elements, midpoint rule) and our MBS (32 bodies) and checked:

- FE vs printed GYRBLAD within :data:`FE_ATOL_HZ` (Table 8 rows 31-34 excepted,
  :data:`EXCEPTED`);
- MBS vs SIMPACK within 0.02 % plus half a printed digit at n = 0, 0.3 % at speed;
- |MBS - GYRBLAD| no larger than |SIMPACK - GYRBLAD| plus 0.05 percentage points.

Table 6 (double pendulum): the closed form linearised about the unstretched
geometry with c = 1 Hz within half a printed digit of the ANALYTICAL column;
MuJoCo's chain (stretched equilibrium) against the same closed form
linearised about the stretched state. Then a convergence study of the chain
(32, 64, 128 bodies) and the gyroscopic resonances of the single blade's fan
(:mod:`rotorsim.reference.resonance_fe`). See ``docs/validation.md``.
"""

from __future__ import annotations

import sys
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

import numpy as np

from rotorsim.blas import one_blas_thread
from rotorsim.reference.resonance_fe import LocatedResonance, ResonanceRow, resonance_rows
from rotorsim.reference.tables import TABLES, TableRow, match_modes, read_table

__all__ = [
    "EXCEPTED",
    "FE_ATOL_HZ",
    "ConvergenceCase",
    "RowCheck",
    "Table6Check",
    "Table6RowCheck",
    "TableCheck",
    "ValidationReport",
    "check_table",
    "check_table6",
    "convergence_case",
    "register",
    "run_validation",
    "write_report",
]

FE_ATOL_HZ = 1e-4  #: FE vs printed GYRBLAD [Hz]
MBS_REST_RTOL, MBS_REST_ATOL_HZ = 2e-4, 0.5e-4  #: MBS vs SIMPACK at n = 0 [-], [Hz]
MBS_SPIN_RTOL = 3e-3  #: MBS vs SIMPACK at speed [-]
GYRBLAD_MARGIN_PP = 0.05  #: allowed excess of |MBS - GYRBLAD| over |SIMPACK - GYRBLAD| [%]
TABLE6_ATOL_HZ = 0.5e-4  #: analytic vs the ANALYTICAL column [Hz]
STRETCHED_ATOL_HZ = 1e-5  #: MuJoCo vs the stretched closed form [Hz]
RATIO_RANGE = (3.0, 5.0)  #: error ratio per doubling of the bodies (1/N^2: 4)
FAN_SPEEDS_HZ = tuple(float(s) for s in np.round(np.arange(0.0, 10.0001, 0.25), 6))

#: Rows exempt from the FE check, with the reason.
EXCEPTED: dict[str, dict[int, str]] = {"table8_rotor4_n0": dict.fromkeys(
    (31, 32, 33, 34),
    "garbled in the source: our FE gives 43.1704 (1K pair) and 43.1738 (0K/2K), the "
    "0K/2K pair equal to the clamped blade's torsion (Table 7: 43.1738); "
    "MBS checked against SIMPACK only")}

Progress = Callable[[str], None]


@dataclass(frozen=True)
class RowCheck:
    """One row of Tables 7-10 with our FE and MBS frequencies [Hz].

    ``fe_ok``/``mbs_ok`` are None where not run or (FE) excepted.
    """

    index: int
    family: str
    order: int
    nodal_diameter: int | None
    gyrblad_hz: float
    simpack_hz: float
    fe_hz: float | None
    mbs_hz: float | None
    fe_ok: bool | None
    mbs_ok: bool | None
    note: str = ""

    @property
    def fe_error_hz(self) -> float | None:
        """Our FE minus GYRBLAD [Hz]."""
        return None if self.fe_hz is None else self.fe_hz - self.gyrblad_hz

    @property
    def mbs_vs_simpack_pct(self) -> float | None:
        """(MBS / SIMPACK - 1) [%]."""
        return None if self.mbs_hz is None else 100.0 * (self.mbs_hz / self.simpack_hz - 1.0)

    @property
    def mbs_vs_gyrblad_pct(self) -> float | None:
        """(MBS / GYRBLAD - 1) [%]."""
        return None if self.mbs_hz is None else 100.0 * (self.mbs_hz / self.gyrblad_hz - 1.0)

    @property
    def simpack_vs_gyrblad_pct(self) -> float:
        """(SIMPACK / GYRBLAD - 1) [%], the paper's own MBS error."""
        return 100.0 * (self.simpack_hz / self.gyrblad_hz - 1.0)

    @property
    def passed(self) -> bool:
        """No check of this row failed."""
        return self.fe_ok is not False and self.mbs_ok is not False

    @property
    def mode(self) -> str:
        """``"flap 2 K1"``-style label."""
        k = "" if self.nodal_diameter is None else f" K{self.nodal_diameter}"
        return f"{self.family} {self.order}{k}"


@dataclass(frozen=True)
class TableCheck:
    """One of Tables 7-10 checked: case, speed [Hz], rows."""

    name: str
    case: str
    speed_hz: float
    rows: tuple[RowCheck, ...]

    @property
    def passed(self) -> bool:
        """Every row passed."""
        return all(r.passed for r in self.rows)

    @property
    def max_fe_error_hz(self) -> float | None:
        """Largest |FE - GYRBLAD| over the checked rows [Hz]."""
        v = [abs(r.fe_error_hz) for r in self.rows if r.fe_ok is not None]
        return max(v) if v else None

    @property
    def max_mbs_vs_simpack_pct(self) -> float | None:
        """Largest |MBS / SIMPACK - 1| [%]."""
        v = [abs(r.mbs_vs_simpack_pct) for r in self.rows if r.mbs_vs_simpack_pct is not None]
        return max(v) if v else None

    @property
    def max_gyrblad_excess_pp(self) -> float | None:
        """Largest |MBS - GYRBLAD| - |SIMPACK - GYRBLAD| [percentage points] (rows not excepted)."""
        v = [abs(r.mbs_vs_gyrblad_pct) - abs(r.simpack_vs_gyrblad_pct) for r in self.rows
             if r.mbs_vs_gyrblad_pct is not None and r.index not in EXCEPTED.get(self.name, {})]
        return max(v) if v else None


def _match(rows: list[TableRow], modes: Any) -> list[tuple[TableRow, float | None, str]]:
    """Rows paired by label; a row left over takes the nearest free mode of its family.

    That fallback is needed where a degenerate pair of different nodal diameters
    (0K/2K torsion at n = 0) mixes, so that both modes classify alike.
    """
    pairs = match_modes(rows, list(modes.labels), list(modes.frequencies_hz))
    free = [(lab.family, float(f)) for lab, f in zip(modes.labels, modes.frequencies_hz,
                                                      strict=True)]
    for row, f in pairs:
        if f is not None:
            free.remove((row.family, f))
    out = []
    for row, f in pairs:
        note = ""
        cand = [m for m in free if m[0] == row.family]
        if f is None and cand:
            best = min(cand, key=lambda m: abs(m[1] - row.gyrblad_hz))
            free.remove(best)
            f, note = best[1], "matched by family and frequency (degenerate pair mixes K)"
        out.append((row, f, note))
    return out


def check_table(name: str, *, fe: bool = True, mbs: bool = True, n_elements: int = 32,
                n_bodies: int = 32) -> TableCheck:
    """Our FE and MBS against one of the paper's Tables 7-10.

    Parameters
    ----------
    name : str
        A key of :data:`rotorsim.reference.tables.TABLES`.
    fe, mbs : bool
        Run our FE (``n_elements`` per blade, midpoint rule) / our MuJoCo chain
        (``n_bodies`` per blade).
    """
    from rotorsim.cases import load_case

    case, speed = TABLES[name]
    rows = read_table(name)
    rotor = load_case(case)
    n = len(rows) + 6
    fe_pairs = mbs_pairs = None
    if fe:
        from rotorsim.reference.methods import fe_as_modes

        fe_pairs = _match(rows, fe_as_modes(rotor, speed, n_modes=n, n_elements=n_elements))
    if mbs:
        from rotorsim.analysis import mbs_modes
        from rotorsim.build import build_model

        mbs_pairs = _match(rows, mbs_modes(build_model(rotor.with_bodies(n_bodies)), speed,
                                           n_modes=n))
    excepted = EXCEPTED.get(name, {})
    out = []
    for i, row in enumerate(rows):
        f_fe, note_fe = (fe_pairs[i][1], fe_pairs[i][2]) if fe_pairs else (None, "")
        f_mbs, note_mbs = (mbs_pairs[i][1], mbs_pairs[i][2]) if mbs_pairs else (None, "")
        fe_ok = None if not fe or row.index in excepted else (
            f_fe is not None and abs(f_fe - row.gyrblad_hz) <= FE_ATOL_HZ)
        mbs_ok = None
        if mbs:
            mbs_ok = f_mbs is not None
            if f_mbs is not None:
                tol = (MBS_REST_RTOL * row.simpack_hz + MBS_REST_ATOL_HZ if speed == 0.0
                       else MBS_SPIN_RTOL * row.simpack_hz)
                mbs_ok = abs(f_mbs - row.simpack_hz) <= tol
                if row.index not in excepted:
                    ours = abs(f_mbs / row.gyrblad_hz - 1.0) * 100.0
                    theirs = abs(row.simpack_hz / row.gyrblad_hz - 1.0) * 100.0
                    mbs_ok = mbs_ok and ours <= theirs + GYRBLAD_MARGIN_PP
        note = "; ".join(x for x in (excepted.get(row.index, ""), note_fe or note_mbs) if x)
        out.append(RowCheck(row.index, row.family, row.order, row.nodal_diameter,
                            row.gyrblad_hz, row.simpack_hz, f_fe, f_mbs, fe_ok, mbs_ok, note))
    return TableCheck(name, case, float(speed), tuple(out))


@dataclass(frozen=True)
class Table6RowCheck:
    """One frequency of Table 6 [Hz]: the paper's three columns and ours.

    ``analytic_hz``: closed form about the unstretched geometry (the paper's
    linearisation); ``stretched_hz``: closed form about the stretched
    equilibrium; ``mujoco_hz``: our MuJoCo chain (stretched, as MuJoCo
    linearises about the spun-up state).
    """

    speed_hz: float
    index: int
    analytical_hz: float
    gyrblad_hz: float
    simpack_hz: float
    analytic_hz: float
    stretched_hz: float
    mujoco_hz: float
    analytic_ok: bool
    mujoco_ok: bool


@dataclass(frozen=True)
class Table6Check:
    """Table 6 reproduced; ``stretch_m`` maps speed [Hz] to the slides' stretch (u1, u2) [m]."""

    rows: tuple[Table6RowCheck, ...]
    stretch_m: dict[float, tuple[float, float]]

    @property
    def passed(self) -> bool:
        """Analytic and MuJoCo checks all passed."""
        return all(r.analytic_ok and r.mujoco_ok for r in self.rows)

    @property
    def max_analytic_error_hz(self) -> float:
        """Largest |analytic - ANALYTICAL| [Hz]."""
        return max(abs(r.analytic_hz - r.analytical_hz) for r in self.rows)


def check_table6() -> Table6Check:
    """Table 6: closed form (unstretched, c = 1 Hz) and the ``double-pendulum`` MuJoCo case."""
    from rotorsim.analysis import mbs_modes
    from rotorsim.build import build_model
    from rotorsim.cases import load_case
    from rotorsim.reference.double_pendulum import (
        DoublePendulumParams,
        double_pendulum_frequencies,
        equilibrium_stretch,
        read_table6,
    )

    rotor = load_case("double-pendulum")
    paper, ours = DoublePendulumParams.paper(), DoublePendulumParams.from_rotor(rotor)
    model = build_model(rotor)
    rows, stretch = [], {}
    for speed in sorted({r.speed_hz for r in read_table6()}):
        pub = sorted((r for r in read_table6() if r.speed_hz == speed),
                     key=lambda r: r.analytical_hz)
        k = len(pub)
        fa = np.sort(double_pendulum_frequencies(paper, speed, prestretch=False)
                     .frequencies_hz)[:k]
        fs = np.sort(double_pendulum_frequencies(ours, speed, prestretch=True)
                     .frequencies_hz)[:k]
        fm = np.sort(mbs_modes(model, speed, n_modes=8).frequencies_hz)[:k]
        stretch[speed] = equilibrium_stretch(ours, speed)
        for r, a, s, m in zip(pub, fa, fs, fm, strict=True):
            rows.append(Table6RowCheck(speed, r.index, r.analytical_hz, r.gyrblad_hz,
                                       r.simpack_hz, float(a), float(s), float(m),
                                       abs(a - r.analytical_hz) <= TABLE6_ATOL_HZ,
                                       abs(m - s) <= STRETCHED_ATOL_HZ))
    return Table6Check(tuple(rows), stretch)


@dataclass(frozen=True, eq=False)
class ConvergenceCase:
    """MBS frequencies of the single blade on refined chains against the continuum.

    Attributes
    ----------
    label : str
        Description (speed, section variant).
    speed_hz : float
        Rotor speed [Hz].
    axial_scale : float
        Factor on EA (100: a control with the centrifugal stretch removed).
    bodies : tuple of int
        Bodies per blade, each twice the previous.
    modes : tuple of str
        ``"flap 1"``-style labels.
    continuum_hz : ndarray, (n_modes,)
        Converged FE frequencies (:func:`rotorsim.reference.beam_fe.richardson`) [Hz].
    gyrblad_hz : ndarray, (n_modes,)
        Printed GYRBLAD (NaN for the control) [Hz].
    mbs_hz : ndarray, (n_bodies, n_modes)
        Our MBS [Hz] (NaN where a mode was not found).
    checked : bool
        Whether the error ratios must lie in :data:`RATIO_RANGE`.
    """

    label: str
    speed_hz: float
    axial_scale: float
    bodies: tuple[int, ...]
    modes: tuple[str, ...]
    continuum_hz: np.ndarray
    gyrblad_hz: np.ndarray
    mbs_hz: np.ndarray
    checked: bool

    @property
    def error_pct(self) -> np.ndarray:
        """(MBS / continuum - 1) [%], (n_bodies, n_modes)."""
        return 100.0 * (self.mbs_hz / self.continuum_hz - 1.0)

    @property
    def error_vs_gyrblad_pct(self) -> np.ndarray:
        """(MBS / GYRBLAD - 1) [%], (n_bodies, n_modes)."""
        return 100.0 * (self.mbs_hz / self.gyrblad_hz - 1.0)

    @property
    def ratios(self) -> np.ndarray:
        """Error vs the continuum over that with twice the bodies, (n_bodies - 1, n_modes)."""
        e = self.error_pct
        return e[:-1] / e[1:]

    @property
    def observed_order(self) -> np.ndarray | None:
        """log2 of successive differences of the three finest chains (self-convergence)."""
        if len(self.bodies) < 3:
            return None
        f = self.mbs_hz[-3:]
        return np.log2(np.abs((f[0] - f[1]) / (f[1] - f[2])))

    @property
    def limit_offset_pct(self) -> np.ndarray | None:
        """Richardson limit of the chain (1/N^2, two finest) against the continuum [%]."""
        if len(self.bodies) < 2:
            return None
        f = (4.0 * self.mbs_hz[-1] - self.mbs_hz[-2]) / 3.0
        return 100.0 * (f / self.continuum_hz - 1.0)

    @property
    def passed(self) -> bool:
        """Ratios in :data:`RATIO_RANGE` (always True when not checked)."""
        r = self.ratios
        return (not self.checked) or bool(np.all((r >= RATIO_RANGE[0]) & (r <= RATIO_RANGE[1])))


def convergence_case(speed_hz: float, bodies: Sequence[int] = (32, 64, 128), *,
                     axial_scale: float = 1.0, checked: bool = True, n_modes: int = 17,
                     progress: Progress | None = None) -> ConvergenceCase:
    """The princeton blade's chain at ``speed_hz`` [Hz] on each of ``bodies``, vs the continuum."""
    from rotorsim.analysis import mbs_modes
    from rotorsim.build import build_model
    from rotorsim.cases import load_case
    from rotorsim.reference.beam_fe import richardson

    rotor = load_case("princeton-blade")
    if axial_scale != 1.0:
        sec = rotor.blade.section
        rotor = replace(rotor, blade=replace(rotor.blade, section=replace(
            sec, ea=sec.ea * axial_scale)))
    ex = richardson(rotor, speed_hz, n_modes)
    count: dict[str, int] = {}
    keys = []
    for kind in ex.kinds:
        fam = "elongation" if kind == "axial" else kind
        count[fam] = count.get(fam, 0) + 1
        keys.append((fam, count[fam]))
    table = {0.0: "table7_blade_n0", 6.0: "table9_blade_n6"}.get(float(speed_hz))
    printed = {} if table is None or axial_scale != 1.0 else {
        (r.family, r.order): r.gyrblad_hz for r in read_table(table)}
    mbs = np.full((len(bodies), len(keys)), np.nan)
    for j, nb in enumerate(bodies):
        if progress:
            progress(f"convergence n = {speed_hz:g} Hz, EA x {axial_scale:g}: {nb} bodies")
        m = mbs_modes(build_model(rotor.with_bodies(nb)), speed_hz, n_modes=n_modes + 4)
        got = {(lab.family, lab.order): float(f) for lab, f in zip(m.labels, m.frequencies_hz,
                                                                     strict=True)}
        mbs[j] = [got.get(k, np.nan) for k in keys]
    label = f"n = {speed_hz:g} Hz" + ("" if axial_scale == 1.0 else f", EA x {axial_scale:g}")
    return ConvergenceCase(label, float(speed_hz), float(axial_scale), tuple(bodies),
                           tuple(f"{f} {o}" for f, o in keys), np.array(ex.converged_hz),
                           np.array([printed.get(k, np.nan) for k in keys]), mbs, checked)


@dataclass(frozen=True)
class ValidationReport:
    """Everything ``rotorsim validate`` computed.

    Attributes
    ----------
    tables : tuple of TableCheck
        Tables 7, 8, 9, 10.
    table6 : Table6Check
        The double pendulum.
    convergence : tuple of ConvergenceCase
        n = 0 Hz, n = 6 Hz (not checked: the stretch), n = 6 Hz with EA x 100.
    resonances : tuple of ResonanceRow
        The paper's Fig. 5 resonances, FE and MBS.
    fe_resonances, mbs_resonances : tuple of LocatedResonance
        All located on the FE / MBS fan (MBS None with ``fast``).
    fast : bool
        The CI subset.
    wall_s : float
        Run time [s].
    fan : FanDiagram or None
        The FE fan (for the plot).
    """

    tables: tuple[TableCheck, ...]
    table6: Table6Check
    convergence: tuple[ConvergenceCase, ...]
    resonances: tuple[ResonanceRow, ...]
    fe_resonances: tuple[LocatedResonance, ...]
    mbs_resonances: tuple[LocatedResonance, ...] | None
    fast: bool
    wall_s: float
    fan: Any = None

    @property
    def passed(self) -> bool:
        """Every reproduction within its tolerance."""
        return (all(t.passed for t in self.tables) and self.table6.passed
                and all(c.passed for c in self.convergence)
                and all(r.fe_ok and r.mbs_ok is not False for r in self.resonances))

    def summary(self) -> list[str]:
        """One line per part: max errors and pass/fail."""
        def g(v: float | None, fmt: str) -> str:
            return "-" if v is None else format(v, fmt)

        def ok(p: bool) -> str:
            return "pass" if p else "FAIL"

        lines = []
        for t in self.tables:
            fe = g(None if t.max_fe_error_hz is None else t.max_fe_error_hz * 1e4, ".2f")
            mbs = ("MBS not run" if t.max_mbs_vs_simpack_pct is None else
                   f"max |MBS-SIMPACK| {t.max_mbs_vs_simpack_pct:.4f} %, max |MBS-G| - "
                   f"|SIMPACK-G| {t.max_gyrblad_excess_pp:+.4f} pp")
            lines.append(f"{t.name:<18} max |FE-GYRBLAD| {fe}e-4 Hz, {mbs}: {ok(t.passed)}")
        t6 = self.table6
        lines.append(f"{'table6 (pendulum)':<18} max |analytic-ANALYTICAL| "
                     f"{t6.max_analytic_error_hz * 1e4:.2f}e-4 Hz, MuJoCo (stretched) = closed "
                     f"form: {ok(t6.passed)}")
        for c in self.convergence:
            if c.checked:
                r = c.ratios
                what = f"error ratio per doubling {np.nanmin(r):.2f}-{np.nanmax(r):.2f}: "
                what += ok(c.passed)
            else:
                what = (f"chain limit off the continuum by up to "
                        f"{np.nanmax(np.abs(c.limit_offset_pct)):.3f} % (stretch): not checked")
            lines.append(f"convergence {c.label:<16} {what}")
        for row in self.resonances:
            fe = g(row.fe.speed_hz if row.fe else None, ".3f")
            mb = g(row.mbs.speed_hz if row.mbs else None, ".3f")
            lines.append(f"resonance {row.paper.name:<25} FE {fe} Hz, MBS {mb} Hz "
                         f"(paper {row.paper.paper}): {ok(row.fe_ok and row.mbs_ok is not False)}")
        lines.append(f"{'PASS' if self.passed else 'FAIL'} ({'fast, ' if self.fast else ''}"
                     f"{self.wall_s:.0f} s)")
        return lines


def run_validation(*, fast: bool = False, progress: Progress | None = None,
                   workers: int | None = None) -> ValidationReport:
    """Run every check (``fast``: the subset CI runs, see ``docs/validation.md``).

    Parameters
    ----------
    fast : bool
        MBS of Tables 7 and 9 only, chains of 32 and 64 bodies, no MBS fan.
    progress : callable, optional
        Called with a line of text before each step.
    workers : int, optional
        Processes for the MBS fan sweep (default: the cores available).
    """

    from rotorsim.cases import load_case
    from rotorsim.reference.resonance_fe import blade_fan, locate_resonances, solver

    say = progress or (lambda _msg: None)
    t0 = time.perf_counter()
    # One BLAS thread: many small eigen-solves, up to 6x faster on a loaded machine.
    with one_blas_thread():
        tables = []
        for name in ("table7_blade_n0", "table8_rotor4_n0", "table9_blade_n6",
                     "table10_rotor4_n6"):
            mbs = not fast or TABLES[name][0] == "princeton-blade"
            say(f"{name}: FE" + (" and MBS" if mbs else ""))
            tables.append(check_table(name, mbs=mbs))
        say("table 6: double pendulum")
        t6 = check_table6()
        bodies = (32, 64) if fast else (32, 64, 128)
        conv = (convergence_case(0.0, bodies, progress=say),
                convergence_case(6.0, bodies, checked=False, progress=say),
                convergence_case(6.0, bodies, axial_scale=100.0, progress=say))
        blade = load_case("princeton-blade")
        say("single-blade FE fan 0-10 Hz and resonances")
        fe_solve = solver(blade, "fe")
        fan = blade_fan(blade, FAN_SPEEDS_HZ, method="fe", solve=fe_solve)
        fe_res = locate_resonances(fan, solve=fe_solve)
        mbs_res = None
        if not fast:
            say("single-blade MBS fan 0-10 Hz and resonances")
            mbs_solve = solver(blade, "mbs")
            mbs_fan = blade_fan(blade, FAN_SPEEDS_HZ, method="mbs", solve=mbs_solve,
                                workers=workers)
            mbs_res = locate_resonances(mbs_fan, solve=mbs_solve)
    return ValidationReport(tuple(tables), t6, conv, resonance_rows(fe_res, mbs_res), fe_res,
                            mbs_res, fast, time.perf_counter() - t0, fan)


# ------------------------------------------------------------------ report


def write_report(report: ValidationReport, out: str | Path, *, plots: bool = True
                 ) -> list[Path]:
    """Write ``report.md``, one CSV per part and the PNG plots into ``out``; returns the paths."""
    from rotorsim.plotting.validate import report_files, save_plots

    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    paths = []
    for name, text in report_files(report).items():
        (out / name).write_text(text)
        paths.append(out / name)
    return paths + (save_plots(report, out) if plots else [])


# ------------------------------------------------------------------ CLI


def cmd_validate(args: Any) -> int:
    """``rotorsim validate``: run, write the report, print the summary; 1 on any failure."""
    def say(msg: str) -> None:
        if not args.quiet:
            print(f"validate: {msg}", file=sys.stderr, flush=True)

    report = run_validation(fast=args.fast, progress=say)
    paths = write_report(report, args.out)
    for line in report.summary():
        print(line)
    say(f"wrote {len(paths)} files to {args.out}")
    return 0 if report.passed else 1


def register(sub: Any) -> None:
    """Add the ``validate`` subcommand to an argparse subparsers object."""
    p = sub.add_parser("validate", help="reproduce the paper's tables; write a report")
    p.add_argument("--out", default="validation", metavar="DIR",
                   help="report directory (default validation/)")
    p.add_argument("--fast", action="store_true",
                   help="the CI subset (< 60 s): MBS of Tables 7 and 9, FE of all")
    p.add_argument("--quiet", action="store_true", help="no progress on stderr")
    p.set_defaults(func=cmd_validate)
