"""Eigen-solution of a :class:`LinearSystem`: frequencies, damping, labelled modes.

The result class, :class:`~rotorsim.common.modes.Modes`, is the one every
method returns (MBS, FE, analytic); it lives in :mod:`rotorsim.common.modes`
and is re-exported here.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from rotorsim.analysis.linearise import LinearSystem
from rotorsim.build.names import parse_dof
from rotorsim.common.eigsolve import (
    DENSE_LIMIT,
    REAL_TOL,
    EigenSolution,
    gyroscopic,
    is_oscillatory,
    lowest_modes,
)
from rotorsim.common.labels import KINDS, ModeLabel, label_modes, symmetry_adapt
from rotorsim.common.modes import Modes

__all__ = [
    "Modes",
    "blade_dof_index",
    "eigen",
    "label_eigenpairs",
    "modes",
]


def blade_dof_index(dof_names: tuple[str, ...]) -> tuple[int, np.ndarray, list[str]]:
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


def eigen(lin: LinearSystem, n_want: int, eigen_method: str = "exact") -> EigenSolution:
    """Continuous eigenvalues [1/s] and position parts of the eigenvectors.

    Holds at least the ``n_want`` lowest oscillatory modes (see
    :func:`rotorsim.common.eigsolve.lowest_modes` for how the solver is
    chosen and what it falls back to).

    ``eigen_method="exact"``: eigenvalues of :meth:`LinearSystem.state_matrix` (for
    the transition path, the Euler step undone exactly). ``eigen_method="log"``:
    log(z)/dt of the discrete transition eigenvalues z, which carries the
    integrator's own error (frequency ~ (omega dt)^2/24; growth rates of
    gyroscopically coupled modes ~ dt, e.g. +0.029 1/s on the Princeton
    blade's elongation mode at 6 Hz with dt = 1e-5 s).
    """
    if eigen_method == "log":
        if lin.transition is None:
            raise ValueError("eigen='log' needs the transition path")
        # (T - I)/dt has T's eigenvectors and eigenvalues (z - 1)/dt near the
        # continuous ones, so the same shifts about 0 find the lowest modes.
        size = lin.transition.shape[0]
        sol = lowest_modes((lin.transition - np.eye(size)) / lin.dt, lin.n_dof, n_want)
        z = 1.0 + lin.dt * sol.eigenvalues.astype(complex)
        return dataclasses.replace(sol, eigenvalues=np.log(z) / lin.dt)
    if eigen_method != "exact":
        raise ValueError(f"eigen_method must be 'exact' or 'log', got {eigen_method!r}")
    state = lin.state_matrix()
    conservative = None
    if 2 * lin.n_dof <= DENSE_LIMIT:
        conservative = gyroscopic(lin.mass, state, lin.n_dof, n_want)
    return lowest_modes(state, lin.n_dof, n_want, conservative=conservative)


def label_eigenpairs(lin: LinearSystem, lam: np.ndarray, vec: np.ndarray
                     ) -> tuple[np.ndarray, tuple[ModeLabel, ...]]:
    """Normalised shapes and labels of eigenpairs of ``lin``.

    Parameters
    ----------
    lin : LinearSystem
        The system the eigenpairs belong to.
    lam : numpy.ndarray
        Eigenvalues [1/s], one per mode, in the order wanted.
    vec : numpy.ndarray
        Complex (m, n_dof) position parts of the eigenvectors, rows as ``lam``.

    Returns
    -------
    shapes : numpy.ndarray
        The rows re-phased (largest-energy component real positive) and
        scaled (largest component of the dominant kind 1); degenerate
        clusters of a rotor re-based onto pure nodal diameters.
    labels : tuple of ModeLabel
    """
    vec = np.array(vec, dtype=complex)
    if len(lam) == 0:
        return vec.reshape(0, lin.n_dof), ()
    k = lin.spring_stiffness
    n_blades, index, _ = blade_dof_index(lin.dof_names)
    if n_blades > 1:
        vec = symmetry_adapt(lam, vec, index, k)
    kinds = np.array(["hub" if n.startswith("hub/") else parse_dof(n).kind for n in lin.dof_names])
    energy = np.abs(vec) ** 2 * k
    kinetic = np.abs(vec) ** 2 * np.abs(np.diag(lin.mass))
    # A rigid-body mode (a free hub at n = 0) strains no spring: its shares
    # come from the kinetic energy instead, so it is labelled by what moves.
    # Rayleigh frequency below 1e-3 rad/s: FD noise on a zero eigenvalue.
    rigid = energy.sum(axis=1) <= 1e-6 * kinetic.sum(axis=1)
    energy = np.where(rigid[:, None], kinetic, energy)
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
    freqs = np.asarray(lam).imag / (2 * math.pi)
    if n_blades > 1:
        labels = label_modes(freqs, shares, vec[:, index], k[index[0]], hub_kinetic,
                             speed_hz=lin.speed_hz)
    else:
        labels = label_modes(freqs, shares, None, None, hub_kinetic, speed_hz=lin.speed_hz)
    return vec, tuple(labels)


def modes(lin: LinearSystem, n_modes: int = 20, eigen_method: str = "exact") -> Modes:
    """Eigenmodes of a linear system: the lowest ``n_modes`` oscillatory ones.

    Parameters
    ----------
    lin : LinearSystem
        From :func:`rotorsim.analysis.linearise`.
    n_modes : int
        Number of oscillatory modes to keep, by frequency (a conjugate pair
        counts once). Real eigenvalues (rigid-body, overdamped, divergent)
        never take their places: the rightmost ``n_modes`` of those found are
        kept apart, in :attr:`Modes.aperiodic_eigenvalues`.
    eigen_method : str
        ``"exact"`` or ``"log"`` (see :func:`eigen`).
    """
    if n_modes < 1:
        raise ValueError(f"n_modes must be at least 1, got {n_modes!r}")
    sol = eigen(lin, n_modes, eigen_method)
    lam, vec = sol.eigenvalues, sol.vectors
    found = np.abs(lam) <= sol.complete_below
    if eigen_method == "log":
        # Beyond omega*dt = 1 the Euler step no longer resolves the mode.
        found &= np.abs(lam.imag) * lin.dt < 1.0
    osc = found & is_oscillatory(lam)
    real = found & (np.abs(lam.imag) <= REAL_TOL * (np.abs(lam) + 1e-300))
    io = np.nonzero(osc)[0]
    io = io[np.lexsort((lam[io].real, lam[io].imag))][:n_modes]
    ir = np.nonzero(real)[0]
    ir = ir[np.argsort(-lam[ir].real, kind="stable")]
    n_real = len(ir)
    ir = ir[:n_modes]
    shapes, labels = label_eigenpairs(lin, lam[io], vec[:, io].T)
    lam_r = lam[ir].real + 0j
    shapes_r, labels_r = label_eigenpairs(lin, lam_r, vec[:, ir].T)
    n_blades, _, _ = blade_dof_index(lin.dof_names)
    return Modes(
        speed_hz=lin.speed_hz,
        method=lin.linearisation if eigen_method == "exact" else f"{lin.linearisation}-log",
        eigenvalues=lam[io],
        dof_names=lin.dof_names,
        shapes=shapes,
        labels=labels,
        n_blades=max(n_blades, 1),
        fingerprint=lin.fingerprint,
        dt=lin.dt,
        aperiodic_eigenvalues=lam_r.real.copy(),
        aperiodic_shapes=shapes_r,
        aperiodic_labels=labels_r,
        n_aperiodic=n_real,
        solver=sol.solver,
        solver_notes=sol.notes,
        weights=lin.spring_stiffness,
    )
