"""The linear analysis that fits a rotor on a fixed-frame support, chosen automatically.

Without a support (hub springs turning with the rotor) nothing here is used:
the system is time-invariant in the rotating frame and
:func:`rotorsim.analysis.modal.modes` solves it as before. With one, MuJoCo's
coordinates are mixed (support fixed, blades rotating) and the state matrix
A(psi) of a linearisation at drive angle psi is periodic in psi. Three
analyses, in order of preference (``docs/linearisation.md``):

``rotating``
    the support resolved on rotating axes (:mod:`rotorsim.analysis.frames`);
    time-invariant when the support is isotropic, whatever the blades.
``multiblade``
    the blades in multiblade (Coleman) coordinates, the hub on fixed axes;
    time-invariant for identical, evenly spaced blades (N >= 3).
``floquet``
    periodic in every frame (dissimilar blades, two blades on an anisotropic
    support): A(psi) sampled at M azimuths over one revolution, interpolated
    by its Fourier series, and the monodromy matrix integrated with the
    sixth-order Magnus method (:mod:`rotorsim.common.floquet`).

The choice is made by measurement, not by reading the description: A is
linearised at 5 azimuths and transformed into each frame; the first frame
whose matrices agree within :data:`SPREAD_TOL` (relative, well above the
finite-difference noise) is time-invariant, and its analysis is used. The
reason is recorded in the result.

Every analysis reports frequencies in both frames: a mode's periodic part
is mapped into each frame over one revolution, and its dominant harmonic
fixes the frequency there (``omega +- K Omega`` for the constant-coefficient
analyses, the Floquet exponent's branch for the periodic one).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

import mujoco
import numpy as np

from rotorsim.analysis.frames import azimuths
from rotorsim.analysis.modal import energy_weights
from rotorsim.analysis.periodic_result import PeriodicModes, label_periodic
from rotorsim.analysis.periodic_setup import (
    ANALYSES,
    ANALYSIS_FRAME,
    MIN_SAMPLES,
    N_AZIMUTHS,
    N_SAMPLES,
    SAMPLES_TOL,
    SPREAD_TOL,
    UNBALANCE_TOL,
    AnalysisChoice,
    PeriodicSetup,
    has_support,
    linearise_at,
    setup,
)
from rotorsim.common.eigsolve import GROWTH_THRESHOLD, is_oscillatory, is_real, rightmost
from rotorsim.common.floquet import (
    floquet,
    fourier_interpolant,
    monodromy,
    multiplier_change,
    resolved,
    resolved_floor,
    stiffness_index,
)
from rotorsim.errors import AnalysisError

__all__ = [
    "ANALYSES",
    "MIN_SAMPLES",
    "N_SAMPLES",
    "SPREAD_TOL",
    "UNBALANCE_TOL",
    "AnalysisChoice",
    "PeriodicModes",
    "PeriodicSetup",
    "choose_analysis",
    "has_support",
    "linearise_at",
    "periodic_growth",
    "periodic_modes",
    "setup",
]

def _spread(mats: list[np.ndarray]) -> float:
    stack = np.array(mats)
    mean = stack.mean(axis=0)
    scale = float(np.max(np.abs(mean)))
    return float(np.max(np.abs(stack - mean))) / scale if scale > 0 else 0.0


def choose_analysis(ps: PeriodicSetup, *, n_azimuths: int = N_AZIMUTHS,
                    tol: float = SPREAD_TOL) -> AnalysisChoice:
    """Measure which frame makes the supported rotor time-invariant.

    Parameters
    ----------
    ps : PeriodicSetup
        From :func:`setup` at a speed > 0 (at rest every frame is the same).
    n_azimuths : int
        Linearisations over the azimuth (>= 2).
    tol : float
        Relative spread [-] accepted as time-invariant.
    """
    if n_azimuths < 2:
        raise ValueError(f"the invariance check needs 2 azimuths or more, got {n_azimuths}")
    psis = azimuths(n_azimuths)
    states = [ps.state_at(float(p)) for p in psis]
    spreads: dict[str, float] = {}
    for frame in ("rotating", "fixed"):
        if not ps.frames.available(frame):
            spreads[frame] = math.nan
            continue
        spreads[frame] = _spread([ps.frames.to_frame(a, frame, float(p), ps.omega)
                                  for p, a in zip(psis, states, strict=True)])
    n = len(psis)
    rot, fix = spreads["rotating"], spreads["fixed"]
    if rot <= tol:
        return AnalysisChoice("rotating", f"time-invariant with the support on rotating axes "
                              f"(isotropic support): the state matrices at {n} azimuths agree "
                              f"to {rot:.1e} (tolerance {tol:.0e})", spreads, tuple(psis),
                              ps.eq.speed_hz)
    if fix <= tol:
        return AnalysisChoice("multiblade", "anisotropic support (rotating-frame spread "
                              f"{rot:.1e}); time-invariant in multiblade coordinates: the "
                              f"state matrices at {n} azimuths agree to {fix:.1e} "
                              f"(tolerance {tol:.0e})", spreads, tuple(psis), ps.eq.speed_hz)
    why = ps.blades_differ or (f"{ps.frames.n_blades} blade(s)" if ps.frames.n_blades < 3
                               else "")
    why = f" ({why})" if why else ""
    fixed_text = ("no multiblade coordinates" if math.isnan(fix) else
                  f"multiblade spread {fix:.1e}")
    return AnalysisChoice("floquet", f"periodic in every frame{why}: rotating-frame spread "
                          f"{rot:.1e}, {fixed_text} (tolerance {tol:.0e})", spreads,
                          tuple(psis), ps.eq.speed_hz)


# ------------------------------------------------------------ constant systems


def _constant(ps: PeriodicSetup, analysis: str) -> np.ndarray:
    """The time-invariant state matrix [1/s] of ``analysis`` from the linearisation at psi = 0."""
    return ps.frames.to_frame(ps.lin.state_matrix(), ANALYSIS_FRAME[analysis], 0.0, ps.omega)


# ------------------------------------------------------------------- Floquet


def _samples(ps: PeriodicSetup, n_samples: int) -> np.ndarray:
    """A(psi_j) [1/s] at psi_j = 2 pi j / M, stacked (M, 2n, 2n)."""
    if int(n_samples) != n_samples or n_samples < MIN_SAMPLES:
        raise ValueError(f"Floquet analysis needs at least {MIN_SAMPLES} azimuth samples per "
                         f"revolution to resolve the period, got {n_samples}")
    return np.array([ps.state_at(2.0 * math.pi * j / n_samples) for j in range(n_samples)])


def _floquet_frame(ps: PeriodicSetup) -> str | None:
    for frame in ("fixed", "rotating"):
        if ps.frames.available(frame):
            return frame
    return None


def _frame_map(ps: PeriodicSetup, frame: str | None) -> Callable[[Any], np.ndarray] | None:
    if frame is None:
        return None
    om = ps.omega

    def r(t: Any) -> np.ndarray:
        tt = np.atleast_1d(np.asarray(t, dtype=float))
        return np.array([ps.frames.state_inverse(frame, om * x, om) for x in tt])

    return r


def integrator(samples: np.ndarray, period: float, n_steps: int) -> str:
    """The monodromy integrator for these samples: ``magnus6``, or ``cf4`` when stiff.

    Stiff means a step longer than :data:`STIFF_INDEX` / rho(A) (an elastic
    blade's fast modes at a low rotor speed), where the Magnus series of a
    step diverges: ``magnus6`` then returns wrong growth rates or overflows,
    and the commutator-free ``cf4`` does not (:mod:`rotorsim.common.floquet`).
    """
    return "cf4" if stiffness_index(samples, period, n_steps) > STIFF_INDEX else "magnus6"


def _failed(ps: PeriodicSetup, exc: Exception) -> AnalysisError:
    return AnalysisError(f"Floquet analysis at {ps.eq.speed_hz:g} Hz failed: {exc}")


def _warn_aliases(samples: np.ndarray, fl: Any, period: float, warnings: list[str],
                  n_samples: int) -> None:
    """Say so when modes are faster than the sampling of the periodic parts resolves.

    The frequencies come from the dominant harmonic of each periodic part,
    sampled at the steps, and only harmonics below a quarter of the samples
    are listed (:data:`ALIASED_SHARE`). A mode faster than half the sampling
    rate shows up folded, anywhere in the band, and the top-quarter energy
    test does not see it; its growth rate is unaffected. The mean of A tells
    how many modes are beyond the listed band (those damped beyond
    resolution excepted).
    """
    limit = 2.0 * math.pi * (fl.resolution // 4) / period  # rad/s
    lam = np.linalg.eigvals(np.asarray(samples).mean(axis=0))
    sel = (lam.imag > limit) & (lam.real > resolved_floor(fl.multipliers, period))
    if np.any(sel):
        top = float(np.max(lam.imag[sel]))
        # The refinement check doubles the default 4 M steps: 2 M harmonics listed.
        need = int(math.ceil(1.25 * top * period / (2.0 * math.pi) / 2.0))
        warnings.append(f"{int(np.sum(sel))} mode(s) are faster than the {fl.resolution} "
                        f"samples per revolution resolve ({limit / (2.0 * math.pi):.4g} Hz, "
                        f"up to {top / (2.0 * math.pi):.4g} Hz): listed "
                        "frequencies may be their aliases (growth rates are not affected); "
                        f"--samples {max(need, 2 * n_samples)} resolves them")


def _growth_floquet(ps: PeriodicSetup, n_samples: int, n_steps: int) -> complex:
    """Rightmost principal exponent [1/s] (frequency folded into +-Omega/2), no checks."""
    period = 1.0 / ps.eq.speed_hz
    samples = _samples(ps, n_samples)
    a_of_t = fourier_interpolant(samples, period)
    try:
        phi = monodromy(a_of_t, period, method=integrator(samples, period, n_steps),
                        n_steps=n_steps, vectorized=True)
    except ArithmeticError as exc:
        raise _failed(ps, exc) from None
    with np.errstate(divide="ignore"):  # an underflowed multiplier: log 0 = -inf
        lam = np.log(np.linalg.eigvals(phi[-1]).astype(complex)) / period
    return complex(lam[int(np.argmax(lam.real))])


#: h rho(A) above which :func:`integrator` takes ``cf4`` (measured: docs/linearisation.md).
STIFF_INDEX = 1.0
#: Energy share in the top quarter of the sampled harmonics above which a Floquet
#: mode's frequency is aliased: it is left out of the listed modes.
ALIASED_SHARE = 0.5


def _default_steps(n_samples: int) -> int:
    # Magnus error comes from the variation of A only: a few steps per
    # retained harmonic (M/2 of them) suffice; measured in tests/test_periodic.py.
    return max(64, 4 * n_samples)


# ------------------------------------------------------------------ entry points


def periodic_growth(ps: PeriodicSetup, analysis: str, *, n_samples: int = N_SAMPLES,
                    n_steps: int | None = None) -> complex:
    """Rightmost eigenvalue or exponent [1/s] of a supported rotor at one speed (for scans).

    Its real part is the largest growth rate; its imaginary part is the
    frequency in the analysis's frame (Floquet: the principal value only).
    """
    if analysis not in ANALYSES:
        raise ValueError(f"analysis must be one of {', '.join(ANALYSES)}, got {analysis!r}")
    if analysis == "floquet" and ps.eq.speed_hz > 0:
        return _growth_floquet(ps, n_samples, n_steps or _default_steps(n_samples))
    a = ps.lin.state_matrix() if analysis == "floquet" else _constant(ps, analysis)
    return complex(rightmost(a, ps.lin.n_dof, 1).eigenvalues[0])


def periodic_modes(model: mujoco.MjModel, speed_hz: float, *, analysis: str = "auto",
                   n_modes: int = 20, n_azimuths: int = N_AZIMUTHS,
                   n_samples: int = N_SAMPLES, n_steps: int | None = None,
                   check: bool = True, ps: PeriodicSetup | None = None,
                   choice: AnalysisChoice | None = None) -> PeriodicModes:
    """Modes of a rotor on a fixed-frame support, frequencies in both frames.

    Parameters
    ----------
    model : mujoco.MjModel
        A rotor with ``support/...`` joints.
    speed_hz : float
        Rotor speed n [Hz].
    analysis : str
        ``auto`` (measured, :func:`choose_analysis`), or one of
        :data:`ANALYSES` to force it (a time-dependence the forced analysis
        cannot represent is reported in the warnings).
    n_modes : int
        Oscillatory modes kept (lowest by frequency in the analysis's frame).
    n_azimuths : int
        Linearisations of the invariance check.
    n_samples : int
        Floquet: azimuth samples M of A(psi) per revolution (>= 8); the
        exponents are also computed from every other sample (M/2) and the
        change reported.
    n_steps : int, optional
        Floquet: Magnus steps per revolution (default max(64, 4 M)).
    check : bool
        Floquet: refine the steps and halve the samples, and report the
        changes (warnings above 1e-7 and 1e-6 1/s).
    ps : PeriodicSetup, optional
        A setup already made at this speed (saves the equilibrium).
    choice : AnalysisChoice, optional
        A choice already measured (e.g. by a stability scan).

    Returns
    -------
    PeriodicModes
    """
    if analysis != "auto" and analysis not in ANALYSES:
        raise ValueError(f"analysis must be 'auto' or one of {', '.join(ANALYSES)}, "
                         f"got {analysis!r}")
    if n_modes < 1:
        raise ValueError(f"n_modes must be at least 1, got {n_modes!r}")
    ps = ps or setup(model, speed_hz)
    warnings: list[str] = []
    if speed_hz == 0.0:
        # At rest nothing turns: every frame is MuJoCo's, and the system is constant.
        choice = AnalysisChoice("rotating", "rotor at rest: time-invariant in every frame",
                                {}, (0.0,), 0.0)
    elif choice is None:
        choice = choose_analysis(ps, n_azimuths=n_azimuths)
    used = choice.analysis if analysis == "auto" else analysis
    reason = choice.reason if analysis == "auto" else f"asked for; measured: {choice.reason}"
    if analysis != "auto" and speed_hz > 0:
        frame = ANALYSIS_FRAME.get(used)
        if frame is not None and not choice.spreads.get(frame, math.nan) <= SPREAD_TOL:
            warnings.append(f"the {used} analysis assumes a time-invariant system, but the "
                            f"{frame}-frame state matrices spread by "
                            f"{choice.spreads.get(frame, math.nan):.1e} over the azimuth "
                            "(periodic): use floquet")
    if used == "floquet" and speed_hz == 0.0:
        raise ValueError("Floquet analysis needs a rotor speed > 0 Hz (at rest the period "
                         "1/n is infinite)")
    if used == "floquet":
        return _floquet_modes(ps, choice, reason, n_modes, n_samples, n_steps, check, warnings)
    return _constant_modes(ps, choice, used, reason, n_modes, warnings)


def _keep(lam: np.ndarray, n_modes: int, valid: np.ndarray | None = None
          ) -> tuple[np.ndarray, np.ndarray]:
    """Indices of the oscillatory (Im > 0, lowest first) and the real (rightmost first) ones."""
    ok = np.ones(len(lam), dtype=bool) if valid is None else valid
    osc = np.nonzero(ok & is_oscillatory(lam))[0]
    osc = osc[np.lexsort((lam[osc].real, lam[osc].imag))][:n_modes]
    real = np.nonzero(ok & is_real(lam))[0]
    real = real[np.argsort(-lam[real].real, kind="stable")][:n_modes]
    return osc, real


def _constant_modes(ps: PeriodicSetup, choice: AnalysisChoice, used: str, reason: str,
                    n_modes: int, warnings: list[str]) -> PeriodicModes:
    frame = ANALYSIS_FRAME[used]
    a = _constant(ps, used)
    lam, vec = np.linalg.eig(a)
    osc, real = _keep(lam, n_modes)
    n = ps.lin.n_dof
    # Periodic parts in MuJoCo's coordinates over one revolution: P_a(psi) z.
    m = _n_harmonic_samples(ps)
    psis = 2.0 * math.pi * np.arange(m) / m
    idx = np.concatenate([osc, real])
    z = vec[:n, idx]
    parts = np.array([ps.frames.dof_matrix(frame, p) @ z for p in psis])
    return label_periodic(ps, used, reason, choice, frame, lam[idx], lam[idx], parts, psis,
                          n_osc=len(osc), warnings=warnings, floquet_info=None,
                          weights_energy=energy_weights(ps.lin))


def _n_harmonic_samples(ps: PeriodicSetup) -> int:
    # The transforms carry harmonics up to (N - 1)/2 + 1 of the rotor speed.
    return int(max(16, 4 * (ps.frames.n_blades + 2)))


def _floquet_modes(ps: PeriodicSetup, choice: AnalysisChoice, reason: str, n_modes: int,
                   n_samples: int, n_steps: int | None, check: bool, warnings: list[str]
                   ) -> PeriodicModes:
    period = 1.0 / ps.eq.speed_hz
    steps = n_steps or _default_steps(n_samples)
    samples = _samples(ps, n_samples)
    a_of_t = fourier_interpolant(samples, period)
    method = integrator(samples, period, steps)
    frame = _floquet_frame(ps)
    n = ps.lin.n_dof
    w = np.concatenate([ps.frames.mass_weights(ps.lin.mass, frame), np.zeros(n)])
    try:
        fl = floquet(a_of_t, period, method=method, n_steps=steps, vectorized=True,
                     frame_transform=_frame_map(ps, frame), frame=frame or "mujoco",
                     weights=w, check=check, keep_transition=True)
    except ArithmeticError as exc:
        raise _failed(ps, exc) from None
    warnings += list(fl.notes)
    keep = resolved(fl.multipliers)
    if not np.all(keep):
        warnings.append(f"{int(np.sum(~keep))} exponent(s) not resolved and not listed: "
                        "multipliers below 1e-10 of the largest, i.e. modes with growth "
                        f"rates below {resolved_floor(fl.multipliers, period):.3g} 1/s")
    _warn_aliases(samples, fl, period, warnings, n_samples)
    fast = keep & (fl.alias_shares > ALIASED_SHARE)
    if np.any(fast):
        top = float(np.max(fl.eigenvalues.real[fast]))
        warnings.append(f"{int(np.sum(fast))} exponent(s) faster than the {fl.resolution} "
                        "samples per revolution resolve (most of their energy in the top "
                        "quarter of the sampled harmonics, so their frequency is aliased): "
                        "not listed; the largest growth rate among them is "
                        f"{top:.3g} 1/s{' (UNSTABLE)' if top > GROWTH_THRESHOLD else ''}")
        keep = keep & ~fast
    info: dict[str, Any] = {"samples": int(n_samples), "steps": int(fl.resolution),
                            "method": method,
                            "change_per_s": float(fl.change_per_s), "samples_change_per_s": None,
                            "max_multiplier": float(np.max(np.abs(fl.multipliers)))}
    if check:
        half = fourier_interpolant(samples[::2], period)
        mu_half = np.linalg.eigvals(monodromy(half, period, method=method,
                                              n_steps=fl.resolution,
                                              vectorized=True)[-1]).astype(complex)
        change = multiplier_change(fl.multipliers, mu_half, period)
        info["samples_change_per_s"] = change
        if not change <= SAMPLES_TOL:
            warnings.append(f"Floquet not converged in the azimuth samples: exponents change "
                            f"by {change:.2e} 1/s from {n_samples // 2} to {n_samples} samples "
                            f"(tolerance {SAMPLES_TOL:.0e}); give more samples")
    # The periodic parts for the other frame and the labels: the same monodromy
    # (the one floquet kept), eigenvectors matched to the exponents by their multipliers.
    phi = fl.transition
    mu, vec = np.linalg.eig(phi[-1])
    lam = fl.eigenvalues
    osc, real = _keep(lam, n_modes, keep)
    idx = np.concatenate([osc, real])
    cols = [int(np.argmin(np.abs(mu - fl.multipliers[i]))) for i in idx]
    times = period * np.arange(fl.resolution) / fl.resolution
    lam0 = np.log(mu[cols].astype(complex)) / period
    parts = np.matmul(phi[:-1, :n, :], vec[:, cols]) * \
        np.exp(-np.outer(times, lam0))[:, None, :]
    psis = ps.omega * times
    return label_periodic(ps, "floquet", reason, choice, frame or "mujoco", lam[idx], lam0,
                          parts, psis, n_osc=len(osc), warnings=warnings, floquet_info=info,
                          weights_energy=energy_weights(ps.lin))
