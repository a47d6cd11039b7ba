"""Results of ``rotorsim validate``: the tolerances and the frozen checks of each part.

Read by :mod:`rotorsim.validate.checks` (which fills them), :mod:`rotorsim.validate.report`
and :mod:`rotorsim.plotting.validate`; the constants are documented in
``docs/validation.md``.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from rotorsim.compare.resonance_fe import LocatedResonance, ResonanceRow

__all__ = [
    "EXCEPTED",
    "FAN_SPEEDS_HZ",
    "FE_ATOL_HZ",
    "GYRBLAD_MARGIN_PP",
    "MBS_REST_ATOL_HZ",
    "MBS_REST_RTOL",
    "MBS_SPIN_RTOL",
    "RATIO_RANGE",
    "STRETCHED_ATOL_HZ",
    "TABLE6_ATOL_HZ",
    "ConvergenceCase",
    "RowCheck",
    "Table6Check",
    "Table6RowCheck",
    "TableCheck",
    "ValidationReport",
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


class Compared:
    """Mixin of a compared row with ``value``, ``reference`` and ``rtol``: its error and check."""

    @property
    def error(self) -> float | None:
        """(ours / reference - 1) [-]."""
        return relative_error(self.value, self.reference)  # type: ignore[attr-defined]

    @property
    def ok(self) -> bool | None:
        """Within the tolerance (None: not checked)."""
        return within(self.value, self.reference, self.rtol)  # type: ignore[attr-defined]


class ComparedRows:
    """Mixin of a set of :class:`Compared` ``rows``: passed when none fails."""

    @property
    def passed(self) -> bool:
        """Every checked row within its tolerance."""
        return all(r.ok is not False for r in self.rows)  # type: ignore[attr-defined]


def relative_error(value: float | None, reference: float) -> float | None:
    """(value / reference - 1) [-]; None without a value or for a zero reference."""
    if value is None or reference == 0:
        return None
    return value / reference - 1.0


def within(value: float | None, reference: float, rtol: float | None) -> bool | None:
    """``value`` within ``rtol`` of ``reference`` (None: not checked; a zero reference
    needs a zero value; a missing or non-finite value fails)."""
    if rtol is None:
        return None
    if value is None or not np.isfinite(value):
        return False
    if reference == 0:
        return value == 0
    return abs(value / reference - 1.0) <= rtol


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
    ground : GroundResonanceCheck or None
        The Hammond cases against Coleman-Feingold and Deutsch
        (:mod:`rotorsim.validate.ground`).
    real : RealRotorCheck or None
        The real-rotor fixtures and the FEMBS columns (:mod:`rotorsim.validate.real`).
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
    ground: Any = None
    real: Any = None

    @property
    def passed(self) -> bool:
        """Every reproduction within its tolerance."""
        return (all(t.passed for t in self.tables) and self.table6.passed
                and all(c.passed for c in self.convergence)
                and all(r.fe_ok and r.mbs_ok is not False for r in self.resonances)
                and (self.ground is None or self.ground.passed)
                and (self.real is None or self.real.passed))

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
        if self.ground is not None:
            lines.append(self.ground.summary())
        if self.real is not None:
            lines.append(self.real.summary())
        lines.append(f"{'PASS' if self.passed else 'FAIL'} ({'fast, ' if self.fast else ''}"
                     f"{self.wall_s:.0f} s)")
        return lines

    def plot_files(self, out: str | Path, *, dpi: int = 110) -> list[Path]:
        """Write the figures (one per table, convergence, the FE fan) into ``out`` as PNG.

        Parameters
        ----------
        out : str or pathlib.Path
            An existing folder.
        dpi : int
            Resolution [dots per inch].

        Returns
        -------
        list of pathlib.Path
            The files written.
        """
        # Plotting is the layer above: imported here, so the report loads no matplotlib.
        from rotorsim.plotting.validate import save_plots

        return save_plots(self, out, dpi=dpi)
