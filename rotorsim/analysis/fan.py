"""Fan diagrams of a rotor: sweep, track, refine."""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence
from typing import Any

from rotorsim.analysis.resonance import Resonance, find_resonances
from rotorsim.analysis.sweep import (
    FailedSpeed,
    default_workers,
    import_in_background,
    local_solver,
    share_model,
    start_workers,
    sweep,
    worker_pool,
)
from rotorsim.analysis.track import FanDiagram, track, track_by_levels
from rotorsim.build.rotor import Rotor, RotorLike, as_rotor
from rotorsim.common.modes import Modes
from rotorsim.errors import AnalysisError

__all__ = ["fan", "fan_resonances"]


def fan(
    rotor: RotorLike,
    speeds_hz: Sequence[float],
    *,
    n_modes: int = 20,
    workers: int | None = None,
    progress: bool = False,
    max_refine: int = 3,
    frame: str | None = None,
    analysis: str = "auto",
) -> FanDiagram:
    """Fan diagram of the lowest ``n_modes`` branches over ``speeds_hz``.

    A rotor on a fixed-frame support goes through
    :func:`rotorsim.analysis.periodic.periodic_modes` at each speed (in this
    process: such models are small), and its fan is by default the fixed
    frame's, the Coleman diagram ground-resonance engineers read.

    Parameters
    ----------
    rotor : Rotor or RotorSpec
        The rotor (workers rebuild the model from its MJCF).
    speeds_hz : sequence of float
        Rotor speeds [Hz].
    n_modes : int
        Branches to track (a margin of extra modes is solved for); at most
        as many as the speeds have oscillatory modes (a rigid blade on
        hinges has two). A speed with fewer than the branches tracked (free
        hinges at rest have none) is left out, listed in ``failed``.
    workers : int, optional
        Processes for the sweep (default: available cores).
    progress : bool
        Progress bar on stderr.
    max_refine : int
        Times the speed step may be halved where tracking is ambiguous.
    frame : str, optional
        ``rotating`` or ``fixed``: the frame of the frequencies. Default:
        fixed for a rotor on a support, rotating otherwise (the only one
        without a support).
    analysis : str
        Supported rotors: ``auto`` or one of ``rotating``, ``multiblade``,
        ``floquet``.
    """
    rotor = as_rotor(rotor)
    from rotorsim.analysis import periodic

    if periodic.has_support(rotor.model):
        return _supported_fan(rotor, speeds_hz, n_modes, frame or "fixed", analysis,
                              max_refine)
    if frame not in (None, "rotating") or analysis not in ("auto", "rotating"):
        raise ValueError(f"fan of {rotor.name}: frame 'fixed' and the multiblade and Floquet "
                         "analyses need a rotor on a fixed-frame support; this one has none")
    xml = rotor.xml
    solved = n_modes + max(4, n_modes // 4)
    n_workers = default_workers() if workers is None else workers
    if n_workers <= 1:
        results = sweep(xml, speeds_hz, n_modes=solved, workers=1, progress=progress)
        return _track_fan(rotor.name, speeds_hz, results, n_modes, max_refine,
                          local_solver(xml, solved), batched=False)
    # One pool for the sweep and the refinements: the tracker's extra speeds
    # of one level go out together, one per worker (one at a time in this
    # process they were a quarter of the fan's wall time on rotor4-soft).
    pool = worker_pool(n_workers)
    try:
        # The tracker's assignment solver lives in scipy.optimize, whose import
        # (0.7-1.2 s) would otherwise follow the sweep; imported while the
        # workers compute instead, once they are forked (a thread alive at a
        # fork could leave the child an import lock held for ever).
        share_model(xml, rotor.model)
        start_workers(pool)
        import_in_background("scipy.optimize")
        results = sweep(xml, speeds_hz, n_modes=solved, progress=progress, pool=pool)
        return _track_fan(rotor.name, speeds_hz, results, n_modes, max_refine,
                          lambda s: sweep(xml, s, n_modes=solved, pool=pool, chunk=1),
                          batched=True)
    finally:
        # Not waiting: after a failure the other tasks are dropped, not finished.
        pool.shutdown(wait=False, cancel_futures=True)


def _track_fan(name: str, speeds_hz: Sequence[float], results: Sequence[Modes | FailedSpeed],
               n_modes: int, max_refine: int, solver: Any, *, batched: bool) -> FanDiagram:
    """Track a fan of a rotor without a support; ``solver(speeds)`` solves refinements."""
    good, failed, n_track = _trackable(name, speeds_hz, results, n_modes)

    def solve(speeds: list[float]) -> list[Modes | FailedSpeed]:
        return [r if isinstance(r, FailedSpeed) or len(r) >= n_track else
                FailedSpeed(s, f"{len(r)} oscillatory mode(s)")
                for s, r in zip(speeds, solver(speeds), strict=True)]

    speeds, found = [s for s, _ in good], [r for _, r in good]
    diagram = (track_by_levels(name, speeds, found, n_modes=n_track, solve=solve,
                               max_refine=max_refine) if batched else
               track(name, speeds, found, n_modes=n_track, solve=solve, max_refine=max_refine))
    return dataclasses.replace(diagram, failed=tuple(sorted(failed, key=lambda f: f.speed_hz)))


def _trackable(name: str, speeds_hz: Sequence[float], results: Sequence[Modes | FailedSpeed],
               n_modes: int) -> tuple[list[tuple[float, Modes]], list[FailedSpeed], int]:
    """The speeds a fan can track, the failed ones, and the number of branches.

    Small models (a rigid blade on hinges) have fewer oscillatory modes than
    asked for, and free hinges at rest none at all: track what the speeds
    have, leaving out (as failed, said why) those with fewer.
    """
    failed = [r for r in results if isinstance(r, FailedSpeed)]
    good = [(float(s), r) for s, r in zip(speeds_hz, results, strict=True)
            if not isinstance(r, FailedSpeed)]
    if not good:
        raise AnalysisError(f"fan of {name}: every speed failed, e.g. "
                            f"{failed[0].speed_hz:g} Hz: {failed[0].error}")
    n_track = min(n_modes, max(len(r) for _, r in good))
    if n_track == 0:
        raise AnalysisError(f"fan of {name}: no oscillatory mode at any speed")
    failed += [FailedSpeed(s, f"{len(r)} oscillatory mode(s), fewer than the {n_track} "
                              "branches tracked") for s, r in good if len(r) < n_track]
    return [(s, r) for s, r in good if len(r) >= n_track], failed, n_track


def _supported_fan(rotor: Rotor, speeds_hz: Sequence[float], n_modes: int, frame: str,
                   analysis: str, max_refine: int) -> FanDiagram:
    """The fan of a rotor on a support: periodic modes at each speed, seen in ``frame``."""
    from rotorsim.analysis import periodic
    from rotorsim.blas import one_blas_thread

    speeds = [float(s) for s in speeds_hz]
    if not speeds:
        raise ValueError("a fan needs at least one speed")
    model = rotor.model
    top = max(speeds)
    with one_blas_thread():
        # Measured once, at the top speed, and used everywhere (at rest every
        # frame is the same).
        choice = periodic.choose_analysis(periodic.setup(model, top)) if top > 0 else None
    solved = n_modes + max(4, n_modes // 4)

    def solve(at: list[float]) -> list[Modes | FailedSpeed]:
        out: list[Modes | FailedSpeed] = []
        with one_blas_thread():
            for s in at:
                try:
                    res = periodic.periodic_modes(model, s, analysis=analysis, n_modes=solved,
                                                  choice=choice if s > 0 else None)
                    out.append(res.to_modes(frame))
                except AnalysisError as exc:
                    out.append(FailedSpeed(s, str(exc)))
        return out

    results = solve(speeds)
    good, failed, n_track = _trackable(rotor.name, speeds, results, n_modes)

    def refine(at: list[float]) -> list[Modes | FailedSpeed]:
        return [r if isinstance(r, FailedSpeed) or len(r) >= n_track else
                FailedSpeed(s, f"{len(r)} oscillatory mode(s)")
                for s, r in zip(at, solve(at), strict=True)]

    diagram = track(rotor.name, [s for s, _ in good], [r for _, r in good], n_modes=n_track,
                    solve=refine, max_refine=max_refine)
    return dataclasses.replace(diagram, failed=tuple(sorted(failed, key=lambda f: f.speed_hz)))


def fan_resonances(rotor: RotorLike, diagram: FanDiagram, *, tol_hz: float = 1e-3
                   ) -> tuple[Resonance, ...]:
    """Gyroscopic resonances along a rotor's fan, refined by extra solves.

    Parameters
    ----------
    rotor : Rotor or RotorSpec
        The rotor the diagram was computed for.
    diagram : FanDiagram
        Its fan diagram (from :func:`fan`).
    tol_hz : float
        Refinement tolerance on the resonance speeds [Hz].
    """
    solve = local_solver(as_rotor(rotor).xml, len(diagram.modes[0]))
    return find_resonances(diagram, solve=solve, tol_hz=tol_hz)
