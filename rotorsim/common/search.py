"""One-dimensional searches over rotor speed (shared by stability and resonances)."""

from __future__ import annotations

import math
from collections.abc import Callable

__all__ = ["golden_max"]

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
