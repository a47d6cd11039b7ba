"""The eigen-solver's faster paths against closed forms and the dense solver.

Each path (the squared real problem, the one-window shifted solve, the
pre-filtered frame shifts, the unrestarted Krylov space) must give the
answer of the path it replaces, and fall back to it where it cannot vouch
for its own (docs/linearisation.md, "Eigen-solvers").
"""

from __future__ import annotations

import math

import numpy as np
import pytest
import scipy.linalg

from rotorsim.common import eigsolve

#: Frequencies [rad/s] agree with the dense solution to this (its own error ~1e-12).
RTOL = 1e-10


def _state(mass: np.ndarray, gyro: np.ndarray, stiff: np.ndarray) -> np.ndarray:
    """State matrix of M q'' + G q' + K q = 0, state (q, q')."""
    n = mass.shape[0]
    inv = np.linalg.inv(mass)
    return np.block([[np.zeros((n, n)), np.eye(n)], [-inv @ stiff, -inv @ gyro]])


def _random_gyroscopic(n: int, seed: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Real M, K positive definite with a wide spread (as a chain's), G skew."""
    rng = np.random.default_rng(seed)
    q, _ = np.linalg.qr(rng.standard_normal((n, n)))
    mass = q @ np.diag(rng.uniform(0.5, 2.0, n)) @ q.T
    q2, _ = np.linalg.qr(rng.standard_normal((n, n)))
    stiff = q2 @ np.diag(np.geomspace(10.0, 1e7, n)) @ q2.T  # omega 3 ... 3e3 rad/s
    g = rng.standard_normal((n, n)) * 2.0
    return mass, g - g.T, stiff


def _dense_positive(state: np.ndarray, count: int) -> np.ndarray:
    lam = scipy.linalg.eigvals(state)
    return np.sort(lam.imag[lam.imag > 0])[:count]


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_real_gyroscopic_from_the_squared_problem_equals_dense(seed):
    mass, gyro, stiff = _random_gyroscopic(60, seed)
    state = _state(mass, gyro, stiff)
    sol = eigsolve.gyroscopic(mass, state, 60, 8)
    assert sol is not None and sol.solver == "hermitian"
    np.testing.assert_allclose(np.sort(sol.eigenvalues.imag), _dense_positive(state, 18),
                               rtol=RTOL, atol=0)
    # Its vectors are eigenvectors: (lambda^2 M + lambda G + K) q = 0.
    for lam, q in zip(sol.eigenvalues, sol.vectors.T, strict=True):
        r = (lam**2 * mass + lam * gyro + stiff) @ q
        assert np.linalg.norm(r) <= 1e-9 * np.linalg.norm(stiff) * np.linalg.norm(q)


def test_squared_problem_refused_falls_back_to_the_complex_solver(monkeypatch):
    mass, gyro, stiff = _random_gyroscopic(40, 3)
    state = _state(mass, gyro, stiff)
    fast = eigsolve.gyroscopic(mass, state, 40, 5)
    # A residual check that fails: the complex Hermitian solver answers alike.
    monkeypatch.setattr(eigsolve, "_SQUARED_RESIDUAL", 0.0)
    slow = eigsolve.gyroscopic(mass, state, 40, 5)
    np.testing.assert_allclose(fast.eigenvalues.imag, slow.eigenvalues.imag, rtol=1e-12, atol=0)
    assert fast.complete_below == pytest.approx(slow.complete_below, rel=1e-12)


def _whirling(omega_0: np.ndarray, spin: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Uncoupled masses seen from a frame turning at ``spin``: z = x + i y per mass.

    m z'' + 2 i Omega m z' + (k - m Omega^2) z = 0 has lambda = i (-Omega +- omega_0):
    K is indefinite once some omega_0 < Omega, and K + i s G - s^2 M is
    k - m (Omega + s)^2, definite at s = -Omega.
    """
    n = len(omega_0)
    mass = np.eye(n, dtype=complex)
    gyro = 2j * spin * np.eye(n)
    stiff = np.diag(omega_0**2 - spin**2).astype(complex)
    return mass, gyro, stiff


@pytest.mark.parametrize("below", [3, 40])
def test_shifted_solve_finds_the_window_around_zero(below, monkeypatch):
    """omega = 0 lies ``below`` eigenvalues into the turning frame's spectrum: one window
    when few lie between, all eigenvalues first when many do."""
    spin, n = 9.0, 40
    omega_0 = np.concatenate([np.linspace(1.0, 8.0, below), np.linspace(10.0, 90.0, n - below)])
    mass, gyro, stiff = _whirling(omega_0, spin)
    full_passes = []
    real = scipy.linalg.eigvalsh
    monkeypatch.setattr(scipy.linalg, "eigvalsh",
                        lambda *a, **k: full_passes.append(1) or real(*a, **k))
    sol = eigsolve.gyroscopic(mass, _state(mass, gyro, stiff), n, 3, shifts=(0.5, -spin))
    assert sol is not None and "K indefinite" in sol.notes[0]
    assert len(full_passes) == (1 if below == 40 else 0)
    exact = np.sort(np.concatenate([-spin + omega_0, -spin - omega_0]))
    near = exact[np.argsort(np.abs(exact), kind="stable")]
    got = np.sort(sol.eigenvalues.imag)
    inside = near[np.abs(near) < sol.complete_below]
    assert len(inside) >= 3
    for w in inside:
        assert np.min(np.abs(got - w)) <= RTOL * abs(w)


def test_prefiltered_shifts_pick_the_first_definite_one():
    """Shifts proven indefinite by a Rayleigh quotient are skipped, never a definite one."""
    spin = 9.0
    omega_0 = np.array([2.0, 4.0, 12.0, 30.0])
    mass, gyro, stiff = _whirling(omega_0, spin)
    shifts = tuple(np.linspace(0.0, -15.0, 61)[1:])
    found = eigsolve._definite_shift(stiff, gyro, mass, shifts)
    # Brute force: the first sigma with K_s positive definite.
    first = next(s for s in shifts
                 if np.all(np.linalg.eigvalsh(stiff + 1j * s * gyro - s * s * mass) > 0))
    assert found is not None and found[0] == first


def test_no_shift_for_an_unstable_system():
    """Two coalesced whirl modes (flutter): no frame makes K definite, so no Hermitian solve."""
    mass = np.eye(2, dtype=complex)
    gyro = np.array([[0.0, 1.0], [-1.0, 0.0]], dtype=complex) * 0.2
    stiff = np.array([[4.0, 3.0], [3.0, -1.0]], dtype=complex)
    state = _state(mass, gyro, stiff)
    assert np.max(scipy.linalg.eigvals(state).real) > 1e-3
    assert eigsolve.gyroscopic(mass, state, 2, 1, shifts=tuple(np.linspace(-3, 3, 61))) is None


def _nonnormal(n: int, seed: int) -> tuple[np.ndarray, np.ndarray]:
    """A complex state matrix with known eigenvalues (lightly damped, two unstable)."""
    rng = np.random.default_rng(seed)
    w = 2 * math.pi * np.linspace(0.5, 400.0, n)
    sign = np.where(rng.random(n) < 0.5, 1.0, -1.0)
    lam = -2e-3 * w + 1j * w * sign
    lam[[3, 7]] += np.array([0.4, 2.0])
    x = rng.standard_normal((n, n)) + 1j * rng.standard_normal((n, n))
    return x @ np.diag(lam) @ np.linalg.inv(x), lam


@pytest.mark.parametrize("seed", [0, 1])
def test_krylov_block_solve_equals_dense(seed):
    a, lam = _nonnormal(300, seed)
    sol = eigsolve.lowest_modes(a, 150, 8, dense_limit=100)
    assert sol.solver == "arnoldi" and not sol.notes
    inside = lam[np.abs(lam) <= sol.complete_below]
    assert len(inside) >= 2 * 8 + 10
    for w in inside:
        assert np.min(np.abs(sol.eigenvalues - w)) <= 1e-9 * abs(w)
    assert np.max(sol.eigenvalues.real) == pytest.approx(np.max(lam.real), rel=1e-9)


def test_krylov_that_cannot_vouch_falls_back_to_dense(monkeypatch):
    a, lam = _nonnormal(300, 2)
    monkeypatch.setattr(eigsolve, "_KRYLOV_TOL", 0.0)  # nothing counts as converged
    sol = eigsolve.lowest_modes(a, 150, 8, dense_limit=100)
    assert sol.solver == "dense" and "dense" in sol.notes[-1]
    assert "krylov" in sol.notes[0]
    np.testing.assert_allclose(np.sort_complex(sol.eigenvalues), np.sort_complex(lam),
                               rtol=1e-8, atol=0)


def test_krylov_space_too_large_goes_dense_without_a_fallback_note():
    # 40 modes of a 300-state block: the space would be 190 vectors, more than
    # half the state, so the dense solver answers at once (and says nothing).
    a, lam = _nonnormal(300, 3)
    sol = eigsolve.lowest_modes(a, 150, 40, dense_limit=100)
    assert sol.solver == "dense" and sol.notes == ()
    np.testing.assert_allclose(np.sort_complex(sol.eigenvalues), np.sort_complex(lam),
                               rtol=1e-8, atol=0)
