"""Eigen-solution of a :class:`LinearSystem`: frequencies, damping, labelled modes."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import scipy.linalg
import scipy.sparse.linalg

from rotorsim.analysis.classify import KINDS, ModeLabel, label_modes, symmetry_adapt
from rotorsim.analysis.linearise import LinearSystem
from rotorsim.blas import one_blas_thread
from rotorsim.build.names import parse_dof

__all__ = ["EigenvalueViews", "Modes", "blade_layout_of", "eigen", "modes"]

# Above this state size the lowest modes come from shift-invert Arnoldi.
_DENSE_LIMIT = 700


class EigenvalueViews:
    """Frequencies, growth rates and damping of an ``eigenvalues`` array.

    Shared by every modal result (MBS, FE, analytic).
    """

    eigenvalues: np.ndarray

    @property
    def frequencies_hz(self) -> np.ndarray:
        """Damped frequencies Im(lambda)/(2 pi) [Hz], rotating frame."""
        return self.eigenvalues.imag / (2.0 * math.pi)

    @property
    def growth_rates_per_s(self) -> np.ndarray:
        """Re(lambda) [1/s]; positive = unstable."""
        return self.eigenvalues.real + 0.0

    @property
    def damping_ratios(self) -> np.ndarray:
        """-Re(lambda)/|lambda| [-]."""
        mag = np.abs(self.eigenvalues)
        # + 0.0 turns the -0.0 of neutral modes into 0.0 for printing.
        return np.where(mag > 0, -self.eigenvalues.real / np.where(mag > 0, mag, 1), 0.0) + 0.0

    def __len__(self) -> int:
        return len(self.eigenvalues)


@dataclass(frozen=True)
class Modes(EigenvalueViews):
    """Eigenmodes at one rotor speed, ascending in frequency.

    Attributes
    ----------
    speed_hz : float
        Rotor speed [Hz].
    method : str
        Linearisation path (``transition`` or ``inverse``; ``fe`` for the FE).
    eigenvalues : numpy.ndarray
        Complex continuous eigenvalues lambda [1/s], one per mode (Im >= 0).
    dof_names : tuple of str
        DOF names, the columns of ``shapes``.
    shapes : numpy.ndarray
        Complex (m, n) mode shapes (positions part) by DOF [m or rad], phase
        set so the largest-energy component is real and positive, scaled so
        the largest component of the mode's own family is 1.
    labels : tuple of ModeLabel
        Family, order, nodal diameter and energy shares of each mode.
    n_blades : int
        Blade count of the rotor.
    fingerprint : str
        Fingerprint of the model.
    dt : float
        Step [s] of the differentiated Euler step (0 when none).
    """

    speed_hz: float
    method: str
    eigenvalues: np.ndarray
    dof_names: tuple[str, ...]
    shapes: np.ndarray
    labels: tuple[ModeLabel, ...]
    n_blades: int
    fingerprint: str
    dt: float = 0.0
    extra: dict[str, Any] = field(default_factory=dict, compare=False)

    def shape(self, i: int) -> dict[str, complex]:
        """Mode ``i`` as {DOF name: complex amplitude}."""
        return dict(zip(self.dof_names, self.shapes[i].tolist(), strict=True))

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready summary (no shapes)."""
        out = []
        for i, lab in enumerate(self.labels):
            out.append({
                "frequency_hz": float(self.frequencies_hz[i]),
                "growth_rate_per_s": float(self.growth_rates_per_s[i]),
                "damping_ratio": float(self.damping_ratios[i]),
                "family": lab.family,
                "order": lab.order,
                "nodal_diameter": lab.nodal_diameter,
                "whirl": lab.whirl,
                "shares": {k: round(v, 6) for k, v in lab.shares.items()},
            })
        return {"speed_hz": self.speed_hz, "method": self.method, "modes": out}

    def table(self) -> str:
        """Readable fixed-width table of the modes."""
        rotor = self.n_blades > 1
        head = f"{'#':>3}  {'family':<10} {'order':>5} " + (f"{'K':>3} {'whirl':<5} "
                                                             if rotor else "")
        head += f"{'freq [Hz]':>12} {'damping':>10} {'growth [1/s]':>13}  shares"
        lines = [head, "-" * len(head)]
        for i, lab in enumerate(self.labels):
            nd = "-" if lab.nodal_diameter is None else str(lab.nodal_diameter)
            wh = {"progressive": "prog", "regressive": "regr"}.get(lab.whirl or "", "")
            k = f"{nd:>3} {wh:<5} " if rotor else ""
            sh = " ".join(f"{n[:3]}={v:.2f}" for n, v in lab.shares.items() if v >= 0.005)
            lines.append(
                f"{i + 1:>3}  {lab.family:<10} {lab.order:>5} {k}{self.frequencies_hz[i]:>12.4f} "
                f"{self.damping_ratios[i]:>10.2e} {self.growth_rates_per_s[i]:>13.3e}  {sh}"
            )
        return "\n".join(lines)

    def plot(self, ax: Any = None) -> Any:
        """Bar chart of frequencies coloured by family (see :mod:`rotorsim.plotting`)."""
        from rotorsim.plotting.modes import plot_modes

        return plot_modes(self, ax=ax)

    def plot_shape(self, rotor: Any, i: int, ax: Any = None) -> Any:
        """Span-wise u, v, w, alpha of mode ``i`` per blade (:mod:`rotorsim.plotting.shapes`).

        ``rotor`` (the :class:`~rotorsim.spec.RotorSpec`) supplies the geometry.
        """
        from rotorsim.plotting.shapes import plot_mode_shape

        return plot_mode_shape(rotor, self, i, ax=ax)


def blade_layout_of(dof_names: tuple[str, ...]) -> tuple[int, np.ndarray, list[str]]:
    """Blade count, index array (n_blades, n_blade_dofs) into the DOFs, and DOF kinds.

    Every blade has the same DOF layout (same builder), ordered by segment
    and kind; the index array maps blade k's j-th DOF to its column.
    """
    per_blade: dict[int, list[tuple[int, int, str]]] = {}
    for col, name in enumerate(dof_names):
        p = parse_dof(name)
        if p.blade >= 0:
            per_blade.setdefault(p.blade, []).append((p.segment, col, p.kind))
    if not per_blade:
        return 0, np.zeros((0, 0), dtype=int), []
    blades = sorted(per_blade)
    rows = [sorted(per_blade[b]) for b in blades]
    index = np.array([[col for _, col, _ in r] for r in rows], dtype=int)
    kinds = [kind for _, _, kind in rows[0]]
    return len(blades), index, kinds


def _eig(matrix: np.ndarray, n_dof: int, n_want: int, sigma: float
         ) -> tuple[np.ndarray, np.ndarray]:
    size = matrix.shape[0]
    # One BLAS thread: identical results whatever the machine's thread count,
    # and multi-threaded OpenBLAS on a busy 2-core machine was measured 80x
    # slower on these sizes (3.7 s instead of 48 ms for a 256 x 256 eig).
    with one_blas_thread():
        if size <= _DENSE_LIMIT or 2 * n_want + 10 >= size - 2:
            val, vec = scipy.linalg.eig(matrix, check_finite=False)
        else:
            # Only the lowest modes are wanted: shift-invert Arnoldi about
            # sigma, from a fixed start vector so results are reproducible.
            v0 = np.ones(size) / np.sqrt(size)
            val, vec = scipy.sparse.linalg.eigs(matrix, k=2 * n_want + 10, sigma=sigma,
                                                which="LM", v0=v0)
    return val, vec[:n_dof]


def eigen(lin: LinearSystem, n_want: int, how: str = "exact") -> tuple[np.ndarray, np.ndarray]:
    """Continuous eigenvalues [1/s] and position parts of the eigenvectors.

    ``how="exact"``: eigenvalues of :meth:`LinearSystem.state_matrix` (for
    the transition path, the Euler step undone exactly). ``how="log"``:
    log(z)/dt of the discrete transition eigenvalues z, which carries the
    integrator's own error (frequency ~ (omega dt)^2/24; growth rates of
    gyroscopically coupled modes ~ dt, e.g. +0.029 1/s on the Princeton
    blade's elongation mode at 6 Hz with dt = 1e-5 s).
    """
    if how == "log":
        if lin.transition is None:
            raise ValueError("eigen='log' needs the transition path")
        z, vec = _eig(lin.transition, lin.n_dof, n_want, 1.0)
        return np.log(z.astype(complex)) / lin.dt, vec
    if how != "exact":
        raise ValueError(f"eigen must be 'exact' or 'log', got {how!r}")
    state = lin.state_matrix()
    if 2 * lin.n_dof <= _DENSE_LIMIT:
        conservative = _gyroscopic_eig(lin.mass, state, lin.n_dof, n_want)
        if conservative is not None:
            return conservative
    # sigma slightly off zero: a free (unsprung) DOF has lambda = 0 exactly.
    return _eig(state, lin.n_dof, n_want, 1e-3)


#: Relative size of the symmetric part of C (damping) and the skew part of K
#: (circulatory forces) below which a system is taken as conservative
#: gyroscopic; the finite-difference noise measured is 5e-9 and 2e-8 (blade),
#: 8e-6 on K with a stiff hub.
_SYM_TOL_C, _SYM_TOL_K = 1e-7, 2e-5


def _gyroscopic_eig(mass: np.ndarray, state: np.ndarray, n: int, n_want: int
                    ) -> tuple[np.ndarray, np.ndarray] | None:
    """Eigen-solution of M q'' + G q' + K q = 0 with G skew and K positive definite.

    Such a system is neutrally stable; with x = (q', q) it reads
    B x' + A x = 0, B = diag(M, K) positive definite and A = [[G, K], [-K, 0]]
    skew, so lambda = i omega with omega the real eigenvalues of the
    Hermitian pencil (i A, B): a Hermitian solver for the lowest ``n_want``
    only, about twice as fast as the general one (and its growth rates are 0,
    not noise). Returns None for any other system (damped, circulatory,
    indefinite K: gyroscopically stabilised or unstable), which then takes
    the general path.
    """
    stiff = -mass @ state[n:, :n]
    damp = -mass @ state[n:, n:]
    scale_c = np.linalg.norm(damp)
    if scale_c > 0 and np.linalg.norm(damp + damp.T) > _SYM_TOL_C * scale_c:
        return None
    if np.linalg.norm(stiff - stiff.T) > _SYM_TOL_K * np.linalg.norm(stiff):
        return None
    k_sym = 0.5 * (stiff + stiff.T)
    try:
        np.linalg.cholesky(k_sym)
    except np.linalg.LinAlgError:
        return None
    g = 0.5 * (damp - damp.T)
    zero = np.zeros((n, n))
    a = np.block([[g, k_sym], [-k_sym, zero]])
    b = np.block([[0.5 * (mass + mass.T), zero], [zero, k_sym]])
    k = min(n_want + 10, n)
    with one_blas_thread():
        omega, vec = scipy.linalg.eigh(1j * a, b, subset_by_index=[n, n + k - 1],
                                       driver="gvx", check_finite=False)
    return 1j * omega, vec[n:]


def modes(lin: LinearSystem, n_modes: int = 20, eigen_method: str = "exact") -> Modes:
    """Eigenmodes of a linear system, lowest ``n_modes`` by frequency.

    Parameters
    ----------
    lin : LinearSystem
        From :func:`rotorsim.analysis.linearise`.
    n_modes : int
        Number of modes to keep (oscillatory modes counted once; real
        eigenvalues count as modes of zero frequency).
    """
    if n_modes < 1:
        raise ValueError(f"n_modes must be at least 1, got {n_modes!r}")
    lam, vec = eigen(lin, n_modes, eigen_method)
    scale = np.abs(lam) + 1e-12
    keep = (lam.imag > 1e-9 * scale) | (np.abs(lam.imag) <= 1e-9 * scale)
    if eigen_method == "log":
        # Beyond omega*dt = 1 the Euler step no longer resolves the mode.
        keep &= np.abs(lam.imag) * lin.dt < 1.0
    lam, vec = lam[keep], vec[:, keep]
    lam = np.where(np.abs(lam.imag) <= 1e-9 * (np.abs(lam) + 1e-12), lam.real + 0j, lam)
    order = np.lexsort((lam.real, lam.imag))[:n_modes]
    lam, vec = lam[order], vec[:, order].T.copy()

    k = lin.spring_stiffness
    n_blades, index, _ = blade_layout_of(lin.dof_names)
    if n_blades > 1:
        vec = symmetry_adapt(lam, vec, index, k)
    kinds = np.array(["hub" if n.startswith("hub/") else parse_dof(n).kind for n in lin.dof_names])
    energy = np.abs(vec) ** 2 * k
    total = energy.sum(axis=1, keepdims=True)
    total[total == 0] = 1.0
    shares = {kind: (energy[:, kinds == kind].sum(axis=1) / total[:, 0]) for kind in KINDS}

    # Phase: the largest-energy component real positive; scale: largest
    # component of the mode's dominant kind is 1.
    for i in range(len(lam)):
        j = int(np.argmax(energy[i]))
        dom = kinds[j]
        ph = vec[i, j] / abs(vec[i, j]) if vec[i, j] != 0 else 1.0
        mag = np.max(np.abs(vec[i, kinds == dom]))
        vec[i] = vec[i] / (ph * (mag if mag > 0 else 1.0))

    hub = kinds == "hub"
    hub_kinetic = None
    if hub.any():
        m = lin.mass
        t_all = np.einsum("md,de,me->m", vec.conj(), m, vec).real
        t_hub = np.einsum("md,de,me->m", vec[:, hub].conj(), m[np.ix_(hub, hub)], vec[:, hub]).real
        hub_kinetic = t_hub / np.where(t_all > 0, t_all, 1.0)
    if n_blades > 1:
        bv = vec[:, index]
        labels = label_modes(lam.imag / (2 * math.pi), shares, bv, k[index[0]], hub_kinetic)
    else:
        labels = label_modes(lam.imag / (2 * math.pi), shares, None, None, hub_kinetic)
    return Modes(
        speed_hz=lin.speed_hz,
        method=lin.method if eigen_method == "exact" else f"{lin.method}-log",
        eigenvalues=lam,
        dof_names=lin.dof_names,
        shapes=vec,
        labels=tuple(labels),
        n_blades=max(n_blades, 1),
        fingerprint=lin.fingerprint,
        dt=lin.dt,
        extra={"weights": k},
    )
