"""GYRBLAD-equivalent rotating-beam finite elements: blade and rotor eigenmodes.

Model
-----
Each blade is a straight Euler-Bernoulli beam of ``n_elements`` equal
elements: Hermite cubics for lag v and flap w (nodal DOFs v, v', w, w'),
linear elements for axial u and torsion alpha. The section rotations are
``(alpha, beta, gamma) = (alpha, -w', v')``. The mass is consistent and
includes the section's rotary inertia (rho*I_flap on w', rho*I_lag on v',
rho*(I_flap + I_lag) on alpha). Without a hub the blade root is clamped at
``root_offset`` from the spin axis; with a hub, every blade root is clamped
to one hub node with six springs (x, y, z, rx, ry, rz) that turn with the
rotor, the rotor plane ``shaft_offset`` above the node on a rigid massless
shaft. Blade k sits at azimuth psi_k = 2 pi k / N.

Rotating-frame terms (derivation)
---------------------------------
Everything is written in the frame spinning at Omega about z. A section of
blade k is a rigid body with centroid ``c = c0 + c1 + c2`` and orientation
``Q = Rot(phi) Rot(Rz(psi_k) theta) Rz(psi_k)`` (orders 0, 1, 2 in the
DOFs), where ``c0 = r Rz e_x + h e_z`` (r radius [m], h shaft offset),
``c1 = d + phi x c0 + Rz delta`` (d, phi: hub translation and rotation;
delta = (u, v, w)), ``c2 = phi x (phi x c0)/2 + phi x Rz delta`` plus the
foreshortening of the bent axis. Its kinetic energy is

    T = m/2 |c' + Omega e_z x c|^2 + 1/2 (Omega e_z + w_r)^T J (Omega e_z + w_r),

with J = Q J_b Q^T (J_b = diag(rho*I_p, rho*I_flap, rho*I_lag) per length)
and w_r the rotating-frame angular velocity. The quadratic part gives, with
chi = phi + Rz theta (first order), A = dc1/dq, B = dchi/dq, E the matrix of
``a^T E b = (a x b)_z`` and P = diag(1, 1, 0):

- mass   M = int m A^T A + B^T J0 B;
- Coriolis/gyroscopic  G = Omega int (-2 m A^T E A + B^T (I_zz E - J0 E - E J0) B)
  (terms c0 x c2' and e_z.chi2' are time derivatives and drop out);
- centrifugal  K_Omega = -Omega^2 int (m (A^T P A + Hess(Pc0 . c2))
  + B^T (S^T J0 S - I_zz P) B), S chi = chi x e_z.

For a single blade this is: Coriolis 2 Omega mu between u and v (``-2 Omega mu
v'`` in the u equation), gyroscopic 2 Omega rho*I_flap between alpha and beta,
softening -mu Omega^2 on u and v and -rho*I_flap Omega^2 on beta, torsion
stiffening (rho*I_lag - rho*I_flap) Omega^2 on alpha. The foreshortening
term of Hess(Pc0 . c2) integrates by parts into the geometric stiffness
``N_x (v'^2 + w'^2)/2``, ``N_x(r) = mu Omega^2 (R^2 - r^2)/2``, R = e + L,
integrated exactly (``axial_force="exact"``) or taken constant at each
element's midpoint (``"midpoint"``, GYRBLAD). The hub-rotation terms of
Hess(Pc0 . c2) integrate by parts the same way into N_x acting on the total
slopes (v' + phi_z, w' - phi_y) plus rigid-lever terms; the midpoint rule is
applied to the total slopes, which is what reproduces Table 10 to the printed
digit (applying it to the blade slopes only leaves errors up to 8e-5 Hz on
the hub-coupled ND0/ND1 modes at 6 Hz). The hub node adds its own rigid-body terms
(mass, inertia), the springs (``rotorsim.build.physics.hub_stiffness``; ``inf`` =
DOF struck out) and dampers. Blade damping is beta * K_elastic (``damping_time``). The
static axial stretch under the centrifugal load is not included (as GYRBLAD).

The first-order form ``[[0, I], [-K, -D]] z = lambda diag(I, M) z`` is solved
densely for small models and by shift-invert Arnoldi otherwise.

:func:`fe_modes` returns the modes as :class:`rotorsim.common.modes.Modes`,
the result every method shares, labelled by the same classifier
(:mod:`rotorsim.common.labels`) as the MuJoCo chain's, so that tables,
tracking and span-wise shapes work on them unchanged.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import scipy.linalg as sla
import scipy.sparse as sp
import scipy.sparse.linalg as spla
from numpy.typing import NDArray

from rotorsim.build.physics import hub_stiffness
from rotorsim.common.labels import label_modes, symmetry_adapt
from rotorsim.common.modes import Modes
from rotorsim.reference.fe_assembly import (
    AXIAL_FORCE_RULES,
    KINDS,
    NODE_DOF_KINDS,
    NODE_DOFS,
    Assembly,
    assemble,
)
from rotorsim.spec import HUB_DOFS, RotorSpec

__all__ = [
    "NODE_DOFS",
    "NODE_DOF_KINDS",
    "Extrapolation",
    "converged_blade_frequencies",
    "dominant_kinds",
    "fe_assemble",
    "fe_modes",
    "richardson",
]

_DENSE_MAX_DOFS = 60  # dense eig up to here (Arnoldi is faster above)


def _check_args(rotor: RotorSpec, speed_hz: float, n_elements: int, axial_force: str,
                n_modes: int) -> float:
    if not isinstance(rotor, RotorSpec):
        raise ValueError(f"rotor must be a RotorSpec, got {type(rotor).__name__}")
    number = (int, float, np.integer, np.floating)
    if isinstance(speed_hz, bool) or not isinstance(speed_hz, number):
        raise ValueError(f"speed_hz must be a number, got {speed_hz!r}")
    speed = float(speed_hz)
    if not math.isfinite(speed) or speed < 0:
        raise ValueError(f"speed_hz must be finite and non-negative, got {speed_hz!r}")
    for name, value in (("n_elements", n_elements), ("n_modes", n_modes)):
        if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < 1:
            raise ValueError(f"{name} must be an integer >= 1, got {value!r}")
    if axial_force not in AXIAL_FORCE_RULES:
        raise ValueError(
            f"axial_force must be one of {', '.join(AXIAL_FORCE_RULES)}, got {axial_force!r}"
        )
    return speed


def fe_assemble(rotor: RotorSpec, speed_hz: float, *, n_elements: int = 32,
                axial_force: str = "midpoint") -> Assembly:
    """Sparse matrices M, G, C, K of the rotating FE model (free DOFs only).

    Parameters
    ----------
    rotor : RotorSpec
        Rotor description.
    speed_hz : float
        Rotor speed n [Hz], >= 0.
    n_elements : int
        Elements per blade, >= 1.
    axial_force : str
        ``"midpoint"`` (GYRBLAD) or ``"exact"`` rule for N_x.

    Returns
    -------
    Assembly
        See :class:`rotorsim.reference.fe_assembly.Assembly`.
    """
    speed = _check_args(rotor, speed_hz, n_elements, axial_force, 1)
    return assemble(rotor, speed, int(n_elements), axial_force)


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
        ncv = min(2 * n, max(2 * nev + 1, 40))
        try:
            v0 = np.cos(np.arange(2 * n) * 0.7) + 1.5  # fixed start: reproducible results
            nu, z = spla.eigs(operator, k=nev, which="LM", tol=1e-13, ncv=ncv, maxiter=20 * n,
                              v0=v0)
        except spla.ArpackNoConvergence as exc:  # pragma: no cover - keep the converged ones
            nu, z = exc.eigenvalues, exc.eigenvectors
    return sigma + 1.0 / nu, z[:n]


def _solve(asm: Assembly, n_modes: int) -> tuple[NDArray[np.complex128], NDArray[np.complex128]]:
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


def fe_modes(rotor: RotorSpec, speed_hz: float, *, n_elements: int = 32,
             axial_force: str = "midpoint", n_modes: int = 20) -> Modes:
    """Lowest oscillatory eigenmodes of a rotating blade or rotor (GYRBLAD model).

    Parameters
    ----------
    rotor : RotorSpec
        Rotor: one blade clamped at ``blade.root_offset`` [m] when ``hub`` is
        None, else ``n_blades`` blades on the six-spring hub.
    speed_hz : float
        Rotor speed n [Hz] (Omega = 2 pi n), finite and >= 0.
    n_elements : int
        Finite elements per blade (>= 1).
    axial_force : str
        ``"midpoint"`` (default, GYRBLAD: N_x constant at each element's
        midpoint) or ``"exact"`` (N_x(r) integrated exactly).
    n_modes : int
        Number of modes wanted (>= 1); fewer come back if the model has fewer
        oscillatory modes.

    Returns
    -------
    Modes
        Eigenvalues [1/s] by frequency and labels (strain-energy shares per
        kind, nodal diameter, whirl); ``shapes`` over the DOFs ``hub/<x..rz>``
        (with a hub) then ``blade<k>/node<i>/<u, v, w, alpha, v', w'>``
        (nodes 1 .. n_elements), normalised to unit modal mass (q^H M q = 1)
        with the largest component real positive, degenerate clusters of a
        rotor re-based onto pure nodal diameters; ``weights``: the elastic
        stiffness diagonal (hub springs, 0 for rigid DOFs, then the blades),
        the MAC metric; ``node_x`` and ``fe_shapes``: the span-wise u, v, w,
        alpha of every blade relative to its root frame. Method
        ``fe-<n_elements>`` (``fe-<n_elements>-exact`` for the exact rule).

    Raises
    ------
    ValueError
        For a bad ``rotor``, ``speed_hz``, ``n_elements``, ``axial_force`` or
        ``n_modes``.
    """
    speed = _check_args(rotor, speed_hz, n_elements, axial_force, n_modes)
    asm = assemble(rotor, speed, int(n_elements), axial_force)
    lam, q = _solve(asm, int(n_modes))
    nm = lam.size
    shares = {kind: 0.5 * np.real(np.sum(q.conj() * (asm.elastic[kind] @ q), axis=0))
              for kind in KINDS}
    total = sum(shares.values())
    total = np.where(total > 0, total, 1.0)
    shares = {kind: v / total for kind, v in shares.items()}
    full = np.zeros((asm.n_full, nm), dtype=complex)
    full[asm.free] = q
    method = f"fe-{int(n_elements)}" + ("-exact" if axial_force == "exact" else "")
    return _labelled(rotor, speed, asm, lam, full, shares, method=method, node_x=asm.node_x)


def _span_shapes(shapes: NDArray[np.complex128], n_blades: int, n_blade_dofs: int,
                 offset: int) -> dict[str, NDArray[np.complex128]]:
    """u, v, w, alpha (m, n_blades, nodes + root) of the blade columns of ``shapes``."""
    nm = shapes.shape[0]
    nodes = shapes[:, offset:].reshape(nm, n_blades, n_blade_dofs // 6, 6)
    out = {}
    for name, col in (("u", 0), ("v", 1), ("w", 2), ("alpha", 3)):
        vals = np.zeros((nm, n_blades, n_blade_dofs // 6 + 1), dtype=complex)
        vals[:, :, 1:] = nodes[..., col]
        out[name] = vals
    return out


def _labelled(rotor: RotorSpec, speed: float, asm: Assembly, lam: NDArray[np.complex128],
              full: NDArray[np.complex128], shares: dict[str, NDArray[np.float64]], *,
              method: str, node_x: NDArray[np.float64]) -> Modes:
    """The FE eigenpairs as labelled :class:`Modes` (names, weights, labels).

    ``full`` holds the modes as columns over the full DOF vector (6 hub DOFs,
    then the blades), ``shares`` the strain-energy shares per kind.
    """
    nbd, nbl = asm.n_blade_dofs, rotor.n_blades
    hub = rotor.hub is not None
    names = [f"hub/{d}" for d in HUB_DOFS] if hub else []
    for k in range(nbl):
        names += [f"blade{k}/node{i + 1:02d}/{d}" for i in range(nbd // len(NODE_DOFS))
                  for d in NODE_DOFS]
    blades = full[6:].T
    shapes = np.hstack([full[:6].T, blades]) if hub else blades
    hub_kinetic = None
    if hub:
        q = full[asm.free]
        total = np.real(np.sum(q.conj() * (asm.mass @ q), axis=0))
        qh = np.zeros_like(q)
        hub_free = asm.free < 6
        qh[hub_free] = q[hub_free]
        hub_kinetic = np.real(np.sum(qh.conj() * (asm.mass @ qh), axis=0)) / total
    # MAC metric for tracking: elastic stiffness diagonal (hub springs, blades).
    weights = np.tile(np.asarray(asm.blade_weights, dtype=float), nbl)
    if hub:
        k_hub = np.array([0.0 if math.isinf(k) else k for k in hub_stiffness(rotor)])
        weights = np.concatenate([k_hub, weights])
    blade_vectors = None
    if nbl > 1:
        index = (6 if hub else 0) + np.arange(nbl * nbd).reshape(nbl, nbd)
        shapes = symmetry_adapt(lam, shapes, index, weights)
        blade_vectors = shapes[:, index]
    labels = label_modes(lam.imag / (2.0 * math.pi), shares, blade_vectors,
                         asm.blade_weights if nbl > 1 else None, hub_kinetic, speed_hz=speed)
    # The span-wise shapes from the final (symmetry-adapted) shapes, so that
    # both describe the same mode inside a degenerate cluster.
    fe_shapes = _span_shapes(shapes, nbl, nbd, 6 if hub else 0)
    return Modes(speed_hz=speed, method=method, eigenvalues=lam, dof_names=tuple(names),
                 shapes=shapes, labels=tuple(labels), n_blades=nbl, weights=weights,
                 node_x=node_x, fe_shapes=fe_shapes)


def _frozen(a: NDArray) -> NDArray:
    a = np.array(a)
    a.flags.writeable = False
    return a


def dominant_kinds(modes: Modes) -> list[str]:
    """Kind of the largest elastic-energy share of each mode.

    Parameters
    ----------
    modes : Modes
        Result of :func:`fe_modes`.

    Returns
    -------
    list of str
        ``"axial"``, ``"torsion"``, ``"flap"``, ``"lag"`` or ``"hub"`` per mode.
    """
    stack = np.stack([modes.shares[k] for k in KINDS])
    return [KINDS[i] for i in np.argmax(stack, axis=0)]


def _matched(modes: Modes) -> dict[tuple[str, int], float]:
    """Frequencies keyed by (dominant kind, order within that kind)."""
    out: dict[tuple[str, int], float] = {}
    count: dict[str, int] = {}
    for kind, f in zip(dominant_kinds(modes), modes.frequencies_hz, strict=True):
        count[kind] = count.get(kind, 0) + 1
        out[(kind, count[kind])] = float(f)
    return out


#: Theoretical convergence order of the frequencies per dominant kind.
_THEORY_ORDER = {"flap": 4.0, "lag": 4.0, "axial": 2.0, "torsion": 2.0, "hub": 4.0}


@dataclass(frozen=True, eq=False)
class Extrapolation:
    """Mesh-convergence study of the lowest modes (see :func:`richardson`).

    Attributes
    ----------
    elements : tuple of 3 int
        The meshes (elements per blade), each twice the previous.
    kinds : tuple of str
        Dominant energy kind of each mode.
    frequencies_hz : ndarray, (3, n_modes)
        Frequencies [Hz] on the three meshes.
    observed_order : ndarray, (n_modes,)
        log2((f1 - f2) / (f2 - f3)); NaN where the changes are not monotone
        or at round-off level (|f2 - f3| < 1e-8 f3).
    converged_hz : ndarray, (n_modes,)
        Extrapolated continuum frequencies [Hz], ascending.
    """

    elements: tuple[int, int, int]
    kinds: tuple[str, ...]
    frequencies_hz: NDArray[np.float64]
    observed_order: NDArray[np.float64]
    converged_hz: NDArray[np.float64]


def richardson(rotor: RotorSpec, speed_hz: float, n_modes: int = 17,
               elements: tuple[int, int, int] = (64, 128, 256),
               method: str = "romberg") -> Extrapolation:
    """Extrapolate the exact-rule FE frequencies to the continuum.

    The frequency error of this element family is a series in h^2: Hermite
    cubic bending converges as h^4, the linear axial and torsion elements as
    h^2, and at speed the lag modes carry an h^2 part through their Coriolis
    coupling to the axial DOF (observed orders 2 ... 4 there, 4.0 for flap,
    2.0 for torsion and elongation).

    Parameters
    ----------
    rotor : RotorSpec
        Rotor description.
    speed_hz : float
        Rotor speed n [Hz].
    n_modes : int
        Number of (lowest) modes returned.
    elements : tuple of 3 int
        Meshes (coarse, medium, fine), each twice the previous.
    method : str
        ``"romberg"`` (default): eliminate the h^2 and h^4 terms from the
        three meshes, f = (64 f3 - 20 f2 + f1)/45, right for pure and mixed
        orders; ``"observed"``: one Richardson step on the two finest meshes
        with the observed order (the theoretical order of the mode's kind
        where the observed one is undefined or outside [1, 8]).

    Returns
    -------
    Extrapolation
        Frequencies on each mesh, observed orders and the extrapolation.
    """
    if (len(elements) != 3 or min(elements) < 1 or elements[1] != 2 * elements[0]
            or elements[2] != 2 * elements[1]):
        raise ValueError(f"elements must be three meshes each doubling, got {elements!r}")
    if method not in ("romberg", "observed"):
        raise ValueError(f"method must be 'romberg' or 'observed', got {method!r}")
    runs = [_matched(fe_modes(rotor, speed_hz, n_elements=ne, axial_force="exact",
                              n_modes=n_modes + 6)) for ne in elements]
    keys = [key for key in runs[2] if key in runs[1] and key in runs[0]]
    freqs = np.array([[run[key] for key in keys] for run in runs])
    f1, f2, f3 = freqs
    d12, d23 = f1 - f2, f2 - f3
    with np.errstate(divide="ignore", invalid="ignore"):
        p_obs = np.where((d12 * d23 > 0) & (np.abs(d23) > 1e-8 * np.abs(f3)),
                         np.log2(np.abs(d12) / np.abs(d23)), np.nan)
    if method == "romberg":
        f_inf = (64.0 * f3 - 20.0 * f2 + f1) / 45.0
    else:
        theory = np.array([_THEORY_ORDER[key[0]] for key in keys])
        p = np.where((p_obs >= 1.0) & (p_obs <= 8.0), p_obs, theory)
        f_inf = f3 - d23 / (2.0**p - 1.0)
    idx = np.argsort(f_inf)[:n_modes]
    return Extrapolation(
        elements=(int(elements[0]), int(elements[1]), int(elements[2])),
        kinds=tuple(keys[i][0] for i in idx),
        frequencies_hz=_frozen(freqs[:, idx]),
        observed_order=_frozen(p_obs[idx]),
        converged_hz=_frozen(f_inf[idx]),
    )


def converged_blade_frequencies(rotor: RotorSpec, speed_hz: float,
                                n_modes: int = 17) -> NDArray[np.float64]:
    """Converged (continuum) frequency estimate [Hz] of the lowest modes.

    Exact axial-force rule on 64, 128 and 256 elements per blade, modes
    matched across meshes by dominant energy kind and order within the kind,
    h^2 and h^4 error terms eliminated (:func:`richardson`, ``"romberg"``).
    Round-off in the 256-element model limits the result to about 1e-7
    relative on the lowest modes.

    Parameters
    ----------
    rotor : RotorSpec
        Rotor description (meant for a single clamped blade; on a rotor the
        matching by kind does not separate nodal diameters).
    speed_hz : float
        Rotor speed n [Hz], >= 0.
    n_modes : int
        Number of modes returned.

    Returns
    -------
    ndarray, (n_modes,)
        Extrapolated rotating-frame frequencies [Hz], ascending.
    """
    return np.array(richardson(rotor, speed_hz, n_modes).converged_hz)
