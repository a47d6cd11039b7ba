"""Monodromy matrices of x' = A(t) x, A(t + T) = A(t), for :mod:`rotorsim.common.floquet`.

Integrators
-----------
The growth errors of an Euler transition matrix (order Omega^2 dt) would
swamp the small growth rates that decide ground resonance; both integrators
here are of high order on the continuous system:

- ``magnus6`` (default): the sixth-order Magnus integrator with three Gauss-
  Legendre nodes per step (Blanes, Casas, Oteo and Ros, Phys. Rep. 470, 2009,
  section 5): each step is an exact matrix exponential of a commutator
  series, so it is exact for a constant A and its error comes from the time
  variation of A only, not from the system's own (fast) frequencies. Fixed
  steps, all A evaluations and exponentials batched.
- ``cf4``: the fourth-order commutator-free Magnus integrator (Blanes and
  Moan, Appl. Numer. Math. 56, 2006; the two-exponential scheme CF4:2 of
  Alvermann and Fehske, J. Comput. Phys. 230, 2011): each step is the
  product of two exponentials of combinations of A at the two Gauss nodes.
  It is exact for a constant A as well, and it never exponentiates a
  commutator, so it stays stable when a step is long against the system's
  fastest modes (h rho(A) >> 1, stiff elastic blades), where the Magnus
  series diverges and ``magnus6`` loses its growth rates or overflows.
- ``dop853``: :func:`scipy.integrate.solve_ivp` (Dormand-Prince 8(5,3)) on
  the n^2 matrix ODE with tight tolerances; an independent check.

:func:`floquet` also repeats the computation with twice the steps (or a 100
times tighter tolerance) and reports the change of the exponents.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

import numpy as np
import scipy.linalg

from rotorsim.blas import one_blas_thread

__all__ = [
    "METHODS",
    "System",
    "fourier_interpolant",
    "monodromy",
    "stiffness_index",
]


#: Gauss-Legendre nodes on [0, 1] of the sixth-order Magnus step.
_GAUSS3 = (0.5 - math.sqrt(15.0) / 10.0, 0.5, 0.5 + math.sqrt(15.0) / 10.0)
#: Gauss-Legendre nodes on [0, 1] and weights of the commutator-free step (CF4:2).
_GAUSS2 = (0.5 - math.sqrt(3.0) / 6.0, 0.5 + math.sqrt(3.0) / 6.0)
_CF4_WEIGHTS = ((3.0 - 2.0 * math.sqrt(3.0)) / 12.0, (3.0 + 2.0 * math.sqrt(3.0)) / 12.0)
#: The integrators of :func:`monodromy`.
METHODS = ("magnus6", "cf4", "dop853")

System = Callable[[Any], np.ndarray]


def _evaluate(system: System, times: np.ndarray, vectorized: bool) -> np.ndarray:
    """A at each time, stacked (m, n, n)."""
    if vectorized:
        out = np.asarray(system(times), dtype=float)
        if out.ndim != 3 or out.shape[0] != len(times):
            raise ValueError("a vectorized system must return (len(t), n, n) for an array t")
        return out
    return np.array([np.asarray(system(float(t)), dtype=float) for t in times])


def _comm(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return a @ b - b @ a


def _magnus6(system: System, period: float, n_steps: int, vectorized: bool, t0: float
             ) -> np.ndarray:
    """Phi(t_j), j = 0 .. n_steps, t_j = t0 + j T / n_steps (sixth-order Magnus)."""
    h = period / n_steps
    starts = t0 + h * np.arange(n_steps)
    nodes = np.concatenate([starts + c * h for c in _GAUSS3])
    a = _evaluate(system, nodes, vectorized)
    n = a.shape[-1]
    a1, a2, a3 = a.reshape(3, n_steps, n, n)
    r15 = math.sqrt(15.0)
    alpha1 = h * a2
    alpha2 = (r15 * h / 3.0) * (a3 - a1)
    alpha3 = (10.0 * h / 3.0) * (a3 - 2.0 * a2 + a1)
    c1 = _comm(alpha1, alpha2)
    c2 = -_comm(alpha1, 2.0 * alpha3 + c1) / 60.0
    omega = alpha1 + alpha3 / 12.0 + _comm(-20.0 * alpha1 - alpha3 + c1, alpha2 + c2) / 240.0
    steps = scipy.linalg.expm(omega)
    phi = np.empty((n_steps + 1, n, n))
    phi[0] = np.eye(n)
    for j in range(n_steps):
        phi[j + 1] = steps[j] @ phi[j]
    return phi


def _cf4(system: System, period: float, n_steps: int, vectorized: bool, t0: float
         ) -> np.ndarray:
    """Phi(t_j), j = 0 .. n_steps (fourth-order commutator-free Magnus, CF4:2)."""
    h = period / n_steps
    starts = t0 + h * np.arange(n_steps)
    a = _evaluate(system, np.concatenate([starts + c * h for c in _GAUSS2]), vectorized)
    n = a.shape[-1]
    a1, a2 = a.reshape(2, n_steps, n, n)
    small, large = _CF4_WEIGHTS
    # The earlier node weighs more in the first factor, the later in the second.
    first = scipy.linalg.expm(h * (large * a1 + small * a2))
    second = scipy.linalg.expm(h * (small * a1 + large * a2))
    phi = np.empty((n_steps + 1, n, n))
    phi[0] = np.eye(n)
    for j in range(n_steps):
        phi[j + 1] = second[j] @ (first[j] @ phi[j])
    return phi


def stiffness_index(samples: np.ndarray, period: float, n_steps: int) -> float:
    """h rho(A) [-]: a step's length against the fastest mode of the mean of A.

    Parameters
    ----------
    samples : numpy.ndarray
        (m, n, n) A [1/s] at equal intervals over the period.
    period : float
        T [s].
    n_steps : int
        Steps per period.

    Returns
    -------
    float
        The Magnus series of a step converges, and ``magnus6`` is accurate,
        when this is below about 1; above it, use ``cf4``.
    """
    mean = np.asarray(samples, dtype=float).mean(axis=0)
    return float(np.max(np.abs(np.linalg.eigvals(mean)))) * period / n_steps


def _dop853(system: System, period: float, n_samples: int, rtol: float, t0: float
            ) -> np.ndarray:
    """Phi(t_j) at t_j = t0 + j T / n_samples, j = 0 .. n_samples (DOP853)."""
    # Imported here: scipy.integrate loads scipy.sparse.linalg, which
    # ``import rotorsim`` leaves out (docs/architecture.md).
    import scipy.integrate

    n = np.asarray(system(t0)).shape[0]

    def rhs(t: float, y: np.ndarray) -> np.ndarray:
        return (np.asarray(system(t), dtype=float) @ y.reshape(n, n)).ravel()

    times = t0 + period * np.arange(n_samples + 1) / n_samples
    sol = scipy.integrate.solve_ivp(rhs, (t0, t0 + period), np.eye(n).ravel(),
                                    method="DOP853", t_eval=times, rtol=rtol,
                                    atol=rtol * 1e-3)
    if not sol.success:
        raise ArithmeticError(f"DOP853 failed over the period: {sol.message}")
    return sol.y.T.reshape(n_samples + 1, n, n)


def monodromy(system: System, period: float, *, method: str = "magnus6", n_steps: int = 128,
              rtol: float = 1e-11, vectorized: bool = False, t0: float = 0.0) -> np.ndarray:
    """Transition matrices Phi(t_j) over one period, Phi(t0) = I; the last is the monodromy.

    Parameters
    ----------
    system : callable
        ``A(t)`` [1/s] at time t [s], (n, n); with ``vectorized`` it takes an
        array of times and returns (m, n, n).
    period : float
        T [s].
    method : str
        ``"magnus6"`` or ``"cf4"`` (fixed ``n_steps``; module docstring), or
        ``"dop853"`` (tolerance ``rtol``, output at ``n_steps`` equal intervals).
    n_steps : int
        Steps (magnus6, cf4) or output intervals (dop853) per period.
    rtol : float
        Relative tolerance of DOP853 [-].
    vectorized : bool
        ``system`` accepts an array of times (faster for magnus6 and cf4).
    t0 : float
        Start time [s].

    Returns
    -------
    numpy.ndarray
        (n_steps + 1, n, n): Phi at t0 + j T / n_steps.
    """
    if not (period > 0 and math.isfinite(period)):
        raise ValueError(f"the period must be positive and finite, got {period!r} s")
    if n_steps < 4:
        raise ValueError(f"n_steps must be >= 4, got {n_steps}")
    if method not in METHODS:
        raise ValueError(f"method must be one of {', '.join(METHODS)}, got {method!r}")
    # One BLAS thread: many small products, where threads only contend (rotorsim.blas).
    with one_blas_thread():
        if method == "magnus6":
            phi = _magnus6(system, period, n_steps, vectorized, t0)
        elif method == "cf4":
            phi = _cf4(system, period, n_steps, vectorized, t0)
        else:
            scalar = system
            if vectorized:
                def scalar(t: float) -> np.ndarray:
                    return np.asarray(system(np.array([t])))[0]
            phi = _dop853(scalar, period, n_steps, rtol, t0)
    if not np.all(np.isfinite(phi)):
        raise ArithmeticError("the transition matrix over the period is not finite")
    return phi

def fourier_interpolant(samples: np.ndarray, period: float, t0: float = 0.0) -> System:
    """Trigonometric interpolant of a periodic matrix sampled at equal intervals.

    For A(t) known only as linearisations along the periodic orbit: the
    callable is exact at the samples and spectrally accurate between them
    for a smooth A. It accepts a scalar or an array of times (``vectorized``).

    Parameters
    ----------
    samples : numpy.ndarray
        (m, n, n) A at t0 + j T / m, j = 0 .. m - 1 [1/s].
    period : float
        T [s].
    t0 : float
        Time of the first sample [s].
    """
    a = np.asarray(samples, dtype=float)
    m = a.shape[0]
    if a.ndim != 3 or m < 3:
        raise ValueError("samples must be (m >= 3, n, n)")
    coef = np.fft.fft(a, axis=0) / m
    harm = np.fft.fftfreq(m, d=1.0 / m)
    if m % 2 == 0:
        # Split the Nyquist term evenly between +m/2 and -m/2 so the
        # interpolant of a real A is real.
        coef = np.concatenate([coef, coef[m // 2: m // 2 + 1] / 2.0])
        coef[m // 2] /= 2.0
        harm = np.concatenate([harm, [m / 2]])
    w = 2.0 * math.pi / period

    def a_of_t(t: Any) -> np.ndarray:
        tt = np.atleast_1d(np.asarray(t, dtype=float)) - t0
        basis = np.exp(1j * w * np.outer(tt, harm))
        out = (basis @ coef.reshape(len(harm), -1)).real.reshape(len(tt), *coef.shape[1:])
        return out if np.ndim(t) else out[0]

    return a_of_t
