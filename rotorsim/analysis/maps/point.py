"""One point of a stability map: one parameter set over the whole speed grid.

A point is computed from its :class:`~rotorsim.spec.RotorSpec` alone (the
task pickles the description, never a MuJoCo object): the worker builds the
model, runs :func:`rotorsim.analysis.stability.stability` over the speed
grid, which gives the least stable eigenvalue's growth rate at each speed
from the whole spectrum, the unstable bands and the failed speeds, and
names the least stable mode at each speed from the modes ``rotorsim modes``
prints: :func:`rotorsim.mbs_modes`, or for a rotor on a fixed-frame
support :func:`rotorsim.analysis.periodic.periodic_modes`. These are the
public entry points, so a point is what ``rotorsim stability`` and
``rotorsim modes`` give when run alone with the same ``--set`` settings,
and the linear analysis they choose (rotating, multiblade, Floquet) is the
map's too.

Whatever goes wrong comes back as a value (``error``), never as an
exception: a worker's exception that the client cannot unpickle, or one
that kills the worker, must not stop the map or lose the other points.
"""

from __future__ import annotations

import math
import time
import traceback
from dataclasses import dataclass
from typing import Any

import numpy as np

from rotorsim.blas import one_blas_thread
from rotorsim.spec import RotorSpec

__all__ = ["PointTask", "compute_point", "failed_point", "margin_of"]

#: Relative agreement [-] between the growth rate of the whole-spectrum solve
#: and a labelled mode's for the mode to be named the least stable one: the
#: two solvers differ by round-off (1e-9 1/s measured), nothing more.
MATCH_TOL = 1e-6


@dataclass(frozen=True)
class PointTask:
    """Everything a worker needs for one point (picklable, no MuJoCo objects).

    Attributes
    ----------
    index : tuple of int
        The point's index on the grid.
    settings : tuple of str
        Its varied ``KEY=VALUE`` settings (recorded with the result).
    spec : RotorSpec
        The rotor with every setting applied.
    speeds_hz : tuple of float
        Equally spaced speeds [Hz], at least two.
    tol_hz : float
        Band-edge and peak tolerance [Hz] of :func:`~rotorsim.analysis.stability.stability`.
    n_modes : int
        Lowest modes solved for to name the least stable mode.
    threshold : float
        Growth rate [1/s] that counts as unstable.
    analysis : str
        Rotor on a support: ``auto`` (measured) or the linear analysis to
        force (``rotorsim stability --analysis``); ignored otherwise.
    n_samples : int or None
        Floquet azimuth samples per revolution (None: the default).
    """

    index: tuple[int, ...]
    settings: tuple[str, ...]
    spec: RotorSpec
    speeds_hz: tuple[float, ...]
    tol_hz: float
    n_modes: int
    threshold: float
    analysis: str = "auto"
    n_samples: int | None = None


def _one_line(exc: BaseException) -> str:
    text = " ".join(line.strip() for line in str(exc).splitlines() if line.strip())
    return f"{type(exc).__name__}: {text}" if text else type(exc).__name__


def _finite(x: float) -> float | None:
    return float(x) if math.isfinite(x) else None


def margin_of(growth: list[float | None], bands: list[dict[str, Any]]) -> float | None:
    """Stability margin [1/s]: minus the largest growth rate over the speeds and bands.

    Positive: every mode decays at every speed, by at least that rate;
    about 0: a neutral mode (undamped, or a free rigid-body DOF); negative:
    unstable somewhere. None when no speed was solved.
    """
    values = [g for g in growth if g is not None] + [b["peak_growth_per_s"] for b in bands]
    # + 0.0: a neutral rotor's margin is 0, not -0 (printed "-0" and stored as -0.0).
    return -max(values) + 0.0 if values else None


def _least_stable_mode(modes: Any, growth: float, n_modes: int
                       ) -> tuple[str, float | None, float | None]:
    """Label and rotating- and fixed-frame frequency [Hz] of the mode growing at ``growth`` [1/s].

    Among the labelled modes that agree with ``growth`` to :data:`MATCH_TOL`,
    the lowest in frequency (neutral modes tie; the choice is then
    reproducible). The fixed-frame frequency is None for a rotor without a
    support (its modes have no single one).
    """
    from rotorsim.common.modes import describe_label

    osc = np.asarray(modes.eigenvalues, complex)
    cands = np.concatenate([osc, np.asarray(modes.aperiodic_eigenvalues, float) + 0j])
    labels = list(modes.labels) + list(modes.aperiodic_labels)
    if cands.size:
        close = np.abs(cands.real - growth) <= MATCH_TOL * max(abs(growth), 1.0)
        if close.any():
            j = int(np.nonzero(close)[0][np.argmin(np.abs(cands.imag[close]))])
            lab = describe_label(labels[j] if j < len(labels) else None)
            if j >= osc.size:
                return lab, 0.0, (0.0 if hasattr(modes, "frequency_fixed_hz") else None)
            if hasattr(modes, "frequency_fixed_hz"):  # PeriodicModes: both frames
                return lab, _finite(modes.frequency_rotating_hz[j]), _finite(
                    modes.frequency_fixed_hz[j])
            return lab, abs(float(osc[j].imag)) / (2 * math.pi), None
    return f"a mode above the {n_modes} lowest", None, None


def _modes_at(rotor: Any, speed: float, task: PointTask) -> Any:
    """The modes ``rotorsim modes`` gives at ``speed`` [Hz] (its dispatch on a support)."""
    if getattr(task.spec, "support", None) is not None:
        from rotorsim.analysis.periodic import periodic_modes

        extra = {} if task.n_samples is None else {"n_samples": task.n_samples}
        return periodic_modes(rotor.model, speed, analysis=task.analysis,
                              n_modes=task.n_modes, **extra)
    from rotorsim.analysis.solve import mbs_modes

    return mbs_modes(rotor, speed, n_modes=task.n_modes)


def failed_point(index: tuple[int, ...], settings: tuple[str, ...], error: str,
                 n_speeds: int, *, retry: bool = False) -> dict[str, Any]:
    """The record of a point that gave no result (``retry``: recompute it on resume)."""
    return {"index": list(index), "settings": list(settings), "error": error, "retry": retry,
            "growth_per_s": [None] * n_speeds, "frequency_hz": [None] * n_speeds,
            "frequency_fixed_hz": [None] * n_speeds, "mode": [None] * n_speeds, "bands": [],
            "margin_per_s": None, "failed_speeds": [], "warnings": [], "analysis": None,
            "compute_s": 0.0}


def compute_point(task: PointTask) -> dict[str, Any]:
    """The map's record of one point (JSON-ready); never raises.

    Returns
    -------
    dict
        ``index``, ``settings``; per speed ``growth_per_s`` [1/s] (largest
        real part of the whole spectrum), ``frequency_hz`` [Hz] (rotating
        frame), ``frequency_fixed_hz`` [Hz] (fixed frame, rotors on a
        support) and ``mode`` of the least stable mode (None where the speed
        failed); ``bands`` (:meth:`Band.to_dict`), ``margin_per_s``
        (:func:`margin_of`), ``failed_speeds``, ``warnings``, ``analysis``
        (rotating, multiblade or floquet), ``error`` (None, or one line when
        the point failed as a whole) and ``compute_s``, the wall time [s]
        the point took in the worker.
    """
    t0 = time.perf_counter()
    n = len(task.speeds_hz)
    try:
        from rotorsim.analysis.stability import stability
        from rotorsim.build.rotor import as_rotor
        from rotorsim.errors import AnalysisError

        a, b = task.speeds_hz[0], task.speeds_hz[-1]
        # A step a hair above the grid's, so that the scan's ceil((b - a) / step) + 1
        # points are the grid's n whatever the round-off of the division.
        step = (b - a) / (n - 1) * (1.0 + 1e-9)
        # As `rotorsim stability --analysis --samples` (given only when asked for).
        extra: dict[str, Any] = {}
        if task.analysis != "auto":
            extra["analysis"] = task.analysis
        if task.n_samples is not None:
            extra["n_samples"] = task.n_samples
        # One BLAS thread: thread counts change the last digits of the eigen-solves
        # (and multi-threaded BLAS on a loaded machine is far slower).
        with one_blas_thread():
            rotor = as_rotor(task.spec)
            st = stability(rotor, (a, b), step_hz=step, tol_hz=task.tol_hz,
                           n_modes=task.n_modes, threshold=task.threshold, **extra)
            if len(st.scan_hz) != n:
                raise AssertionError(f"stability scanned {len(st.scan_hz)} speeds, not {n}")
            growth = [_finite(g) for g in st.scan_growth]
            freq: list[float | None] = [None] * n
            ffix: list[float | None] = [None] * n
            mode: list[str | None] = [None] * n
            for i, g in enumerate(growth):
                if g is None:
                    continue
                try:
                    m = _modes_at(rotor, float(st.scan_hz[i]), task)
                except AnalysisError as exc:
                    mode[i] = f"unknown ({_one_line(exc)})"
                    continue
                mode[i], freq[i], ffix[i] = _least_stable_mode(m, g, task.n_modes)
        bands = [band.to_dict() for band in st.bands]
        return {"index": list(task.index), "settings": list(task.settings), "error": None,
                "retry": False, "growth_per_s": growth, "frequency_hz": freq,
                "frequency_fixed_hz": ffix, "mode": mode, "bands": bands,
                "margin_per_s": margin_of(growth, bands),
                "failed_speeds": [{"speed_hz": float(s), "error": e} for s, e in st.failed],
                "warnings": list(st.warnings), "analysis": getattr(st, "analysis", None),
                "compute_s": time.perf_counter() - t0}
    except Exception as exc:  # noqa: BLE001 - recorded with the point; the map goes on
        out = failed_point(task.index, task.settings, _one_line(exc), n)
        # The innermost frame says where (the message alone may not).
        where = traceback.extract_tb(exc.__traceback__)[-1:]
        if where:
            out["error"] += f" (at {where[0].filename.rsplit('/', 1)[-1]}:{where[0].lineno})"
        out["compute_s"] = time.perf_counter() - t0
        return out
