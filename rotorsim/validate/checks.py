"""The computations of ``rotorsim validate``: each check of the paper's tables, and all of them.

:func:`run_validation` runs every part under one BLAS thread and returns a
:class:`~rotorsim.validate.results.ValidationReport`.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from dataclasses import replace
from typing import Any

import numpy as np

from rotorsim.blas import one_blas_thread
from rotorsim.compare.resonance_fe import resonance_rows
from rotorsim.reference.tables import TABLES, TableRow, match_modes, read_table
from rotorsim.validate.ground import check_ground_resonance
from rotorsim.validate.real import check_real_rotors
from rotorsim.validate.results import (
    EXCEPTED,
    FAN_SPEEDS_HZ,
    FE_ATOL_HZ,
    GYRBLAD_MARGIN_PP,
    MBS_REST_ATOL_HZ,
    MBS_REST_RTOL,
    MBS_SPIN_RTOL,
    STRETCHED_ATOL_HZ,
    TABLE6_ATOL_HZ,
    ConvergenceCase,
    RowCheck,
    Table6Check,
    Table6RowCheck,
    TableCheck,
    ValidationReport,
)

__all__ = ["check_table", "check_table6", "convergence_case", "run_validation"]

Progress = Callable[[str], None]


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
        from rotorsim.compare.methods import fe_as_modes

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
    keys = list(ex.labels)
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

def run_validation(*, fast: bool = False, progress: Progress | None = None,
                   workers: int | None = None) -> ValidationReport:
    """Run every check (``fast``: the subset CI runs, see ``docs/validation.md``).

    Parameters
    ----------
    fast : bool
        MBS of Tables 7 and 9 only, chains of 32 and 64 bodies, no MBS fan, one
        Deutsch point instead of three.
    progress : callable, optional
        Called with a line of text before each step.
    workers : int, optional
        Processes for the MBS fan sweep (default: the cores available).
    """

    from rotorsim.cases import load_case
    from rotorsim.compare.resonance_fe import blade_fan, locate_resonances, solver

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
        say("ground resonance: Hammond (1974) cases vs Coleman-Feingold and Deutsch")
        ground = check_ground_resonance(fast=fast)
        say("real rotors: Wright, tapered, hinged blades; the FEMBS columns")
        real = check_real_rotors(fast=fast)
    return ValidationReport(tuple(tables), t6, conv, resonance_rows(fe_res, mbs_res), fe_res,
                            mbs_res, fast, time.perf_counter() - t0, fan, ground, real)
