"""One blade description as the bodies and joints of its chain (pure numpy, no MuJoCo).

The rule (``docs/discretisation.md``):

- **bodies**: mass, mass centre and full inertia tensor integrated over
  each body's span of the section table (Gauss-Legendre, :data:`GAUSS_POINTS`
  points between consecutive table stations, exact for the piecewise-cubic
  moments of an untwisted table), plus the point masses on the span;
- **springs**: each chain joint's stiffness from the compliance of the span
  [i d, (i+1) d] it stands for, 1/k = integral ds / EI(s), exact for a
  property linear between stations; EI/d for a uniform section;
- **twist**: flap and lag joint axes turned about x by the twist at the
  joint; section rotary inertia and mass-centre offset turned with it;
- **hinges**: flap, lag, pitch joints at the hinge point on the first body
  outboard of it; the blade inboard of the hinge is one welded body.

The time-step estimate from these springs and spans is
:func:`rotorsim.build.builder.omega_max_estimate`.

A uniform ``[blade.section]`` (or a table that is constant, see
:func:`uniform_section`) uses the closed forms of the original builder
(:func:`uniform_span`, EI / d), so its numbers are bit-identical to it.
:mod:`rotorsim.build.builder` turns a :class:`BladePlan` into an ``MjSpec``;
:mod:`rotorsim.build.physics` uses :func:`blade_inertial` for the rigid rotor.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from rotorsim.build import names
from rotorsim.build.inertia import axial_inertia, check_triangle, floored, refuse_massless_torsion
from rotorsim.sections import PointMass, SectionTable
from rotorsim.spec import BeamSection, BladeSpec, SpecError

__all__ = [
    "CHAIN_AXES",
    "GAUSS_POINTS",
    "HINGE_NEXT",
    "RIGID_INERTIA_FLOOR",
    "BladePlan",
    "BodyPlan",
    "Inertial",
    "JointPlan",
    "UniformSection",
    "blade_inertial",
    "blade_layout",
    "chain_stiffness",
    "combine",
    "compliance",
    "hinge_x",
    "plan_blade",
    "table_span",
    "twist_at",
    "twisted_axis",
    "uniform_section",
    "uniform_span",
]

#: Gauss-Legendre points per interval between table stations: exact to
#: degree 7, so the cubic moments (mu x^2, mu e x, ...) are integrated exactly.
GAUSS_POINTS = 4
_GX, _GW = np.polynomial.legendre.leggauss(GAUSS_POINTS)
#: Smallest principal inertia of a rigid blade's body, relative to its
#: inertia about the hinge: MuJoCo refuses a moving body with a zero
#: principal inertia (a thin blade's pitch inertia). 1e-9 I moves the flap
#: frequency by 5e-10 relative, below any printed digit.
RIGID_INERTIA_FLOOR = 1.0e-9
# Inboard parts (root offset to hinge) shorter than this fraction of the
# blade are no part at all: the hinge is at the root.
_ZERO_SPAN = 1.0e-12
# A point mass this close (relative to the blade length) to a body boundary
# is on the boundary and goes to the outboard body.
_STATION_TOL = 1.0e-9

#: Section stiffness column of each chain-joint DOF.
_STIFFNESS_COLUMN = {"axial": "ea", "torsion": "gj", "flap": "ei_flap", "lag": "ei_lag"}
#: Axes of the chain-joint DOFs in the untwisted blade frame.
CHAIN_AXES = {"axial": (1.0, 0.0, 0.0), "torsion": (1.0, 0.0, 0.0),
              "flap": (0.0, -1.0, 0.0), "lag": (0.0, 0.0, 1.0)}
#: Axes of the root hinges (never twisted: they belong to the hub).
_HINGE_AXES = {"flap": (0.0, -1.0, 0.0), "lag": (0.0, 0.0, 1.0), "pitch": (1.0, 0.0, 0.0)}
#: Chain-joint kind that continues a hinge outboard (for the time-step estimate).
HINGE_NEXT = {"flap": "flap", "lag": "lag", "pitch": "torsion"}


@dataclass(frozen=True)
class Inertial:
    """Mass properties of a part of a blade.

    Attributes
    ----------
    mass : float
        Mass [kg].
    com : numpy.ndarray
        (3,) mass centre [m] in blade axes, from the start of the part's span.
    inertia : numpy.ndarray
        (3, 3) inertia tensor about the mass centre in blade axes [kg m^2].
    """

    mass: float
    com: NDArray[np.float64]
    inertia: NDArray[np.float64]

    @property
    def is_diagonal(self) -> bool:
        """Principal axes along the blade axes (no twist, no offset)."""
        off = self.inertia - np.diag(np.diag(self.inertia))
        return not np.any(off)

    def about(self, point: NDArray[np.float64] | Sequence[float]) -> NDArray[np.float64]:
        """(3, 3) inertia tensor about ``point`` [m] (same origin as ``com``) [kg m^2]."""
        r = self.com - np.asarray(point, dtype=float)
        return self.inertia + self.mass * (float(r @ r) * np.eye(3) - np.outer(r, r))


def combine(parts: Sequence[Inertial]) -> Inertial:
    """Mass properties of several parts measured from the same origin (parallel axes)."""
    if len(parts) == 1:
        return parts[0]
    mass = sum(p.mass for p in parts)
    com = sum((p.mass * p.com for p in parts), np.zeros(3)) / mass
    inertia = sum((p.about(com) for p in parts), np.zeros((3, 3)))
    return Inertial(mass, com, inertia)


@dataclass(frozen=True)
class UniformSection:
    """The physical values of a section that is the same along the whole blade.

    A ``[blade.section]``, or a table whose every column is constant (and
    without twist or offset): both are discretised by the closed forms.

    Attributes
    ----------
    mass_per_length : float
        mu [kg/m].
    ea, gj : float
        Axial [N] and torsional [N m^2] stiffness.
    ei_flap, ei_lag : float
        Bending stiffness [N m^2].
    rot_inertia_flap, rot_inertia_lag : float
        Section rotary inertia per length [kg m].
    chord, thickness : float
        Drawn box size [m].
    """

    mass_per_length: float
    ea: float
    gj: float
    ei_flap: float
    ei_lag: float
    rot_inertia_flap: float
    rot_inertia_lag: float
    chord: float
    thickness: float

    @property
    def rot_inertia_polar(self) -> float:
        """rho (I_flap + I_lag) [kg m], summed as :class:`BeamSection` does."""
        return self.rot_inertia_flap + self.rot_inertia_lag


_UNIFORM_FIELDS = ("mass_per_length", "ea", "gj", "ei_flap", "ei_lag", "rot_inertia_flap",
                   "rot_inertia_lag", "chord", "thickness")


def uniform_section(blade: BladeSpec) -> UniformSection | None:
    """The blade's section if it is the same everywhere, else None (or a rigid blade).

    A two-station table of equal values thus builds exactly as the
    ``[blade.section]`` it tabulates (same floating-point operations).
    """
    if blade.section is not None:
        return UniformSection(*(float(getattr(blade.section, f)) for f in _UNIFORM_FIELDS))
    t = blade.sections
    if t is None:
        return None
    for name in ("twist_deg", "cg_offset"):
        if t.has(name) and any(getattr(t, name)):
            return None
    values = []
    for f in _UNIFORM_FIELDS:
        col = getattr(t, f)
        if col is None:
            values.append(float(t.at(f, 0.0)))
        elif len(set(col)) != 1:
            return None
        else:
            values.append(float(col[0]))
    return UniformSection(*values)


def uniform_span(section: UniformSection | BeamSection, length: float) -> Inertial:
    """A uniform box segment of ``length`` [m]: mass mu l at its centre.

    Principal inertia (l rho J, mu l^3/12 + l rho I_flap, mu l^3/12 + l rho
    I_lag) [kg m^2], in the original builder's floating-point operations.
    """
    m = section.mass_per_length * length
    bend = m * length**2 / 12.0
    inertia = np.diag([length * section.rot_inertia_polar, bend + length * section.rot_inertia_flap,
                       bend + length * section.rot_inertia_lag])
    return Inertial(m, np.array([length / 2.0, 0.0, 0.0]), inertia)


def _nodes(table: SectionTable, length: float, x0: float, x1: float
           ) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Gauss nodes x [m] and weights [m] on [x0, x1], per interval between stations."""
    xs = table.breakpoints(x0 / length, x1 / length) * length
    # The ends exactly, not through eta: spans must tile the blade.
    xs[0], xs[-1] = x0, x1
    a, b = xs[:-1, None], xs[1:, None]
    half = (b - a) / 2.0
    return ((a + b) / 2.0 + half * _GX).ravel(), (half * _GW).ravel()


def table_span(table: SectionTable, length: float, x0: float, x1: float) -> Inertial:
    """Mass properties of the table's blade between x0 and x1 [m] from the root.

    Parameters
    ----------
    table : SectionTable
        The section properties over eta = x / length.
    length : float
        Blade length L [m] (stations are x / L).
    x0, x1 : float
        Span [m] from the blade root, x0 < x1.

    Returns
    -------
    Inertial
        Mass centre from x0. Each section's mass sits at ``cg_offset`` along
        the twisted chordwise axis (0, cos theta, sin theta); its rotary
        inertia is (rho I_flap + rho I_lag, rho I_flap, rho I_lag) about the
        twisted axes through that point.
    """
    x, w = _nodes(table, length, x0, x1)
    eta = x / length
    dm = w * table.at("mass_per_length", eta)
    theta = np.radians(table.at("twist_deg", eta))
    e = table.at("cg_offset", eta)
    cth, sth = np.cos(theta), np.sin(theta)
    p = np.stack([x - x0, e * cth, e * sth], axis=1)
    mass = float(dm.sum())
    com = dm @ p / mass
    r = p - com
    inertia = np.einsum("n,nij->ij", dm, (r * r).sum(axis=1)[:, None, None] * np.eye(3)
                        - r[:, :, None] * r[:, None, :])
    rif, ril = table.at("rot_inertia_flap", eta), table.at("rot_inertia_lag", eta)
    sec = np.zeros((x.size, 3, 3))
    sec[:, 0, 0] = rif + ril
    sec[:, 1, 1] = rif * cth**2 + ril * sth**2
    sec[:, 2, 2] = rif * sth**2 + ril * cth**2
    sec[:, 1, 2] = sec[:, 2, 1] = (rif - ril) * sth * cth
    inertia = inertia + np.einsum("n,nij->ij", w, sec)
    return Inertial(mass, com, inertia)


def _span(blade: BladeSpec, x0: float, length: float) -> Inertial:
    """The blade's sections over [x0, x0 + length] [m] (closed form for a uniform one)."""
    sec = uniform_section(blade)
    if sec is not None:
        return uniform_span(sec, length)
    return table_span(blade.table, blade.length, x0, x0 + length)


def _point_inertial(p: PointMass, x: float) -> Inertial:
    return Inertial(p.mass, np.array([x, 0.0, 0.0]), np.diag(np.asarray(p.inertia, dtype=float)))


def compliance(table: SectionTable, column: str, length: float, x0: float, x1: float) -> float:
    """Integral of ds / P(s) [m/N or 1/(N m)] over [x0, x1] [m], P = ``column`` linear per station.

    Exact: over an interval of length h with end values Pa, Pb the integral
    is h ln(Pb/Pa) / (Pb - Pa), written as h/Pa * log1p(r)/r, r = (Pb - Pa)/Pa,
    which stays accurate as r -> 0.
    """
    xs = table.breakpoints(x0 / length, x1 / length) * length
    xs[0], xs[-1] = x0, x1
    vals = table.at(column, xs / length)
    total = 0.0
    for h, pa, pb in zip(np.diff(xs), vals[:-1], vals[1:], strict=True):
        r = (pb - pa) / pa
        total += h / pa * (math.log1p(r) / r if r != 0.0 else 1.0)
    return total


def blade_inertial(blade: BladeSpec) -> Inertial:
    """Mass properties of the whole blade, rigid, mass centre from the blade root.

    For a rigid blade the root is the hinge and the values are the
    description's (no :data:`RIGID_INERTIA_FLOOR`).
    """
    if blade.rigid is not None:
        rb = blade.rigid
        a = rb.inertia_about_cg
        return Inertial(rb.mass, np.array([rb.cg, 0.0, 0.0]), np.diag([rb.pitch_inertia, a, a]))
    parts = [_span(blade, 0.0, blade.length)]
    parts += [_point_inertial(p, p.station * blade.length) for p in blade.point_masses]
    return combine(parts)


@dataclass(frozen=True)
class JointPlan:
    """One joint of a body: a spring hinge or slide at the body's origin.

    Attributes
    ----------
    name : str
        Unprefixed joint name (:mod:`rotorsim.build.names`).
    dof : str
        Chain DOF (``axial``, ``torsion``, ``flap``, ``lag``) or hinge
        (``flap``, ``lag``, ``pitch``).
    hinge : bool
        A root hinge rather than a chain joint.
    axis : tuple of 3 float
        Axis in the body frame (blade axes).
    stiffness : float
        Spring [N/m or N m/rad].
    damping : float
        Damper [N s/m or N m s/rad].
    """

    name: str
    dof: str
    hinge: bool
    axis: tuple[float, float, float]
    stiffness: float
    damping: float

    @property
    def slide(self) -> bool:
        """An axial slide (every other joint is a hinge)."""
        return not self.hinge and self.dof == "axial"


@dataclass(frozen=True)
class BodyPlan:
    """One rigid body of a blade, the child of the one before it in :attr:`BladePlan.bodies`.

    Attributes
    ----------
    name : str
        Unprefixed body name.
    kind : str
        ``"inboard"`` (welded, inboard of the hinge), ``"root"`` (Hencky root
        piece), ``"segment"`` or ``"rigid"``.
    pos : float
        Origin [m] along x from the parent body's origin (the blade frame's
        for the first body).
    start : float
        Origin [m] from the blade root.
    length : float
        Span [m] (drawn box length).
    inertial : Inertial
        Mass properties, mass centre from the body's origin.
    joints : tuple of JointPlan
        Joints at the origin, in chain order.
    chord, thickness : float
        Drawn box size [m] (at the span's centre).
    twist : float
        Drawn box rotation about x [rad] (the twist at the span's centre).
    """

    name: str
    kind: str
    pos: float
    start: float
    length: float
    inertial: Inertial
    joints: tuple[JointPlan, ...]
    chord: float
    thickness: float
    twist: float


@dataclass(frozen=True)
class BladePlan:
    """The bodies of one blade, root first, and where its chain starts.

    Attributes
    ----------
    bodies : tuple of BodyPlan
        Every body; each is the child of the one before it.
    hinge_x : float
        Hinge (chain origin) [m] from the blade root; 0 without a hinge.
    segment : float
        Segment length d = L_out / N [m] of the chain outboard of the hinge.
    """

    bodies: tuple[BodyPlan, ...]
    hinge_x: float
    segment: float

    def body(self, name: str) -> BodyPlan:
        """The body called ``name``."""
        return next(b for b in self.bodies if b.name == name)


def hinge_x(blade: BladeSpec) -> float:
    """Hinge position [m] from the blade root (chain origin): 0 without one or when rigid."""
    if blade.hinge is None or blade.rigid is not None:
        return 0.0
    x = blade.hinge.offset - blade.root_offset
    return x if x > _ZERO_SPAN * blade.length else 0.0


def _chain_layout(blade: BladeSpec, xh: float) -> tuple[float, float, list[tuple[float, float]]]:
    """Segment length d, root-piece length and (joint, body length) [m] along the chain.

    Chain coordinates start at the hinge (the blade root without one).
    """
    n = blade.n_bodies
    d = (blade.length - xh) / n
    if blade.scheme == "hencky":
        return d, d / 2.0, [((i + 0.5) * d, d if i < n - 1 else d / 2.0) for i in range(n)]
    return d, 0.0, [(i * d, d) for i in range(n)]


def blade_layout(blade: BladeSpec) -> tuple[float, list[tuple[float, float]]]:
    """Root-piece length [m] and (joint position, body length) [m] of each chain body.

    Joint positions are measured from the blade root. ``hencky``: joints at
    (i + 1/2) d, rigid root piece d/2, half-length tip body. ``uniform``:
    joints at i d, N equal bodies, no root piece. With a hinge the chain
    starts at the hinge (d = L_out / N, the root piece from the hinge); a
    rigid blade is one body of its length on its hinges at 0.
    """
    if blade.rigid is not None:
        return 0.0, [(0.0, blade.length)]
    xh = hinge_x(blade)
    _, root_len, chain = _chain_layout(blade, xh)
    return root_len, [(xh + x, length) for x, length in chain]


def twist_at(blade: BladeSpec, x: float) -> float:
    """Structural twist [rad] at x [m] from the root (0 for a uniform section)."""
    if blade.sections is None or not blade.sections.has("twist_deg"):
        return 0.0
    return math.radians(float(blade.sections.at("twist_deg", x / blade.length)))


def twisted_axis(axis: tuple[float, float, float], theta: float) -> tuple[float, float, float]:
    """``axis`` turned about x by ``theta`` [rad] (nose-up positive); unchanged at exactly 0."""
    if theta == 0.0:
        return axis
    c, s = math.cos(theta), math.sin(theta)
    return (axis[0], c * axis[1] - s * axis[2], s * axis[1] + c * axis[2])


def chain_stiffness(blade: BladeSpec, dof: str, x0: float, d: float) -> float:
    """Spring [N/m or N m/rad] of a ``dof`` joint standing for the span [x0, x0 + d] [m].

    P / d for a uniform section (P = EA, GJ, EI_flap, EI_lag), else the
    inverse of the span's :func:`compliance`.
    """
    s = uniform_section(blade)
    if s is not None:
        return {"axial": s.ea, "torsion": s.gj, "flap": s.ei_flap, "lag": s.ei_lag}[dof] / d
    return 1.0 / compliance(blade.table, _STIFFNESS_COLUMN[dof], blade.length, x0, x0 + d)


def _drawing(blade: BladeSpec, x0: float, length: float) -> tuple[float, float, float]:
    """Drawn chord [m], thickness [m] and twist [rad] of the span [x0, x0 + length]."""
    sec = uniform_section(blade)
    if sec is not None:
        return sec.chord, sec.thickness, 0.0
    if blade.rigid is not None:
        return blade.chord, 0.02, 0.0
    eta = (x0 + length / 2.0) / blade.length
    t = blade.table
    mid = twist_at(blade, x0 + length / 2.0)
    return float(t.at("chord", eta)), float(t.at("thickness", eta)), mid


def _hinge_joints(blade: BladeSpec) -> tuple[JointPlan, ...]:
    h = blade.hinge
    if h is None:
        return ()
    return tuple(JointPlan(names.hinge_joint(d), d, True, _HINGE_AXES[d], h.stiffness(d),
                           h.damping(d)) for d in h.dofs)


def _merge_coincident(hinges: tuple[JointPlan, ...], joints: tuple[JointPlan, ...]
                      ) -> tuple[tuple[JointPlan, ...], tuple[JointPlan, ...]]:
    """Hinges and first chain joints at the same point (uniform scheme): one joint per axis.

    Two joints about one axis with no body between them make the mass
    matrix singular (MuJoCo: "inertia matrix is too close to singular"), so
    the hinge takes the chain joint's place with the two springs in series,
    1/k = 1/k_h + 1/k_0 (a free hinge stays free). Only the hinge's damper
    remains: ``damping_time`` does not apply to hinges.
    """
    kept = []
    merged = list(hinges)
    for j in joints:
        n = next((n for n, h in enumerate(merged) if HINGE_NEXT[h.dof] == j.dof), None)
        if n is None:
            kept.append(j)
            continue
        h = merged[n]
        k = h.stiffness * j.stiffness / (h.stiffness + j.stiffness) if h.stiffness > 0 else 0.0
        merged[n] = JointPlan(h.name, h.dof, True, h.axis, k, h.damping)
    return tuple(merged), tuple(kept)


def _rigid_plan(blade: BladeSpec) -> BladePlan:
    rb = blade.rigid
    assert rb is not None
    floor = RIGID_INERTIA_FLOOR * rb.inertia
    a = max(rb.inertia_about_cg, floor)
    if rb.pitch_inertia > 2.0 * a:
        raise SpecError(f"blade.rigid.pitch_inertia = {rb.pitch_inertia!r} kg m^2 is more than "
                        f"twice the flap inertia about the mass centre ({a!r} kg m^2): no rigid "
                        "body has such inertia")
    inertial = Inertial(rb.mass, np.array([rb.cg, 0.0, 0.0]),
                        np.diag([max(rb.pitch_inertia, floor), a, a]))
    chord, thick, _ = _drawing(blade, 0.0, blade.length)
    body = BodyPlan(names.segment_body(0), "rigid", 0.0, 0.0, blade.length, inertial,
                    _hinge_joints(blade), chord, thick, 0.0)
    return BladePlan((body,), 0.0, blade.length)


def plan_blade(blade: BladeSpec) -> BladePlan:
    """The bodies and joints of one blade (see the module docstring for the rule)."""
    if blade.rigid is not None:
        return _rigid_plan(blade)
    xh = hinge_x(blade)
    width = names.segment_width(blade.n_bodies)
    d, root_len, chain = _chain_layout(blade, xh)
    # (name, kind, pos from parent, start from root, length, joints)
    raw: list[tuple[str, str, float, float, float, tuple[JointPlan, ...]]] = []
    hinges = _hinge_joints(blade)
    if xh > 0.0:
        raw.append((names.INBOARD_BODY, "inboard", 0.0, 0.0, xh, ()))
    # Origin of the previous body along the chain: the parent's origin (the
    # blade root) lies xh inboard of the chain's.
    x_prev = -xh
    if root_len > 0.0:
        raw.append((names.ROOT_BODY, "root", xh, xh, root_len, hinges))
        hinges, x_prev = (), 0.0
    for i, (x, length) in enumerate(chain):
        theta = twist_at(blade, xh + x)
        joints = tuple(
            JointPlan(names.segment_joint(i, dof, width), dof, False,
                      twisted_axis(CHAIN_AXES[dof], theta), k, blade.damping_time * k)
            for dof in blade.dofs
            for k in [chain_stiffness(blade, dof, xh + i * d, d)])
        if hinges:
            hinges, joints = _merge_coincident(hinges, joints)
        raw.append((names.segment_body(i, width), "segment", x - x_prev, xh + x, length,
                    hinges + joints))
        hinges, x_prev = (), x
    starts = [r[3] for r in raw]
    extra: list[list[Inertial]] = [[] for _ in raw]
    for p in blade.point_masses:
        xp = p.station * blade.length
        j = max(i for i, s in enumerate(starts) if s <= xp + _STATION_TOL * blade.length)
        extra[j].append(_point_inertial(p, xp - starts[j]))
    bodies = []
    # The moving bodies (all but the welded inboard one): inertia about the
    # axis, largest principal inertia, name, turned by a torsion joint.
    moving: list[tuple[float, float, str, bool]] = []
    for (name, kind, pos, start, length, joints), pms in zip(raw, extra, strict=True):
        inertial = combine([_span(blade, start, length), *pms])
        if pms:
            check_triangle(inertial.inertia, name)
        if kind != "inboard":
            moving.append((axial_inertia(inertial.mass, inertial.com, inertial.inertia),
                           float(np.linalg.eigvalsh(inertial.inertia)[-1]), name,
                           kind == "segment"))
        inertial = Inertial(inertial.mass, inertial.com, floored(inertial.inertia))
        chord, thick, tw = _drawing(blade, start, length)
        bodies.append(BodyPlan(name, kind, pos, start, length, inertial, joints, chord, thick,
                               tw))
    axial, largest, body_names, twisting = (list(c) for c in zip(*moving, strict=True))
    pitch = blade.hinge is not None and "pitch" in blade.hinge.dofs
    refuse_massless_torsion(axial, largest, body_names, twisting, blade.dofs, pitch)
    return BladePlan(tuple(bodies), xh, d)
