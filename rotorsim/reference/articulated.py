"""Rigid articulated blade with hinge offset and hinge springs, in closed form.

Model
-----
One uniform rigid blade (length L, mass per length mu, section rotary inertia
rho*I_flap, rho*I_lag per length) hinged at radius e on the rotating hub,
the frame spinning at Omega about z. The hinge is, in series, an axial slide
u, then torsion alpha (about x), flap phi (about -y, rotorsim's sign: tip
up) and lag zeta (about z) hinges with springs k_u, k_alpha, k_beta, k_zeta:
``BladeSpec(scheme="uniform", n_bodies=1)`` with ``root_offset=e``, joint
stiffness = section stiffness / L. The body is MuJoCo's box: mass m = mu L,
centre inertia J_x = L (rho I_f + rho I_l), J_y = m L^2/12 + L rho I_f,
J_z = m L^2/12 + L rho I_l.

With S = m L/2 (first moment about the hinge), r = e + u_s (hinge radius
after the static stretch u_s = Omega^2 S'/(k_u - Omega^2 m), S' = m (e +
L/2), zero without an axial DOF), and the inertias about the hinge
I_beta = m L^2/3 + L rho I_f, I_zeta = m L^2/3 + L rho I_l, the linearised
equations split into two uncoupled pairs (derivation in
``docs/analytic-models.md``)::

    in plane (u, zeta):
        m u''       - 2 Omega S zeta' + (k_u - Omega^2 m) u        = 0
        I_zeta zeta'' + 2 Omega S u'  + (k_zeta + Omega^2 S r) zeta = 0
    out of plane (alpha, phi):
        J_x alpha'' + 2 Omega L rho I_f phi' + (k_alpha + Omega^2 L (rho I_l - rho I_f)) alpha = 0
        I_beta phi'' - 2 Omega L rho I_f alpha'
                     + (k_beta + Omega^2 (I_beta - 2 L rho I_f + S r)) phi = 0

So a flap-only blade has

    omega_beta^2 = k_beta / I_beta + Omega^2 (1 + (e S - 2 L rho I_f) / I_beta)

(the classic 1 + 3e/(2L) for rho I_f = 0), and a lag-only blade

    omega_zeta^2 = (k_zeta + Omega^2 e S) / I_zeta.

The section's rotary inertia adds to the hinge inertia and, for flap, takes
away twice its share of the centrifugal stiffness (the body's own
centrifugal moment (J_z - J_x) Omega^2 = (m L^2/12 - L rho I_f) Omega^2).
Each coupled pair is a quadratic in omega^2 when undamped
(:func:`coupled_pair_frequencies_hz`). Joint damping beta k (``damping_time``)
is included in :func:`articulated_modes`.

:func:`analytic_modes` dispatches a :class:`rotorsim.RotorSpec` to whichever
analytic model describes it (this one, the double pendulum, Coleman's rotor).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from rotorsim.common.modes import Modes
from rotorsim.reference.double_pendulum import (
    DoublePendulumParams,
    double_pendulum_frequencies,
    modes_from_matrices,
)
from rotorsim.spec import DOF_KINDS, BeamSection, BladeSpec, RotorSpec

__all__ = [
    "ArticulatedBladeParams",
    "ArticulatedMatrices",
    "analytic_modes",
    "articulated_matrices",
    "articulated_modes",
    "coupled_pair_frequencies_hz",
    "flap_frequency_hz",
    "lag_frequency_hz",
]


@dataclass(frozen=True)
class ArticulatedBladeParams:
    """A rigid blade on a spring hinge at radius e (a ``uniform`` one-body blade).

    Parameters
    ----------
    length : float
        Blade length L from the hinge [m].
    mass_per_length : float
        mu [kg/m].
    rot_inertia_flap, rot_inertia_lag : float
        Section rotary inertia per length rho*I_y, rho*I_z [kg m].
    hinge_offset : float
        Hinge radius e [m].
    k_flap, k_lag, k_torsion, k_axial : float
        Hinge springs k_beta, k_zeta [N m/rad], k_alpha [N m/rad], k_u [N/m].
    damping_time : float
        Joint damping beta [s] (damping beta * k on every joint).
    dofs : tuple of str
        Joint DOFs present (rotorsim names).
    chord, thickness : float
        Drawn box b, h [m] (geometry only).
    """

    length: float
    mass_per_length: float
    rot_inertia_flap: float
    rot_inertia_lag: float
    hinge_offset: float
    k_flap: float = 1.0
    k_lag: float = 1.0
    k_torsion: float = 1.0
    k_axial: float = 1.0
    damping_time: float = 0.0
    dofs: tuple[str, ...] = ("flap", "lag")
    chord: float = 0.1
    thickness: float = 0.02

    @property
    def mass(self) -> float:
        """m = mu L [kg]."""
        return self.mass_per_length * self.length

    @property
    def first_moment(self) -> float:
        """S = m L / 2 about the hinge [kg m]."""
        return self.mass * self.length / 2.0

    @property
    def flap_inertia(self) -> float:
        """I_beta = m L^2/3 + L rho I_f about the hinge [kg m^2]."""
        return self.mass * self.length**2 / 3.0 + self.length * self.rot_inertia_flap

    @property
    def lag_inertia(self) -> float:
        """I_zeta = m L^2/3 + L rho I_l about the hinge [kg m^2]."""
        return self.mass * self.length**2 / 3.0 + self.length * self.rot_inertia_lag

    @property
    def torsion_inertia(self) -> float:
        """J_x = L (rho I_f + rho I_l) [kg m^2]."""
        return self.length * (self.rot_inertia_flap + self.rot_inertia_lag)

    @classmethod
    def from_rotor(cls, rotor: RotorSpec) -> ArticulatedBladeParams:
        """The blade of a rotor with ``uniform`` one-body blades."""
        b = rotor.blade
        if b.n_bodies != 1 or b.scheme != "uniform":
            raise ValueError("an articulated blade is a uniform one-body blade")
        s = b.section
        return cls(length=b.length, mass_per_length=s.mass_per_length,
                   rot_inertia_flap=s.rot_inertia_flap, rot_inertia_lag=s.rot_inertia_lag,
                   hinge_offset=b.root_offset, k_flap=b.joint_stiffness("flap"),
                   k_lag=b.joint_stiffness("lag"), k_torsion=b.joint_stiffness("torsion"),
                   k_axial=b.joint_stiffness("axial"), damping_time=b.damping_time,
                   dofs=b.dofs, chord=s.chord, thickness=s.thickness)

    def to_rotor(self, name: str = "articulated", n_blades: int = 1) -> RotorSpec:
        """The same blade as a rotorsim rotor on a rigid hub (section stiffness = k L)."""
        ln = self.length
        sec = BeamSection(ea=self.k_axial * ln, ei_flap=self.k_flap * ln,
                          ei_lag=self.k_lag * ln, gj=self.k_torsion * ln,
                          mass_per_length=self.mass_per_length,
                          rot_inertia_flap=self.rot_inertia_flap,
                          rot_inertia_lag=self.rot_inertia_lag,
                          chord=self.chord, thickness=self.thickness)
        blade = BladeSpec(section=sec, length=ln, n_bodies=1, dofs=self.dofs,
                          scheme="uniform", root_offset=self.hinge_offset,
                          damping_time=self.damping_time)
        return RotorSpec(blade=blade, n_blades=n_blades, name=name)


def flap_frequency_hz(params: ArticulatedBladeParams, speed_hz: float) -> float:
    """Rotating flap frequency of a flap-only blade [Hz].

    omega^2 = k_beta / I_beta + Omega^2 (1 + (e S - 2 L rho I_f) / I_beta).
    """
    w2 = (2.0 * math.pi * speed_hz) ** 2
    ib = params.flap_inertia
    sec = params.length * params.rot_inertia_flap
    om2 = params.k_flap / ib + w2 * (1.0 + (params.hinge_offset * params.first_moment
                                             - 2.0 * sec) / ib)
    return math.sqrt(om2) / (2.0 * math.pi)


def lag_frequency_hz(params: ArticulatedBladeParams, speed_hz: float) -> float:
    """Rotating lag frequency of a lag-only blade [Hz].

    omega^2 = (k_zeta + Omega^2 e S) / I_zeta; imaginary (returned as NaN)
    where negative.
    """
    w2 = (2.0 * math.pi * speed_hz) ** 2
    om2 = (params.k_lag + w2 * params.hinge_offset * params.first_moment) / params.lag_inertia
    return math.sqrt(om2) / (2.0 * math.pi) if om2 >= 0 else math.nan


def coupled_pair_frequencies_hz(m1: float, k1: float, m2: float, k2: float,
                                g: float) -> tuple[float, float]:
    """Undamped frequencies [Hz] of ``m1 x'' - g y' + k1 x = 0, m2 y'' + g x' + k2 y = 0``.

    The roots omega^2 of ``(k1 - m1 w^2)(k2 - m2 w^2) - g^2 w^2 = 0``, i.e.
    ``m1 m2 w^4 - (m1 k2 + m2 k1 + g^2) w^2 + k1 k2 = 0``; units SI (g in
    N s/m or N m s). NaN for a root that is not real and positive.
    """
    a, b, c = m1 * m2, -(m1 * k2 + m2 * k1 + g * g), k1 * k2
    disc = b * b - 4.0 * a * c
    if disc < 0:
        return math.nan, math.nan
    sq = math.sqrt(disc)
    roots = sorted(((-b - sq) / (2.0 * a), (-b + sq) / (2.0 * a)))
    lo, hi = (math.sqrt(r) / (2.0 * math.pi) if r > 0 else math.nan for r in roots)
    return lo, hi


@dataclass(frozen=True)
class ArticulatedMatrices:
    """Linearised blade at one speed, DOFs in rotorsim's order (axial, torsion, flap, lag).

    Attributes
    ----------
    speed_hz : float
        Rotor speed n [Hz].
    mass, gyroscopic, damping, stiffness : numpy.ndarray
        (4, 4) M, G (skew, Coriolis and gyroscopic), C (joints) and K
        (springs plus centrifugal) [SI].
    stretch : float
        Static axial stretch u_s [m].
    dof_names : tuple of str
        ``("axial", "torsion", "flap", "lag")``.
    """

    speed_hz: float
    mass: np.ndarray
    gyroscopic: np.ndarray
    damping: np.ndarray
    stiffness: np.ndarray
    stretch: float
    dof_names: tuple[str, ...] = DOF_KINDS


def articulated_matrices(params: ArticulatedBladeParams,
                         speed_hz: float) -> ArticulatedMatrices:
    """Closed-form 4-DOF matrices of the articulated blade at ``speed_hz`` [Hz].

    All four DOFs, whatever ``params.dofs`` says; the stretch only with an
    axial DOF.
    """
    om = 2.0 * math.pi * speed_hz
    w2 = om * om
    m, s, ln = params.mass, params.first_moment, params.length
    e = params.hinge_offset
    u_s = 0.0
    if "axial" in params.dofs and speed_hz != 0.0:
        u_s = w2 * m * (e + ln / 2.0) / (params.k_axial - w2 * m)
    r = e + u_s
    sec_f, sec_l = ln * params.rot_inertia_flap, ln * params.rot_inertia_lag
    ib, iz = params.flap_inertia, params.lag_inertia
    ax, to, fl, lg = 0, 1, 2, 3
    mass = np.diag([m, params.torsion_inertia, ib, iz])
    gyr = np.zeros((4, 4))
    gyr[lg, ax], gyr[ax, lg] = 2.0 * om * s, -2.0 * om * s
    gyr[to, fl], gyr[fl, to] = 2.0 * om * sec_f, -2.0 * om * sec_f
    springs = np.array([params.k_axial, params.k_torsion, params.k_flap, params.k_lag])
    stiff = np.diag(springs + w2 * np.array([-m, sec_l - sec_f, ib - 2.0 * sec_f + s * r, s * r]))
    return ArticulatedMatrices(speed_hz=float(speed_hz), mass=mass, gyroscopic=gyr,
                               damping=np.diag(params.damping_time * springs),
                               stiffness=stiff, stretch=u_s)


def articulated_modes(params: ArticulatedBladeParams, speed_hz: float) -> Modes:
    """Rotating-frame modes of the articulated blade (absent DOFs struck out)."""
    mats = articulated_matrices(params, speed_hz)
    keep = [i for i, n in enumerate(DOF_KINDS) if n in params.dofs]
    sub = np.ix_(keep, keep)
    return modes_from_matrices(mats.mass[sub], (mats.gyroscopic + mats.damping)[sub],
                               mats.stiffness[sub], speed_hz=speed_hz, model="articulated",
                               dof_names=tuple(DOF_KINDS[i] for i in keep))


def _repeat(modes: Modes, n_blades: int) -> Modes:
    if n_blades == 1:
        return modes
    lam = np.repeat(modes.eigenvalues, n_blades)
    names = tuple(f"blade{k}/{n}" for k in range(n_blades) for n in modes.dof_names)
    return replace(modes, eigenvalues=lam, dof_names=names)


def analytic_modes(rotor: RotorSpec, speed_hz: float) -> Modes:
    """Analytic rotating-frame modes of a rotor, where a closed-form model exists.

    Supported: ``uniform`` blades of one body (articulated blade) or two
    bodies (double pendulum), any DOFs, on a rigid hub (each blade's modes
    repeated ``n_blades`` times); and N >= 3 one-body lag-only blades on a
    hub with only x and y springs (Coleman, :mod:`rotorsim.reference.coleman`).

    Parameters
    ----------
    rotor : RotorSpec
        The rotor.
    speed_hz : float
        Rotor speed n [Hz].

    Returns
    -------
    Modes
        Eigenvalues only (:func:`~rotorsim.reference.double_pendulum.modes_from_matrices`):
        ``frequencies_hz`` ascending [Hz], as many modes as the MuJoCo model has DOFs.

    Raises
    ------
    NotImplementedError
        For any other rotor.
    """
    b = rotor.blade
    if rotor.hub is None and b.scheme == "uniform" and b.n_bodies == 1:
        return _repeat(articulated_modes(ArticulatedBladeParams.from_rotor(rotor), speed_hz),
                       rotor.n_blades)
    if rotor.hub is None and b.scheme == "uniform" and b.n_bodies == 2:
        one = replace(rotor, n_blades=1)
        return _repeat(double_pendulum_frequencies(DoublePendulumParams.from_rotor(one),
                                                   speed_hz), rotor.n_blades)
    if rotor.hub is not None:
        from rotorsim.reference.coleman import ColemanParams, coleman_modes

        try:
            params = ColemanParams.from_rotor(rotor)
        except ValueError as exc:
            raise NotImplementedError(f"no analytic model for {rotor.name!r}: {exc}") from None
        return coleman_modes(params, speed_hz)
    raise NotImplementedError(
        f"no analytic model for {rotor.name!r}: needs uniform blades of 1 or 2 bodies on a "
        "rigid hub, or 1-body lag-only blades on an x-y hub (Coleman)")
