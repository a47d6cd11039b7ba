"""Recovering Table 6's unprinted spring constants by least squares.

The paper gives the double pendulum's geometry and eight ANALYTICAL
frequencies but not its springs c1, c4, c5, c6. :func:`fit_table6` fits them
to the published frequencies with the closed-form model of
:mod:`rotorsim.reference.double_pendulum`, from several starts, and reports
every distinct local minimum -- the evidence that c_i = 1 Hz is the
paper's choice (``docs/analytic-models.md``).
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass, replace

import numpy as np
import scipy.optimize

from rotorsim.reference.double_pendulum import DoublePendulumParams, double_pendulum_frequencies
from rotorsim.reference.tables import read_table6

__all__ = ["Table6Fit", "fit_table6"]

#: Kinds in the order of the fitted vector (c1, c4, c5, c6).
_KINDS = ("axial", "torsion", "flap", "lag")


@dataclass(frozen=True)
class Table6Fit:
    """Least-squares recovery of Table 6's spring constants.

    Attributes
    ----------
    frequencies_hz : tuple of 4 float
        Best (c1, c4, c5, c6) [Hz] (axial, torsion, flap, lag) in the
        convention k_i = (2 pi c_i)^2 m_i.
    max_residual_hz : float
        Largest |model - published| over the eight frequencies [Hz].
    residuals_hz : tuple of float
        Model minus published, Table 6's rows sorted by frequency per speed [Hz].
    minima : tuple of (tuple of 4 float, float)
        Distinct local minima found, (c, max residual), best first.
    prestretch : bool
        Which linearisation was fitted.
    """

    frequencies_hz: tuple[float, float, float, float]
    max_residual_hz: float
    residuals_hz: tuple[float, ...]
    minima: tuple[tuple[tuple[float, ...], float], ...]
    prestretch: bool


def _published() -> dict[float, np.ndarray]:
    """Table 6's ANALYTICAL frequencies [Hz], sorted, per rotor speed [Hz]."""
    rows = read_table6()
    return {sp: np.sort([r.analytical_hz for r in rows if r.speed_hz == sp])
            for sp in sorted({r.speed_hz for r in rows})}


def _residual(c: np.ndarray, published: dict[float, np.ndarray],
              prestretch: bool) -> np.ndarray:
    """Model minus published [Hz] at springs ``c`` [Hz]; a missing mode counts as 0 Hz."""
    params = DoublePendulumParams.paper(tuple(c))
    out = []
    for speed, pub in published.items():
        f = double_pendulum_frequencies(params, speed, prestretch=prestretch).frequencies_hz
        f = np.sort(f)[: len(pub)]
        out.append(np.pad(f, (0, len(pub) - len(f))) - pub)
    return np.concatenate(out)


def _starts(rest_hz: np.ndarray, n_random: int, seed: int) -> list[np.ndarray]:
    """Starting springs [Hz]: each assignment of the rest frequencies to the kinds, and random.

    At rest each kind's lowest mode is proportional to its c, so a published
    rest frequency divided by that kind's frequency at c = 1 Hz is the c
    that puts it there.
    """
    per_kind = np.array([
        double_pendulum_frequencies(replace(DoublePendulumParams.paper(), dofs=(kind,)),
                                    0.0).frequencies_hz[0]
        for kind in _KINDS])
    starts = [np.array(p) / per_kind for p in sorted(set(itertools.permutations(rest_hz)))]
    rng = np.random.default_rng(seed)
    starts += [np.exp(rng.uniform(math.log(0.2), math.log(5.0), 4)) for _ in range(n_random)]
    return starts


def _solve(c0: np.ndarray, published: dict[float, np.ndarray], prestretch: bool,
           tol: float) -> scipy.optimize.OptimizeResult:
    # In log c: the springs stay positive and the steps are relative.
    return scipy.optimize.least_squares(
        lambda x: _residual(np.exp(x), published, prestretch), np.log(c0),
        xtol=tol, ftol=tol, gtol=tol)


def fit_table6(*, prestretch: bool = False, n_random: int = 0, seed: int = 0) -> Table6Fit:
    """Fit (c1, c4, c5, c6) to the eight ANALYTICAL frequencies of Table 6.

    Geometry l/b/h = 4/4/2 m per body is given; m cancels. The model's four
    lowest frequencies at each speed are compared, sorted, to the published
    ones. Starts: every assignment of the four published rest frequencies to
    the four DOF kinds (at rest each kind's lowest mode is proportional to
    its c), plus ``n_random`` log-uniform starts in [0.2, 5] Hz.

    Parameters
    ----------
    prestretch : bool
        Fit the stretched (True) or the paper's unstretched (False) linearisation.
    n_random : int
        Extra random starts.
    seed : int
        Seed of the random starts.

    Returns
    -------
    Table6Fit
        The best minimum, polished, and every distinct one found.
    """
    published = _published()
    minima: dict[tuple[float, ...], float] = {}
    for c0 in _starts(published[0.0], n_random, seed):
        try:
            res = _solve(c0, published, prestretch, 1e-13)
        except (ValueError, np.linalg.LinAlgError):
            continue  # a start beyond a static divergence: no equilibrium there
        key = tuple(round(float(v), 4) for v in np.exp(res.x))
        err = float(np.max(np.abs(res.fun)))
        if key not in minima or err < minima[key]:
            minima[key] = err
    ranked = sorted(minima.items(), key=lambda kv: kv[1])
    res = _solve(np.array(ranked[0][0]), published, prestretch, 1e-14)
    c1, c4, c5, c6 = (float(v) for v in np.exp(res.x))
    return Table6Fit(frequencies_hz=(c1, c4, c5, c6),
                     max_residual_hz=float(np.max(np.abs(res.fun))),
                     residuals_hz=tuple(float(v) for v in res.fun),
                     minima=tuple(ranked), prestretch=prestretch)
