"""Eigen-solvers for linearised rotors that always answer, or say why not.

Two questions are asked of a state matrix A (x' = A x, x = (q, v)):

- the **lowest oscillatory modes** by frequency (:func:`lowest_modes`), for
  tables and fans: shift-invert Arnoldi about a point near 0 when the system
  is large, a Hermitian solver for conservative gyroscopic systems, the dense
  solver otherwise and whenever Arnoldi fails;
- the **rightmost eigenvalues** (:func:`rightmost`), for stability: always
  from the whole spectrum (dense), because with damping the least stable
  mode need not be among the lowest by frequency, nor among those nearest 0.

Arnoldi fails on these systems in known ways: rigid or zero-frequency modes,
the speed where a rotating-frame frequency passes through zero, a shift on an
eigenvalue, degenerate clusters (identical blades at n = 0) split by the
number of wanted modes. Each attempt is therefore checked (the shift-invert
factorisation, ARPACK's convergence, that enough oscillatory modes lie
inside the radius where the result is complete), retried with another shift
and a larger subspace, and finally replaced by the dense solver.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg

from rotorsim.blas import one_blas_thread
from rotorsim.errors import EigenError

__all__ = [
    "DENSE_LIMIT",
    "GROWTH_THRESHOLD",
    "NOISE_GROWTH",
    "REAL_TOL",
    "EigenSolution",
    "gyroscopic",
    "is_oscillatory",
    "is_real",
    "lowest_modes",
    "rightmost",
]

#: Growth rate [1/s] above which a mode counts as unstable: well above the
#: finite-difference noise of neutral modes (:data:`NOISE_GROWTH`).
GROWTH_THRESHOLD = 1e-4
#: Noise floor [1/s] of neutral modes' growth rates: measured below 1e-9 1/s
#: with the exact recovery of the Euler step (docs/linearisation.md); values
#: below it are printed as 0.
NOISE_GROWTH = 1e-6
#: Up to this state size the lowest modes come from the dense solver.
DENSE_LIMIT = 700
#: |Im lambda| <= this x |lambda| counts as a real eigenvalue (no oscillation,
#: damping ratio above 1 - 5e-9). Not 0: nearly equal overdamped roots (blade
#: damping, one per high mode, all near -1/tau) come out of the solver as
#: complex pairs with |Im| / |lambda| up to 1e-7, a "frequency" of 1e-5 Hz
#: that no one could observe.
REAL_TOL = 1e-4
#: Shifts [1/s] tried in turn for shift-invert Arnoldi: off zero (a free DOF
#: has lambda = 0 exactly), off each other, and irrational-looking so that
#: none sits on an eigenvalue of a real model.
_SHIFTS = (-1.0e-3, 0.7317, -3.1416e-2)
#: Arnoldi restarts allowed per attempt before it counts as failed.
_MAX_RESTARTS = 300


@dataclass(frozen=True)
class EigenSolution:
    """Eigenpairs of a state matrix, position parts of the vectors.

    Attributes
    ----------
    eigenvalues : numpy.ndarray
        Complex eigenvalues [1/s] found (both members of conjugate pairs).
    vectors : numpy.ndarray
        Position parts (n_dof, m) of the eigenvectors, columns as eigenvalues.
    solver : str
        ``dense``, ``hermitian`` or ``arnoldi`` (what produced the answer).
    complete_below : float
        Every eigenvalue with |lambda| below this [1/s] is in the set
        (``inf`` for the dense solver).
    notes : tuple of str
        What failed on the way (retries, the fallback), for the result.
    """

    eigenvalues: np.ndarray
    vectors: np.ndarray
    solver: str
    complete_below: float
    notes: tuple[str, ...] = ()


def is_oscillatory(lam: np.ndarray) -> np.ndarray:
    """True where an eigenvalue has a frequency (Im > 0 beyond round-off).

    An eigenvalue within :data:`NOISE_GROWTH` of 0 has none, whatever its
    phase: a free DOF's double zero (a hub axis without a spring) comes out
    as a pair +-i 1e-8 rad/s, which was listed as an oscillatory mode of
    2.5e-9 Hz.
    """
    return (lam.imag > REAL_TOL * (np.abs(lam) + 1e-300)) & (np.abs(lam) > NOISE_GROWTH)


def is_real(lam: np.ndarray) -> np.ndarray:
    """True where an eigenvalue has no frequency: |Im| within round-off, or ~0 (see
    :func:`is_oscillatory`); each member of a conjugate pair counts."""
    return ~is_oscillatory(lam) & ~is_oscillatory(lam.conj())


def _dense(matrix: np.ndarray, n_dof: int, vectors: bool = True) -> EigenSolution:
    try:
        with one_blas_thread():
            if vectors:
                val, vec = scipy.linalg.eig(matrix, check_finite=False)
                vec = vec[:n_dof]
            else:
                val = scipy.linalg.eigvals(matrix, check_finite=False)
                vec = np.zeros((n_dof, 0), dtype=complex)
    except (np.linalg.LinAlgError, ValueError) as exc:
        raise EigenError(f"dense eigen-solver failed: {exc}") from None
    if not np.all(np.isfinite(val)):
        raise EigenError("dense eigen-solver returned non-finite eigenvalues "
                         "(the linearised system holds NaN or inf)")
    return EigenSolution(val, vec, "dense", float("inf"))


def _arnoldi(matrix: np.ndarray, n_dof: int, k: int, sigma: float) -> EigenSolution:
    # Imported here: ``import rotorsim`` leaves the sparse solvers out.
    import scipy.sparse.linalg

    size = matrix.shape[0]
    ncv = min(size - 1, max(2 * k + 1, k + 40))
    v0 = np.ones(size) / np.sqrt(size)  # fixed start vector: reproducible results
    with one_blas_thread():
        val, vec = scipy.sparse.linalg.eigs(matrix, k=k, sigma=sigma, which="LM", v0=v0,
                                            ncv=ncv, maxiter=_MAX_RESTARTS)
    if not np.all(np.isfinite(val)):
        raise ArithmeticError("non-finite eigenvalues")
    # ARPACK returns the k eigenvalues nearest sigma: every eigenvalue inside
    # the k-th distance is in the set; |lambda| < that distance - |sigma| is
    # then certainly inside.
    radius = float(np.max(np.abs(val - sigma))) - abs(sigma)
    return EigenSolution(val, vec[:n_dof], "arnoldi", radius)


#: Relative residual |A^-1 x - theta x| / |theta| below which a Ritz pair of
#: :func:`_krylov` counts as converged (its eigenvalues then agree with the
#: dense solver's to 1e-11 on rotor4-soft's unstable K = 1 block).
_KRYLOV_TOL = 1e-12


def _krylov(matrix: np.ndarray, n_dof: int, k: int, sigma: float, dim: int
            ) -> EigenSolution | None:
    """The converged eigenpairs nearest ``sigma`` from one shift-invert Krylov space.

    Arnoldi without restarts (full re-orthogonalisation, a dense LU of
    A - sigma I): for the state matrices of a few hundred that ARPACK takes
    80-500 ms on, 30-50 ms. Ritz pairs are taken nearest ``sigma`` first
    and up to the first one not converged; None unless ``k`` are.
    """
    size = matrix.shape[0]
    dim = min(dim, size - 1)
    dtype = np.result_type(matrix.dtype, np.complex128)
    lapack = scipy.linalg.lapack
    with one_blas_thread():
        lu, piv, info = lapack.zgetrf(matrix.astype(dtype) - sigma * np.eye(size))
        if info != 0:
            return None
        basis = np.zeros((size, dim + 1), dtype=dtype)
        hess = np.zeros((dim + 1, dim), dtype=dtype)
        # A fixed, generic start vector: reproducible, and with no symmetry
        # that could hide a mode from the space.
        start = np.random.default_rng(20261217).standard_normal(size) + 0j
        basis[:, 0] = start / np.linalg.norm(start)
        for j in range(dim):
            w, info = lapack.zgetrs(lu, piv, basis[:, j])
            done = basis[:, :j + 1]
            h = done.conj().T @ w
            w -= done @ h
            again = done.conj().T @ w  # second pass: orthogonal to round-off
            w -= done @ again
            hess[:j + 1, j] = h + again
            hess[j + 1, j] = norm = np.linalg.norm(w)
            if not norm > 0:
                return None
            basis[:, j + 1] = w / norm
        theta, y = scipy.linalg.eig(hess[:dim, :dim], check_finite=False)
    if not np.all(np.isfinite(theta)) or np.any(theta == 0):
        return None
    residual = np.abs(hess[dim, dim - 1] * y[dim - 1]) / (np.abs(theta)
                                                        * np.linalg.norm(y, axis=0))
    order = np.argsort(-np.abs(theta), kind="stable")
    converged = residual[order] <= _KRYLOV_TOL
    count = len(order) if converged.all() else int(np.argmin(converged))
    if count < k:
        return None
    keep = order[:count]
    lam = sigma + 1.0 / theta[keep]
    vec = basis[:n_dof, :dim] @ y[:, keep]
    radius = float(np.max(np.abs(lam - sigma))) - abs(sigma)
    return EigenSolution(lam, vec, "arnoldi", radius)


def lowest_modes(matrix: np.ndarray, n_dof: int, n_want: int, *,
                 conservative: EigenSolution | None = None,
                 dense_limit: int = DENSE_LIMIT) -> EigenSolution:
    """Eigenpairs holding at least the ``n_want`` lowest oscillatory modes.

    Parameters
    ----------
    matrix : numpy.ndarray
        State matrix (2 n_dof x 2 n_dof) [1/s], state (q, v).
    n_dof : int
        Number of DOFs n (the position part of the state).
    n_want : int
        Oscillatory modes wanted (each conjugate pair counts once).
    conservative : EigenSolution, optional
        An answer already found by a structure-exploiting solver (used as is).
    dense_limit : int
        Largest state size solved densely; above it and up to
        :data:`DENSE_LIMIT`, one shift-invert Krylov space (:func:`_krylov`),
        retried larger, then the dense solver.

    Returns
    -------
    EigenSolution
        All eigenvalues found; the oscillatory ones below ``complete_below``
        are complete. Raises :class:`~rotorsim.errors.EigenError` only when
        the dense solver fails too.
    """
    if conservative is not None:
        return conservative
    size = matrix.shape[0]
    k = 2 * n_want + 10
    if size <= min(dense_limit, DENSE_LIMIT) or k >= size - 2:
        return _dense(matrix, n_dof)
    notes: list[str] = []
    if size <= DENSE_LIMIT:
        dim = 2 * k + 10
        if dim >= size // 2:
            # A space of half the state buys nothing over the dense solver.
            return _dense(matrix, n_dof)
        while dim < size // 2:
            sol = _krylov(matrix, n_dof, k, _SHIFTS[0], dim)
            if sol is not None:
                lam = sol.eigenvalues
                inside = is_oscillatory(lam) & (np.abs(lam) <= sol.complete_below)
                if int(inside.sum()) >= n_want:
                    return sol
            notes.append(f"krylov (dimension {dim}) did not converge {k} eigenvalues "
                         f"with {n_want} oscillatory; retried larger")
            dim *= 2
        dense = _dense(matrix, n_dof)
        notes.append("fell back to the dense solver")
        return EigenSolution(dense.eigenvalues, dense.vectors, "dense", dense.complete_below,
                             tuple(notes))
    import scipy.sparse.linalg  # for ARPACK's exceptions; see _arnoldi

    for attempt, sigma in enumerate(_SHIFTS):
        if k >= size - 2:
            break
        try:
            sol = _arnoldi(matrix, n_dof, k, sigma)
        except (scipy.sparse.linalg.ArpackNoConvergence, scipy.sparse.linalg.ArpackError,
                RuntimeError, ArithmeticError, np.linalg.LinAlgError, ValueError) as exc:
            notes.append(f"arnoldi (k={k}, shift {sigma:g}) failed: "
                         f"{type(exc).__name__}: {str(exc).splitlines()[0][:80]}")
            k = min(2 * k, size - 3)
            continue
        lam = sol.eigenvalues
        inside = is_oscillatory(lam) & (np.abs(lam) <= sol.complete_below)
        if int(inside.sum()) >= n_want:
            return EigenSolution(lam, sol.vectors, "arnoldi", sol.complete_below,
                                 tuple(notes))
        # Real (overdamped) eigenvalues near 0 crowd the oscillatory ones out:
        # a larger subspace reaches further.
        notes.append(f"arnoldi (k={k}) found {int(inside.sum())} of {n_want} "
                     f"oscillatory modes; attempt {attempt + 2} with a larger subspace")
        k = min(2 * k, size - 3)
    dense = _dense(matrix, n_dof)
    notes.append("fell back to the dense solver")
    return EigenSolution(dense.eigenvalues, dense.vectors, "dense", dense.complete_below,
                         tuple(notes))


def rightmost(matrix: np.ndarray, n_dof: int, count: int = 1, *, vectors: bool = False
              ) -> EigenSolution:
    """The ``count`` eigenvalues of largest real part, from the whole spectrum.

    A real eigenvalue and a conjugate pair each count once (the member with
    Im >= 0 is kept). Dense on purpose: no subset ordered by frequency or by
    distance to a shift is guaranteed to hold the least stable mode of a
    damped system (overdamped modes at -1e4 ... -1e6 1/s crowd the lowest
    ones, and high-frequency modes can be the unstable ones).

    Parameters
    ----------
    matrix : numpy.ndarray
        State matrix [1/s].
    n_dof : int
        Number of DOFs (position part of the state).
    count : int
        Eigenvalues returned, rightmost first.
    vectors : bool
        Also return the position parts of their eigenvectors.
    """
    sol = _dense(matrix, n_dof, vectors=vectors)
    lam = sol.eigenvalues
    upper = lam.imag >= -REAL_TOL * (np.abs(lam) + 1e-300)
    idx = np.nonzero(upper)[0]
    # Ties (neutral modes) broken by frequency, so the choice is reproducible.
    order = idx[np.lexsort((lam[idx].imag, -lam[idx].real))][:count]
    vec = sol.vectors[:, order] if vectors else sol.vectors
    return EigenSolution(lam[order], vec, "dense", float("inf"))


#: Relative size of the symmetric part of C (damping) and the skew part of K
#: (circulatory forces) below which a system is taken as conservative
#: gyroscopic; the finite-difference noise measured is 5e-9 and 2e-8 (blade),
#: 8e-6 on K with a stiff hub.
_SYM_TOL_C, _SYM_TOL_K = 1e-7, 2e-5


def gyroscopic(mass: np.ndarray, state: np.ndarray, n: int, n_want: int,
               shifts: tuple[float, ...] = ()) -> EigenSolution | None:
    """Eigen-solution of M q'' + G q' + K q = 0 with G skew and K positive definite.

    Such a system is neutrally stable; with x = (q', q) it reads
    B x' + A x = 0, B = diag(M, K) positive definite and A = [[G, K], [-K, 0]]
    skew, so lambda = i omega with omega the real eigenvalues of the
    Hermitian pencil (i A, B): a Hermitian solver for the lowest ``n_want``
    only, about twice as fast as the general one (and its growth rates are 0,
    not noise). Returns None for any other system (damped, circulatory,
    indefinite K unless a shift below makes it definite), which then takes
    the general path.

    A complex system (one nodal diameter of a cyclic rotor: M and K
    Hermitian, G skew-Hermitian) has no conjugate pairs: its pencil has n
    negative and n positive omega (K definite keeps every one off 0), and
    the ``n_want`` + 10 nearest 0 on each side are returned, the negative
    ones as lambda = i omega with Im < 0.

    ``shifts`` [rad/s] (complex systems only): where K is indefinite (a
    soft hub above its frequency, in the rotating frame), each sigma is
    tried in turn until K_s = K + i sigma G - sigma^2 M is positive
    definite. Then q = exp(i sigma t) p turns the system into
    M p'' + (G + 2 i sigma M) p' + K_s p = 0, conservative gyroscopic with
    K_s definite: it is neutrally stable, and its eigenvalues are the
    system's less i sigma. (No such sigma exists while the system is
    unstable.)
    """
    stiff = -mass @ state[n:, :n]
    damp = -mass @ state[n:, n:]
    scale_c = np.linalg.norm(damp)
    if scale_c > 0 and np.linalg.norm(damp + damp.conj().T) > _SYM_TOL_C * scale_c:
        return None
    if np.linalg.norm(stiff - stiff.conj().T) > _SYM_TOL_K * np.linalg.norm(stiff):
        return None
    k_sym = 0.5 * (stiff + stiff.conj().T)
    m_sym = 0.5 * (mass + mass.conj().T)
    g = 0.5 * (damp - damp.conj().T)
    sigma, notes = 0.0, ()
    try:
        l_m = np.linalg.cholesky(m_sym)
    except np.linalg.LinAlgError:
        return None
    try:
        l_k = np.linalg.cholesky(k_sym)
    except np.linalg.LinAlgError:
        found = _definite_shift(k_sym, g, m_sym, shifts) if np.iscomplexobj(k_sym) else None
        if found is None:
            return None
        sigma, l_k = found
        g = g + 2j * sigma * m_sym
        notes = (f"K indefinite; K + i s G - s^2 M positive definite at s = {sigma:.6g} "
                 "rad/s: neutrally stable, solved in the frame turning at s",)
    # The standard form of the pencil with B = L L^H, L = diag(Lm, Lk):
    # L^-1 (i A) L^-H = i [[Lm^-1 G Lm^-H, F], [-F^H, 0]], F = Lm^-1 Lk, found
    # by triangular solves only; a third faster than the generalised solver
    # (LAPACK's gvx) on the 32-body blade, eigenvalues within 3e-13 of it.
    solve = scipy.linalg.solve_triangular
    g_t = solve(l_m, solve(l_m, g, lower=True).conj().T, lower=True).conj().T
    f_t = solve(l_m, l_k, lower=True)
    std = np.block([[g_t, f_t], [-f_t.conj().T, np.zeros((n, n))]])
    k = min(n_want + 10, n)
    if sigma:
        omega, vec, lo, hi = _shifted_window(std, n, k, sigma)
    else:
        lo = n - k if np.iscomplexobj(std) else n
        hi = n + k - 1
        real = None if np.iscomplexobj(std) else _real_skew_lowest(std, n, k)
        if real is not None:
            omega, vec = real
        else:
            with one_blas_thread():
                omega, vec = scipy.linalg.eigh(1j * std, subset_by_index=[lo, hi],
                                               driver="evr", check_finite=False)
    omega = omega + sigma
    # Back to the pencil's vectors x = L^-H y; their position part is Lk^-H y2.
    vec = solve(l_k.conj().T, vec[n:], lower=False)
    # Only the k nearest 0 (on each side) of the whole spectrum: complete
    # inside the nearest one left out.
    below = float("inf") if lo == 0 else float(-omega[0])
    above = float("inf") if hi == 2 * n - 1 else float(omega[-1])
    if not sigma and lo == n:
        below = above
    return EigenSolution(1j * omega, vec, "hermitian", min(below, above), notes)


#: Spare eigenvalue pairs beyond those wanted in :func:`_real_skew_lowest`:
#: the cut of the squared spectrum may split a near-degenerate pair of
#: frequencies, which only spoils the Ritz values next to it.
_SPARE_PAIRS = 2
#: Largest residual |i S x - omega x| / omega accepted from the squared
#: problem (measured 2e-12 ... 8e-12 on the 32-body blade and rotor4-soft's
#: real blocks; the complex solver's 5e-13 ... 3e-12). Above it, the
#: complex solver answers.
_SQUARED_RESIDUAL = 1e-10


def _real_skew_lowest(skew: np.ndarray, n: int, k: int
                      ) -> tuple[np.ndarray, np.ndarray] | None:
    """The ``k`` smallest positive eigenvalues of i S (S real skew, 2n x 2n), their vectors.

    i S has the eigenvalues +-omega; S^T S = -S^2 is real symmetric with
    each omega^2 twice. The eigenvectors of its smallest 2 (k + spare)
    eigenvalues span an invariant subspace of S, on which the Rayleigh-Ritz
    problem gives the pairs; a real symmetric solve of the same size costs
    half the complex Hermitian one (13 vs 27 ms on the 32-body blade).
    Squaring widens the spread of the spectrum, so each pair's residual is
    checked: None where any exceeds :data:`_SQUARED_RESIDUAL`.
    """
    pairs = min(k + _SPARE_PAIRS, n)
    with one_blas_thread():
        _, basis = scipy.linalg.eigh(skew.T @ skew, subset_by_index=[0, 2 * pairs - 1],
                                     driver="evr", check_finite=False)
        small = basis.T @ skew @ basis
        omega, vec = np.linalg.eigh(0.5j * (small - small.T))
    # Ascending: -omega_pairs ... -omega_1, omega_1 ... omega_pairs.
    omega, vec = omega[pairs:pairs + k], basis @ vec[:, pairs:pairs + k]
    residual = np.linalg.norm(1j * (skew @ vec) - vec * omega, axis=0)
    if not np.all(residual <= _SQUARED_RESIDUAL * omega):
        return None
    return omega, vec


def _shifted_window(std: np.ndarray, n: int, k: int, sigma: float
                    ) -> tuple[np.ndarray, np.ndarray, int, int]:
    """Eigenpairs of i std for the ``k`` eigenvalues on each side of -sigma, and their indices.

    omega = 0 of the system sits at -sigma in the turning frame, an unknown
    number of eigenvalues from the middle of the spectrum: one window of 3k
    from the middle, on the side of -sigma, holds it unless many
    eigenvalues lie between 0 and -sigma. Otherwise all eigenvalues are
    found first (values only) to place it.
    """
    size = 2 * n
    h = 1j * std
    if sigma > 0:
        lo_w, hi_w = max(0, n - 2 * k), min(size, n + k) - 1
    else:
        lo_w, hi_w = max(0, n - k), min(size, n + 2 * k) - 1
    with one_blas_thread():
        omega, vec = scipy.linalg.eigh(h, subset_by_index=[lo_w, hi_w], driver="evr",
                                       check_finite=False)
    mid = lo_w + int(np.searchsorted(omega, -sigma))
    lo, hi = max(0, mid - k), min(size, mid + k) - 1
    if lo >= lo_w and hi <= hi_w:
        return omega[lo - lo_w:hi - lo_w + 1], vec[:, lo - lo_w:hi - lo_w + 1], lo, hi
    with one_blas_thread():
        every = scipy.linalg.eigvalsh(h, driver="evr", check_finite=False)
        mid = int(np.searchsorted(every, -sigma))
        lo, hi = max(0, mid - k), min(size, mid + k) - 1
        omega, vec = scipy.linalg.eigh(h, subset_by_index=[lo, hi], driver="evr",
                                       check_finite=False)
    return omega, vec, lo, hi


#: Generalised eigenvectors of (K, M) whose Rayleigh quotients rule shifts
#: out in :func:`_definite_shift` before any factorisation.
_SHIFT_WITNESSES = 10


def _definite_shift(stiff: np.ndarray, gyro: np.ndarray, mass: np.ndarray,
                    shifts: tuple[float, ...]) -> tuple[float, np.ndarray] | None:
    """The first sigma of ``shifts`` with K + i sigma G - sigma^2 M definite, and its factor.

    Where the first fails, each vector x of a few lowest modes of (K, M)
    rules out every sigma with x^H K_s x = a + sigma b - sigma^2 c <= 0 (a
    proof that K_s is not definite), so only the survivors are factorised:
    an unstable block (no sigma works) cost 62 factorisations, 80 ms on
    rotor4-soft's K = 1 block, and now costs one eigen-solve of K and M.
    """
    def factor(sigma: float) -> np.ndarray | None:
        shifted = stiff + 1j * sigma * gyro - sigma * sigma * mass
        try:
            return np.linalg.cholesky(0.5 * (shifted + shifted.conj().T))
        except np.linalg.LinAlgError:
            return None

    if not shifts:
        return None
    found = factor(shifts[0])
    if found is not None:
        return float(shifts[0]), found
    n = stiff.shape[0]
    with one_blas_thread():
        _, x = scipy.linalg.eigh(0.5 * (stiff + stiff.conj().T), 0.5 * (mass + mass.conj().T),
                                 subset_by_index=[0, min(_SHIFT_WITNESSES, n) - 1],
                                 check_finite=False)
    a = np.einsum("ij,ik,kj->j", x.conj(), stiff, x).real
    b = np.einsum("ij,ik,kj->j", x.conj(), 1j * gyro, x).real
    c = np.einsum("ij,ik,kj->j", x.conj(), mass, x).real
    rest = np.asarray(shifts[1:], dtype=float)
    possible = np.all(a + rest[:, None] * b - rest[:, None] ** 2 * c > 0, axis=1)
    for sigma in rest[possible]:
        found = factor(float(sigma))
        if found is not None:
            return float(sigma), found
    return None
