"""Fan diagrams of a rotor: sweep, track, refine."""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence

from rotorsim.analysis.resonance import Resonance, find_resonances
from rotorsim.analysis.sweep import FailedSpeed, local_solver, sweep
from rotorsim.analysis.track import FanDiagram, track
from rotorsim.build.rotor import RotorLike, as_rotor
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
) -> FanDiagram:
    """Fan diagram of the lowest ``n_modes`` branches over ``speeds_hz``.

    Parameters
    ----------
    rotor : Rotor or RotorSpec
        The rotor (workers rebuild the model from its MJCF).
    speeds_hz : sequence of float
        Rotor speeds [Hz].
    n_modes : int
        Branches to track (a margin of extra modes is solved for).
    workers : int, optional
        Processes for the sweep (default: available cores).
    progress : bool
        Progress bar on stderr.
    max_refine : int
        Times the speed step may be halved where tracking is ambiguous.
    """
    rotor = as_rotor(rotor)
    xml = rotor.xml
    solved = n_modes + max(4, n_modes // 4)
    results = sweep(xml, speeds_hz, n_modes=solved, workers=workers, progress=progress)
    failed = [r for r in results if isinstance(r, FailedSpeed)]
    good = [(float(s), r) for s, r in zip(speeds_hz, results, strict=True)
            if not isinstance(r, FailedSpeed)]
    if not good:
        raise AnalysisError(f"fan of {rotor.name}: every speed failed, e.g. "
                            f"{failed[0].speed_hz:g} Hz: {failed[0].error}")
    solve = local_solver(xml, solved)
    diagram = track(rotor.name, [s for s, _ in good], [r for _, r in good],
                    n_modes=n_modes, solve=solve, max_refine=max_refine)
    return dataclasses.replace(diagram, failed=tuple(failed))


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
