"""Stability over rotor speed: every unstable band, its edges, peak and mode.

At each speed the least stable eigenvalue is taken from the *whole*
spectrum of the linearised system (:func:`rotorsim.common.eigsolve.rightmost`),
never from a subset ordered by frequency: with blade damping the lowest
"modes" by frequency are overdamped real ones, and a frequency-ordered subset
can miss the unstable mode entirely.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import mujoco
import numpy as np

from rotorsim.analysis.equilibrium import equilibrium
from rotorsim.analysis.linearise import LinearSystem, linearise
from rotorsim.analysis.modal import BLADES_DIFFER, modes, rightmost_eigenvalues
from rotorsim.blas import one_blas_thread
from rotorsim.build.rotor import Rotor, RotorLike, model_of, spec_of
from rotorsim.common.eigsolve import GROWTH_THRESHOLD
from rotorsim.common.modes import Modes, describe_label
from rotorsim.common.search import bisect_change, flagged_runs, golden_max
from rotorsim.errors import AnalysisError
from rotorsim.spec import RotorSpec

__all__ = ["GROWTH_THRESHOLD", "Band", "Stability", "least_stable", "max_growth", "stability"]


@dataclass(frozen=True)
class Band:
    """One unstable speed band.

    Attributes
    ----------
    onset_hz : float
        Speed [Hz] where the largest growth rate rises through the threshold
        (the range start when already unstable there: ``open_start``).
    end_hz : float or None
        Speed [Hz] where it falls back; None when still unstable at the range end.
    peak_growth_per_s : float
        Largest growth rate [1/s] in the band.
    peak_speed_hz : float
        Its speed [Hz].
    mode : str
        The mode that is least stable at the peak (family, order, K, whirl).
    frequency_hz : float or None
        Its frequency [Hz] in the rotating frame at the peak (0: divergence;
        None if the analysis failed there).
    open_start : bool
        The band starts at or before the range start.
    frequency_fixed_hz : float or None
        Its frequency [Hz] in the fixed frame at the peak (rotors on a
        support; None for the others).
    """

    onset_hz: float
    end_hz: float | None
    peak_growth_per_s: float
    peak_speed_hz: float
    mode: str
    frequency_hz: float | None
    open_start: bool = False
    frequency_fixed_hz: float | None = None

    def to_dict(self) -> dict[str, Any]:
        """The layout of one entry of ``bands`` in ``rotorsim stability --json``."""
        return {"onset_hz": self.onset_hz, "end_hz": self.end_hz,
                "peak_growth_per_s": self.peak_growth_per_s,
                "peak_speed_hz": self.peak_speed_hz, "mode": self.mode,
                "frequency_hz": self.frequency_hz, "open_start": self.open_start,
                "frequency_fixed_hz": self.frequency_fixed_hz}


@dataclass(frozen=True)
class Stability:
    """Unstable bands of a rotor over a speed range.

    Attributes
    ----------
    case : str
    range_hz : tuple of float
        Speeds searched [Hz].
    bands : tuple of Band
        Every unstable band found, in speed order.
    scan_hz, scan_growth : numpy.ndarray
        The coarse scan: speeds and largest growth rate at each (NaN where
        the speed failed; those are listed in ``failed``).
    tol_hz : float
        Bisection tolerance on the band edges [Hz].
    failed : tuple of (float, str)
        Speeds [Hz] where the equilibrium or the eigen-solution failed, with
        the reason; the result holds only the speeds that succeeded.
    warnings : tuple of str
        What makes the result less than sure (failed speeds near an edge;
        an unconverged Floquet analysis at a band's peak).
    analysis : str
        The linear analysis used (:mod:`rotorsim.analysis.periodic`):
        ``rotating`` (no support, or an isotropic one), ``multiblade`` or
        ``floquet``.
    analysis_reason : str
        Why (what was measured).
    """

    case: str
    range_hz: tuple[float, float]
    bands: tuple[Band, ...]
    scan_hz: np.ndarray
    scan_growth: np.ndarray
    tol_hz: float
    failed: tuple[tuple[float, str], ...] = ()
    warnings: tuple[str, ...] = field(default=())
    analysis: str = "rotating"
    analysis_reason: str = ""

    @property
    def onset_hz(self) -> float | None:
        """Onset [Hz] of the first band, None if stable throughout."""
        return self.bands[0].onset_hz if self.bands else None

    @property
    def band_end_hz(self) -> float | None:
        """End [Hz] of the first band (None if none, or unstable to the range end)."""
        return self.bands[0].end_hz if self.bands else None

    @property
    def peak_growth_rate_per_s(self) -> float | None:
        """Largest growth rate [1/s] over all bands."""
        return max(b.peak_growth_per_s for b in self.bands) if self.bands else None

    @property
    def peak_speed_hz(self) -> float | None:
        """Speed [Hz] of the largest growth rate over all bands."""
        if not self.bands:
            return None
        return max(self.bands, key=lambda b: b.peak_growth_per_s).peak_speed_hz

    def to_dict(self) -> dict[str, Any]:
        """The JSON layout of ``rotorsim stability --json``."""
        return {
            "case": self.case,
            "range_hz": list(self.range_hz),
            "onset_hz": self.onset_hz,
            "band_end_hz": self.band_end_hz,
            "peak_growth_rate_per_s": self.peak_growth_rate_per_s,
            "peak_speed_hz": self.peak_speed_hz,
            "bands": [b.to_dict() for b in self.bands],
            "failed_speeds": [{"speed_hz": s, "error": e} for s, e in self.failed],
            "warnings": list(self.warnings),
            "analysis": self.analysis,
            "analysis_reason": self.analysis_reason,
        }

    def plot(self, ax: Any = None) -> Any:
        """Largest growth rate against speed (see :mod:`rotorsim.plotting.stability`)."""
        from rotorsim.plotting.stability import plot_stability

        return plot_stability(self, ax=ax)


def max_growth(m: Modes) -> float:
    """Largest growth rate [1/s] among the modes a :class:`Modes` holds.

    Only as complete as the modes solved for; :func:`least_stable` looks at
    the whole spectrum.
    """
    g = list(m.growth_rates_per_s) + list(m.aperiodic_eigenvalues)
    return float(np.max(g))


def least_stable(lin: LinearSystem) -> complex:
    """The rightmost eigenvalue [1/s] of the whole linearised system (Im >= 0)."""
    return complex(rightmost_eigenvalues(lin, 1)[0])


def _mode_name(lin: LinearSystem, n_modes: int, lam: complex | None = None,
               notes: list[str] | None = None) -> tuple[str, float]:
    """Label and frequency [Hz] of the least stable mode of ``lin``.

    ``lam``: its rightmost eigenvalue [1/s] when already known (saves a dense solve).
    ``notes``: gets the modes' note that the blades differ (the name then has no K).
    """
    if lam is None:
        lam = least_stable(lin)
    m = modes(lin, n_modes)
    if notes is not None:
        notes += [n for n in m.solver_notes if n.startswith(BLADES_DIFFER)]
    cands = np.concatenate([m.eigenvalues, m.aperiodic_eigenvalues + 0j])
    labs = m.labels + m.aperiodic_labels
    if len(cands):
        j = int(np.argmin(np.abs(cands - lam)))
        if abs(cands[j] - lam) <= 1e-6 * max(abs(lam), 1.0):
            return describe_label(labs[j]), lam.imag / (2 * math.pi)
    return f"a mode above the {n_modes} lowest", lam.imag / (2 * math.pi)


def stability(
    model: RotorLike | mujoco.MjModel,
    range_hz: tuple[float, float],
    *,
    case: str | None = None,
    step_hz: float = 0.1,
    tol_hz: float = 1e-3,
    n_modes: int = 20,
    threshold: float = GROWTH_THRESHOLD,
    progress: Callable[[int, int], None] | None = None,
    analysis: str = "auto",
    n_samples: int | None = None,
) -> Stability:
    """Scan, then bisect every speed where the largest growth rate crosses the threshold.

    A rotor on a fixed-frame support is periodic in MuJoCo's coordinates; the
    analysis that fits it (:mod:`rotorsim.analysis.periodic`) is measured once,
    at the top of the range, and used at every speed. Rotors without a
    support are analysed in the rotating frame, as always.

    Parameters
    ----------
    model : Rotor, RotorSpec or mujoco.MjModel
        The rotor (see :mod:`rotorsim.build.rotor`) or its compiled model.
    range_hz : (float, float)
        Speed range [Hz] to search, 0 <= A < B.
    case : str, optional
        Case name for the result (default: the spec's name, or "rotor").
    step_hz : float
        Coarse scan step [Hz]; bands narrower than this can be missed.
    tol_hz : float
        Bisection tolerance [Hz] on the band edges.
    n_modes : int
        Modes solved for to name the unstable mode (the growth rates
        themselves always come from the whole spectrum).
    threshold : float
        Growth rate [1/s] that counts as unstable.
    progress : callable, optional
        ``progress(done, total)`` after each coarse-scan speed.
    analysis : str
        ``auto`` (measured), or ``rotating``, ``multiblade``, ``floquet`` to
        force one on a supported rotor.
    n_samples : int, optional
        Floquet: azimuth samples per revolution (default
        :data:`rotorsim.analysis.periodic.N_SAMPLES`; at least 8).
    """
    if case is None:
        case = spec_of(model).name if isinstance(model, (Rotor, RotorSpec)) else "rotor"
    model = model_of(model)
    a, b = (float(x) for x in range_hz)
    if not (math.isfinite(a) and math.isfinite(b)) or a < 0 or b <= a:
        raise ValueError(f"speed range must satisfy 0 <= start < stop, got {a}:{b}")
    if not (tol_hz > 0 and step_hz > 0):
        raise ValueError(f"step_hz and tol_hz must be positive, got {step_hz}, {tol_hz}")
    failed: dict[float, str] = {}
    warnings: list[str] = []
    notes: list[str] = []
    # The rightmost eigenvalue [1/s] at each speed solved: the band's mode is
    # named from it at the peak without a second dense solve.
    cache: dict[float, complex] = {}
    engine = _Engine(model, b, analysis, n_samples, n_modes, notes)

    def growth(speed: float) -> float | None:
        if speed in cache:
            return cache[speed].real
        if speed in failed:
            return None
        try:
            cache[speed] = engine.rightmost(speed)
        except AnalysisError as exc:
            failed[speed] = str(exc)
            return None
        return cache[speed].real

    n = max(2, int(math.ceil((b - a) / step_hz)) + 1)
    scan = np.linspace(a, b, n)
    values = np.empty(n)
    with one_blas_thread():
        for i, s in enumerate(scan):
            g = growth(float(s))
            values[i] = np.nan if g is None else g
            if progress:
                progress(i + 1, n)

        def unstable(x: float) -> bool | None:
            g = growth(x)
            return None if g is None else g > threshold

        def edge(lo: float, hi: float, rising: bool) -> float:
            # A speed that fails (e.g. the equilibrium at a critical speed) is
            # nudged inside the bracket before the edge is given up as unsure.
            lo, hi, resolved = bisect_change(unstable, lo, hi, tol_hz, at_lo=not rising,
                                             nudges=(0.0, 0.25, -0.25))
            if not resolved:
                warnings.append(f"band edge between {lo:.4f} and {hi:.4f} Hz not resolved "
                                "further: the analysis failed there")
            return round(float(0.5 * (lo + hi)), 6)

        flags = [None if not np.isfinite(v) else bool(v > threshold) for v in values]
        bands = []
        for before, first, last, after in flagged_runs(flags):
            if before is None:
                # From the range start, or after speeds that failed (taken as stable).
                start = (float(scan[0]), True) if first == 0 else (
                    edge(a, float(scan[first]), True), False)
            else:
                start = (edge(float(scan[before]), float(scan[first]), True), False)
            end = None if after is None else edge(float(scan[last]), float(scan[after]), False)
            bands.append((start, end))
        ok = np.nonzero(np.isfinite(values))[0]

        result = []
        for (onset, open_start), end in bands:
            lo, hi = onset, b if end is None else end
            inside = ok[(scan[ok] >= lo - 1e-12) & (scan[ok] <= hi + 1e-12)]
            if inside.size:
                i = int(inside[np.argmax(values[inside])])
                blo, bhi = max(scan[max(i - 1, 0)], lo), min(scan[min(i + 1, n - 1)], hi)
            else:
                blo, bhi = lo, hi

            def g_or_low(x: float) -> float:
                g = growth(x)
                return -math.inf if g is None else g

            x, best = golden_max(g_or_low, float(blo), float(bhi), tol_hz)
            peak_speed = round(float(x), 6)
            cands = [(g_or_low(peak_speed), peak_speed), (best, x)] + [
                (float(values[k]), float(scan[k])) for k in inside]
            peak, at = max(cands)
            at = round(float(at), 6)
            fixed = None
            try:
                mode, freq, fixed = engine.name(at, cache.get(at), warnings)
            except AnalysisError as exc:
                mode, freq = f"unknown ({exc})", None
            result.append(Band(onset_hz=onset, end_hz=end, peak_growth_per_s=float(peak),
                               peak_speed_hz=at, mode=mode,
                               frequency_hz=None if freq is None else round(float(freq), 6),
                               open_start=open_start,
                               frequency_fixed_hz=None if fixed is None else round(fixed, 6)))
    for s, e in sorted(failed.items()):
        warnings.append(f"analysis failed at {s:g} Hz: {e}")
    if notes:
        warnings.append(f"the unstable modes are named without K or whirl: {notes[0]}")
    return Stability(case=case, range_hz=(a, b), bands=tuple(result), scan_hz=scan,
                     scan_growth=values, tol_hz=tol_hz, failed=tuple(sorted(failed.items())),
                     warnings=tuple(dict.fromkeys(engine.warnings + warnings)),
                     analysis=engine.analysis, analysis_reason=engine.reason)


class _Engine:
    """Rightmost eigenvalue and unstable mode at a speed, by the analysis that fits."""

    def __init__(self, model: mujoco.MjModel, top_hz: float, analysis: str,
                 n_samples: int | None, n_modes: int, notes: list[str]) -> None:
        from rotorsim.analysis import periodic

        self.model, self.n_modes, self.notes = model, n_modes, notes
        self.warnings: list[str] = []
        self.n_samples = periodic.N_SAMPLES if n_samples is None else n_samples
        self.supported = periodic.has_support(model)
        self.choice = None
        if not self.supported:
            if analysis not in ("auto", "rotating"):
                raise ValueError(f"analysis {analysis!r} needs a rotor on a fixed-frame support; "
                                 "this one has none (its hub springs turn with the rotor)")
            self.analysis = "rotating"
            self.reason = ("no fixed-frame support (the hub springs turn with the rotor): "
                           "time-invariant in the rotating frame")
            return
        if analysis != "auto" and analysis not in periodic.ANALYSES:
            raise ValueError(f"analysis must be 'auto' or one of {', '.join(periodic.ANALYSES)}, "
                             f"got {analysis!r}")
        if self.n_samples < periodic.MIN_SAMPLES:
            raise ValueError(f"Floquet analysis needs at least {periodic.MIN_SAMPLES} azimuth "
                             f"samples per revolution to resolve the period, got {self.n_samples}")
        # Measured once, at the top of the range (at rest every frame is the same).
        self.choice = periodic.choose_analysis(periodic.setup(model, top_hz))
        self.analysis = self.choice.analysis if analysis == "auto" else analysis
        self.reason = (self.choice.reason if analysis == "auto"
                       else f"asked for; measured at {top_hz:g} Hz: {self.choice.reason}")
        if analysis != "auto" and self.analysis != self.choice.analysis:
            self.warnings.append(f"the {self.analysis} analysis was asked for, but the "
                                 f"measurement at {top_hz:g} Hz says {self.choice.analysis}: "
                                 f"{self.choice.reason}")

    def rightmost(self, speed: float) -> complex:
        """Rightmost eigenvalue or Floquet exponent [1/s] at ``speed`` [Hz]."""
        if not self.supported:
            return least_stable(linearise(self.model, equilibrium(self.model, speed)))
        from rotorsim.analysis import periodic

        ps = periodic.setup(self.model, speed)
        return periodic.periodic_growth(ps, self.analysis, n_samples=self.n_samples)

    def name(self, speed: float, lam: complex | None, warnings: list[str]
             ) -> tuple[str, float | None, float | None]:
        """Label, rotating- and fixed-frame frequency [Hz] of the least stable mode at ``speed``."""
        if not self.supported:
            lin = linearise(self.model, equilibrium(self.model, speed))
            mode, freq = _mode_name(lin, self.n_modes, lam, self.notes)
            return mode, freq, None
        from rotorsim.analysis import periodic

        res = periodic.periodic_modes(self.model, speed, analysis=self.analysis,
                                      n_modes=self.n_modes, n_samples=self.n_samples,
                                      choice=self.choice)
        warnings += [f"at {speed:g} Hz: {w}" for w in res.warnings
                     if not w.startswith(f"the {self.analysis} analysis assumes")]
        g_osc = res.eigenvalues.real
        g_real = res.aperiodic_eigenvalues
        if len(g_real) and (not len(g_osc) or g_real.max() > g_osc.max()):
            j = int(np.argmax(g_real))
            return describe_label(res.aperiodic_labels[j]), 0.0, 0.0
        if not len(g_osc):
            return "unknown (no mode found)", None, None
        i = int(np.argmax(g_osc))
        return (describe_label(res.labels[i]), float(res.frequency_rotating_hz[i]),
                float(res.frequency_fixed_hz[i]))
