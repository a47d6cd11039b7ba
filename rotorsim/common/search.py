"""One-dimensional searches over rotor speed, shared by the MBS stability, the
resonance search and the analytic references: a golden-section maximum, a
bisection on a boolean, and the runs of a flagged scan."""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence

__all__ = ["bisect_change", "flagged_runs", "golden_max"]

_G = (math.sqrt(5.0) - 1.0) / 2.0


def golden_max(f: Callable[[float], float], lo: float, hi: float, tol: float
               ) -> tuple[float, float]:
    """Golden-section search for the maximum of a unimodal ``f`` on [lo, hi].

    Returns the midpoint of the final bracket (width <= ``tol``) and the
    largest value of ``f`` evaluated.
    """
    x1, x2 = hi - _G * (hi - lo), lo + _G * (hi - lo)
    f1, f2 = f(x1), f(x2)
    while hi - lo > tol:
        if f1 > f2:
            hi, x2, f2 = x2, x1, f1
            x1 = hi - _G * (hi - lo)
            f1 = f(x1)
        else:
            lo, x1, f1 = x1, x2, f2
            x2 = lo + _G * (hi - lo)
            f2 = f(x2)
    return 0.5 * (lo + hi), max(f1, f2)


def bisect_change(pred: Callable[[float], bool | None], lo: float, hi: float, tol: float,
                  *, at_lo: bool | None = None, nudges: Sequence[float] = (0.0,)
                  ) -> tuple[float, float, bool]:
    """Narrow [lo, hi], where the boolean ``pred`` changes, to a width <= ``tol``.

    Parameters
    ----------
    pred : callable
        ``pred(x)``: True/False (e.g. unstable at speed x [Hz]), or None when
        it cannot be evaluated there (the search then stops).
    lo, hi : float
        A bracket with pred(lo) != pred(hi).
    tol : float
        Final bracket width.
    at_lo : bool, optional
        pred(lo) when already known (saves an evaluation).
    nudges : sequence of float
        Where pred is None at the midpoint, the points midpoint + f (hi - lo)
        tried in turn for these fractions f (first 0), before giving up.

    Returns
    -------
    lo, hi : float
        The final bracket.
    resolved : bool
        False when the search stopped early on a None.
    """
    f_lo = pred(lo) if at_lo is None else at_lo
    while hi - lo > tol:
        mid = 0.5 * (lo + hi)
        v = None
        for f in nudges:
            v = pred(mid + f * (hi - lo))
            if v is not None:
                break
        if v is None:
            return lo, hi, False
        if v == f_lo:
            lo = mid
        else:
            hi = mid
    return lo, hi, True


def flagged_runs(flags: Sequence[bool | None]
                 ) -> list[tuple[int | None, int, int, int | None]]:
    """Runs of True among the known entries of ``flags`` (None = unknown, skipped).

    Returns, per run, ``(before, first, last, after)``: the indices of the known
    entry before the run (None when the run starts at the first known entry),
    of the run's first and last entries, and of the known entry after it (None
    when the run reaches the last known entry). A crossing lies between
    ``before`` and ``first``, and between ``last`` and ``after``.
    """
    known = [i for i, f in enumerate(flags) if f is not None]
    runs: list[tuple[int | None, int, int, int | None]] = []
    before: int | None = None
    start: int | None = None
    for j, i in enumerate(known):
        prev = known[j - 1] if j else None
        if flags[i] and start is None:
            start, before = i, prev
        elif not flags[i] and start is not None:
            runs.append((before, start, known[j - 1], i))
            start = None
    if start is not None:
        runs.append((before, start, known[-1], None))
    return runs
