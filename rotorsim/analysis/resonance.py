"""Gyroscopic resonances along a fan diagram (the paper's Figs. 5-8).

Rotation couples DOF kinds that the doubly symmetric section keeps apart at
rest: flap with torsion (gyroscopic 2 Omega rho I between alpha and -w'), lag
with elongation (Coriolis 2 Omega mu between u and v). Where two branches of
different kinds meet, the coupled components of both modes rise sharply:

- a weakly coupled *crossing* (torsion with the 4th or 5th flap) shows as a
  narrow peak of the coupled strain-energy share along each branch;
- a strongly coupled *veering* (5th lag with the 1st elongation) shows as the
  branch's dominant kind handing over to the other (shares crossing).

:func:`find_resonances` finds both from the shares along tracked branches
and refines the speed with extra solves (golden section on the peak,
bisection on the hand-over), following the branch by MAC.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from rotorsim.analysis.track import FanDiagram, mac_matrix
from rotorsim.common.labels import FAMILY_OF_KIND, KIND_OF_FAMILY
from rotorsim.common.modes import Modes
from rotorsim.common.search import golden_max

__all__ = ["Resonance", "find_resonances"]



@dataclass(frozen=True)
class Resonance:
    """A speed where two branches of different kinds couple.

    Attributes
    ----------
    speed_hz : float
        Rotor speed [Hz] of the peak coupling (crossing) or hand-over (veering).
    frequency_hz : float
        Frequency [Hz] of the branch there.
    branch : str
        The branch whose share was examined (its name at the first speed).
    partner : str
        The branch of the coupled kind nearest in frequency there.
    kind : str
        ``"crossing"`` or ``"veering"``.
    share : float
        Peak strain-energy share [-] of the coupled kind in ``branch``.
    coupled_kind : str
        The DOF kind that couples in.
    """

    speed_hz: float
    frequency_hz: float
    branch: str
    partner: str
    kind: str
    share: float
    coupled_kind: str


def _best(mode_ref: Modes, i_ref: int, cand: Modes) -> int:
    mac = mac_matrix(mode_ref, cand)[i_ref]
    return int(np.argmax(mac))


def _refine_peak(fan: FanDiagram, b: int, s: int, kind: str,
                 solve: Callable[[list[float]], list[Modes]], tol: float) -> tuple[float, float]:
    speeds = fan.speeds_hz
    ref, i_ref = fan.modes[s], int(fan.branches[b].indices[s])
    lo, hi = speeds[max(s - 1, 0)], speeds[min(s + 1, len(speeds) - 1)]

    def share(x: float) -> float:
        m = solve([x])[0]
        return m.labels[_best(ref, i_ref, m)].shares[kind]

    return golden_max(share, float(lo), float(hi), tol)


def _refine_handover(fan: FanDiagram, b: int, s: int, own: str, kind: str,
                     solve: Callable[[list[float]], list[Modes]], tol: float) -> float:
    speeds = fan.speeds_hz
    lo, hi = float(speeds[s]), float(speeds[s + 1])
    ref, i_ref = fan.modes[s], int(fan.branches[b].indices[s])
    while hi - lo > tol:
        mid = 0.5 * (lo + hi)
        m = solve([mid])[0]
        sh = m.labels[_best(ref, i_ref, m)].shares
        if sh[kind] > sh[own]:
            hi = mid
        else:
            lo = mid
            ref, i_ref = m, _best(ref, i_ref, m)
    return 0.5 * (lo + hi)


def find_resonances(
    fan: FanDiagram,
    *,
    solve: Callable[[list[float]], list[Modes]] | None = None,
    min_share: float = 1e-3,
    prominence: float = 3.0,
    tol_hz: float = 1e-3,
) -> tuple[Resonance, ...]:
    """Locate gyroscopic resonances along the branches of a fan diagram.

    Parameters
    ----------
    fan : FanDiagram
        Tracked branches with their modes.
    solve : callable, optional
        ``solve(speeds) -> list[Modes]`` for refinement (same model and mode
        count as the fan); without it speeds are grid points.
    min_share : float
        Smallest coupled strain-energy share [-] that counts as a peak.
    prominence : float
        A peak must exceed the share three grid points either side by this factor.
    tol_hz : float
        Refinement tolerance [Hz].

    Returns
    -------
    tuple of Resonance
        Sorted by speed; a pair of branches reported once (by the branch
        with the larger coupled share).
    """
    speeds = fan.speeds_hz
    found: list[Resonance] = []
    for b, br in enumerate(fan.branches):
        own = KIND_OF_FAMILY.get(br.family)
        if own is None or own == "hub":  # blade resonances only
            continue
        shares = fan.shares(b)
        for kind in ("flap", "lag", "torsion", "axial"):
            if kind == own:
                continue
            v = shares[kind]
            hand = np.nonzero((v[:-1] <= shares[own][:-1]) & (v[1:] > shares[own][1:]))[0]
            if hand.size:
                s = int(hand[0])
                x = (_refine_handover(fan, b, s, own, kind, solve, tol_hz) if solve
                     else 0.5 * (speeds[s] + speeds[s + 1]))
                found.append(_make(fan, b, x, "veering", 0.5, kind))
                continue
            for s in range(1, len(v) - 1):
                if not (v[s] >= v[s - 1] and v[s] >= v[s + 1] and v[s] > min_share):
                    continue
                left, right = v[max(s - 3, 0)], v[min(s + 3, len(v) - 1)]
                if v[s] < prominence * max(left, right, 1e-12):
                    continue
                x, peak = (_refine_peak(fan, b, s, kind, solve, tol_hz) if solve
                           else (float(speeds[s]), float(v[s])))
                found.append(_make(fan, b, x, "crossing", peak, kind))
    return _dedupe(found, step=float(np.max(np.diff(speeds))) if len(speeds) > 1 else 1.0)


def _make(fan: FanDiagram, b: int, speed: float, kind: str, share: float,
          coupled: str) -> Resonance:
    br = fan.branches[b]
    f = float(np.interp(speed, fan.speeds_hz, br.frequency_hz))
    fam = FAMILY_OF_KIND[coupled]
    partners = [p for p in fan.branches if p.family == fam]
    partner = min(partners, key=lambda p: abs(np.interp(speed, fan.speeds_hz, p.frequency_hz) - f),
                  default=None)
    return Resonance(speed_hz=round(float(speed), 6), frequency_hz=f, branch=br.name,
                     partner=partner.name if partner else fam, kind=kind, share=float(share),
                     coupled_kind=coupled)


def _dedupe(found: list[Resonance], step: float) -> tuple[Resonance, ...]:
    out: list[Resonance] = []
    for r in sorted(found, key=lambda r: -r.share):
        pair = {r.branch, r.partner}
        if any({o.branch, o.partner} == pair and abs(o.speed_hz - r.speed_hz) <= 2 * step
               for o in out):
            continue
        out.append(r)
    return tuple(sorted(out, key=lambda r: r.speed_hz))
