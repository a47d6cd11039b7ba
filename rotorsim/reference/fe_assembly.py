"""Matrix assembly of the rotating-beam finite-element model (see :mod:`.beam_fe`).

The model and the derivation of its rotating-frame terms are described in
the docstring of :mod:`rotorsim.reference.beam_fe`; this module only builds
the sparse matrices.

Degrees of freedom
------------------
Global vector, before the rigid hub DOFs are struck out:

- 6 hub DOFs ``x, y, z, rx, ry, rz`` (translations [m] and small rotation
  vector [rad] of the hub node, in the rotating hub frame);
- per blade ``k`` (``k = 0 .. n_blades-1``), per node ``i = 1 .. n_elements``
  (node 0, the root, is clamped to the hub) six DOFs, :data:`NODE_DOFS`:
  ``u, v, w`` [m], ``alpha`` [rad], ``v' = dv/dx`` [-], ``w' = dw/dx`` [-],
  all in the blade's own frame (x radial, y lag, z flap).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp
from numpy.typing import NDArray

from rotorsim.build.physics import hub_stiffness
from rotorsim.reference.fe_kinematics import _E, _EZ, _P, _S, skew
from rotorsim.spec import RotorSpec

__all__ = [
    "AXIAL_FORCE_RULES",
    "KINDS",
    "NODE_DOFS",
    "NODE_DOF_KINDS",
    "Assembly",
    "assemble",
    "held_node_dofs",
    "section_terms",
]

#: DOFs of one blade node, in their order inside the blade DOF vector.
NODE_DOFS: tuple[str, ...] = ("u", "v", "w", "alpha", "vp", "wp")
#: Elastic-energy kind of each node DOF.
NODE_DOF_KINDS: tuple[str, ...] = ("axial", "lag", "flap", "torsion", "lag", "flap")
#: Kinds of the elastic strain energy (the keys of the energy shares).
KINDS: tuple[str, ...] = ("axial", "torsion", "flap", "lag", "hub")
#: Rules for the centrifugal axial force in the geometric stiffness.
AXIAL_FORCE_RULES: tuple[str, ...] = ("midpoint", "exact")


def held_node_dofs(dofs: tuple[str, ...], size: int) -> NDArray[np.bool_]:
    """(size,) True at the node DOFs held at zero, for a blade with ``blade.dofs`` = ``dofs``.

    ``size`` DOFs of consecutive nodes, each in :data:`NODE_DOFS` order. The
    chain has no joint of a kind left out of ``dofs`` (it is rigid in that
    kind); the FE strikes that kind's node DOFs to match (lag: v and v',
    flap: w and w', axial: u, torsion: alpha).
    """
    gone = [i for i, kind in enumerate(NODE_DOF_KINDS) if kind not in dofs]
    return np.isin(np.arange(size) % len(NODE_DOFS), gone)

_N_GAUSS = 5


@dataclass(frozen=True)
class Assembly:
    """Sparse matrices of the linearised rotor, restricted to the free DOFs.

    Equation of motion ``M q'' + (G + C) q' + K q = 0`` in the rotating frame.

    Attributes
    ----------
    mass : scipy.sparse.csc_matrix
        Consistent mass matrix M [kg, kg m, kg m^2].
    gyro : scipy.sparse.csc_matrix
        Skew-symmetric Coriolis/gyroscopic matrix G [kg/s ...].
    damping : scipy.sparse.csc_matrix
        Viscous damping C: hub dampers plus beta * K_elastic of the blades.
    stiffness : scipy.sparse.csc_matrix
        Total stiffness K: elastic + hub springs + geometric (N_x) +
        centrifugal (rotating-frame) terms [N/m ...].
    elastic : dict of str to scipy.sparse.csc_matrix
        Elastic stiffness split by kind (:data:`KINDS`); their sum is the
        elastic part of K.
    free : ndarray of int
        Indices into the full DOF vector (6 hub DOFs, then the blades) of the
        DOFs kept (rigid hub DOFs struck out).
    n_full : int
        Length of the full DOF vector.
    n_blade_dofs : int
        DOFs per blade (6 * n_elements).
    node_x : ndarray
        Radial positions [m] of the blade nodes, root included.
    blade_weights : ndarray
        Diagonal of the elastic stiffness of one blade, (n_blade_dofs,).
    dof_names : tuple of str
        Names of the full DOF vector (general path; empty on the GYRBLAD
        path, whose layout is fixed).
    blade_slices : tuple of (int, int)
        Each blade's range in the full DOF vector (general path).
    span_maps : tuple of ndarray
        Per blade, (4, n_nodes, n_dofs): its DOFs to the span-wise u, v, w,
        alpha at ``blade_node_x`` (general path).
    blade_node_x : tuple of ndarray
        Per blade, the radii [m] of the span-wise points (general path).
    weights_full : ndarray or None
        Energy weights of all blade DOFs, blades in order (general path).
    """

    mass: sp.csc_matrix
    gyro: sp.csc_matrix
    damping: sp.csc_matrix
    stiffness: sp.csc_matrix
    elastic: dict[str, sp.csc_matrix]
    free: NDArray[np.int64]
    n_full: int
    n_blade_dofs: int
    node_x: NDArray[np.float64]
    blade_weights: NDArray[np.float64]
    dof_names: tuple[str, ...] = ()
    blade_slices: tuple[tuple[int, int], ...] = ()
    span_maps: tuple[NDArray[np.float64], ...] = ()
    blade_node_x: tuple[NDArray[np.float64], ...] = ()
    weights_full: NDArray[np.float64] | None = None


def _shape_functions(h: float) -> dict[str, NDArray[np.float64]]:
    """Element interpolation at the Gauss points of an element of length h [m].

    Returns arrays (n_gauss, 12) (or (n_gauss, 3, 12) for the vectors) over
    the element DOFs ``[u, v, w, alpha, v', w']`` of its two nodes.
    """
    xg, wg = np.polynomial.legendre.leggauss(_N_GAUSS)
    xi = 0.5 * (xg + 1.0)
    one = np.ones_like(xi)
    lin = np.stack([1.0 - xi, xi], axis=1)
    dlin = np.stack([-one, one], axis=1) / h
    herm = np.stack(
        [1 - 3 * xi**2 + 2 * xi**3, h * (xi - 2 * xi**2 + xi**3), 3 * xi**2 - 2 * xi**3,
         h * (xi**3 - xi**2)], axis=1)
    dherm = np.stack(
        [(-6 * xi + 6 * xi**2) / h, 1 - 4 * xi + 3 * xi**2, (6 * xi - 6 * xi**2) / h,
         3 * xi**2 - 2 * xi], axis=1)
    ddherm = np.stack(
        [(-6 + 12 * xi) / h**2, (-4 + 6 * xi) / h, (6 - 12 * xi) / h**2, (6 * xi - 2) / h],
        axis=1)
    ng = xi.size

    def place(vals: NDArray[np.float64], dofs: tuple[int, ...]) -> NDArray[np.float64]:
        out = np.zeros((ng, 12))
        for j, d in enumerate(dofs):
            out[:, d] = vals[:, j]
        return out

    u_dofs, a_dofs = (0, 6), (3, 9)
    v_dofs, w_dofs = (1, 4, 7, 10), (2, 5, 8, 11)
    sf = {
        "xi": xi,
        "w": 0.5 * wg * h,
        "u": place(lin, u_dofs),
        "du": place(dlin, u_dofs),
        "a": place(lin, a_dofs),
        "da": place(dlin, a_dofs),
        "v": place(herm, v_dofs),
        "dv": place(dherm, v_dofs),
        "ddv": place(ddherm, v_dofs),
        "w_": place(herm, w_dofs),
        "dw": place(dherm, w_dofs),
        "ddw": place(ddherm, w_dofs),
    }
    sf["disp"] = np.stack([sf["u"], sf["v"], sf["w_"]], axis=1)  # (u, v, w)
    sf["rot"] = np.stack([sf["a"], -sf["dw"], sf["dv"]], axis=1)  # (alpha, beta, gamma)
    return sf


def _rz(psi: float) -> NDArray[np.float64]:
    c, s = math.cos(psi), math.sin(psi)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def section_terms(
    mass: float,
    inertia: NDArray[np.float64],
    psi: float,
    radius: NDArray[np.float64],
    height: float,
    omega: float,
) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """Rotating-frame quadratic forms of rigid sections, per unit of their mass measure.

    The section DOFs are ``[d, phi, delta, theta]`` (12): hub translation
    d [m] and rotation phi [rad] (rotating hub axes), then the section's
    displacement delta = (u, v, w) [m] and rotation theta = (alpha, beta,
    gamma) [rad] in the frame of a blade at azimuth ``psi``.

    Parameters
    ----------
    mass : float
        Mass of the section [kg] (or per length [kg/m]).
    inertia : ndarray (3, 3)
        Principal inertia of the section in the blade frame [kg m^2] (or per
        length [kg m]); its z axis must stay a principal axis.
    psi : float
        Blade azimuth [rad].
    radius : ndarray
        Radii r [m] of the sections (any shape); r = 0 with height 0 is the
        hub node itself.
    height : float
        Height h [m] of the rotor plane above the hub node.
    omega : float
        Rotor speed Omega [rad/s].

    Returns
    -------
    m, g, k : ndarray (radius.shape + (12, 12))
        Mass, gyroscopic (skew) and centrifugal stiffness contributions:
        ``M q'' + G q' + K q`` from the kinetic energy of the sections.
    """
    radius = np.asarray(radius, dtype=float)
    rz = _rz(psi)
    j0 = rz @ inertia @ rz.T
    i_zz = j0[2, 2]
    rho = radius[..., None] * rz[:, 0]  # in-plane position vector
    c0 = rho + height * _EZ
    shape = radius.shape
    a = np.zeros(shape + (3, 12))
    a[..., :3] = np.eye(3)
    a[..., 3:6] = -skew(c0)
    a[..., 6:9] = rz
    b = np.zeros(shape + (3, 12))
    b[..., 3:6] = np.eye(3)
    b[..., 9:12] = rz
    # Hessian of (P c0) . c2, c2 = phi x (phi x c0)/2 + phi x (Rz delta)
    hc = np.zeros(shape + (12, 12))
    r2 = np.sum(rho * c0, axis=-1)
    hc[..., 3:6, 3:6] = 0.5 * (rho[..., :, None] * c0[..., None, :]
                               + c0[..., :, None] * rho[..., None, :])
    hc[..., 3:6, 3:6] -= r2[..., None, None] * np.eye(3)
    cross = -skew(rho) @ rz
    hc[..., 3:6, 6:9] = cross
    hc[..., 6:9, 3:6] = np.swapaxes(cross, -1, -2)

    def form(x: NDArray[np.float64], mid: NDArray[np.float64]) -> NDArray[np.float64]:
        return np.einsum("...ki,kl,...lj->...ij", x, mid, x)

    m = mass * form(a, np.eye(3)) + form(b, j0)
    g = omega * (mass * form(a, -2.0 * _E) + form(b, i_zz * _E - j0 @ _E - _E @ j0))
    k = -(omega**2) * (mass * (form(a, _P) + hc) + form(b, _S.T @ j0 @ _S - i_zz * _P))
    return m, g, k


def assemble(rotor: RotorSpec, speed_hz: float, n_elements: int, axial_force: str) -> Assembly:
    """Assemble the linearised rotating-frame matrices of a rotor.

    Parameters
    ----------
    rotor : RotorSpec
        Rotor description (blade section, length, root offset, hub).
    speed_hz : float
        Rotor speed n [Hz]; Omega = 2 pi n [rad/s].
    n_elements : int
        Finite elements per blade.
    axial_force : str
        ``"midpoint"`` or ``"exact"`` rule for N_x in the geometric stiffness.

    Returns
    -------
    Assembly
        The sparse matrices on the free DOFs.
    """
    blade, hub = rotor.blade, rotor.hub
    sec = blade.section
    mu = sec.mass_per_length
    omega = 2.0 * math.pi * speed_hz
    ne = n_elements
    h = blade.length / ne
    r_tip = blade.root_offset + blade.length
    height = hub.shaft_offset if hub is not None else 0.0
    nb_dofs = 6 * ne
    n_full = 6 + rotor.n_blades * nb_dofs
    sf = _shape_functions(h)
    ng = sf["xi"].size
    x_left = blade.root_offset + h * np.arange(ne)
    r_g = x_left[:, None] + h * sf["xi"][None, :]  # (ne, ng) radii of the Gauss points [m]
    wt = np.broadcast_to(sf["w"], (ne, ng))

    def quad(a: NDArray[np.float64], f: NDArray[np.float64] | float) -> NDArray[np.float64]:
        """int f a^T a over each element, a (ng, 12) -> (ne, 12, 12)."""
        return np.einsum("eg,gi,gj->eij", wt * f, a, a)

    k_el = {
        "axial": quad(sf["du"], sec.ea),
        "torsion": quad(sf["da"], sec.gj),
        "flap": quad(sf["ddw"], sec.ei_flap),
        "lag": quad(sf["ddv"], sec.ei_lag),
    }
    n_exact = 0.5 * mu * omega**2 * (r_tip**2 - r_g**2)
    if axial_force == "midpoint":
        r_mid = (x_left + 0.5 * h)[:, None]
        n_rule = np.broadcast_to(0.5 * mu * omega**2 * (r_tip**2 - r_mid**2), r_g.shape)
    else:
        n_rule = n_exact
    # Geometric stiffness. section_terms() holds the hub-rotation part of the
    # centrifugal potential exactly; integrated by parts it is N_x acting on
    # the total slopes (v' + phi_z, w' - phi_y) minus N_x on the blade slopes,
    # plus rigid terms. Hence K_geo = Kg_blade(exact) + Kg_total(rule) -
    # Kg_total(exact): nothing more for the exact rule, while the midpoint
    # rule (GYRBLAD) applies the element-midpoint N_x to the total slopes.
    k_blade = sum(k_el.values()) + quad(sf["dv"], n_exact) + quad(sf["dw"], n_exact)
    dn = n_rule - n_exact

    j_blade = np.diag([sec.rot_inertia_polar, sec.rot_inertia_flap, sec.rot_inertia_lag])
    # element DOFs [hub 6, element 12] -> section DOFs [d, phi, delta, theta]
    emap = np.zeros((ng, 12, 18))
    emap[:, :6, :6] = np.eye(6)
    emap[:, 6:9, 6:] = sf["disp"]
    emap[:, 9:12, 6:] = sf["rot"]
    names = ("M", "G", "K", "axial", "torsion", "flap", "lag")
    rows: list[NDArray[np.int64]] = []
    cols: list[NDArray[np.int64]] = []
    vals: dict[str, list[NDArray[np.float64]]] = {key: [] for key in names}
    for k in range(rotor.n_blades):
        psi = 2.0 * math.pi * k / rotor.n_blades
        m_e, g_e, k_e = (
            np.einsum("eg,gki,egkl,glj->eij", wt, emap, x, emap, optimize=True)
            for x in section_terms(mu, j_blade, psi, r_g, height, omega)
        )
        k_e[:, 6:, 6:] += k_blade
        slopes = np.zeros((ng, 2, 18))
        slopes[:, 0, 6:], slopes[:, 1, 6:] = sf["dv"], sf["dw"]
        slopes[:, 0, 5] = 1.0  # v' + phi_z
        slopes[:, 1, 3], slopes[:, 1, 4] = math.sin(psi), -math.cos(psi)  # w' - phi_y(blade)
        k_e += np.einsum("eg,gki,gkj->eij", wt * dn, slopes, slopes)
        # global indices of the 18 element DOFs (-1: the clamped root node)
        base = 6 + k * nb_dofs
        node = np.arange(ne)[:, None]
        idx = np.empty((ne, 18), dtype=np.int64)
        idx[:, :6] = np.arange(6)
        idx[:, 6:12] = np.where(node == 0, -1, base + (node - 1) * 6 + np.arange(6))
        idx[:, 12:] = base + node * 6 + np.arange(6)
        ii = np.broadcast_to(idx[:, :, None], (ne, 18, 18))
        jj = np.broadcast_to(idx[:, None, :], (ne, 18, 18))
        ok = (ii >= 0) & (jj >= 0)
        rows.append(ii[ok])
        cols.append(jj[ok])
        vals["M"].append(m_e[ok])
        vals["G"].append(g_e[ok])
        vals["K"].append(k_e[ok])
        for kind, mat in k_el.items():
            full = np.zeros((ne, 18, 18))
            full[:, 6:, 6:] = mat
            vals[kind].append(full[ok])

    # hub node: own mass and inertia, springs (inf = rigid, struck out), dampers
    hub_i = np.diag(hub.inertia) if hub is not None else np.zeros((3, 3))
    hub_mats = section_terms(hub.mass if hub is not None else 0.0, hub_i, 0.0, np.zeros(()),
                             0.0, omega)
    k_hub = np.array(hub_stiffness(rotor), dtype=float)
    rigid = ~np.isfinite(k_hub)
    k_spring = np.diag(np.where(rigid, 0.0, k_hub))
    c_hub = np.diag(hub.damping) if hub is not None else np.zeros((6, 6))
    hi, hj = np.meshgrid(np.arange(6), np.arange(6), indexing="ij")
    rows.append(hi.ravel())
    cols.append(hj.ravel())
    vals["M"].append(hub_mats[0][:6, :6].ravel())
    vals["G"].append(hub_mats[1][:6, :6].ravel())
    vals["K"].append((hub_mats[2][:6, :6] + k_spring).ravel())
    for kind in k_el:
        vals[kind].append(np.zeros(36))
    row, col = np.concatenate(rows), np.concatenate(cols)
    free = np.concatenate([np.flatnonzero(~rigid), np.arange(6, n_full)])
    held = np.concatenate([np.zeros(6, dtype=bool), held_node_dofs(blade.dofs, n_full - 6)])
    free = free[~held[free]]

    def build(values: list[NDArray[np.float64]] | NDArray[np.float64]) -> sp.csc_matrix:
        data = np.concatenate(values) if isinstance(values, list) else values
        return sp.coo_matrix((data, (row, col)), shape=(n_full, n_full)).tocsc()

    full_mats = {key: build(v) for key, v in vals.items()}
    sub = {key: mat[free][:, free] for key, mat in full_mats.items()}
    hub_only = np.zeros(row.size)
    hub_only[-36:] = k_spring.ravel()
    elastic = {kind: sub[kind] for kind in k_el}
    elastic["hub"] = build(hub_only)[free][:, free]
    damp = np.zeros(row.size)
    damp[-36:] = c_hub.ravel()
    k_blades = elastic["axial"] + elastic["torsion"] + elastic["flap"] + elastic["lag"]
    damping = (build(damp)[free][:, free] + blade.damping_time * k_blades).tocsc()
    # diagonal of one blade's elastic stiffness (the same for every blade)
    k_diag = sum(full_mats[kind].diagonal() for kind in k_el)
    return Assembly(
        mass=sub["M"],
        gyro=sub["G"],
        damping=damping,
        stiffness=sub["K"],
        elastic=elastic,
        free=free,
        n_full=n_full,
        n_blade_dofs=nb_dofs,
        node_x=blade.root_offset + h * np.arange(ne + 1),
        blade_weights=np.asarray(k_diag[6 : 6 + nb_dofs]).copy(),
    )
