"""Ground resonance in ``rotorsim validate``: the MuJoCo model against Coleman-Feingold and Deutsch.

The Hammond (1974) cases (``rotorsim/cases/hammond-1974*.toml``) are analysed
by :func:`rotorsim.analysis.stability.stability`, which picks the analysis
that fits (multiblade, rotating frame, Floquet), and compared with the
independent references of ``rotorsim/reference`` (docs/ground-resonance.md):

- band edges and peak growth rates against Coleman and Feingold's model
  (:func:`rotorsim.reference.coleman_feingold.unstable_bands`, multiblade for
  identical blades, Floquet for the failed damper), within
  :data:`EDGE_RTOL` and :data:`PEAK_RTOL`;
- the support damping at the stability boundary of the isotropic rotor,
  bisected on the MuJoCo growth rates, against the exact boundary of the
  whirl quartic (:func:`rotorsim.reference.deutsch.support_damping_boundary`)
  within :data:`BOUNDARY_RTOL`; Deutsch's closed form is shown beside it
  (an estimate, not checked).

Hammond's own published figures could not be found (docs/ground-resonance.md),
so the references are the models, not the paper.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from rotorsim.common.search import bisect_change, golden_max
from rotorsim.validate.results import Compared, ComparedRows

__all__ = ["BOUNDARY_RTOL", "EDGE_RTOL", "PEAK_RTOL", "GroundResonanceCheck", "GroundRow",
           "check_ground_resonance"]

EDGE_RTOL = 5e-3  #: band edges, MuJoCo vs Coleman-Feingold [-] (the issue's 0.5 %)
PEAK_RTOL = 1e-2  #: peak growth rates [-]
BOUNDARY_RTOL = 1e-2  #: support damping at the boundary, MuJoCo vs the exact quartic [-]
_TOL_HZ = 1e-3  #: bisection tolerance of the MuJoCo band edges [Hz]


@dataclass(frozen=True)
class GroundRow(Compared):
    """One compared quantity.

    Attributes
    ----------
    case : str
        The built-in case (with its overrides, if any).
    quantity : str
        What, with its unit.
    reference : float
        The reference's value.
    mujoco : float or None
        Ours (None: not found).
    rtol : float or None
        Relative tolerance [-]; None: shown, not checked.
    analysis : str
        The analysis the MuJoCo side used.
    source : str
        The reference's route.
    """

    case: str
    quantity: str
    reference: float
    mujoco: float | None
    rtol: float | None
    analysis: str
    source: str

    @property
    def value(self) -> float | None:
        """Ours: the MuJoCo model's value (the report's column)."""
        return self.mujoco

    @property
    def method(self) -> str:
        """The analysis ours comes from."""
        return self.analysis


@dataclass(frozen=True)
class GroundResonanceCheck(ComparedRows):
    """All ground-resonance comparisons of one validation run."""

    rows: tuple[GroundRow, ...]
    wall_s: float = 0.0

    def summary(self) -> str:
        """One line: worst checked errors and pass/fail."""
        errs = [abs(r.error) for r in self.rows if r.ok is not None and r.error is not None]
        worst = max(errs) * 100 if errs else 0.0
        n = sum(r.ok is not None for r in self.rows)
        return (f"{'ground resonance':<18} {n} checks vs Coleman-Feingold / Deutsch, worst "
                f"{worst:.3f} %: {'pass' if self.passed else 'FAIL'}")


def _bands(case: str, range_hz: tuple[float, float], *, step_hz: float = 0.1,
           overrides: tuple[str, ...] = ()) -> object:
    from rotorsim.analysis.stability import stability
    from rotorsim.build import build_model
    from rotorsim.cases import load_case

    return stability(build_model(load_case(case, overrides=list(overrides))), range_hz,
                     step_hz=step_hz, tol_hz=_TOL_HZ)


def _band_rows(case: str, range_hz: tuple[float, float], method: str, *,
               step_hz: float = 0.1) -> list[GroundRow]:
    from rotorsim.reference import coleman_feingold as cf

    params = cf.hammond_1974(case)
    # Floquet scans of the reference cost 27 ms per speed: fewer, then bisected.
    n_scan = 200 if method == "multiblade" else 30
    ref = cf.unstable_bands(params, range_hz, method=method, n_scan=n_scan, tol_hz=1e-6)
    st = _bands(case, range_hz, step_hz=step_hz)
    source = f"Coleman-Feingold ({method})"
    rows = [GroundRow(case, f"unstable bands in {range_hz[0]:g}-{range_hz[1]:g} Hz",
                      float(len(ref.intervals)), float(len(st.bands)), 0.0, st.analysis, source)]
    for k, ((lo, hi), band) in enumerate(zip(ref.intervals, st.bands, strict=False), 1):
        peak_n, peak_g = cf.peak_growth(params, (lo, hi), method=method, tol_hz=1e-4)
        rows += [GroundRow(case, f"band {k} onset [Hz]", lo, band.onset_hz, EDGE_RTOL,
                           st.analysis, source),
                 GroundRow(case, f"band {k} end [Hz]", hi, band.end_hz, EDGE_RTOL, st.analysis,
                           source),
                 GroundRow(case, f"band {k} peak growth [1/s]", peak_g, band.peak_growth_per_s,
                           PEAK_RTOL, st.analysis, source),
                 GroundRow(case, f"band {k} peak speed [Hz]", peak_n, band.peak_speed_hz, None,
                           st.analysis, source)]
    return rows


def _boundary_rows(c_lag: float) -> list[GroundRow]:
    from rotorsim.analysis import periodic
    from rotorsim.build import build_model
    from rotorsim.cases import load_case
    from rotorsim.reference import coleman_feingold as cf
    from rotorsim.reference import deutsch

    case = "hammond-1974-isotropic-undamped"
    params = cf.hammond_1974(case)
    exact, worst = deutsch.support_damping_boundary(params, c_lag, (1.0, 6.0))
    used = ""

    def max_growth(c_s: float) -> float:
        nonlocal used
        model = build_model(load_case(case, overrides=[
            f"blade.hinge.lag_damping={c_lag}", f"support.x.damping={c_s}",
            f"support.y.damping={c_s}"]))
        choice = periodic.choose_analysis(periodic.setup(model, worst))
        used = choice.analysis

        def g(n: float) -> float:
            return periodic.periodic_growth(periodic.setup(model, n), used).real

        return golden_max(g, max(worst - 0.3, 0.05), worst + 0.3, 2e-3)[1]

    lo, hi, ok = bisect_change(lambda c: max_growth(c) > 0.0, 0.8 * exact, 1.2 * exact,
                               1e-3 * exact)
    ours = 0.5 * (lo + hi) if ok else None
    label = f"{case}, lag damping {c_lag:g} N m s/rad"
    what = "support damping at the boundary [N s/m]"
    return [GroundRow(label, what, exact, ours, BOUNDARY_RTOL, used,
                      "exact boundary of the whirl quartic (reference/deutsch.py)"),
            GroundRow(label, what, deutsch.deutsch_support_damping(params, c_lag), ours, None,
                      used, "Deutsch's closed form (estimate)")]


def check_ground_resonance(*, fast: bool = False) -> GroundResonanceCheck:
    """Compare the Hammond cases' MuJoCo stability with the references.

    Parameters
    ----------
    fast : bool
        One Deutsch point (c_zeta = 2000 N m s/rad) instead of three.
    """
    import time

    from rotorsim.reference import coleman_feingold as cf

    t0 = time.perf_counter()
    rows: list[GroundRow] = []
    rows += _band_rows("hammond-1974-undamped", (0.1, 10.0), "multiblade")
    rows += _band_rows("hammond-1974-isotropic-undamped", (1.0, 6.0), "multiblade")
    rows += _band_rows("hammond-1974-failed-damper", (3.0, 6.0), "floquet", step_hz=0.25)
    st = _bands("hammond-1974", (0.1, 10.0))
    ref = cf.unstable_bands(cf.hammond_1974("hammond-1974"), (0.1, 10.0))
    rows.append(GroundRow("hammond-1974", "unstable bands in 0.1-10 Hz",
                          float(len(ref.intervals)), float(len(st.bands)), 0.0, st.analysis,
                          "Coleman-Feingold (multiblade)"))
    for c_lag in ((2000.0,) if fast else (1000.0, 2000.0, 4000.0)):
        rows += _boundary_rows(c_lag)
    if not all(math.isfinite(r.reference) for r in rows):
        raise ArithmeticError("a ground-resonance reference value is not finite")
    return GroundResonanceCheck(tuple(rows), time.perf_counter() - t0)
