"""Eigen-solver of the rotating-beam FE (:mod:`rotorsim.reference.beam_fe`).

The first-order form ``[[0, I], [-K, -D]] z = lambda diag(I, M) z`` is
solved densely for small models and by shift-invert Arnoldi otherwise; the
oscillatory modes come back by frequency, normalised to unit modal mass
with the largest component real positive.
"""

from __future__ import annotations

import numpy as np
import scipy.linalg as sla
import scipy.sparse as sp
import scipy.sparse.linalg as spla
from numpy.typing import NDArray

from rotorsim.reference.fe_assembly import Assembly

__all__ = ["solve"]

_DENSE_MAX_DOFS = 60  # dense eig up to here (Arnoldi is faster above)


def _first_order(asm: Assembly) -> tuple[sp.csc_matrix, sp.csc_matrix, sp.csc_matrix]:
    return asm.mass, (asm.gyro + asm.damping).tocsc(), asm.stiffness


def _factor_shifted(m: sp.csc_matrix, d: sp.csc_matrix, k: sp.csc_matrix
                    ) -> tuple[float, spla.SuperLU]:
    """LU of K + sigma D + sigma^2 M for the first real shift sigma [1/s] that works."""
    for sigma in (0.0, -1.0, -7.3):
        try:
            return sigma, spla.splu((k + sigma * d + sigma**2 * m).tocsc())
        except RuntimeError:
            continue
    raise np.linalg.LinAlgError("the stiffness matrix is singular at every shift tried")


def arnoldi_basis(nev: int, size: int) -> int:
    """Arnoldi basis size for ``nev`` eigenvalues of an operator of order ``size``.

    ARPACK's minimum, 2 nev + 1, stalled on some spectra: the tapered blade at
    96 elements took 19 000-23 000 products (17-30 s) for nev = 22 and 28, but 74
    for 36. With 3 nev + 1 each takes about a hundred (``bench/bench_fe_solve.py``).
    """
    return min(size, max(3 * nev + 1, 40))


def _eig_shift_invert(m: sp.csc_matrix, d: sp.csc_matrix, k: sp.csc_matrix,
                      n_wanted: int | None
                      ) -> tuple[NDArray[np.complex128], NDArray[np.complex128]]:
    """Eigenpairs of the first-order form via T = (A - sigma B)^-1 B.

    With A = [[0, I], [-K, -D]], B = diag(I, M), z = [q, lambda q]:
    T [c; e] = [a; c + sigma a], a = -(K + sigma D + sigma^2 M)^-1 (M e + (D + sigma M) c),
    and lambda = sigma + 1/nu. ``n_wanted=None``: all (dense), else Arnoldi.
    """
    n = m.shape[0]
    sigma, lu = _factor_shifted(m, d, k)
    dsm = (d + sigma * m).tocsc()
    if n_wanted is None:
        top = -lu.solve(np.hstack([dsm.toarray(), m.toarray()]))
        t = np.vstack([top, np.hstack([np.eye(n), np.zeros((n, n))]) + sigma * top])
        nu, z = sla.eig(t)
        ok = np.abs(nu) > 0
        nu, z = nu[ok], z[:, ok]
    else:

        def op(x: NDArray[np.float64]) -> NDArray[np.float64]:
            x = np.asarray(x).ravel()
            c = x[:n]
            a = -lu.solve(m @ x[n:] + dsm @ c)
            return np.concatenate([a, c + sigma * a])

        operator = spla.LinearOperator((2 * n, 2 * n), matvec=op, dtype=np.float64)
        nev = min(n_wanted, 2 * n - 2)
        ncv = arnoldi_basis(nev, 2 * n)
        try:
            v0 = np.cos(np.arange(2 * n) * 0.7) + 1.5  # fixed start: reproducible results
            nu, z = spla.eigs(operator, k=nev, which="LM", tol=1e-13, ncv=ncv, maxiter=20 * n,
                              v0=v0)
        except spla.ArpackNoConvergence as exc:  # pragma: no cover - keep the converged ones
            nu, z = exc.eigenvalues, exc.eigenvectors
    return sigma + 1.0 / nu, z[:n]


def solve(asm: Assembly, n_modes: int) -> tuple[NDArray[np.complex128], NDArray[np.complex128]]:
    """Lowest ``n_modes`` oscillatory eigenpairs (lambda [1/s], q on the free DOFs)."""
    m, d, k = _first_order(asm)
    n = m.shape[0]
    want = 2 * n_modes + 8
    if n <= _DENSE_MAX_DOFS or want >= 2 * n - 2:
        lam, q = _eig_shift_invert(m, d, k, None)
    else:
        while True:
            lam, q = _eig_shift_invert(m, d, k, want)
            scale = max(np.max(np.abs(lam)), 1.0)
            if np.count_nonzero(lam.imag > 1e-9 * scale) > n_modes or want >= 2 * n - 2:
                break
            want = min(2 * want, 2 * n - 2)
    scale = max(np.max(np.abs(lam)), 1.0)
    keep = np.flatnonzero(lam.imag > 1e-9 * scale)
    order = keep[np.argsort(lam.imag[keep], kind="stable")][:n_modes]
    lam, q = lam[order], q[:, order]
    # normalise: unit modal mass, largest component real positive
    mq = m @ q
    q = q / np.sqrt(np.real(np.sum(q.conj() * mq, axis=0)))
    big = q[np.argmax(np.abs(q), axis=0), np.arange(q.shape[1])]
    return lam, q * (np.abs(big) / big)
