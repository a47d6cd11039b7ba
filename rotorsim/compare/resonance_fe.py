"""Gyroscopic resonances of the single blade on the FE and MBS fan diagrams (paper Fig. 5).

The detection is :func:`rotorsim.analysis.resonance.find_resonances` (peaks
of the coupled strain-energy share along a tracked branch for weak crossings,
the dominant kind handing over for strong veerings). :func:`locate_resonances`
runs it with a share threshold low enough for the 5th flap / 1st torsion
crossing (coupled share only ~1e-3 a grid step away from it) and adds what a
grid can still miss: tracked branches of coupled kinds (flap-torsion through
the gyroscopic term, lag-elongation through Coriolis) whose frequencies
change order between two speeds are a crossing the tracker followed through;
it is refined by bisection on the order of the two modes, each followed by
MAC from the last speed on its side. Veerings also get the band of speeds
over which the coupled share along the branch rises from 10 % to 90 %.

:func:`blade_fan` builds the fan of either method over the same speeds
(``"fe"``: :func:`rotorsim.reference.beam_fe.fe_modes`; ``"mbs"``: the
MuJoCo chain through :func:`rotorsim.analysis.sweep.sweep`), and
:func:`solver` the matching ``solve(speeds)`` for refinement.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from rotorsim.analysis.track import FanDiagram, mac_matrix, track
from rotorsim.blas import one_blas_thread
from rotorsim.common.labels import KIND_OF_FAMILY
from rotorsim.common.modes import Modes
from rotorsim.spec import RotorSpec

__all__ = [
    "MBS_FE_RESONANCE_HZ",
    "PAPER_RESONANCES",
    "LocatedResonance",
    "PaperResonance",
    "ResonanceRow",
    "blade_fan",
    "locate_resonances",
    "paper_resonances",
    "resonance_rows",
    "solver",
]

Solve = Callable[[list[float]], list[Modes]]
_COUPLED = (frozenset({"flap", "torsion"}), frozenset({"lag", "elongation"}))
#: Allowed |MBS - FE| of a resonance speed [Hz]: the 32-body chain's frequency
#: errors (up to 0.2 % on the 5th lag at 6 Hz) shift where branches meet.
MBS_FE_RESONANCE_HZ = 0.2


@dataclass(frozen=True)
class LocatedResonance:
    """A speed where two branches of coupled kinds meet.

    Attributes
    ----------
    speed_hz : float
        Rotor speed [Hz] of the peak coupling (crossing) or of the hand-over
        (veering, equal shares).
    frequency_hz : float
        Frequency of ``branch`` there [Hz] (rotating frame).
    branch, partner : str
        Names of the two branches (labels at the fan's first speed).
    kind : str
        ``"crossing"`` (weak coupling) or ``"veering"`` (strong coupling).
    share : float
        Coupled strain-energy share [-] in ``branch`` at ``speed_hz``.
    band_hz : tuple of 2 float or None
        Speeds [Hz] where the coupled share along ``branch`` passes 10 % and
        90 % (veerings; None for crossings, narrower than the grid).
    source : str
        ``"find_resonances"`` or ``"order-change"`` (the supplement here).
    """

    speed_hz: float
    frequency_hz: float
    branch: str
    partner: str
    kind: str
    share: float
    band_hz: tuple[float, float] | None
    source: str

    @property
    def pair(self) -> frozenset[str]:
        """The two branch names."""
        return frozenset((self.branch, self.partner))


@dataclass(frozen=True)
class PaperResonance:
    """A resonance the paper locates in its Fig. 5 (single blade, 0-10 Hz).

    Attributes
    ----------
    name : str
        Short description.
    pair : frozenset of str
        Branch names of the two modes.
    paper : str
        What the paper says (speeds in Hz).
    range_hz : tuple of 2 float
        Speed range [Hz] the paper's statement allows.
    """

    name: str
    pair: frozenset[str]
    paper: str
    range_hz: tuple[float, float]


#: The gyroscopic resonances of the paper's Fig. 5.
PAPER_RESONANCES: tuple[PaperResonance, ...] = (
    PaperResonance("1st torsion x 5th flap", frozenset({"torsion 1", "flap 5"}),
                   "near 3.0 Hz (mode shapes at n = 3.02 / 3.04 Hz)", (2.9, 3.1)),
    PaperResonance("1st torsion x 4th flap", frozenset({"torsion 1", "flap 4"}),
                   "near 6.5 Hz", (6.3, 6.7)),
    PaperResonance("5th lag x 1st elongation", frozenset({"lag 5", "elongation 1"}),
                   "between 8.6 and 9.2 Hz", (8.6, 9.2)),
)


def solver(rotor: RotorSpec, method: str, *, n_modes: int = 22, n_elements: int = 32) -> Solve:
    """``solve(speeds) -> list[Modes]`` of one method for refinement.

    Parameters
    ----------
    rotor : RotorSpec
        The rotor (MBS: its own bodies per blade).
    method : str
        ``"fe"`` (``n_elements`` elements, midpoint rule) or ``"mbs"``.
    n_modes : int
        Modes solved per speed.
    n_elements : int
        FE elements per blade.
    """
    if method == "fe":
        from rotorsim.reference.beam_fe import fe_modes

        return lambda speeds: [fe_modes(rotor, s, n_modes=n_modes, n_elements=n_elements)
                               for s in speeds]
    if method == "mbs":
        from rotorsim.analysis.solve import mbs_modes
        from rotorsim.build import build_model

        model = build_model(rotor)
        return lambda speeds: [mbs_modes(model, s, n_modes=n_modes) for s in speeds]
    raise ValueError(f"method must be 'fe' or 'mbs', got {method!r}")


def blade_fan(rotor: RotorSpec, speeds_hz: Sequence[float], *, method: str = "fe",
              n_modes: int = 17, n_solved: int = 22, workers: int | None = None,
              solve: Solve | None = None) -> FanDiagram:
    """Fan diagram of ``rotor`` by the FE or the MuJoCo chain, tracked by MAC.

    Parameters
    ----------
    rotor : RotorSpec
        The rotor.
    speeds_hz : sequence of float
        Ascending rotor speeds [Hz].
    method : str
        ``"fe"`` or ``"mbs"``.
    n_modes : int
        Branches tracked (the lowest at the first speed), as in :func:`rotorsim.fan`.
    n_solved : int
        Modes solved per speed (a margin above ``n_modes``).
    workers : int, optional
        Processes for the MBS sweep (default: the cores available).
    solve : callable, optional
        Refinement solver (default :func:`solver` of ``method``).
    """
    speeds = [float(s) for s in speeds_hz]
    solve = solve or solver(rotor, method, n_modes=n_solved)
    # One BLAS thread: many small eigen-solves, several times faster on a loaded machine.
    with one_blas_thread():
        if method == "mbs":
            from rotorsim.analysis.sweep import FailedSpeed, sweep
            from rotorsim.build import to_xml

            results = sweep(to_xml(rotor), speeds, n_modes=n_solved, workers=workers)
            # A speed that failed is left out of the tracking, not tracked as a mode set.
            kept = [(s, r) for s, r in zip(speeds, results, strict=True)
                    if not isinstance(r, FailedSpeed)]
            speeds, results = [s for s, _ in kept], [r for _, r in kept]
        else:
            results = solve(speeds)
        return track(f"{rotor.name} ({method})", speeds, results, n_modes=n_modes,
                     solve=solve)


def _lead(fan: FanDiagram, solve: Solve | None, min_share: float,
          tol_hz: float) -> list[Any]:
    try:
        from rotorsim.analysis.resonance import find_resonances
    except ImportError:  # pragma: no cover - the generic module is part of the package
        return []
    return list(find_resonances(fan, solve=solve, min_share=min_share, tol_hz=tol_hz))


def _follow(ref: Modes, i_ref: int, cand: Modes) -> int:
    return int(np.argmax(mac_matrix(ref, cand)[i_ref]))


def _bisect_order(fan: FanDiagram, a: int, b: int, s: int, solve: Solve,
                  tol_hz: float) -> tuple[float, float]:
    """Speed [Hz] where branches a and b change order in [s, s+1], and the coupled share."""
    lo, hi = float(fan.speeds_hz[s]), float(fan.speeds_hz[s + 1])
    ref = fan.modes[s]
    ia, ib = int(fan.branches[a].indices[s]), int(fan.branches[b].indices[s])
    above = ref.frequencies_hz[ia] > ref.frequencies_hz[ib]
    kind_b = KIND_OF_FAMILY[fan.branches[b].family]
    share = float(ref.labels[ia].shares[kind_b])
    while hi - lo > tol_hz:
        mid = 0.5 * (lo + hi)
        m = solve([mid])[0]
        ja, jb = _follow(ref, ia, m), _follow(ref, ib, m)
        share = float(m.labels[ja].shares[kind_b])
        if ja == jb:  # inside the veering zone: both follow the same mode
            return mid, share
        if (m.frequencies_hz[ja] > m.frequencies_hz[jb]) == above:
            lo, ref, ia, ib = mid, m, ja, jb
        else:
            hi = mid
    return 0.5 * (lo + hi), share


def _band(fan: FanDiagram, b: int, kind: str, level: float) -> tuple[float, float] | None:
    v = fan.shares(b)[kind]
    s = fan.speeds_hz
    out = []
    for lev in (level, 1.0 - level):
        up = np.nonzero((v[:-1] < lev) & (v[1:] >= lev))[0]
        if not up.size:
            return None
        i = int(up[0])
        out.append(float(s[i] + (lev - v[i]) * (s[i + 1] - s[i]) / (v[i + 1] - v[i])))
    return out[0], out[1]


def locate_resonances(fan: FanDiagram, *, solve: Solve | None = None, min_share: float = 1e-4,
                      tol_hz: float = 1e-3, band_level: float = 0.1
                      ) -> tuple[LocatedResonance, ...]:
    """Gyroscopic resonances along the branches of a fan diagram.

    Parameters
    ----------
    fan : FanDiagram
        Tracked branches with their modes (FE or MBS).
    solve : callable, optional
        ``solve(speeds) -> list[Modes]`` of the same model and mode count,
        for refinement; without it speeds are grid estimates.
    min_share : float
        Smallest coupled share [-] that counts as a peak on the grid.
    tol_hz : float
        Refinement tolerance on the speed [Hz].
    band_level : float
        Veering band: coupled share from ``band_level`` to ``1 - band_level``.

    Returns
    -------
    tuple of LocatedResonance
        Sorted by speed, each pair of branches once per speed.
    """
    with one_blas_thread():
        return _locate(fan, solve, min_share, tol_hz, band_level)


def _locate(fan: FanDiagram, solve: Solve | None, min_share: float, tol_hz: float,
            band_level: float) -> tuple[LocatedResonance, ...]:
    out: list[LocatedResonance] = []
    names = [b.name for b in fan.branches]
    for r in _lead(fan, solve, min_share, tol_hz):
        band = None
        if r.kind == "veering" and r.branch in names:
            band = _band(fan, names.index(r.branch), r.coupled_kind, band_level)
        out.append(LocatedResonance(float(r.speed_hz), float(r.frequency_hz), r.branch,
                                    r.partner, r.kind, float(r.share), band,
                                    "find_resonances"))
    step = float(np.max(np.diff(fan.speeds_hz))) if len(fan.speeds_hz) > 1 else 1.0
    for a, ba in enumerate(fan.branches):
        for b, bb in enumerate(fan.branches):
            if b <= a or frozenset({ba.family, bb.family}) not in _COUPLED:
                continue
            d = ba.frequency_hz - bb.frequency_hz
            for s in np.nonzero(np.sign(d[:-1]) * np.sign(d[1:]) < 0)[0]:
                s = int(s)
                x0 = float(fan.speeds_hz[s] - d[s] * (fan.speeds_hz[s + 1] - fan.speeds_hz[s])
                           / (d[s + 1] - d[s]))
                if any(o.pair == {ba.name, bb.name} and abs(o.speed_hz - x0) <= 2 * step
                       for o in out):
                    continue
                if solve is None:
                    x, share = x0, float(max(fan.shares(a)[KIND_OF_FAMILY[bb.family]][s:s + 2]))
                else:
                    x, share = _bisect_order(fan, a, b, s, solve, tol_hz)
                f = float(np.interp(x, fan.speeds_hz, ba.frequency_hz))
                out.append(LocatedResonance(round(x, 6), f, ba.name, bb.name, "crossing",
                                            share, None, "order-change"))
    return tuple(sorted(out, key=lambda r: r.speed_hz))


def paper_resonances(found: Sequence[LocatedResonance]
                     ) -> dict[str, LocatedResonance | None]:
    """The located resonance of each of :data:`PAPER_RESONANCES` (None when absent).

    Where a pair meets more than once, the meeting nearest the paper's range wins.
    """
    out: dict[str, LocatedResonance | None] = {}
    for p in PAPER_RESONANCES:
        mid = 0.5 * sum(p.range_hz)
        cand = [r for r in found if r.pair == p.pair]
        out[p.name] = min(cand, key=lambda r: abs(r.speed_hz - mid)) if cand else None
    return out


@dataclass(frozen=True)
class ResonanceRow:
    """One of the paper's Fig. 5 resonances located on our FE and MBS fans.

    ``fe_ok``: FE speed within the paper's range; ``mbs_ok``: MBS found and within
    :data:`MBS_FE_RESONANCE_HZ` of the FE (None when the MBS fan was not run).
    """

    paper: PaperResonance
    fe: LocatedResonance | None
    mbs: LocatedResonance | None
    fe_ok: bool
    mbs_ok: bool | None


def resonance_rows(fe: Sequence[LocatedResonance],
                   mbs: Sequence[LocatedResonance] | None) -> tuple[ResonanceRow, ...]:
    """Pair the FE and MBS resonances with :data:`PAPER_RESONANCES` and check them."""
    pf = paper_resonances(fe)
    pm = paper_resonances(mbs) if mbs is not None else {}
    out = []
    for p in PAPER_RESONANCES:
        f, m = pf[p.name], pm.get(p.name)
        fe_ok = f is not None and p.range_hz[0] <= f.speed_hz <= p.range_hz[1]
        mbs_ok = None if mbs is None else (
            m is not None and f is not None
            and abs(m.speed_hz - f.speed_hz) <= MBS_FE_RESONANCE_HZ)
        out.append(ResonanceRow(p, f, m, fe_ok, mbs_ok))
    return tuple(out)
