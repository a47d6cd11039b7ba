"""Coleman's ground-resonance model: N >= 3 lag-hinged rigid blades on a compliant hub.

Model
-----
N identical rigid blades (length L, mass m = mu L, first moment about the
hinge S = m L/2, hinge inertia I_zeta = m L^2/3 + L rho I_lag) on lag hinges
at radius e with spring k_zeta and damper c_zeta, on a hub node of mass M_h
with in-plane springs k_x, k_y and dampers c_x, c_y. Everything is written
in the frame spinning at Omega about z, where blade k sits at the fixed
azimuth psi_k = 2 pi k / N; M = M_h + N m is the total in-plane mass.

Multiblade coordinates (constant in this frame; N >= 3 so that
sum cos 2 psi_k = sum sin 2 psi_k = 0)::

    zeta_k = zeta_0 + zeta_c cos psi_k + zeta_s sin psi_k + (reactionless terms)

The hub couples only to the cyclic pair (zeta_c, zeta_s). With
K_zeta = k_zeta + Omega^2 e S and q = (x, y, zeta_c, zeta_s)::

    M_r = [[M, 0, 0, -NS/2], [0, M, NS/2, 0], [0, NS/2, N I_zeta/2, 0],
           [-NS/2, 0, 0, N I_zeta/2]]
    G_r = Omega [[0, -2M, -NS, 0], [2M, 0, 0, -NS], [NS, 0, 0, 0], [0, NS, 0, 0]]
    K_r = [[k_x - Omega^2 M, 0, 0, Omega^2 NS/2], [0, k_y - Omega^2 M, -Omega^2 NS/2, 0],
           [0, -Omega^2 NS/2, N K_zeta/2, 0], [Omega^2 NS/2, 0, 0, N K_zeta/2]]
    C_r = diag(c_x, c_y, N c_zeta/2, N c_zeta/2)

and ``M_r q'' + (G_r + C_r) q' + K_r q = 0``. The collective and the N - 3
reactionless lag modes are ``I_zeta zeta'' + c_zeta zeta' + K_zeta zeta = 0``
each (N - 2 of them). Derivation in ``docs/analytic-models.md``.

Hub frame
---------
rotorsim's hub springs and dampers turn with the rotor. For an isotropic
hub (k_x = k_y) the spring force -k r is the same vector in every frame, so
rotating and fixed springs are the same system (and so is the hub mass). A
damper is not: a fixed damper acts on the absolute velocity r' + Omega e_z x r,
so in the rotating frame it is a rotating damper plus the circulatory
stiffness c Omega [[0, -1], [1, 0]] on (x, y). ``hub_damping_frame="fixed"``
adds that term (isotropic c only: anisotropic fixed dampers make the
rotating-frame equations periodic). With rotating dampers only (rotorsim)
every damper is positive in the rotating frame, and by the Kelvin-Tait-
Chetaev theorem the damped rotor is stable exactly where K_r is positive
definite: it loses stability at the speed where det K_r = 0,

    (k_h - M W)(k_zeta + e S W) = (N S^2 / 2) W^2,   W = Omega^2,

whatever the damping (:func:`rotating_damping_boundary_hz`), and stays
unstable above it: supercritical whirl driven by rotating damping, not the
classic (Deutsch) ground-resonance boundary of fixed landing-gear damping.

Coalescence band
----------------
The undamped band is the interval of rotor speeds where the undamped cyclic
system has an eigenvalue with positive real part. Its edges are collisions of
two eigenvalues on the imaginary axis: the regressing lag mode (fixed-frame
frequency Omega - nu_zeta) and the forward hub mode (omega_h) merge. For an
isotropic hub the cyclic system is the complex 2-DOF system in z = x + i y,
w = zeta_c + i zeta_s, whose fixed-frame eigenvalues are the rotating-frame
ones plus i Omega, the same shift for both colliding eigenvalues; so the
band (and its growth rates) is the same in both frames. In rotating-frame
frequency omega the characteristic equation is the real quartic

    (k_h - M (omega + Omega)^2)(K_zeta - I_zeta omega^2) - (N S^2/2)(omega + Omega)^4 = 0

and the band is where two of its roots are complex (negative discriminant).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, replace

import numpy as np
import scipy.optimize

from rotorsim.build.physics import hub_stiffness
from rotorsim.common.modes import Modes
from rotorsim.common.search import bisect_change, flagged_runs
from rotorsim.reference.double_pendulum import modes_from_matrices
from rotorsim.spec import BeamSection, BladeSpec, HubSpec, RotorSpec

__all__ = [
    "CYCLIC_DOFS",
    "ColemanMatrices",
    "ColemanParams",
    "SpeedBand",
    "coalescence_band",
    "coalescence_band_discriminant",
    "coleman_matrices",
    "coleman_modes",
    "max_growth_rate",
    "rotating_damping_boundary_hz",
    "stability_boundaries",
    "unstable_intervals",
    "whirl_eigenvalues",
]

#: DOFs of the cyclic (hub-coupled) subsystem.
CYCLIC_DOFS: tuple[str, ...] = ("hub/x", "hub/y", "lag/cos", "lag/sin")


@dataclass(frozen=True)
class ColemanParams:
    """N lag-hinged rigid blades on a hub with in-plane springs.

    Parameters
    ----------
    n_blades : int
        N >= 3.
    blade_length : float
        L [m] from the hinge.
    mass_per_length : float
        mu [kg/m].
    rot_inertia_lag : float
        Section rotary inertia per length rho*I_lag [kg m].
    hinge_offset : float
        e [m].
    k_lag : float
        Lag spring k_zeta [N m/rad].
    c_lag : float
        Lag damper c_zeta [N m s/rad].
    hub_mass : float
        Hub node mass M_h [kg].
    k_hub : tuple of 2 float
        (k_x, k_y) [N/m].
    c_hub : tuple of 2 float
        (c_x, c_y) [N s/m].
    hub_damping_frame : str
        ``"rotating"`` (rotorsim's hub) or ``"fixed"`` (isotropic c only).
    """

    n_blades: int
    blade_length: float
    mass_per_length: float
    rot_inertia_lag: float
    hinge_offset: float
    k_lag: float
    hub_mass: float
    k_hub: tuple[float, float]
    c_lag: float = 0.0
    c_hub: tuple[float, float] = (0.0, 0.0)
    hub_damping_frame: str = "rotating"

    def __post_init__(self) -> None:
        if self.n_blades < 3:
            raise ValueError(f"Coleman's model needs n_blades >= 3, got {self.n_blades}")
        if self.hub_damping_frame not in ("rotating", "fixed"):
            raise ValueError(f"hub_damping_frame must be 'rotating' or 'fixed', "
                             f"got {self.hub_damping_frame!r}")
        if self.hub_damping_frame == "fixed" and self.c_hub[0] != self.c_hub[1]:
            raise ValueError("fixed-frame hub damping must be isotropic (c_x == c_y)")

    @property
    def blade_mass(self) -> float:
        """m = mu L [kg]."""
        return self.mass_per_length * self.blade_length

    @property
    def first_moment(self) -> float:
        """S = m L/2 [kg m]."""
        return self.blade_mass * self.blade_length / 2.0

    @property
    def lag_inertia(self) -> float:
        """I_zeta = m L^2/3 + L rho I_lag [kg m^2]."""
        return self.blade_mass * self.blade_length**2 / 3.0 + \
            self.blade_length * self.rot_inertia_lag

    @property
    def total_mass(self) -> float:
        """M = M_h + N m [kg]."""
        return self.hub_mass + self.n_blades * self.blade_mass

    def undamped(self) -> ColemanParams:
        """The same rotor with every damper removed."""
        return replace(self, c_lag=0.0, c_hub=(0.0, 0.0))

    @classmethod
    def from_rotor(cls, rotor: RotorSpec) -> ColemanParams:
        """From a rotorsim rotor: 1-body lag-only uniform blades, hub springs x, y only."""
        b, hub = rotor.blade, rotor.hub
        if hub is None:
            raise ValueError("Coleman's model needs a hub")
        if b.n_bodies != 1 or b.scheme != "uniform" or b.dofs != ("lag",):
            raise ValueError("Coleman's model needs uniform one-body lag-only blades")
        if rotor.n_blades < 3:
            raise ValueError("Coleman's model needs n_blades >= 3")
        k = hub_stiffness(rotor)
        if not all(math.isinf(v) for v in k[2:]) or any(math.isinf(v) for v in k[:2]):
            raise ValueError("Coleman's model needs hub springs on x and y only (others inf)")
        k_lag = b.joint_stiffness("lag")
        return cls(n_blades=rotor.n_blades, blade_length=b.length,
                   mass_per_length=b.section.mass_per_length,
                   rot_inertia_lag=b.section.rot_inertia_lag, hinge_offset=b.root_offset,
                   k_lag=k_lag, c_lag=b.damping_time * k_lag, hub_mass=hub.mass,
                   k_hub=(k[0], k[1]), c_hub=(hub.damping[0], hub.damping[1]))

    def to_rotor(self, name: str = "coleman", chord: float = 0.1,
                 thickness: float = 0.02) -> RotorSpec:
        """The rotorsim rotor (rotating hub dampers; blade damping via damping_time).

        Only lag joints exist, so the section's other stiffnesses are placeholders (1).
        """
        if self.hub_damping_frame != "rotating":
            raise ValueError("rotorsim's hub dampers rotate: no rotor for fixed hub damping")
        ln = self.blade_length
        sec = BeamSection(ea=1.0, ei_flap=1.0, ei_lag=self.k_lag * ln, gj=1.0,
                          mass_per_length=self.mass_per_length,
                          rot_inertia_flap=self.rot_inertia_lag,
                          rot_inertia_lag=self.rot_inertia_lag, chord=chord,
                          thickness=thickness)
        blade = BladeSpec(section=sec, length=ln, n_bodies=1, dofs=("lag",),
                          scheme="uniform", root_offset=self.hinge_offset,
                          damping_time=self.c_lag / self.k_lag)
        inf = math.inf
        hub = HubSpec(stiffness=(self.k_hub[0], self.k_hub[1], inf, inf, inf, inf),
                      mass=self.hub_mass, damping=(self.c_hub[0], self.c_hub[1], 0, 0, 0, 0))
        return RotorSpec(blade=blade, n_blades=self.n_blades, hub=hub, name=name)


@dataclass(frozen=True)
class ColemanMatrices:
    """Cyclic subsystem in the rotating frame, DOFs :data:`CYCLIC_DOFS`.

    Attributes
    ----------
    speed_hz : float
        Rotor speed n [Hz].
    mass, gyroscopic, damping, stiffness : numpy.ndarray
        (4, 4) M_r, G_r (skew), C_r, K_r [SI]; K_r includes the circulatory
        term of fixed-frame hub damping when asked for.
    """

    speed_hz: float
    mass: np.ndarray
    gyroscopic: np.ndarray
    damping: np.ndarray
    stiffness: np.ndarray
    dof_names: tuple[str, ...] = CYCLIC_DOFS


def coleman_matrices(params: ColemanParams, speed_hz: float) -> ColemanMatrices:
    """The cyclic (x, y, zeta_c, zeta_s) matrices at rotor speed ``speed_hz`` [Hz]."""
    om = 2.0 * math.pi * speed_hz
    w2 = om * om
    n, s, mt, iz = params.n_blades, params.first_moment, params.total_mass, params.lag_inertia
    ns2 = n * s / 2.0
    kz = params.k_lag + w2 * params.hinge_offset * s
    mass = np.array([[mt, 0, 0, -ns2], [0, mt, ns2, 0], [0, ns2, n * iz / 2, 0],
                     [-ns2, 0, 0, n * iz / 2]], dtype=float)
    gyr = om * np.array([[0, -2 * mt, -n * s, 0], [2 * mt, 0, 0, -n * s],
                         [n * s, 0, 0, 0], [0, n * s, 0, 0]], dtype=float)
    kx, ky = params.k_hub
    stiff = np.array([[kx - w2 * mt, 0, 0, w2 * ns2], [0, ky - w2 * mt, -w2 * ns2, 0],
                      [0, -w2 * ns2, n * kz / 2, 0], [w2 * ns2, 0, 0, n * kz / 2]])
    cx, cy = params.c_hub
    damp = np.diag([cx, cy, n * params.c_lag / 2, n * params.c_lag / 2])
    if params.hub_damping_frame == "fixed":
        stiff[0, 1] -= cx * om
        stiff[1, 0] += cx * om
    return ColemanMatrices(speed_hz=float(speed_hz), mass=mass, gyroscopic=gyr,
                           damping=damp, stiffness=stiff)


def coleman_modes(params: ColemanParams, speed_hz: float) -> Modes:
    """All N + 2 rotating-frame modes: cyclic (4) and collective/reactionless (N - 2)."""
    mats = coleman_matrices(params, speed_hz)
    cyc = modes_from_matrices(mats.mass, mats.gyroscopic + mats.damping, mats.stiffness,
                              speed_hz=speed_hz, model="coleman", dof_names=CYCLIC_DOFS)
    om2 = (2.0 * math.pi * speed_hz) ** 2
    kz = params.k_lag + om2 * params.hinge_offset * params.first_moment
    one = modes_from_matrices(np.array([[params.lag_inertia]]), np.array([[params.c_lag]]),
                              np.array([[kz]]), speed_hz=speed_hz, model="coleman",
                              dof_names=("lag/0",))
    lam = np.concatenate([cyc.eigenvalues, np.repeat(one.eigenvalues, params.n_blades - 2)])
    lam = lam[np.lexsort((lam.real, lam.imag))]
    names = CYCLIC_DOFS + tuple(f"lag/{k}" for k in range(params.n_blades - 2))
    return replace(cyc, eigenvalues=lam, dof_names=names)


def whirl_eigenvalues(params: ColemanParams, speed_hz: float, *,
                      frame: str = "fixed") -> Modes:
    """Eigenvalues of the isotropic complex whirl system, the classic Coleman form.

    With Z = (x + i y) e^{i Omega t} (fixed-frame hub) and W = (zeta_c + i
    zeta_s) e^{i Omega t}, an isotropic rotor has ``Z, W ~ e^{sigma t}`` with
    sigma a root of the quartic

        (M sigma^2 + c_h sigma_h + k_h)(I_zeta s^2 + c_zeta s + K_zeta)
            - (N S^2 / 2) sigma^4 = 0,   s = sigma - i Omega,

    sigma_h = sigma for fixed hub dampers, s for rotating ones. The four
    roots, unlike the real form's conjugate pairs, carry the whirl sense:
    Im sigma > 0 is a forward whirl. The real cyclic system's eigenvalues are
    {s} and their conjugates. Independent of :func:`coleman_matrices`.

    Parameters
    ----------
    params : ColemanParams
        Needs k_x == k_y and c_x == c_y.
    speed_hz : float
        Rotor speed n [Hz].
    frame : str
        ``"fixed"`` (sigma) or ``"rotating"`` (s = sigma - i Omega).

    Returns
    -------
    Modes
        All four roots sorted by signed frequency [Hz] (not only Im > 0), in
        ``frame``; eigenvalues only.
    """
    if params.k_hub[0] != params.k_hub[1] or params.c_hub[0] != params.c_hub[1]:
        raise ValueError("the whirl form holds for an isotropic hub only")
    if frame not in ("fixed", "rotating"):
        raise ValueError(f"frame must be 'fixed' or 'rotating', got {frame!r}")
    om = 2.0 * math.pi * speed_hz
    poly = np.polynomial.Polynomial
    sig = poly([0.0, 1.0])
    rel = poly([-1j * om, 1.0])
    sig_h = sig if params.hub_damping_frame == "fixed" else rel
    kz = params.k_lag + om * om * params.hinge_offset * params.first_moment
    p = ((params.total_mass * sig**2 + params.c_hub[0] * sig_h + params.k_hub[0])
         * (params.lag_inertia * rel**2 + params.c_lag * rel + kz)
         - (params.n_blades * params.first_moment**2 / 2.0) * sig**4)
    roots = p.roots() - (1j * om if frame == "rotating" else 0.0)
    roots = roots[np.lexsort((roots.real, roots.imag))]
    return Modes(speed_hz=float(speed_hz), method="analytic-coleman-whirl", eigenvalues=roots,
                 dof_names=("hub/z", "lag/w"), frame=frame)


def max_growth_rate(params: ColemanParams, speed_hz: float) -> float:
    """Largest Re(lambda) [1/s] of the cyclic subsystem at ``speed_hz`` [Hz]."""
    mats = coleman_matrices(params, speed_hz)
    mod = modes_from_matrices(mats.mass, mats.gyroscopic + mats.damping, mats.stiffness,
                              speed_hz=speed_hz, model="coleman", dof_names=CYCLIC_DOFS)
    return float(np.max(mod.growth_rates_per_s))


@dataclass(frozen=True)
class SpeedBand:
    """Rotor-speed intervals [Hz] where a growth rate is positive.

    Attributes
    ----------
    intervals : tuple of (float, float)
        (start, end) [Hz] of each unstable interval within the scanned range;
        an end equal to the range's upper limit means "still unstable there".
    """

    intervals: tuple[tuple[float, float], ...]

    @property
    def edges_hz(self) -> tuple[float, ...]:
        """All interval ends, flattened [Hz]."""
        return tuple(v for iv in self.intervals for v in iv)


def unstable_intervals(growth: Callable[[float], float], range_hz: tuple[float, float],
                       *, n_scan: int = 200,
                       threshold: float = 1e-6, tol_hz: float = 1e-9) -> SpeedBand:
    """Intervals where ``growth(speed_hz) > threshold``, scanned then bisected.

    Parameters
    ----------
    growth : callable
        Largest growth rate [1/s] at a rotor speed [Hz] (analytic or MuJoCo).
    range_hz : tuple of float
        (lo, hi) [Hz] scanned on ``n_scan`` equal steps.
    threshold : float
        Growth rate [1/s] above which a speed counts as unstable (above the
        noise of finite-difference linearisations).
    tol_hz : float
        Bisection tolerance [Hz].
    """
    speeds = np.linspace(range_hz[0], range_hz[1], n_scan + 1)

    def unstable(n: float) -> bool:
        return bool(growth(n) > threshold)

    def edge(i: int, j: int, at_lo: bool) -> float:
        lo, hi, _ = bisect_change(unstable, float(speeds[i]), float(speeds[j]), tol_hz,
                                  at_lo=at_lo)
        return 0.5 * (lo + hi)

    flags: list[bool | None] = [unstable(float(n)) for n in speeds]
    intervals = []
    for before, first, last, after in flagged_runs(flags):
        start = float(speeds[0]) if before is None else edge(before, first, False)
        end = float(speeds[-1]) if after is None else edge(last, after, True)
        intervals.append((start, end))
    return SpeedBand(intervals=tuple(intervals))


def coalescence_band(params: ColemanParams, range_hz: tuple[float, float] = (0.0, 10.0),
                     *, n_scan: int = 200, threshold: float = 1e-6,
                     tol_hz: float = 1e-9) -> SpeedBand:
    """Undamped coalescence band(s) [Hz]: dampers removed, bisection on the growth rate.

    Keywords as :func:`unstable_intervals`.
    """
    und = params.undamped()
    return unstable_intervals(lambda n: max_growth_rate(und, n), range_hz, n_scan=n_scan,
                              threshold=threshold, tol_hz=tol_hz)


def stability_boundaries(params: ColemanParams,
                         range_hz: tuple[float, float] = (0.0, 10.0),
                         *, n_scan: int = 200, threshold: float = 1e-6,
                         tol_hz: float = 1e-9) -> SpeedBand:
    """Unstable speed intervals [Hz] of the damped rotor (bisection on the growth rate).

    Keywords as :func:`unstable_intervals`.
    """
    return unstable_intervals(lambda n: max_growth_rate(params, n), range_hz,
                              n_scan=n_scan, threshold=threshold, tol_hz=tol_hz)


def _quartic(params: ColemanParams, speed_hz: float) -> np.ndarray:
    """Coefficients (highest first) in omega of the isotropic undamped quartic."""
    om = 2.0 * math.pi * speed_hz
    mt, iz, s, n = params.total_mass, params.lag_inertia, params.first_moment, params.n_blades
    kh = params.k_hub[0]
    kz = params.k_lag + om * om * params.hinge_offset * s
    x = np.polynomial.Polynomial([om, 1.0])  # omega + Omega
    w = np.polynomial.Polynomial([0.0, 1.0])
    p = (kh - mt * x**2) * (kz - iz * w**2) - (n * s * s / 2.0) * x**4
    return p.coef[::-1]


def _discriminant(coef: np.ndarray) -> float:
    """Discriminant of a quartic a x^4 + b x^3 + c x^2 + d x + e (sign is what matters)."""
    a, b, c, d, e = (float(v) for v in coef / np.max(np.abs(coef)))
    return (256 * a**3 * e**3 - 192 * a**2 * b * d * e**2 - 128 * a**2 * c**2 * e**2
            + 144 * a**2 * c * d**2 * e - 27 * a**2 * d**4 + 144 * a * b**2 * c * e**2
            - 6 * a * b**2 * d**2 * e - 80 * a * b * c**2 * d * e + 18 * a * b * c * d**3
            + 16 * a * c**4 * e - 4 * a * c**3 * d**2 - 27 * b**4 * e**2
            + 18 * b**3 * c * d * e - 4 * b**3 * d**3 - 4 * b**2 * c**3 * e
            + b**2 * c**2 * d**2)


def coalescence_band_discriminant(params: ColemanParams,
                                  range_hz: tuple[float, float] = (0.0, 10.0),
                                  n_scan: int = 400) -> SpeedBand:
    """Undamped band [Hz] of an isotropic hub from the quartic's discriminant (< 0 inside).

    Independent of the eigen-solver: the edges are roots of the discriminant,
    found by ``brentq`` to machine precision.
    """
    if params.k_hub[0] != params.k_hub[1]:
        raise ValueError("the quartic holds for an isotropic hub only (k_x == k_y)")
    speeds = np.linspace(range_hz[0], range_hz[1], n_scan + 1)
    vals = [_discriminant(_quartic(params, float(n))) for n in speeds]
    edges = [scipy.optimize.brentq(lambda n: _discriminant(_quartic(params, n)),
                                   float(speeds[i]), float(speeds[i + 1]), xtol=1e-13)
             for i in range(n_scan) if vals[i] * vals[i + 1] < 0]
    if vals[0] < 0:
        edges.insert(0, float(speeds[0]))
    if vals[-1] < 0:
        edges.append(float(speeds[-1]))
    return SpeedBand(intervals=tuple(zip(edges[::2], edges[1::2], strict=True)))


def rotating_damping_boundary_hz(params: ColemanParams) -> float:
    """Speed [Hz] above which rotating-frame damping destabilises the rotor (isotropic hub).

    The positive root W = Omega^2 of det K_r = 0:
    ``-(M e S + N S^2/2) W^2 + (k_h e S - M k_zeta) W + k_h k_zeta = 0``.
    """
    if params.k_hub[0] != params.k_hub[1]:
        raise ValueError("closed form for an isotropic hub only (k_x == k_y)")
    mt, s, n, e = params.total_mass, params.first_moment, params.n_blades, params.hinge_offset
    kh, kz = params.k_hub[0], params.k_lag
    a, b, c = -(mt * e * s + n * s * s / 2.0), kh * e * s - mt * kz, kh * kz
    w = (-b - math.sqrt(b * b - 4 * a * c)) / (2 * a)  # a < 0, c > 0: one positive root
    return math.sqrt(w) / (2.0 * math.pi)
