"""Eigen-solution of a :class:`LinearSystem`: frequencies, damping, labelled modes.

The result class, :class:`~rotorsim.common.modes.Modes`, is the one every
method returns (MBS, FE, analytic); it lives in :mod:`rotorsim.common.modes`
and is re-exported here.

Blades are found by their joint names (:func:`blade_columns`; root hinges
``blade{k}/hinge/...`` first). Whether they are all the same is read off the
linear system (:func:`blade_differences`), so sweeps that see only the MJCF
know it too: when they differ, the labels carry no nodal diameter or whirl
(:mod:`rotorsim.common.labels`) and :attr:`Modes.solver_notes` says why.
Springless root hinges are weighted by their centrifugal stiffness
(:func:`energy_weights`).
"""

from __future__ import annotations

import dataclasses
import functools
import math

import numpy as np
import scipy.linalg

from rotorsim.analysis.cyclic import split_blocks
from rotorsim.analysis.linearise import LinearSystem
from rotorsim.blas import one_blas_thread
from rotorsim.build.names import parse_dof
from rotorsim.common.eigsolve import (
    DENSE_LIMIT,
    EigenSolution,
    gyroscopic,
    is_oscillatory,
    is_real,
    lowest_modes,
    rightmost,
)
from rotorsim.common.labels import (
    KINDS,
    SUPPORT_KIND,
    ModeLabel,
    label_modes,
    symmetry_adapt,
)
from rotorsim.common.modes import Modes
from rotorsim.errors import EigenError

__all__ = [
    "BLADES_DIFFER",
    "FROZEN_AZIMUTH",
    "Modes",
    "blade_columns",
    "blade_differences",
    "blade_dof_index",
    "energy_weights",
    "eigen",
    "label_eigenpairs",
    "modes",
    "rightmost_eigenvalues",
]


#: Start of the :attr:`Modes.solver_notes` entry of a rotor whose blades differ.
BLADES_DIFFER = "blades differ"
#: Start of the :attr:`Modes.solver_notes` entry of a rotor on a fixed-frame support.
FROZEN_AZIMUTH = "fixed-frame support"
# Relative differences of per-blade diagonals below these are noise: the
# equilibrium of identical blades is symmetric to ~1e-7 rad, which moves the
# diagonals of M, K and C by at most 2.5e-9, 6.3e-7 and 1.4e-7 (measured on
# the built-in rotors, 4 and 12 bodies, 0 - 6 Hz, both paths). The springs
# come straight from the MJCF (6 digits, the same text for equal blades).
_SPRING_RTOL = 1e-9
_MASS_RTOL = 1e-6
_LINEAR_RTOL = 1e-5


def blade_columns(dof_names: tuple[str, ...]) -> dict[int, list[int]]:
    """Columns of each blade's DOFs, hinges first, then by segment (builder order within one).

    Parameters
    ----------
    dof_names : tuple of str
        DOF names (``LinearSystem.dof_names``).

    Returns
    -------
    dict of int to list of int
        Blade index -> its columns; empty for a model without blades.
    """
    return {b: list(cols) for b, cols in _blade_columns(tuple(dof_names))}


# Cached: labelling asks for the same model's columns a dozen times per speed.
@functools.lru_cache(maxsize=64)
def _blade_columns(dof_names: tuple[str, ...]) -> tuple[tuple[int, tuple[int, ...]], ...]:
    per_blade: dict[int, list[tuple[int, int]]] = {}
    for col, name in enumerate(dof_names):
        p = parse_dof(name)
        if p.blade >= 0:
            per_blade.setdefault(p.blade, []).append((p.segment, col))
    return tuple((b, tuple(col for _, col in sorted(per_blade[b]))) for b in sorted(per_blade))


def _local(name: str) -> str:
    """A blade DOF's name without its ``blade{k}/`` prefix."""
    return name.split("/", 1)[1]


def blade_dof_index(dof_names: tuple[str, ...]) -> tuple[int, np.ndarray, list[str]]:
    """Blade count, index array (n_blades, n_blade_dofs) into the DOFs, and DOF kinds.

    See :func:`_blade_dof_index` (once per name tuple; the index array is
    read-only).
    """
    n, index, kinds = _blade_dof_index(tuple(dof_names))
    return n, index, list(kinds)


@functools.lru_cache(maxsize=32)
def _blade_dof_index(dof_names: tuple[str, ...]) -> tuple[int, np.ndarray, tuple[str, ...]]:
    """Blade count, index array (n_blades, n_blade_dofs) into the DOFs, and DOF kinds.

    The index array maps blade k's j-th DOF to its column (hinges first,
    then by segment and kind).

    Raises
    ------
    ValueError
        When the blades do not have the same joints (a hinged blade among
        hingeless ones, different body counts): no index array fits them.
    """
    cols = blade_columns(dof_names)
    if not cols:
        return 0, np.zeros((0, 0), dtype=int), ()
    rows = list(cols.values())
    first = [_local(dof_names[c]) for c in rows[0]]
    for b, r in cols.items():
        if [_local(dof_names[c]) for c in r] != first:
            raise ValueError(f"blade {b} has other joints than blade {next(iter(cols))}: "
                             "the blades have no common DOF layout")
    index = np.array(rows, dtype=int)
    index.setflags(write=False)
    kinds = tuple(parse_dof(dof_names[c]).kind for c in rows[0])
    return len(rows), index, kinds


def _linear_diagonals(lin: LinearSystem) -> tuple[np.ndarray, np.ndarray]:
    """Diagonals of the effective stiffness K and damping C [SI] of ``lin``.

    K = -M d(qacc)/dq and C = -M d(qacc)/dv hold the springs and dampers,
    the centrifugal stiffening and the gyroscopic terms (whose diagonal is
    only the dampers'); the inverse path has them directly.
    """
    if lin.stiffness is not None and lin.damping is not None:
        return np.diag(lin.stiffness).copy(), np.diag(lin.damping).copy()
    assert lin.transition is not None
    n, m = lin.n_dof, lin.mass
    dq = lin.transition[n:, :n] / lin.dt
    dv = (lin.transition[n:, n:] - np.eye(n)) / lin.dt
    # diag(M A) without forming M A.
    return -(m * dq.T).sum(axis=1), -(m * dv.T).sum(axis=1)


def energy_weights(lin: LinearSystem) -> np.ndarray:
    """Energy weight [N/m or N m/rad] of each DOF: its spring, or a hinge's effective stiffness.

    A root hinge may have no spring (an articulated blade): what holds it
    is the centrifugal field, so it is weighted by the diagonal of the
    effective stiffness (spring + centrifugal, clipped at 0). Every other
    DOF keeps its joint spring. These weights give the energy shares, the
    nodal-diameter projections and :attr:`Modes.weights` (the tracking MAC).
    """
    w = np.array(lin.spring_stiffness, dtype=float)
    hinge = np.array([parse_dof(n).hinge for n in lin.dof_names], dtype=bool)
    if hinge.any():
        k_eff, _ = _linear_diagonals(lin)
        w[hinge] = np.maximum(np.maximum(k_eff[hinge], 0.0), w[hinge])
    return w


def blade_differences(lin: LinearSystem) -> str:
    """How the blades of ``lin`` differ, or "" when they are all the same.

    Compares every blade with blade 0: the joints (by name), the joint
    springs, and the diagonals of the mass matrix, of the effective
    stiffness (springs and centrifugal stiffening: catches other offsets and
    lengths) and of the effective damping (the dampers), each to a tolerance
    above the equilibrium's asymmetry noise.

    Parameters
    ----------
    lin : LinearSystem
        The linearised rotor.

    Returns
    -------
    str
        One line naming the first difference found, e.g. ``"blade 2 differs
        from blade 0 in its joint springs (seg03/axial: 1.25e+08 vs 1e+08)"``.
    """
    cols = blade_columns(lin.dof_names)
    if len(cols) < 2:
        return ""
    names = lin.dof_names
    ref_b, ref = next(iter(cols.items()))
    ref_names = [_local(names[c]) for c in ref]
    for b, c in cols.items():
        mine = [_local(names[j]) for j in c]
        if mine != ref_names:
            extra = sorted(set(mine) ^ set(ref_names))
            what = f" ({', '.join(extra[:3])})" if extra else ""
            return f"blade {b} differs from blade {ref_b} in its joints{what}"
    m = np.diag(lin.mass)
    k_eff, c_eff = _linear_diagonals(lin)
    springs = np.asarray(lin.spring_stiffness, dtype=float)
    r = np.array(ref)
    # Scales: each DOF's own value; for the damping the critical damping
    # sqrt(K M) (or M x 1/s when the stiffness vanishes, as for a free hinge
    # at rest), so that round-off on a zero damper never counts.
    crit = np.sqrt(np.abs(k_eff[r]) * m[r]) + m[r]
    checks = (
        ("joint springs", springs, np.abs(springs[r]) + 1e-300, _SPRING_RTOL),
        ("mass matrix (inertia)", m, np.abs(m[r]) + 1e-300, _MASS_RTOL),
        ("stiffness (springs and centrifugal)", k_eff,
         np.abs(k_eff[r]) + m[r] + 1e-9 * np.max(np.abs(k_eff[r])), _LINEAR_RTOL),
        ("damping", c_eff, crit, _LINEAR_RTOL),
    )
    for what, values, scale, rtol in checks:
        for b, c in cols.items():
            dev = np.abs(values[np.array(c)] - values[r]) / scale
            j = int(np.argmax(dev))
            if dev[j] > rtol:
                return (f"blade {b} differs from blade {ref_b} in its {what} "
                        # + 0.0 prints a negative zero as 0
                        f"({ref_names[j]}: {values[c[j]] + 0.0:.6g} vs {values[r[j]] + 0.0:.6g})")
    return ""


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
    blocks = _blocks(lin)
    if blocks is not None:
        return _block_eigen(blocks, n_want, lin.speed_hz)
    state = lin.state_matrix()
    conservative = None
    if 2 * lin.n_dof <= DENSE_LIMIT:
        conservative = gyroscopic(lin.mass, state, lin.n_dof, n_want)
    return lowest_modes(state, lin.n_dof, n_want, conservative=conservative)


def _blocks(lin: LinearSystem) -> list | None:
    """The per-nodal-diameter systems of ``lin`` where it has cyclic symmetry, else None."""
    if lin.cyclic is None:
        return None
    if lin.accel_q is not None and lin.accel_v is not None:
        accel_q, accel_v = lin.accel_q, lin.accel_v
    else:
        state, n = lin.state_matrix(), lin.n_dof
        accel_q, accel_v = state[n:, :n], state[n:, n:]
    # analytic_vel with a symmetry made blades 1 ... N-1 from blade 0 by P.
    blocks, _ = split_blocks(lin.cyclic, lin.mass, accel_q, accel_v,
                             blade_columns_symmetric=lin.linearisation == "analytic_vel")
    return blocks


#: How a solution per nodal diameter announces itself in its first note.
_PER_K = "cyclic symmetry: solved per nodal diameter"


def _cyclic_note(blocks: list) -> str:
    sizes = ", ".join(f"K={b.k}: {b.basis.shape[1]}" for b in blocks)
    return f"{_PER_K} (DOFs {sizes})"


def _upper(lam: np.ndarray, vec: np.ndarray | None, complex_block: bool
           ) -> tuple[np.ndarray, np.ndarray | None]:
    """A complex block's eigenpairs as modes of the real system.

    Each eigenpair of block K is one of the rotor's; its conjugate belongs to
    N - K. Those with Im < 0 are taken as their conjugates (modes of N - K
    with Im > 0); real ones (a free hub's rigid translation, overdamped
    roots) stand for two real modes, K's and N - K's, so they are kept with
    their conjugate vectors as well.
    """
    if not complex_block:
        return lam, vec
    real = is_real(lam)
    flip = (lam.imag < 0) & ~real
    out = np.concatenate([np.where(flip, lam.conj(), lam), lam[real]])
    if vec is None:
        return out, None
    vec = np.where(flip[None, :], vec.conj(), vec)
    return out, np.hstack([vec, vec[:, real].conj()])


#: Frame speeds tried, as fractions of the rotor speed, where a block's K is
#: indefinite (see :func:`rotorsim.common.eigsolve.gyroscopic`): rotor4-soft's
#: K = 1 block is definite between 0.1 and 1.1 Omega at 2 Hz, 0.6 and 0.75
#: at 4 Hz; nearest 0.65 first, both senses.
_SHIFT_FRACTIONS = tuple(sorted((s * f for f in np.arange(0.05, 1.51, 0.05) for s in (1, -1)),
                                key=lambda x: (abs(abs(x) - 0.65), -x)))


#: Largest non-conservative (unstable, damped) block solved densely; above it one
#: Krylov space is 5-8x faster (rotor4-soft's unstable K = 1 block: 30-50 vs 230 ms).
_BLOCK_DENSE_LIMIT = 200


def _block_eigen(blocks: list, n_want: int, speed_hz: float = 0.0) -> EigenSolution:
    """Lowest modes of each nodal diameter's system, in the full DOFs, merged.

    The N nodal diameters share the ``n_want`` lowest modes (N identical
    blades: each blade mode once per K), so each block is asked for its
    share, ceil(n_want / N); the union must then hold ``n_want``
    oscillatory modes inside the bound where it is complete, else every
    block is asked again for twice as many (a soft hub's modes, or
    clustered blade modes, can fall in one K).
    """
    omega = 2.0 * math.pi * speed_hz
    shifts = tuple(omega * f for f in _SHIFT_FRACTIONS) if omega else ()
    n_diameters = sum(2 if b.complex else 1 for b in blocks)
    largest = max(b.basis.shape[1] for b in blocks)
    ask = -(-n_want // max(n_diameters, 1))
    while True:
        sol = _solve_blocks(blocks, ask, shifts)
        lam = sol.eigenvalues
        inside = is_oscillatory(lam) & (np.abs(lam) <= sol.complete_below)
        if int(inside.sum()) >= n_want or ask >= n_want or ask >= largest:
            return sol
        ask = min(2 * ask, n_want)


def _solve_blocks(blocks: list, n_want: int, shifts: tuple[float, ...]) -> EigenSolution:
    """The ``n_want`` lowest modes of each block (as :func:`lowest_modes`), merged."""
    lams, vecs, notes, used = [], [], [_cyclic_note(blocks)], []
    below = float("inf")
    for b in blocks:
        m = b.basis.shape[1]
        cons = gyroscopic(b.mass, b.state, m, n_want, shifts=shifts) \
            if 2 * m <= DENSE_LIMIT else None
        sol = lowest_modes(b.state, m, n_want, conservative=cons,
                           dense_limit=_BLOCK_DENSE_LIMIT)
        lam, vec = _upper(sol.eigenvalues, np.asarray(b.basis @ sol.vectors), b.complex)
        lams.append(lam)
        vecs.append(vec)
        # Each block is complete below its own bound; the union below the least.
        below = min(below, sol.complete_below)
        notes += [f"K={b.k}: {x}" for x in sol.notes]
        used.append(sol.solver)
    notes[0] += " with " + ", ".join(f"K={b.k}: {s}" for b, s in zip(blocks, used, strict=True))
    # One word for the whole: the least structured solver any block needed.
    solver = next(s for s in ("arnoldi", "dense", "hermitian") if s in used)
    return EigenSolution(np.concatenate(lams), np.hstack(vecs), solver, below, tuple(notes))


def rightmost_eigenvalues(lin: LinearSystem, count: int = 1) -> np.ndarray:
    """The ``count`` rightmost eigenvalues [1/s] of ``lin`` (Im >= 0), from the whole spectrum.

    Per nodal diameter where ``lin`` has cyclic symmetry (the union of each
    block's ``count`` rightmost holds the system's), else from the whole
    state matrix (:func:`rotorsim.common.eigsolve.rightmost`).
    """
    blocks = _blocks(lin)
    if blocks is None:
        return rightmost(lin.state_matrix(), lin.n_dof, count).eigenvalues
    parts = []
    for b in blocks:
        if b.complex:
            # All of a complex block's eigenvalues: no conjugate pairs to halve.
            with one_blas_thread():
                lam = scipy.linalg.eigvals(b.state, check_finite=False)
            if not np.all(np.isfinite(lam)):
                raise EigenError("dense eigen-solver returned non-finite eigenvalues for the "
                                 f"K={b.k} block (the linearised system holds NaN or inf)")
            parts.append(_upper(lam, None, True)[0])
        else:
            parts.append(rightmost(b.state, b.basis.shape[1], count).eigenvalues)
    lam = np.concatenate(parts)
    order = np.lexsort((lam.imag, -lam.real))
    return lam[order][:count]


@functools.lru_cache(maxsize=32)
def _kinds(dof_names: tuple[str, ...]) -> np.ndarray:
    """Each DOF's kind ("hub" for the hub's), read-only, once per name tuple."""
    out = np.array(["hub" if n.startswith("hub/") else parse_dof(n).kind for n in dof_names])
    out.setflags(write=False)
    return out


def _quadratic(vec: np.ndarray, matrix: np.ndarray) -> np.ndarray:
    """Re(v^H X v) of each row v of ``vec`` (a matrix product, not a 3-operand einsum)."""
    if np.iscomplexobj(matrix) or not np.iscomplexobj(vec):
        return ((vec.conj() @ matrix) * vec).sum(axis=1).real
    # Re(v^H X v) = a X a + b X b for v = a + ib and a real X: two real
    # products instead of a complex copy of X (4 MB on the 4 x 32 rotor).
    re, im = np.ascontiguousarray(vec.real), np.ascontiguousarray(vec.imag)
    return ((re @ matrix) * re).sum(axis=1) + ((im @ matrix) * im).sum(axis=1)


def label_eigenpairs(lin: LinearSystem, lam: np.ndarray, vec: np.ndarray, *,
                     identical_blades: bool | None = None, weights: np.ndarray | None = None,
                     pure: bool = False) -> tuple[np.ndarray, tuple[ModeLabel, ...]]:
    """Normalised shapes and labels of eigenpairs of ``lin``.

    Parameters
    ----------
    lin : LinearSystem
        The system the eigenpairs belong to.
    lam : numpy.ndarray
        Eigenvalues [1/s], one per mode, in the order wanted.
    vec : numpy.ndarray
        Complex (m, n_dof) position parts of the eigenvectors, rows as ``lam``.
    identical_blades : bool, optional
        Whether the blades are all the same; None finds out
        (:func:`blade_differences`). False: no symmetry adaptation, and no
        nodal diameter or whirl in the labels.
    weights : numpy.ndarray, optional
        (n_dof,) energy weights; default :func:`energy_weights`.
    pure : bool
        The vectors are pure nodal diameters (solved per K): no cluster is
        re-based (9-15 ms per speed on the 4 x 32 rotor).

    Returns
    -------
    shapes : numpy.ndarray
        The rows re-phased (largest-energy component real positive) and
        scaled (largest component of the dominant kind 1); degenerate
        clusters of a rotor of identical blades re-based onto pure nodal
        diameters.
    labels : tuple of ModeLabel
    """
    vec = np.array(vec, dtype=complex)
    if len(lam) == 0:
        return vec.reshape(0, lin.n_dof), ()
    k = energy_weights(lin) if weights is None else np.asarray(weights, dtype=float)
    if identical_blades is None:
        identical_blades = not blade_differences(lin)
    n_blades = len(blade_columns(lin.dof_names))
    symmetric = identical_blades and n_blades > 1
    index = blade_dof_index(lin.dof_names)[1] if symmetric else None
    if index is not None and not pure:
        vec = symmetry_adapt(lam, vec, index, k)
    kinds = _kinds(lin.dof_names)
    energy = np.abs(vec) ** 2 * k
    kinetic = np.abs(vec) ** 2 * np.abs(np.diag(lin.mass))
    # A rigid-body mode (a free hub at n = 0) strains no spring: its shares
    # come from the kinetic energy instead, so it is labelled by what moves.
    # Rayleigh frequency below 1e-3 rad/s: FD noise on a zero eigenvalue.
    rigid = energy.sum(axis=1) <= 1e-6 * kinetic.sum(axis=1)
    energy = np.where(rigid[:, None], kinetic, energy)
    total = energy.sum(axis=1, keepdims=True)
    total[total == 0] = 1.0
    support = kinds == SUPPORT_KIND
    # The support share exists only where the model has a support, so that
    # every other rotor's labels (and their JSON) stay as they were.
    present = KINDS + ((SUPPORT_KIND,) if support.any() else ())
    shares = {kind: (energy[:, kinds == kind].sum(axis=1) / total[:, 0]) for kind in present}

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
        t_all = _quadratic(vec, m)
        t_hub = _quadratic(vec[:, hub], m[np.ix_(hub, hub)])
        hub_kinetic = t_hub / np.where(t_all > 0, t_all, 1.0)
    extra: dict = {}
    if support.any():
        m = lin.mass
        t_all = _quadratic(vec, m)
        t_sup = _quadratic(vec[:, support], m[np.ix_(support, support)])
        axes = [parse_dof(n).axis for n, s in zip(lin.dof_names, support, strict=True) if s]
        extra = {"support_kinetic": t_sup / np.where(t_all > 0, t_all, 1.0),
                 "support_axes": [axes[int(np.argmax(e))] for e in energy[:, support]]}
    freqs = np.asarray(lam).imag / (2 * math.pi)
    if index is not None:
        labels = label_modes(freqs, shares, vec[:, index], k[index[0]], hub_kinetic,
                             speed_hz=lin.speed_hz, **extra)
    else:
        labels = label_modes(freqs, shares, None, None, hub_kinetic, speed_hz=lin.speed_hz,
                             identical_blades=n_blades < 2, **extra)
    return vec, tuple(labels)


def modes(lin: LinearSystem, n_modes: int = 20, eigen_method: str = "exact", *,
          identical_blades: bool | None = None) -> Modes:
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
    identical_blades : bool, optional
        Whether the rotor's blades are all the same (cyclic symmetry);
        None (default) finds out from ``lin`` (:func:`blade_differences`).
        When they differ, no mode gets a nodal diameter or a whirl and
        :attr:`Modes.solver_notes` says why (an entry starting with
        :data:`BLADES_DIFFER`).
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
    real = found & is_real(lam)
    io = np.nonzero(osc)[0]
    io = io[np.lexsort((lam[io].real, lam[io].imag))][:n_modes]
    ir = np.nonzero(real)[0]
    ir = ir[np.argsort(-lam[ir].real, kind="stable")]
    n_real = len(ir)
    ir = ir[:n_modes]
    n_blades = len(blade_columns(lin.dof_names))
    notes = tuple(sol.notes)
    per_k = bool(sol.notes) and sol.notes[0].startswith(_PER_K)
    if n_blades < 2:
        reason = ""
    elif identical_blades is None:
        # Solved per nodal diameter: the matrices commute with the blade-to-
        # blade turn to 1e-6, a closer check than the diagonals compared there.
        reason = "" if per_k else blade_differences(lin)
    else:
        reason = "" if identical_blades else "the caller says so"
    if reason:
        notes += (f"{BLADES_DIFFER}: {reason}; no cyclic symmetry, so no mode is given a "
                  "nodal diameter K or a whirl",)
    if n_blades > 1 and any(parse_dof(n).kind == SUPPORT_KIND for n in lin.dof_names):
        # Support DOFs in the fixed frame, blade DOFs in the rotating one: the
        # coefficients depend on the azimuth, so these are frozen-time values.
        notes += (f"{FROZEN_AZIMUTH}: the support moves in the fixed frame and the blades in "
                  "the rotating one, so these eigenvalues belong to the system frozen at one "
                  "azimuth, not to the rotor; its exponents need multiblade coordinates or "
                  "Floquet analysis (docs/ground-resonance.md)",)
    weights = energy_weights(lin)
    same = not reason
    shapes, labels = label_eigenpairs(lin, lam[io], vec[:, io].T, identical_blades=same,
                                      weights=weights, pure=per_k)
    lam_r = lam[ir].real + 0j
    shapes_r, labels_r = label_eigenpairs(lin, lam_r, vec[:, ir].T, identical_blades=same,
                                          weights=weights, pure=per_k)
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
        solver_notes=notes,
        weights=weights,
    )
