"""Stability over rotor speed: onset and end of unstable bands, peak growth."""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import mujoco
import numpy as np

from rotorsim.analysis.equilibrium import equilibrium
from rotorsim.analysis.linearise import linearise
from rotorsim.analysis.modal import Modes, modes
from rotorsim.analysis.search import golden_max
from rotorsim.blas import one_blas_thread

__all__ = ["GROWTH_THRESHOLD", "Stability", "max_growth", "stability"]

#: Growth rate [1/s] above which a mode counts as unstable: well above the
#: finite-difference noise of neutral modes (< 1e-6 1/s with the exact
#: recovery of the Euler step, see rotorsim.analysis.modal.eigen).
GROWTH_THRESHOLD = 1e-4


@dataclass(frozen=True)
class Stability:
    """Unstable band of a rotor over a speed range.

    Attributes
    ----------
    case : str
    range_hz : tuple of float
        Speeds searched [Hz].
    onset_hz, band_end_hz : float or None
        Speeds [Hz] where the largest growth rate crosses the threshold
        upward and back downward (bisected to ``tol_hz``); None if none.
    peak_growth_rate_per_s, peak_speed_hz : float or None
        Largest growth rate [1/s] in the range and its speed [Hz].
    scan_hz, scan_growth : numpy.ndarray
        The coarse scan: speeds and largest growth rate at each.
    tol_hz : float
    """

    case: str
    range_hz: tuple[float, float]
    onset_hz: float | None
    band_end_hz: float | None
    peak_growth_rate_per_s: float | None
    peak_speed_hz: float | None
    scan_hz: np.ndarray
    scan_growth: np.ndarray
    tol_hz: float

    def to_dict(self) -> dict[str, Any]:
        """The JSON layout of ``rotorsim stability --json``."""
        return {
            "case": self.case,
            "onset_hz": self.onset_hz,
            "band_end_hz": self.band_end_hz,
            "peak_growth_rate_per_s": self.peak_growth_rate_per_s,
            "peak_speed_hz": self.peak_speed_hz,
        }

    def plot(self, ax: Any = None) -> Any:
        """Largest growth rate against speed (see :mod:`rotorsim.plotting.stability`)."""
        from rotorsim.plotting.stability import plot_stability

        return plot_stability(self, ax=ax)


def max_growth(m: Modes) -> float:
    """Largest growth rate [1/s] among the modes."""
    return float(np.max(m.growth_rates_per_s))


def _solver(model: mujoco.MjModel, n_modes: int) -> Callable[[float], float]:
    def growth(speed: float) -> float:
        eq = equilibrium(model, speed)
        return max_growth(modes(linearise(model, eq), n_modes))

    return growth


def stability(
    model: mujoco.MjModel,
    range_hz: tuple[float, float],
    *,
    case: str = "rotor",
    step_hz: float = 0.1,
    tol_hz: float = 1e-3,
    n_modes: int = 20,
    threshold: float = GROWTH_THRESHOLD,
    progress: Callable[[int, int], None] | None = None,
) -> Stability:
    """Bracket and bisect the speeds where the largest growth rate crosses zero.

    Parameters
    ----------
    model : mujoco.MjModel
        The rotor model.
    range_hz : (float, float)
        Speed range [Hz] to search.
    case : str
        Case name for the result.
    step_hz : float
        Coarse scan step [Hz]; bands narrower than this can be missed.
    tol_hz : float
        Bisection tolerance [Hz] on the band edges.
    n_modes : int
        Lowest modes examined at each speed.
    threshold : float
        Growth rate [1/s] that counts as unstable.
    progress : callable, optional
        ``progress(done, total)`` after each coarse-scan speed.
    """
    a, b = (float(x) for x in range_hz)
    if not (math.isfinite(a) and math.isfinite(b)) or a < 0 or b <= a:
        raise ValueError(f"--range must be A:B with 0 <= A < B, got {a}:{b}")
    if not (tol_hz > 0 and step_hz > 0):
        raise ValueError("step_hz and tol_hz must be positive")
    growth = _solver(model, n_modes)
    n = max(2, int(math.ceil((b - a) / step_hz)) + 1)
    scan = np.linspace(a, b, n)
    values = np.empty(n)
    with one_blas_thread():
        for i, s in enumerate(scan):
            values[i] = growth(float(s))
            if progress:
                progress(i + 1, n)

        def bisect(lo: float, hi: float, rising: bool) -> float:
            while hi - lo > tol_hz:
                mid = 0.5 * (lo + hi)
                unstable = growth(mid) > threshold
                if unstable == rising:
                    hi = mid
                else:
                    lo = mid
            return round(float(0.5 * (lo + hi)), 6)

        unstable = values > threshold
        onset = end = None
        ups = np.nonzero(~unstable[:-1] & unstable[1:])[0]
        downs = np.nonzero(unstable[:-1] & ~unstable[1:])[0]
        if ups.size:
            onset = bisect(scan[ups[0]], scan[ups[0] + 1], rising=True)
        elif unstable[0]:
            onset = float(scan[0])
        if onset is not None:
            after = downs[scan[downs] >= onset - step_hz] if downs.size else downs
            if after.size:
                end = bisect(scan[after[0]], scan[after[0] + 1], rising=False)
        peak = peak_speed = None
        if unstable.any():
            i = int(np.argmax(values))
            lo, hi = scan[max(i - 1, 0)], scan[min(i + 1, n - 1)]
            x, best = golden_max(growth, float(lo), float(hi), tol_hz)
            peak_speed = round(float(x), 6)
            peak = max(float(np.max(values)), best, growth(peak_speed))
    return Stability(case=case, range_hz=(a, b), onset_hz=onset, band_end_hz=end,
                     peak_growth_rate_per_s=peak, peak_speed_hz=peak_speed,
                     scan_hz=scan, scan_growth=values, tol_hz=tol_hz)
