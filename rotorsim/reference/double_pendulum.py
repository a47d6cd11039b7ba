"""Rotating rigid double pendulum of the seed paper (Section 3, Tables 1-6), in closed form.

Model
-----
Two uniform rigid boxes (length l, chord b, thickness h, mass m/2 each) in
series along the rotating x axis, the frame spinning at Omega about z. Joint
1 sits at radius e (``root_offset``, 0 in the paper), joint 2 at the outer
end of body 1. Each joint is, in series: an axial slide u along the parent's
x axis, then torsion alpha (about x), flap beta (about y) and lag gamma
(about z) hinges about the slid point, each with a linear spring; the
lateral displacements v, w are blocked. This is exactly the chain that
``BladeSpec(scheme="uniform", n_bodies=2)`` builds (joint stiffness =
section stiffness / (L/2)). The DOF vector is the paper's (eq. 2)::

    u = (u1, u2, gamma1, gamma2, alpha1, alpha2, beta1, beta2)

with beta a rotation about +y as in the paper (rotorsim's flap hinge turns
about -y: beta = -flap; frequencies do not depend on the sign).

The linearised equation of motion is the paper's eq. (1)::

    (K_s - Omega^2 K_f + Omega^2 K_g) u + 2 Omega D_g u' + M_s u'' = 0

linearised about the spun-up equilibrium: the axial springs stretch by
(u1s, u2s) under the centrifugal load (``prestretch=True``, what a MuJoCo
model does), or not at all (``prestretch=False``: the paper's a priori
linearisation, equivalent to axial springs preloaded by the centrifugal
force so that the spun-up equilibrium is the drawn geometry). The order of
the three hinges inside a joint does not matter: all angles vanish at the
equilibrium, two hinge orders differ by a change of coordinates that is the
identity to first order, and such a change leaves the linearisation at an
equilibrium unchanged (derivation in ``docs/analytic-models.md``). The slide
comes first, so the hinges turn about the stretched joint position.

The closed-form entries (m_b = m/2; body centre inertias J_x = m_b (b^2 +
h^2)/12, J_y = m_b (l^2 + h^2)/12, J_z = m_b (l^2 + b^2)/12, or in general
the box's l^2/12 terms plus the section's rotary inertia; r1 = e + u1s;
s = l + u2s + l/2 the distance from joint 1 to the centre of body 2;
a1 = r1 + l/2, a2 = r1 + s the centre radii)::

    M_s   uu: m_b [[2, 1], [1, 1]]
          gg: [[m_b (l^2/4 + s^2) + 2 J_z, m_b s l/2 + J_z], [., m_b l^2/4 + J_z]]
          aa: J_x [[2, 1], [1, 1]]        bb: as gg with J_y
    K_f   uu: m_b [[2, 1], [1, 1]]       gg: m_b [[l^2/4 + s^2, s l/2], [., l^2/4]]
          aa: (J_y - J_z) [[2, 1], [1, 1]]   bb: (J_x - J_z) [[2, 1], [1, 1]]
    K_g   gg = bb: m_b [[a1 l/2 + a2 s, a2 l/2], [., a2 l/2]]
    D_g   (g, u): m_b [[l/2 + s, s], [l/2, l/2]],  (u, g) = -(g, u)^T
          (b, a): (J_x + J_y - J_z)/2 [[2, 1], [1, 1]],  (a, b) = -(b, a)^T
    K_s   diag(c1, c1, c6, c6, c4, c4, c5, c5)

K_f collects the translational centrifugal softening and the body's own
centrifugal moment, K_g the geometric stiffness (centrifugal force on the
foreshortening of the centres), D_g the Coriolis (u-gamma) and gyroscopic
(alpha-beta) couplings. The stretch solves the 2 x 2 static equations
``c1 u1 = Omega^2 m_b (a1 + a2)``, ``c1 u2 = Omega^2 m_b a2``.

Spring constants of Table 6
---------------------------
The paper does not print c1, c4, c5, c6 or m. All four are c_i = 1 Hz in the
paper's hub convention, k_i = (2 pi c_i)^2 m_i with m_i = M_s[i, i] of the
first DOF of each kind at rest (the generalised mass of the rigid pendulum
moved in that DOF alone): with ``prestretch=False`` this reproduces all eight
published ANALYTICAL frequencies to the printed digit. The mass m cancels
(every matrix scales with it), so it cannot be recovered; see
:func:`rotorsim.reference.fit.fit_table6`. The published table is read by
:func:`rotorsim.reference.tables.read_table6`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from rotorsim.common.modes import Modes
from rotorsim.reference.tables import Table6Row, read_table6
from rotorsim.spec import DOF_KINDS, BeamSection, BladeSpec, RotorSpec

__all__ = [
    "PAPER_DOFS",
    "DoublePendulumMatrices",
    "DoublePendulumParams",
    "Table6Row",  # re-exported from .tables: rotorsim.validate reads it here
    "double_pendulum_frequencies",
    "double_pendulum_matrices",
    "equilibrium_stretch",
    "modes_from_matrices",
    "read_table6",  # re-exported from .tables, as Table6Row
]

#: The paper's DOF order (eq. 2).
PAPER_DOFS: tuple[str, ...] = ("u1", "u2", "gamma1", "gamma2", "alpha1", "alpha2",
                               "beta1", "beta2")
_KIND_OF = {"u": "axial", "gamma": "lag", "alpha": "torsion", "beta": "flap"}


# ------------------------------------------------------------------ results


def modes_from_matrices(
    mass: np.ndarray,
    damping: np.ndarray,
    stiffness: np.ndarray,
    *,
    speed_hz: float,
    model: str,
    dof_names: tuple[str, ...],
) -> Modes:
    """Eigenvalues of ``M q'' + D q' + K q = 0`` as :class:`~rotorsim.common.modes.Modes`.

    Eigenvalues only (no shapes, labels or weights): those with Im > 0 and
    each real one (a mode of zero frequency), sorted by (Im, Re) like the
    MBS modes; method ``analytic-<model>``, rotating frame.

    Parameters
    ----------
    mass, damping, stiffness : numpy.ndarray
        (n, n) M [kg, kg m^2], D (damping plus gyroscopic) and K, SI units.
    speed_hz : float
        Rotor speed [Hz], recorded.
    model : str
        Model name, recorded.
    dof_names : tuple of str
        DOF names, recorded.
    """
    n = mass.shape[0]
    a = np.block([[np.zeros((n, n)), np.eye(n)],
                  [-np.linalg.solve(mass, stiffness), -np.linalg.solve(mass, damping)]])
    lam = np.linalg.eigvals(a)
    scale = np.abs(lam) + 1e-12
    real = np.abs(lam.imag) <= 1e-9 * scale
    lam = np.where(real, lam.real + 0j, lam)
    lam = lam[(lam.imag > 0) | real]
    lam = lam[np.lexsort((lam.real, lam.imag))]
    return Modes(speed_hz=float(speed_hz), method=f"analytic-{model}", eigenvalues=lam,
                 dof_names=tuple(dof_names))


# ------------------------------------------------------------------ parameters


@dataclass(frozen=True)
class DoublePendulumParams:
    """Two equal rigid bodies on spring joints, as a ``uniform`` two-body blade.

    Parameters
    ----------
    body_length : float
        Length l of each body [m] (blade length 2 l).
    mass_per_length : float
        mu [kg/m]; each body has mass mu l.
    rot_inertia_flap, rot_inertia_lag : float
        Section rotary inertia per length rho*I_y, rho*I_z [kg m]
        (mu h^2/12 and mu b^2/12 for a solid box).
    k_axial, k_torsion, k_flap, k_lag : float
        Spring constant of each joint (both joints alike) [N/m, N m/rad]:
        the paper's c1, c4, c5, c6.
    root_offset : float
        Radius e of joint 1 [m].
    damping_time : float
        Joint damping beta [s]: each joint has damping beta * k.
    dofs : tuple of str
        Joint DOFs present (rotorsim names); absent ones are struck out.
    chord, thickness : float
        b, h [m] (geometry of the drawn boxes only).
    """

    body_length: float
    mass_per_length: float
    rot_inertia_flap: float
    rot_inertia_lag: float
    k_axial: float
    k_torsion: float
    k_flap: float
    k_lag: float
    root_offset: float = 0.0
    damping_time: float = 0.0
    dofs: tuple[str, ...] = DOF_KINDS
    chord: float = 0.1
    thickness: float = 0.02

    @property
    def body_mass(self) -> float:
        """Mass of one body m_b = m/2 [kg]."""
        return self.mass_per_length * self.body_length

    def centre_inertia(self) -> tuple[float, float, float]:
        """Principal inertia (J_x, J_y, J_z) of one body about its centre [kg m^2]."""
        ln, mb = self.body_length, self.body_mass
        return (ln * (self.rot_inertia_flap + self.rot_inertia_lag),
                mb * ln**2 / 12.0 + ln * self.rot_inertia_flap,
                mb * ln**2 / 12.0 + ln * self.rot_inertia_lag)

    def generalised_masses(self) -> dict[str, float]:
        """m_i of the paper's frequency convention, per DOF kind [kg, kg m^2].

        M_s[i, i] at rest of u1, alpha1, beta1, gamma1: the rigid pendulum
        moved in that DOF alone.
        """
        m0 = double_pendulum_matrices(replace(self, root_offset=0.0), 0.0).mass
        return {"axial": m0[0, 0], "torsion": m0[4, 4], "flap": m0[6, 6], "lag": m0[2, 2]}

    @classmethod
    def box(cls, length: float, chord: float, thickness: float, mass: float,
            frequencies_hz: tuple[float, float, float, float] = (1.0, 1.0, 1.0, 1.0),
            *, root_offset: float = 0.0, damping_time: float = 0.0,
            dofs: tuple[str, ...] = DOF_KINDS) -> DoublePendulumParams:
        """Two solid boxes l x b x h of total mass m, springs given as frequencies.

        Parameters
        ----------
        length, chord, thickness : float
            l (one body), b, h [m].
        mass : float
            Total mass m of both bodies [kg].
        frequencies_hz : tuple of 4 float
            (c1, c4, c5, c6) [Hz] for (axial, torsion, flap, lag):
            k_i = (2 pi c_i)^2 m_i (:meth:`generalised_masses`).
        root_offset, damping_time, dofs
            As the fields of the same names.
        """
        mu = mass / (2.0 * length)
        base = cls(body_length=length, mass_per_length=mu,
                   rot_inertia_flap=mu * thickness**2 / 12.0,
                   rot_inertia_lag=mu * chord**2 / 12.0,
                   k_axial=1.0, k_torsion=1.0, k_flap=1.0, k_lag=1.0,
                   root_offset=root_offset, damping_time=damping_time, dofs=dofs,
                   chord=chord, thickness=thickness)
        gm = base.generalised_masses()
        ks = {kind: (2.0 * math.pi * c) ** 2 * gm[kind]
              for kind, c in zip(("axial", "torsion", "flap", "lag"), frequencies_hz,
                                 strict=True)}
        return replace(base, k_axial=ks["axial"], k_torsion=ks["torsion"],
                       k_flap=ks["flap"], k_lag=ks["lag"])

    @classmethod
    def paper(cls, frequencies_hz: tuple[float, float, float, float] = (1.0, 1.0, 1.0, 1.0),
              mass: float = 1.0) -> DoublePendulumParams:
        """Table 6's pendulum: l/b/h = 4/4/2 m per body (8 m in all), c = 1 Hz.

        ``mass`` [kg] is not in the paper and cancels out of every frequency.
        """
        return cls.box(4.0, 4.0, 2.0, mass, frequencies_hz)

    @classmethod
    def from_rotor(cls, rotor: RotorSpec) -> DoublePendulumParams:
        """The pendulum of a one-blade ``uniform`` two-body rotor on a rigid hub."""
        b = rotor.blade
        if b.n_bodies != 2 or b.scheme != "uniform" or rotor.hub is not None:
            raise ValueError("a double pendulum is a uniform 2-body blade on a rigid hub")
        s = b.section
        return cls(body_length=b.length / 2.0, mass_per_length=s.mass_per_length,
                   rot_inertia_flap=s.rot_inertia_flap, rot_inertia_lag=s.rot_inertia_lag,
                   k_axial=b.joint_stiffness("axial"), k_torsion=b.joint_stiffness("torsion"),
                   k_flap=b.joint_stiffness("flap"), k_lag=b.joint_stiffness("lag"),
                   root_offset=b.root_offset, damping_time=b.damping_time, dofs=b.dofs,
                   chord=s.chord, thickness=s.thickness)

    def to_rotor(self, name: str = "double-pendulum") -> RotorSpec:
        """The same system as a rotorsim rotor (section stiffness = k * l)."""
        ln = self.body_length
        sec = BeamSection(ea=self.k_axial * ln, ei_flap=self.k_flap * ln,
                          ei_lag=self.k_lag * ln, gj=self.k_torsion * ln,
                          mass_per_length=self.mass_per_length,
                          rot_inertia_flap=self.rot_inertia_flap,
                          rot_inertia_lag=self.rot_inertia_lag,
                          chord=self.chord, thickness=self.thickness)
        blade = BladeSpec(section=sec, length=2.0 * ln, n_bodies=2, dofs=self.dofs,
                          scheme="uniform", root_offset=self.root_offset,
                          damping_time=self.damping_time)
        return RotorSpec(blade=blade, name=name)


# ------------------------------------------------------------------ matrices


@dataclass(frozen=True)
class DoublePendulumMatrices:
    """The paper's eq. (1) matrices at one rotor speed, DOFs in :data:`PAPER_DOFS`.

    Attributes
    ----------
    speed_hz : float
        Rotor speed n [Hz].
    mass : numpy.ndarray
        M_s [kg, kg m, kg m^2].
    stiffness : numpy.ndarray
        K_s, the joint springs [N/m, N m/rad].
    centrifugal : numpy.ndarray
        K_f [kg, kg m^2] (enters as -Omega^2 K_f).
    geometric : numpy.ndarray
        K_g [kg m^2] (enters as +Omega^2 K_g).
    gyroscopic : numpy.ndarray
        D_g [kg, kg m, kg m^2], skew (enters as 2 Omega D_g).
    damping : numpy.ndarray
        Joint damping beta K_s [N s/m, N m s/rad].
    stretch : tuple of float
        Static axial stretch (u1s, u2s) [m] about which it is linearised.
    """

    speed_hz: float
    mass: np.ndarray
    stiffness: np.ndarray
    centrifugal: np.ndarray
    geometric: np.ndarray
    gyroscopic: np.ndarray
    damping: np.ndarray
    stretch: tuple[float, float]
    dof_names: tuple[str, ...] = PAPER_DOFS

    @property
    def omega(self) -> float:
        """Omega = 2 pi n [rad/s]."""
        return 2.0 * math.pi * self.speed_hz

    @property
    def effective_stiffness(self) -> np.ndarray:
        """K_s - Omega^2 K_f + Omega^2 K_g [N/m, N m/rad]."""
        w2 = self.omega**2
        return self.stiffness - w2 * self.centrifugal + w2 * self.geometric

    @property
    def effective_damping(self) -> np.ndarray:
        """2 Omega D_g + joint damping [N s/m, N m s/rad]."""
        return 2.0 * self.omega * self.gyroscopic + self.damping


def equilibrium_stretch(params: DoublePendulumParams, speed_hz: float) -> tuple[float, float]:
    """Static axial stretch (u1s, u2s) [m] of the two slides at rotor speed ``speed_hz`` [Hz].

    Solves ``k u1 = W m_b (a1 + a2)``, ``k u2 = W m_b a2`` with W = Omega^2 and
    the centre radii a1 = e + u1 + l/2, a2 = e + u1 + u2 + 3 l/2 (Cramer's
    rule). Zero without an axial DOF. Raises ``ValueError`` at the speed
    where the axial stiffness matrix is singular (static divergence).
    """
    if "axial" not in params.dofs or speed_hz == 0.0:
        return 0.0, 0.0
    w2 = (2.0 * math.pi * speed_hz) ** 2
    k, mb, ln, e = params.k_axial, params.body_mass, params.body_length, params.root_offset
    a10, a20 = e + ln / 2.0, e + 1.5 * ln
    p, q, r = k - 2.0 * w2 * mb, -w2 * mb, k - w2 * mb
    det = p * r - q * q
    if det == 0.0:
        raise ValueError(f"axial divergence at {speed_hz} Hz: no equilibrium")
    f1, f2 = w2 * mb * (a10 + a20), w2 * mb * a20
    return (f1 * r - q * f2) / det, (p * f2 - q * f1) / det


def double_pendulum_matrices(params: DoublePendulumParams, speed_hz: float = 0.0, *,
                             prestretch: bool = True) -> DoublePendulumMatrices:
    """Closed-form 8-DOF matrices of eq. (1) at rotor speed ``speed_hz`` [Hz].

    Parameters
    ----------
    params : DoublePendulumParams
        The pendulum.
    speed_hz : float
        Rotor speed n [Hz]; the matrices depend on it through the stretch.
    prestretch : bool
        Linearise about the stretched equilibrium (True, as MuJoCo) or the
        unstretched geometry (False, the paper's ANALYTICAL column).

    Returns
    -------
    DoublePendulumMatrices
        All eight DOFs, whatever ``params.dofs`` says.
    """
    u1s, u2s = equilibrium_stretch(params, speed_hz) if prestretch else (0.0, 0.0)
    ln, mb = params.body_length, params.body_mass
    jx, jy, jz = params.centre_inertia()
    s = ln + u2s + ln / 2.0
    a1 = params.root_offset + u1s + ln / 2.0
    a2 = params.root_offset + u1s + s
    pair = np.array([[2.0, 1.0], [1.0, 1.0]])
    u, g, a, b = slice(0, 2), slice(2, 4), slice(4, 6), slice(6, 8)
    z = np.zeros((8, 8))
    m, kf, kg, dg = z.copy(), z.copy(), z.copy(), z.copy()

    m[u, u] = mb * pair
    lever = np.array([[ln**2 / 4.0 + s * s, s * ln / 2.0], [s * ln / 2.0, ln**2 / 4.0]])
    m[g, g] = mb * lever + jz * pair
    m[a, a] = jx * pair
    m[b, b] = mb * lever + jy * pair

    kf[u, u] = mb * pair
    kf[g, g] = mb * lever
    kf[a, a] = (jy - jz) * pair
    kf[b, b] = (jx - jz) * pair

    geo = mb * np.array([[a1 * ln / 2.0 + a2 * s, a2 * ln / 2.0],
                         [a2 * ln / 2.0, a2 * ln / 2.0]])
    kg[g, g] = geo
    kg[b, b] = geo

    cor = mb * np.array([[ln / 2.0 + s, s], [ln / 2.0, ln / 2.0]])
    dg[g, u] = cor
    dg[u, g] = -cor.T
    gyr = 0.5 * (jx + jy - jz) * pair
    dg[b, a] = gyr
    dg[a, b] = -gyr.T

    ks = np.diag([params.k_axial] * 2 + [params.k_lag] * 2 + [params.k_torsion] * 2
                 + [params.k_flap] * 2)
    return DoublePendulumMatrices(speed_hz=float(speed_hz), mass=m, stiffness=ks,
                                  centrifugal=kf, geometric=kg, gyroscopic=dg,
                                  damping=params.damping_time * ks, stretch=(u1s, u2s))


def double_pendulum_frequencies(params: DoublePendulumParams, speed_hz: float, *,
                                prestretch: bool = True) -> Modes:
    """Rotating-frame modes of the pendulum at ``speed_hz`` [Hz] (absent DOFs struck).

    Returns
    -------
    Modes
        ``frequencies_hz`` ascending [Hz]; DOFs in the paper's order.
    """
    mats = double_pendulum_matrices(params, speed_hz, prestretch=prestretch)
    keep = [i for i, n in enumerate(PAPER_DOFS) if _KIND_OF[n[:-1]] in params.dofs]
    sub = np.ix_(keep, keep)
    return modes_from_matrices(mats.mass[sub], mats.effective_damping[sub],
                               mats.effective_stiffness[sub], speed_hz=speed_hz,
                               model="double-pendulum",
                               dof_names=tuple(PAPER_DOFS[i] for i in keep))
