"""General assembly of the rotating-beam FE: any blades, hinges, rigid blades, options.

:func:`assemble_rotor` builds the same :class:`~rotorsim.reference.fe_assembly.Assembly`
as the GYRBLAD path (:func:`rotorsim.reference.fe_assembly.assemble`) for
every blade the description layer allows: section tables (linear in the
station), twist, mass-centre offset, point masses, root hinges with springs
and dampers, rigid blades, and blades that differ from one another
(``[blades.K]``). On a uniform clamped blade with the default
:class:`FeOptions` it reproduces the GYRBLAD path to round-off (the tests
check 1e-9), which is how its kinematics were validated, and beyond that
against exact kinetic energies (``tests/test_fe_real.py``).

Each piece of mass is a rigid body expanded to second order in its local
DOFs ``[hub x..rz (6), hinge flap, lag, pitch (3), element (12)]``
(:mod:`rotorsim.reference.fe_kinematics`); the frames nest as hub node ->
blade azimuth -> root hinges (flap about -y, then lag about z, then pitch
about x) -> beam section. The model and the options are described in
``docs/fe-reference.md``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
import scipy.sparse as sp
from numpy.typing import NDArray

from rotorsim.build.physics import hub_stiffness
from rotorsim.reference.fe_assembly import (
    NODE_DOFS,
    Assembly,
    held_node_dofs,
    section_terms,
)
from rotorsim.reference.fe_kinematics import (
    Expansion,
    Rotation,
    compose,
    cross_hessian,
    linear,
    rotary_forms,
    rotate,
    translational_forms,
)
from rotorsim.reference.fe_options import FeOptions
from rotorsim.reference.fe_sections import (
    Sections,
    blade_mesh,
    element_average,
    normal_force,
    quadrature,
    sections_at,
    shape_functions,
    trapeze_radius2,
)
from rotorsim.sections import HINGE_DOFS
from rotorsim.spec import BladeSpec, RotorSpec

__all__ = ["assemble_rotor"]

Arr = NDArray[np.float64]
_N = 21  # local DOFs: hub 6, hinge 3, element 12
_HINGE_KIND = {"flap": "flap", "lag": "lag", "pitch": "torsion"}
_EX, _EY, _EZ = np.eye(3)


def _unit_map(cols: dict[int, NDArray[np.float64]]) -> Arr:
    out = np.zeros((3, _N))
    for c, v in cols.items():
        out[:, c] = v
    return out


_D_MAP = _unit_map({0: _EX, 1: _EY, 2: _EZ})
_PHI_MAP = _unit_map({3: _EX, 4: _EY, 5: _EZ})
_FLAP, _LAG, _PITCH = _unit_map({6: -_EY}), _unit_map({7: _EZ}), _unit_map({8: _EX})
# hinges chained flap -> lag -> pitch: R_H = R_f R_l R_p, BCH to second order
_HINGE: Rotation = (_FLAP + _LAG + _PITCH,
                    0.5 * (cross_hessian(_FLAP, _LAG) + cross_hessian(_FLAP, _PITCH)
                           + cross_hessian(_LAG, _PITCH)))


def _rz(psi: float) -> Arr:
    c, s = math.cos(psi), math.sin(psi)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


@dataclass
class _Points:
    """Mass points of one blade (flat, P of them) with their local kinematics."""

    elem: NDArray[np.int64]  # element of each point (-1: rigid with the hub or the hinge)
    weight: Arr  # mass measure: quadrature weight [m] or 1 (bodies)
    mass: Arr  # mass [kg] or per length [kg/m]
    j_mass: Arr  # (P, 3, 3) inertia in the mass matrix, hub axes
    j_rot: Arr  # (P, 3, 3) true inertia, hub axes
    rotating: NDArray[np.bool_]  # rotating-frame terms of j_rot (all but the propeller)
    propeller: NDArray[np.bool_]
    c: Expansion  # mass centre, hub frame
    chi: Rotation  # rotation vector, hub frame


@dataclass
class _Sink:
    """Triplets of the global sparse matrices."""

    rows: list[NDArray[np.int64]] = field(default_factory=list)
    cols: list[NDArray[np.int64]] = field(default_factory=list)
    vals: dict[str, list[tuple[int, Arr]]] = field(default_factory=dict)

    def add(self, idx: NDArray[np.int64], mats: dict[str, Arr]) -> None:
        """Scatter local matrices (E, n, n) with global indices idx (E, n), -1 = none."""
        ii = np.broadcast_to(idx[:, :, None], idx.shape + (idx.shape[1],))
        jj = np.broadcast_to(idx[:, None, :], ii.shape)
        ok = (ii >= 0) & (jj >= 0)
        self.rows.append(ii[ok])
        self.cols.append(jj[ok])
        for key, mat in mats.items():
            self.vals.setdefault(key, []).append((len(self.rows) - 1, mat[ok]))

    def build(self, key: str, n_full: int) -> sp.csc_matrix:
        """The assembled matrix ``key`` (n_full, n_full)."""
        parts = self.vals.get(key, [])
        if not parts:
            return sp.csc_matrix((n_full, n_full))
        row = np.concatenate([self.rows[i] for i, _ in parts])
        col = np.concatenate([self.cols[i] for i, _ in parts])
        data = np.concatenate([v for _, v in parts])
        return sp.coo_matrix((data, (row, col)), shape=(n_full, n_full)).tocsc()


def _chain(y: Expansion, theta: Rotation, hinged: bool, rz: Arr, p: Arr
           ) -> tuple[Expansion, Rotation]:
    """Mass centre and rotation in the hub frame from those in the hinge frame.

    y, theta: position relative to the hinge point and rotation, blade axes;
    ``hinged``: carried by the root hinges (else rigid with the hub).
    """
    batch = y[0].shape[:-1]
    hinge = tuple(np.broadcast_to(a, batch + a.shape) for a in _HINGE)
    if hinged:
        y = rotate(y, hinge)
        theta = compose(hinge, theta)
    w0, w1, w2 = linear(rz, y)
    w = (w0 + p, w1, w2)
    phi = tuple(np.broadcast_to(a, batch + a.shape) for a in (_PHI_MAP, np.zeros((3, _N, _N))))
    c0, c1, c2 = rotate(w, phi)
    rot = (np.einsum("ij,...jn->...in", rz, theta[0]),
           np.einsum("ij,...jmn->...imn", rz, theta[1]))
    return (c0, c1 + _D_MAP, c2), compose(phi, rot)


def _rigid(batch: int, v0: Arr) -> Expansion:
    return v0, np.zeros((batch, 3, _N)), np.zeros((batch, 3, _N, _N))


def _no_rotation(batch: int) -> Rotation:
    return np.zeros((batch, 3, _N)), np.zeros((batch, 3, _N, _N))


def _to_hub(j_blade: Arr, rz: Arr) -> Arr:
    return rz @ j_blade @ rz.T


class _Blade:
    """The local matrices of one blade and its DOF layout."""

    def __init__(self, blade: BladeSpec, k: int, n_blades: int, height: float, omega: float,
                 n_elements: int, opts: FeOptions) -> None:
        self.blade, self.opts, self.omega = blade, opts, omega
        self.psi = 2.0 * math.pi * k / n_blades
        self.rz = _rz(self.psi)
        self.hinge_dofs = blade.hinge.dofs if blade.hinge is not None else ()
        self.elastic = blade.rigid is None
        self.n_elements = n_elements
        self.ne = n_elements if self.elastic else 0
        self.e = blade.hinge.offset if blade.hinge is not None else blade.root_offset
        self.p = height * _EZ + self.rz @ (self.e * _EX)
        self.n_dofs = len(self.hinge_dofs) + 6 * self.ne
        if self.elastic:
            self.mesh = blade_mesh(blade, n_elements)
            self.h = np.diff(self.mesh.x)
            if opts.shear == "timoshenko":
                ga = (blade.section.ga,) if blade.section is not None else blade.sections.ga
                if ga is None or min(ga) <= 0.0:
                    raise ValueError(
                        f"blade {k}: shear='timoshenko' needs the section's shear stiffness "
                        "G*A (BeamSection.ga, SectionTable.ga), positive at every station; "
                        "this blade does not give it")

    # ----------------------------------------------------------- DOF layout

    def local_index(self, base: int) -> NDArray[np.int64]:
        """(ne or 1, 21) global indices of the local DOFs (-1: none or clamped)."""
        hinge = [base + self.hinge_dofs.index(d) if d in self.hinge_dofs else -1
                 for d in HINGE_DOFS]
        n_rows = max(self.ne, 1)
        idx = np.full((n_rows, _N), -1, dtype=np.int64)
        idx[:, :6] = np.arange(6)
        idx[:, 6:9] = hinge
        if self.ne:
            nb = base + len(self.hinge_dofs)
            node = np.arange(self.ne)[:, None]
            idx[:, 9:15] = np.where(node == 0, -1, nb + (node - 1) * 6 + np.arange(6))
            idx[:, 15:] = nb + node * 6 + np.arange(6)
        return idx

    def dof_names(self, k: int) -> list[str]:
        """Names of this blade's DOFs in the global vector."""
        names = [f"blade{k}/hinge/{d}" for d in self.hinge_dofs]
        return names + [f"blade{k}/node{i + 1:02d}/{d}" for i in range(self.ne)
                        for d in NODE_DOFS]

    # ------------------------------------------------------------ the points

    def _shear(self, elem: NDArray[np.int64]) -> tuple[Arr, Arr, Arr] | None:
        """Timoshenko parameters (phi_lag, phi_flap, twist) of the elements ``elem``."""
        if self.opts.shear != "timoshenko":
            return None
        ie, r, w = quadrature(self.blade, self.mesh.x)
        sec = sections_at(self.blade, r)
        kga = self.opts.kappa * sec.ga
        g_l = element_average(sec.ei_lag / kga, ie, w, self.ne)
        g_f = element_average(sec.ei_flap / kga, ie, w, self.ne)
        twist = element_average(sec.twist, ie, w, self.ne)
        h2 = self.h[elem] ** 2
        return 12.0 * g_l[elem] / h2, 12.0 * g_f[elem] / h2, twist[elem]

    def element_points(self) -> tuple[_Points, dict[str, Arr], tuple[Arr, Arr, Arr], Sections]:
        """Beam sections at the quadrature points: mass points, shape functions, points, data.

        Returns the mass points, the shape functions (P, 12), the quadrature
        (element, radius [m], weight [m]) and the section properties.
        """
        b = self.blade
        elem, r, w = quadrature(b, self.mesh.x)
        xi = (r - self.mesh.x[elem]) / self.h[elem]
        sf = shape_functions(xi, self.h[elem], self._shear(elem))
        # "hermite": the Euler-Bernoulli cubic's consistent mass with the
        # shear-flexible stiffness (what NASTRAN's beam elements do).
        sfm = sf if self.opts.mass_shape == "element" else shape_functions(xi, self.h[elem])
        sec = sections_at(b, r)
        return self._section_points(elem, r, w, sec, sfm), sf, (elem, r, w), sec

    def _elem_maps(self, sf: dict[str, Arr]) -> tuple[Arr, Arr]:
        n = sf["u"].shape[0]
        delta = np.zeros((n, 3, _N))
        theta = np.zeros((n, 3, _N))
        delta[:, 0, 9:], delta[:, 1, 9:], delta[:, 2, 9:] = sf["u"], sf["v"], sf["w"]
        theta[:, 0, 9:], theta[:, 1, 9:], theta[:, 2, 9:] = sf["a"], -sf["pw"], sf["pv"]
        return delta, theta

    def _attached(self, r: Arr, c_off: Arr, delta: Arr, theta: Arr, hinged: bool
                  ) -> tuple[Expansion, Rotation]:
        n = r.size
        zero2 = np.zeros((n, 3, _N, _N))
        y_off = rotate((c_off, np.zeros((n, 3, _N)), zero2), (theta, zero2))
        y = (y_off[0] + (r - self.e)[:, None] * _EX, y_off[1] + delta, y_off[2])
        return _chain(y, (theta, zero2), hinged, self.rz, self.p)

    def _section_points(self, elem: NDArray[np.int64], r: Arr, w: Arr, sec: Sections,
                        sf: dict[str, Arr] | None) -> _Points:
        n = r.size
        if sf is None:
            delta, theta = np.zeros((n, 3, _N)), np.zeros((n, 3, _N))
        else:
            delta, theta = self._elem_maps(sf)
        c, chi = self._attached(r, sec.c_off, delta, theta, sf is not None)
        j_true = _to_hub(sec.j, self.rz)
        if self.opts.rotary_inertia:
            j_mass = j_true
        else:
            j_mass = np.zeros_like(j_true)
            axis = self.rz @ _EX
            j_mass[:] = np.outer(axis, axis)
            j_mass = j_mass * (sec.i_flap + sec.i_lag)[:, None, None]
        flag = np.full(n, True)
        return _Points(elem=elem, weight=w, mass=sec.mu, j_mass=j_mass, j_rot=j_true,
                       rotating=flag & self.opts.rotary_inertia,
                       propeller=flag & self.opts.propeller_moment, c=c, chi=chi)

    def body_points(self) -> list[_Points]:
        """Point masses, the rigid blade and the part inboard of the hinge."""
        b, out = self.blade, []
        for p in b.point_masses:
            rp = b.root_offset + b.length * p.station
            r = np.array([rp])
            hinged = rp >= self.e - 1e-12 * b.length and self.elastic
            if hinged:
                i = int(np.clip(np.searchsorted(self.mesh.x, rp, side="right") - 1, 0,
                                self.ne - 1))
                elem = np.array([i])
                shear = self._shear(elem) if self.opts.mass_shape == "element" else None
                sf = shape_functions(np.array([(rp - self.mesh.x[i]) / self.h[i]]),
                                     self.h[elem], shear)
                delta, theta = self._elem_maps(sf)
            else:
                elem = np.array([-1])
                delta, theta = np.zeros((1, 3, _N)), np.zeros((1, 3, _N))
            c, chi = self._attached(r, np.zeros((1, 3)), delta, theta, hinged)
            j = _to_hub(np.diag(p.inertia), self.rz)[None]
            out.append(_Points(elem=elem, weight=np.ones(1), mass=np.array([p.mass]),
                               j_mass=j, j_rot=j, rotating=np.array([True]),
                               propeller=np.array([True]), c=c, chi=chi))
        if b.rigid is not None:
            rg = b.rigid
            j_b = np.diag([rg.pitch_inertia, rg.inertia_about_cg, rg.inertia_about_cg])
            j = _to_hub(j_b, self.rz)[None]
            y = _rigid(1, np.array([rg.cg * _EX]))
            c, chi = _chain(y, _no_rotation(1), True, self.rz, self.p)
            out.append(_Points(elem=np.array([-1]), weight=np.ones(1),
                               mass=np.array([rg.mass]), j_mass=j, j_rot=j,
                               rotating=np.array([True]), propeller=np.array([True]),
                               c=c, chi=chi))
        elif self.e > b.root_offset:
            _, r, w = quadrature(b, np.array([b.root_offset, self.e]))
            sec = sections_at(b, r)
            out.append(self._section_points(np.full(r.size, -1), r, w, sec, None))
        return out

    # ------------------------------------------------------------- matrices

    def inertia_matrices(self, pts: _Points) -> dict[str, Arr]:
        """M, G, K (P, 21, 21) of the mass points."""
        wm = (pts.weight * pts.mass)[:, None]
        m, g, k = translational_forms(wm, pts.c[0][:, None], pts.c[1][:, None],
                                      pts.c[2][:, None], self.omega)
        axis = (self.rz @ _EX)
        for rot, prop in ((True, True), (True, False), (False, True), (False, False)):
            sel = (pts.rotating == rot) & (pts.propeller == prop)
            if not sel.any():
                continue
            w = np.where(sel, pts.weight, 0.0)[:, None]
            mr, gr, kr = rotary_forms(w, pts.j_mass[:, None], pts.j_rot[:, None],
                                      pts.chi[0][:, None], pts.chi[1][:, None], self.omega,
                                      axis, rotating=rot, propeller=prop)
            m, g, k = m + mr, g + gr, k + kr
        return {"M": m, "G": g, "K": k}

    def stiffness_matrices(self, sf: dict[str, Arr], quad: tuple[Arr, Arr, Arr],
                           sec: Sections) -> dict[str, Arr]:
        """Elastic stiffness by kind and the geometric stiffness (P, 21, 21) per point."""
        o, b = self.opts, self.blade
        elem, r, w = quad
        n = r.size
        out = {key: np.zeros((n, _N, _N)) for key in ("axial", "torsion", "flap", "lag", "geo")}

        def add(key: str, coef: Arr, a: Arr) -> None:
            out[key][:, 9:, 9:] += (w * coef)[:, None, None] * a[:, :, None] * a[:, None, :]

        c, s = (x[:, None] for x in sec.cos_sin)
        add("axial", sec.ea, sf["du"])
        add("torsion", sec.gj, sf["da"])
        # bending in the principal axes y' (flap) and z' (lag) of the twisted section
        beta_p, gamma_p = -sf["dpw"], sf["dpv"]
        add("flap", sec.ei_flap, c * beta_p + s * gamma_p)
        add("lag", sec.ei_lag, -s * beta_p + c * gamma_p)
        if o.shear == "timoshenko":
            kga = o.kappa * sec.ga
            gv, gw = sf["dv"] - sf["pv"], sf["dw"] - sf["pw"]
            add("flap", kga, -s * gv + c * gw)  # shear along z'
            add("lag", kga, c * gv + s * gw)  # shear along y'
        n_exact = normal_force(b, self.omega, r)
        if o.axial_force == "exact":
            n_rule = n_exact
        elif o.axial_force == "midpoint":
            mid = 0.5 * (self.mesh.x[:-1] + self.mesh.x[1:])
            n_rule = normal_force(b, self.omega, mid)[elem]
        else:
            n_rule = element_average(n_exact, elem, w, self.ne)[elem]
        add("geo", n_exact, sf["dv"])
        add("geo", n_exact, sf["dw"])
        if o.trapeze:
            add("geo", n_rule * trapeze_radius2(sec), sf["da"])
        # As in the GYRBLAD path: the rigid-frame terms of the inertia forms
        # hold the hub and hinge rotations exactly, which integrated by parts
        # is N_x on the total slopes; a per-element rule acts on those.
        dn = n_rule - n_exact
        if np.any(dn != 0.0):
            slopes = np.zeros((n, 2, _N))
            slopes[:, 0, 9:], slopes[:, 1, 9:] = sf["dv"], sf["dw"]
            slopes[:, 0, 7] = slopes[:, 0, 5] = 1.0  # v' + lag hinge + phi_z
            slopes[:, 1, 6] = 1.0  # w' + flap hinge - phi_y (blade axes)
            slopes[:, 1, 3], slopes[:, 1, 4] = math.sin(self.psi), -math.cos(self.psi)
            out["geo"] += np.einsum("p,pki,pkj->pij", w * dn, slopes, slopes)
        return out


def _per_element(values: Arr, elem: NDArray[np.int64], n_elements: int) -> Arr:
    """Sum of per-point matrices over each element (points sorted by element)."""
    starts = np.searchsorted(elem, np.arange(n_elements))
    return np.add.reduceat(values, starts, axis=0)


_KINDS = ("axial", "torsion", "flap", "lag")


def _blade_span_map(bl: _Blade) -> tuple[Arr, Arr]:
    """Node radii and the map (4, n_nodes, n_dofs) from a blade's DOFs to u, v, w, alpha.

    Displacements relative to the blade's frame on the hub (hinge motion
    included); a rigid blade is sampled at ``n_elements + 1`` points.
    """
    if bl.elastic:
        x = bl.mesh.x
    else:
        x = bl.e + bl.blade.length * np.linspace(0.0, 1.0, bl.n_elements + 1)
    out = np.zeros((4, x.size, bl.n_dofs))
    for i, d in enumerate(bl.hinge_dofs):
        if d == "lag":
            out[1, :, i] = x - bl.e
        elif d == "flap":
            out[2, :, i] = x - bl.e
        else:
            out[3, :, i] = 1.0
    nh = len(bl.hinge_dofs)
    for node in range(1, bl.ne + 1):
        for comp, dof in ((0, 0), (1, 1), (2, 2), (3, 3)):
            out[comp, node, nh + (node - 1) * 6 + dof] = 1.0
    return x, out


def assemble_rotor(rotor: RotorSpec, speed_hz: float, n_elements: int, opts: FeOptions
                   ) -> Assembly:
    """Linearised rotating-frame matrices of any rotor the description allows.

    Parameters
    ----------
    rotor : RotorSpec
        Rotor description (each blade ``rotor.blade_at(k)`` its own).
    speed_hz : float
        Rotor speed n [Hz]; Omega = 2 pi n.
    n_elements : int
        Elements per elastic blade, equal, from the hinge (or the root) to
        the tip.
    opts : FeOptions
        Modelling options.

    Returns
    -------
    Assembly
        The sparse matrices on the free DOFs, with the DOF names, each
        blade's slice and its span-wise map.
    """
    hub = rotor.hub
    omega = 2.0 * math.pi * speed_hz
    height = hub.shaft_offset if hub is not None else 0.0
    blades = [_Blade(rotor.blade_at(k), k, rotor.n_blades, height, omega, n_elements, opts)
              for k in range(rotor.n_blades)]
    sink = _Sink()
    names = [f"hub/{d}" for d in ("x", "y", "z", "rx", "ry", "rz")]
    slices, spans, node_xs, hinge_info = [], [], [], []
    base = 6
    for k, bl in enumerate(blades):
        idx = bl.local_index(base)
        if bl.elastic:
            pts, sf, quad, sec = bl.element_points()
            mats = bl.inertia_matrices(pts)
            mats.update(bl.stiffness_matrices(sf, quad, sec))
            per = {key: _per_element(v, quad[0], bl.ne) for key, v in mats.items()}
            k_el = sum(per[kind] for kind in _KINDS)
            per["K"] = per["K"] + per.pop("geo") + k_el
            per["D"] = bl.blade.damping_time * k_el
            sink.add(idx, per)
        for pts in bl.body_points():
            row = idx[max(int(pts.elem[0]), 0)].copy()[None]
            if pts.elem[0] < 0:
                row[:, 9:] = -1
            mats = {key: v.sum(axis=0, keepdims=True)
                    for key, v in bl.inertia_matrices(pts).items()}
            sink.add(row, mats)
        hinge = bl.blade.hinge
        for i, d in enumerate(bl.hinge_dofs):
            g = np.array([[base + i]])
            kh, ch = hinge.stiffness(d), hinge.damping(d)
            sink.add(g, {"K": np.array([[[kh]]]), "D": np.array([[[ch]]])})
            hinge_info.append((base + i, _HINGE_KIND[d], kh))
        names += bl.dof_names(k)
        slices.append((base, base + bl.n_dofs))
        x, span = _blade_span_map(bl)
        node_xs.append(x)
        spans.append(span)
        base += bl.n_dofs
    n_full = base

    # hub node: own mass and inertia, springs (inf = rigid, struck out), dampers
    hub_i = np.diag(hub.inertia) if hub is not None else np.zeros((3, 3))
    hm = section_terms(hub.mass if hub is not None else 0.0, hub_i, 0.0, np.zeros(()), 0.0,
                       omega)
    k_hub = np.array(hub_stiffness(rotor), dtype=float)
    rigid = ~np.isfinite(k_hub)
    k_spring = np.diag(np.where(rigid, 0.0, k_hub))
    c_hub = np.diag(hub.damping) if hub is not None else np.zeros((6, 6))
    sink.add(np.arange(6)[None], {"M": hm[0][None, :6, :6], "G": hm[1][None, :6, :6],
                                  "K": (hm[2][:6, :6] + k_spring)[None], "D": c_hub[None],
                                  "hub": k_spring[None]})
    free = np.concatenate([np.flatnonzero(~rigid), np.arange(6, n_full)])
    held = np.zeros(n_full, dtype=bool)
    for bl, (start, end) in zip(blades, slices, strict=True):
        # A blade's hinge DOFs come first, then its nodes' (dof_names).
        nodes = start + len(bl.hinge_dofs)
        held[nodes:end] = held_node_dofs(bl.blade.dofs, end - nodes)
    free = free[~held[free]]
    full = {key: sink.build(key, n_full) for key in ("M", "G", "K", "D", "hub", *_KINDS)}
    # The forms are symmetric (G skew) by construction, but not to the last
    # bit: round-off asymmetry splits the exactly degenerate pairs of a
    # rotor at rest by sqrt(eps) and stalls the Arnoldi iteration.
    for key in full:
        sign = -1.0 if key == "G" else 1.0
        full[key] = (0.5 * (full[key] + sign * full[key].T)).tocsc()
    # A hinge without a spring is held by the centrifugal field: for the
    # energy shares it weighs its diagonal of the total stiffness (as the
    # MBS's energy weights do), at least its spring.
    k_diag = full["K"].diagonal()
    extra = {kind: np.zeros(n_full) for kind in _KINDS}
    for g, kind, kh in hinge_info:
        extra[kind][g] = max(kh, k_diag[g], 0.0)
    elastic = {kind: (full[kind] + sp.diags(extra[kind])).tocsc()[free][:, free]
               for kind in _KINDS}
    elastic["hub"] = full["hub"][free][:, free]
    weights_full = sum(full[kind].diagonal() + extra[kind] for kind in _KINDS)
    s0, e0 = slices[0]
    return Assembly(
        mass=full["M"][free][:, free], gyro=full["G"][free][:, free],
        damping=full["D"][free][:, free], stiffness=full["K"][free][:, free],
        elastic=elastic, free=free, n_full=n_full, n_blade_dofs=e0 - s0,
        node_x=node_xs[0], blade_weights=np.asarray(weights_full[s0:e0]).copy(),
        dof_names=tuple(names), blade_slices=tuple(slices), span_maps=tuple(spans),
        blade_node_x=tuple(node_xs), weights_full=np.asarray(weights_full[6:]).copy(),
    )


def body_forms(mass: float, inertia: Arr, c_off: Arr, radius: float, hinge_offset: float,
               psi: float, height: float, omega: float) -> tuple[Arr, Arr, Arr]:
    """M, G, K of one rigid body carried by the hub, the root hinges and a section motion.

    The kernel of every mass piece of :func:`assemble_rotor`, exposed for
    checks against the exact kinetic energy. DOFs (15): hub ``d, phi``
    (6), hinges flap, lag, pitch (3), then the body's displacement delta
    and rotation theta (rotation vector) in the hinge frame (3 + 3).

    Parameters
    ----------
    mass : float
        Mass [kg].
    inertia : ndarray (3, 3)
        Inertia about the mass centre in blade axes [kg m^2] (any symmetric).
    c_off : ndarray (3,)
        Mass centre from the body's reference point, blade axes [m].
    radius : float
        Radius of the reference point [m] (>= ``hinge_offset``).
    hinge_offset : float
        Hinge radius [m].
    psi, height, omega : float
        Blade azimuth [rad], rotor plane above the hub node [m], Omega [rad/s].
    """
    rz = _rz(psi)
    p = height * _EZ + rz @ (hinge_offset * _EX)
    delta, theta = np.zeros((1, 3, _N)), np.zeros((1, 3, _N))
    delta[0, :, 9:12] = np.eye(3)
    theta[0, :, 12:15] = np.eye(3)
    zero2 = np.zeros((1, 3, _N, _N))
    y_off = rotate((np.asarray(c_off, float)[None], np.zeros((1, 3, _N)), zero2), (theta, zero2))
    y = (y_off[0] + (radius - hinge_offset) * _EX, y_off[1] + delta, y_off[2])
    c, chi = _chain(y, (theta, zero2), True, rz, p)
    m, g, k = translational_forms(np.full((1, 1), mass), c[0][:, None], c[1][:, None],
                                  c[2][:, None], omega)
    j = _to_hub(np.asarray(inertia, float), rz)[None, None]
    mr, gr, kr = rotary_forms(np.ones((1, 1)), j, j, chi[0][:, None], chi[1][:, None], omega,
                              rz @ _EX)
    keep = slice(0, 15)
    return (m + mr)[0, keep, keep], (g + gr)[0, keep, keep], (k + kr)[0, keep, keep]
