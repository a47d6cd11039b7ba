"""Floquet analysis of a periodic linear system x' = A(t) x, A(t + T) = A(t).

Method
------
The monodromy matrix Phi(T) (the state transition over one period, Phi(0) =
I) has eigenvalues mu_i, the characteristic multipliers; the system is
asymptotically stable when every |mu_i| < 1. The characteristic exponents

    lambda_i = log(mu_i) / T + i k_i Omega,   Omega = 2 pi / T,

are defined only up to the integer k_i: every solution is x_i(t) = e^{lambda_i t}
p_i(t) with p_i T-periodic, and shifting lambda_i by i Omega moves one
harmonic e^{i Omega t} between the exponential and p_i. The growth rate Re
lambda_i is unambiguous; the frequency is made so by the **dominant
harmonic**: p_i(t) = Phi(t) v_i e^{-lambda0_i t} (lambda0_i the principal
value, v_i the eigenvector of Phi(T)) is sampled over one period, optionally
mapped into a stated frame (``frame_transform``, e.g. individual-blade to
multiblade coordinates), Fourier-analysed, and k_i is the harmonic with the
largest weighted energy sum_c w_c |c_{k, c}|^2. The reported frequency
Im(lambda_i) / 2 pi is then the one that dominates the mode's response in
that frame: for a constant A (or a system that is constant in the frame) it
is the eigenvalue's own frequency.

Integrators
-----------
:func:`rotorsim.common.monodromy.monodromy` (``magnus6``, ``cf4``,
``dop853``; re-exported here). :func:`floquet` repeats the computation with
twice the steps (or a 100 times tighter tolerance) and reports the change of
the resolved exponents.


Hill's method
-------------
:func:`hill` is a second, independent method: with A(t) = sum_j A_j e^{i j
Omega t}, an exponent lambda with p(t) = sum_l c_l e^{i l Omega t} solves
``lambda c_j = sum_l (A_{j-l} - i j Omega delta_jl) c_l``, an eigenproblem of
the truncated Hill matrix (harmonics -H ... H). Each exponent appears once
per harmonic shift; the copy whose eigenvector has its largest weighted block
at j = 0 is the dominant-harmonic one, as above.

Doubt
-----
A result says when it is not sure (:attr:`FloquetResult.notes`):
non-converged exponents; multipliers on the negative real axis near the
negative real axis (frequency Omega/2 mod Omega: the branch of the logarithm,
and the dominant harmonic, are ambiguous); clustered multipliers (ill-conditioned
eigenvectors: their harmonic split is unreliable); no dominant harmonic
(two harmonics of near equal energy); energy in the highest sampled
harmonics (aliasing).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from rotorsim.blas import one_blas_thread
from rotorsim.common.eigsolve import GROWTH_THRESHOLD, REAL_TOL
from rotorsim.common.modes import EigenvalueViews, Modes
from rotorsim.common.monodromy import (
    METHODS,
    System,
    _evaluate,
    fourier_interpolant,
    monodromy,
    stiffness_index,
)

__all__ = [
    "METHODS",
    "FloquetResult",
    "floquet",
    "fourier_interpolant",
    "hill",
    "monodromy",
    "multiplier_change",
    "resolved",
    "resolved_floor",
    "stiffness_index",
]

#: Multipliers closer than this (relative to max(|mu|, 1)) count as clustered.
_CLUSTER_TOL = 1e-6
#: Multipliers within this angle [rad] of the negative real axis are flagged.
_NEAR_PI = 1e-3
#: Share of the dominant harmonic above which a clustered mode counts as clean.
_CLEAN_SHARE = 0.9
#: Smallest over largest |multiplier| below which the smallest lose their digits.
_SPAN = 1e-10
#: Second-largest harmonic energy above this fraction of the largest: ambiguous.
_AMBIGUOUS_SHARE = 0.8
#: Energy fraction above which the top quarter of the sampled harmonics counts as aliasing.
_ALIAS_SHARE = 1e-6



@dataclass(frozen=True, eq=False)
class FloquetResult(EigenvalueViews):
    """Characteristic multipliers and frequency-resolved exponents of a periodic system.

    Attributes
    ----------
    period : float
        T [s].
    multipliers : numpy.ndarray
        (n,) complex mu_i, eigenvalues of the monodromy matrix [-].
    eigenvalues : numpy.ndarray
        (n,) exponents lambda_i [1/s], frequencies resolved by the dominant
        harmonic (module docstring); conjugate pairs both listed, sorted by
        (Im, Re).
    principal : numpy.ndarray
        (n,) log(mu_i) / T [1/s], |Im| <= pi / T.
    harmonics : numpy.ndarray
        (n,) the integers k_i: eigenvalues = principal + i k_i 2 pi / T.
    harmonic_shares : numpy.ndarray
        (n,) energy share of the dominant harmonic of each mode [-].
    method : str
        ``magnus6``, ``cf4``, ``dop853`` or ``hill``.
    resolution : int
        Steps per period (magnus6, cf4), output intervals (dop853) or harmonics H (hill).
    change_per_s : float
        Largest change of an exponent [1/s] when the resolution was refined
        (NaN when not checked).
    frame : str
        The frame of the frequencies (what ``frame_transform`` mapped to).
    notes : tuple of str
        Why the result is not sure; empty when it is.
    alias_shares : numpy.ndarray or None
        (n,) energy share of each mode in the top quarter of the sampled
        harmonics [-]: near 1, the mode is faster than the sampling resolves
        and its frequency is aliased (None for ``hill``).
    transition : numpy.ndarray or None
        (resolution + 1, n, n) Phi(t_j) at the steps, the last the monodromy
        matrix, when :func:`floquet` was asked to keep it; else None.
    """

    period: float
    multipliers: np.ndarray
    eigenvalues: np.ndarray
    principal: np.ndarray
    harmonics: np.ndarray
    harmonic_shares: np.ndarray
    method: str
    resolution: int
    change_per_s: float = math.nan
    frame: str = ""
    notes: tuple[str, ...] = field(default=())
    alias_shares: np.ndarray | None = None
    transition: np.ndarray | None = field(default=None, repr=False)

    __hash__ = None  # type: ignore[assignment]  # holds arrays

    def __post_init__(self) -> None:
        # Read-only copies, as in Modes: a result cannot be changed after the fact.
        for name in ("multipliers", "eigenvalues", "principal", "harmonics",
                     "harmonic_shares"):
            a = np.array(getattr(self, name), copy=True)
            a.setflags(write=False)
            object.__setattr__(self, name, a)
        for name in ("alias_shares", "transition"):
            a = getattr(self, name)
            if a is not None:
                # The transition matrices are large: read-only, not copied.
                a = np.asarray(a)
                a.setflags(write=False)
                object.__setattr__(self, name, a)
        object.__setattr__(self, "notes", tuple(self.notes))

    @property
    def sure(self) -> bool:
        """True when nothing in :attr:`notes` casts doubt on the result."""
        return not self.notes

    @property
    def max_growth_rate(self) -> float:
        """Largest Re(lambda) [1/s] = log(max |mu|) / T."""
        return float(np.max(self.eigenvalues.real))

    @property
    def unstable(self) -> bool:
        """A growth rate above :data:`~rotorsim.common.eigsolve.GROWTH_THRESHOLD`."""
        return self.max_growth_rate > GROWTH_THRESHOLD

    def to_modes(self, speed_hz: float) -> Modes:
        """The exponents with Im >= 0 (and the real ones) as :class:`Modes`, eigenvalues only."""
        lam = self.eigenvalues
        keep = lam.imag >= -REAL_TOL * (np.abs(lam) + 1e-300)
        return Modes(speed_hz=float(speed_hz), method=f"floquet-{self.method}",
                     eigenvalues=lam[keep], frame=self.frame or "rotating",
                     solver_notes=self.notes)

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready summary."""
        return {"period_s": self.period, "method": self.method, "resolution": self.resolution,
                "frame": self.frame, "change_per_s": self.change_per_s,
                "max_growth_rate_per_s": self.max_growth_rate, "notes": list(self.notes),
                "modes": [{"frequency_hz": float(f), "growth_rate_per_s": float(g),
                           "multiplier_abs": float(abs(m)), "harmonic": int(k),
                           "harmonic_share": float(s)}
                          for f, g, m, k, s in zip(self.frequencies_hz, self.growth_rates_per_s,
                                                   self.multipliers, self.harmonics,
                                                   self.harmonic_shares, strict=True)]}


def _weights(weights: np.ndarray | None, n: int) -> np.ndarray:
    if weights is None:
        return np.ones(n)
    w = np.asarray(weights, dtype=float)
    if w.shape != (n,) or np.any(w < 0) or not np.any(w > 0):
        raise ValueError(f"weights must be {n} non-negative numbers, not all 0")
    return w


def _dominant(coef: np.ndarray, harmonics: np.ndarray, w: np.ndarray,
              judged: np.ndarray | None = None
              ) -> tuple[np.ndarray, np.ndarray, list[str], np.ndarray]:
    """Dominant harmonic, its share, notes and alias share per mode (coef: (m, n_state, n_modes)).

    The notes concern the modes in ``judged`` (default all): an unresolved
    mode's periodic part is noise and says nothing about the resolution.
    """
    energy = np.einsum("c,kcm->km", w, np.abs(coef) ** 2)  # (harmonic, mode)
    total = energy.sum(axis=0)
    total = np.where(total > 0, total, 1.0)
    best = np.argmax(energy, axis=0)
    shares = energy[best, np.arange(energy.shape[1])] / total
    notes = []
    mask = np.ones(energy.shape[1], dtype=bool) if judged is None else judged
    ordered = np.sort(energy, axis=0)
    if energy.shape[0] > 1:
        second = ordered[-2] / np.where(ordered[-1] > 0, ordered[-1], 1.0)
        amb = np.nonzero(mask & (second > _AMBIGUOUS_SHARE))[0]
        if len(amb):
            notes.append(f"{len(amb)} mode(s) without a dominant harmonic (two harmonics "
                         f"within {_AMBIGUOUS_SHARE:.0%} in energy): frequency ambiguous")
    high = np.abs(harmonics) >= len(harmonics) // 4
    alias = energy[high].sum(axis=0) / total
    judged_alias = np.where(mask, alias, 0.0)
    if np.any(judged_alias > _ALIAS_SHARE):
        notes.append(f"up to {float(judged_alias.max()):.1e} of a mode's energy in the highest "
                     "sampled harmonics: increase the resolution (aliasing)")
    return harmonics[best], shares, notes, alias


def _multiplier_notes(mu: np.ndarray, harmonics: np.ndarray, shares: np.ndarray
                      ) -> list[str]:
    notes = []
    # Only resolved multipliers are judged: the rest are round-off near 0,
    # of random angle and spacing.
    ok = resolved(mu)
    # The logarithm's branch cut: a multiplier in the direction of -1 is a
    # frequency of Omega/2 (mod Omega), where a conjugate pair may fold onto
    # the same principal frequency and the harmonic split is even.
    near = ok & (np.abs(np.angle(mu)) > math.pi - _NEAR_PI)
    if np.any(near):
        notes.append("multiplier near the negative real axis (as -1: frequency Omega/2 mod "
                     "Omega): branch and harmonic ambiguous")
    scale = np.maximum(np.abs(mu), 1.0)
    gap = np.abs(mu[:, None] - mu[None, :]) / scale[:, None]
    np.fill_diagonal(gap, np.inf)
    gap[~ok, :] = np.inf
    gap[:, ~ok] = np.inf
    # A repeated multiplier is harmless when its modes share one clean harmonic
    # (the collective and differential lag of identical blades); it is not when
    # it joins exponents a multiple of Omega apart, which the eigen-solver may
    # mix into vectors of no single frequency.
    for i, j in zip(*np.nonzero(np.triu(gap < _CLUSTER_TOL)), strict=True):
        if harmonics[i] != harmonics[j] or min(shares[i], shares[j]) < _CLEAN_SHARE:
            notes.append("clustered multipliers (repeated within "
                         f"{_CLUSTER_TOL:g}) of different harmonics: eigenvectors mixed, "
                         "frequencies unreliable")
            break
    if np.any(mu == 0):
        notes.append(f"{int(np.sum(mu == 0))} multiplier(s) underflowed to 0 (modes damped by "
                     "more than 708 / T 1/s): their exponents are that bound, not a value")
    span = float(np.min(np.abs(mu)) / np.max(np.abs(mu)))
    if span < _SPAN:
        # Phi(T) is known to round-off relative to its largest entries, so a
        # multiplier this much smaller has few correct digits.
        decades = f"{-math.log10(span):.0f}" if span > 0 else "more than 300"
        notes.append(f"multipliers span {decades} decades: the exponents of the "
                     "most damped modes are inaccurate (the least damped are not)")
    return notes


def _order(lam: np.ndarray) -> np.ndarray:
    return np.lexsort((lam.real, lam.imag))


def _resolve(phi: np.ndarray, period: float, frame_transform: System | None,
             t0: float, w: np.ndarray | None, vectorized: bool
             ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray, list[str],
                        np.ndarray]:
    """Multipliers, principal and resolved exponents from Phi sampled over a period."""
    m = phi.shape[0] - 1
    n = phi.shape[1]
    mu, vec = np.linalg.eig(phi[-1])
    if np.all(mu == 0):
        raise ArithmeticError("every multiplier is exactly 0: the period is not resolved")
    ok = resolved(mu)
    # A multiplier that underflowed to 0 (a mode damped by more than 700 / T)
    # gets the floor of the floating-point range: its exponent only says "at
    # least this damped", and its periodic part (noise) is not analysed.
    lam0 = np.log(np.where(mu == 0, np.finfo(float).tiny, mu).astype(complex)) / period
    times = period * np.arange(m) / m
    # matmul, not einsum: BLAS for the (steps, n, n) x (n, n) products.
    factor = np.where(ok[None, :], np.exp(-np.outer(times, np.where(ok, lam0, 0.0))), 0.0)
    p = np.matmul(phi[:-1], vec) * factor[:, None, :]
    if frame_transform is not None:
        r = (np.asarray(frame_transform(t0 + times), dtype=float) if vectorized
             else np.array([np.asarray(frame_transform(t0 + t), dtype=float) for t in times]))
        if r.ndim != 3 or r.shape[2] != n:
            raise ValueError(f"frame_transform must return (n', {n}) matrices")
        p = np.matmul(r, p)
    ww = _weights(w, p.shape[1])
    coef = np.fft.fft(p, axis=0) / m
    harm = np.fft.fftfreq(m, d=1.0 / m).astype(int)
    k, shares, notes, alias = _dominant(coef, harm, ww, ok)
    lam = lam0 + 1j * k * (2.0 * math.pi / period)
    return mu, lam0, lam, k, shares, notes, alias


def resolved(mu: np.ndarray) -> np.ndarray:
    """Mask of the multipliers a monodromy matrix resolves: |mu| >= 1e-10 max |mu|.

    Phi(T) is known to round-off relative to its largest entries, so a
    multiplier below that (a mode damped by more than 23 / T [1/s] relative to
    the least damped one) is noise: its exponent says only that the mode is at
    least that damped. Convergence is judged on the resolved ones.
    """
    a = np.abs(np.asarray(mu))
    return a >= _SPAN * float(np.max(a)) if a.size else np.zeros(0, dtype=bool)


def resolved_floor(mu: np.ndarray, period: float) -> float:
    """Growth rate [1/s] below which exponents are not resolved (:func:`resolved`)."""
    return math.log(_SPAN * float(np.max(np.abs(np.asarray(mu))))) / period


def _match_change(lam_a: np.ndarray, lam_b: np.ndarray, period: float) -> float:
    """Largest |Delta lambda| [1/s] of the resolved exponents of a, matched on multipliers."""
    return multiplier_change(np.exp(lam_a * period), np.exp(lam_b * period), period)


def multiplier_change(mu_a: np.ndarray, mu_b: np.ndarray, period: float) -> float:
    """Largest exponent change [1/s] of the resolved multipliers of a, matched nearest first."""
    used: set[int] = set()
    worst = 0.0
    order = np.argsort(-np.abs(mu_a))
    for i in order[resolved(mu_a)[order]]:
        d = np.abs(mu_b - mu_a[i])
        d[list(used)] = np.inf
        j = int(np.argmin(d))
        used.add(j)
        with np.errstate(divide="ignore"):  # matched to an underflowed 0: infinite change
            worst = max(worst, float(abs(np.log(mu_b[j] / mu_a[i]))) / period)
    return worst


def floquet(system: System, period: float, *, method: str = "magnus6", n_steps: int = 128,
            rtol: float = 1e-11, vectorized: bool = False, t0: float = 0.0,
            frame_transform: System | None = None, frame: str = "",
            weights: np.ndarray | None = None, check: bool = True,
            tol_per_s: float = 1e-7, keep_transition: bool = False) -> FloquetResult:
    """Floquet multipliers and exponents of x' = A(t) x, frequencies by dominant harmonic.

    Parameters
    ----------
    system : callable
        ``A(t)`` [1/s], T-periodic; see :func:`monodromy` for ``vectorized``.
    period : float
        T [s].
    method, n_steps, rtol, vectorized, t0
        As :func:`monodromy`; ``n_steps`` is also the number of samples of the
        periodic eigenvectors (harmonics up to n_steps / 2 are resolved).
    frame_transform : callable, optional
        ``R(t)`` (n', n), T-periodic: the periodic parts are analysed as R(t)
        p(t), so frequencies are those of that frame (e.g.
        :func:`rotorsim.common.multiblade.multiblade_frame`); with
        ``vectorized`` it is called with an array of times, as ``system``.
    frame : str
        Name of that frame, recorded.
    weights : numpy.ndarray, optional
        (n',) non-negative energy weight per component in the analysed frame
        (default 1): e.g. masses on the positions, 0 on the velocities.
    check : bool
        Repeat with twice the steps (magnus6, cf4) or rtol / 100 (dop853) and
        report the change of the resolved exponents (:func:`resolved`); the
        refined answer is returned.
    tol_per_s : float
        Largest exponent change [1/s] accepted as converged.
    keep_transition : bool
        Keep Phi(t_j) in :attr:`FloquetResult.transition` (for the periodic
        parts of eigenvectors, without integrating again).

    Returns
    -------
    FloquetResult
        Raises ValueError on a bad period or arguments, ArithmeticError when
        the integration fails.
    """
    phi = monodromy(system, period, method=method, n_steps=n_steps, rtol=rtol,
                    vectorized=vectorized, t0=t0)
    change = math.nan
    notes: list[str] = []
    if check:
        fine_steps, fine_rtol = (n_steps, rtol / 100.0) if method == "dop853" else \
            (2 * n_steps, rtol)
        fine = monodromy(system, period, method=method, n_steps=fine_steps, rtol=fine_rtol,
                         vectorized=vectorized, t0=t0)
        mu_c = np.linalg.eigvals(phi[-1]).astype(complex)
        mu_f = np.linalg.eigvals(fine[-1]).astype(complex)
        change = multiplier_change(mu_c, mu_f, period)
        phi = fine
        n_steps = fine_steps
        if not change <= tol_per_s:
            notes.append(f"not converged: exponents changed by {change:.2e} 1/s on refinement "
                         f"(tolerance {tol_per_s:.0e})")
    with one_blas_thread():
        mu, lam0, lam, k, shares, h_notes, alias = _resolve(phi, period, frame_transform, t0,
                                                         weights, vectorized)
    notes += _multiplier_notes(mu, k, shares) + h_notes
    order = _order(lam)
    return FloquetResult(period=float(period), multipliers=mu[order], eigenvalues=lam[order],
                         principal=lam0[order], harmonics=k[order],
                         harmonic_shares=shares[order], method=method,
                         resolution=int(n_steps), change_per_s=change, frame=frame,
                         notes=tuple(notes), alias_shares=alias[order],
                         transition=phi if keep_transition else None)


def hill(system: System, period: float, *, n_harmonics: int = 20,
         vectorized: bool = False, weights: np.ndarray | None = None,
         frame: str = "") -> FloquetResult:
    """Floquet exponents by Hill's method (truncated Fourier series of A), module docstring.

    Parameters
    ----------
    system : callable
        ``A(t)`` [1/s], T-periodic and smooth (its Fourier series must decay
        well within 2 ``n_harmonics``).
    period : float
        T [s].
    n_harmonics : int
        H: the periodic parts carry harmonics -H ... H.
    vectorized : bool
        ``system`` accepts an array of times.
    weights : numpy.ndarray, optional
        (n,) energy weight per state component (default 1).
    frame : str
        Name of the frame of A, recorded.

    Returns
    -------
    FloquetResult
        ``resolution`` = H; ``change_per_s`` is the change from H to H + H/2.
    """
    with one_blas_thread():
        lam, shares = _hill_once(system, period, n_harmonics, vectorized, weights)
        lam2, _ = _hill_once(system, period, n_harmonics + max(n_harmonics // 2, 2),
                             vectorized, weights)
    change = _match_change(lam, lam2, period)
    w0 = 2.0 * math.pi / period
    principal = np.log(np.exp(lam * period)) / period
    k = np.rint((lam - principal).imag / w0).astype(int)
    notes = _multiplier_notes(np.exp(lam * period), k, shares)
    if not change <= 1e-7:
        notes.append(f"not converged: exponents changed by {change:.2e} 1/s with more harmonics")
    order = _order(lam)
    return FloquetResult(period=float(period), multipliers=np.exp(lam * period)[order],
                         eigenvalues=lam[order], principal=principal[order],
                         harmonics=k[order], harmonic_shares=shares[order], method="hill",
                         resolution=int(n_harmonics), change_per_s=change, frame=frame,
                         notes=tuple(notes))


def _hill_once(system: System, period: float, h: int, vectorized: bool,
               weights: np.ndarray | None) -> tuple[np.ndarray, np.ndarray]:
    m = 4 * h + 4  # samples: coefficients up to 2H without aliasing
    times = period * np.arange(m) / m
    a = _evaluate(system, times, vectorized)
    n = a.shape[1]
    coef = np.fft.fft(a, axis=0) / m  # A_j at index j mod m
    w0 = 2.0 * math.pi / period
    size = 2 * h + 1
    big = np.zeros((size * n, size * n), dtype=complex)
    for r, j in enumerate(range(-h, h + 1)):
        for c, l_ in enumerate(range(-h, h + 1)):
            block = coef[(j - l_) % m]
            if r == c:
                block = block - 1j * j * w0 * np.eye(n)
            big[r * n:(r + 1) * n, c * n:(c + 1) * n] = block
    val, vec = np.linalg.eig(big)
    ww = _weights(weights, n)
    energy = np.einsum("c,rcm->rm", ww, np.abs(vec.reshape(size, n, -1)) ** 2)
    central = energy[h] / np.maximum(energy.sum(axis=0), 1e-300)
    # The copy of each exponent whose eigenvector peaks at harmonic 0: as many
    # as the state has entries, the most central first.
    peak = np.argmax(energy, axis=0) == h
    idx = np.nonzero(peak)[0]
    if len(idx) != n:
        idx = np.argsort(-central)[:n]
    else:
        idx = idx[np.argsort(-central[idx])]
    return val[idx], central[idx]
