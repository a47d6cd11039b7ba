"""Description layer: frozen, validated rotor descriptions in SI units.

A rotor is described by four dataclasses, innermost first:

- :class:`BeamSection` -- stiffness and mass properties of a uniform blade
  section (span-wise tables, point masses, hinges and rigid blades are in
  :mod:`rotorsim.sections`);
- :class:`BladeSpec` -- a straight blade (uniform, tabulated or rigid), its
  rigid-body discretisation and the joint degrees of freedom that exist;
- :class:`HubSpec` -- the six hub springs (rotating with the rotor) and the
  shaft offset;
- :class:`RotorSpec` -- blade count, blade (and the blades that differ), hub,
  and the fixed-frame support (the airframe at the hub,
  :class:`~rotorsim.support.SupportSpec` in :mod:`rotorsim.support`).

All of them are immutable, refuse invalid values with :class:`SpecError`
naming the field and the value, and round-trip through TOML
(:mod:`rotorsim.spec_toml`: ``load_toml``, ``dump_toml``). What follows from a description
by physics -- the rigid rotor's inertia, the hub springs of a hub given as
frequencies -- is the builder's: :mod:`rotorsim.build.physics`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, fields, replace
from typing import Any

import numpy as np

from rotorsim.sections import (
    HINGE_DOFS,
    HingeSpec,
    PointMass,
    RigidBlade,
    SectionTable,
)
from rotorsim.spec_checks import SpecError, check_finite, check_positive
from rotorsim.support import SupportAxis, SupportSpec

__all__ = [
    "DOF_KINDS",
    "HINGE_DOFS",
    "HUB_DOFS",
    "BeamSection",
    "BladeSpec",
    "HingeSpec",
    "HubSpec",
    "PointMass",
    "RigidBlade",
    "RotorSpec",
    "SectionTable",
    "SpecError",
    "SupportAxis",
    "SupportSpec",
]

#: Joint degrees of freedom a blade joint can have, in the order they are
#: chained inside one joint (outboard of the previous body).
DOF_KINDS: tuple[str, ...] = ("axial", "torsion", "flap", "lag")
#: Hub spring degrees of freedom: translations along and rotations about the
#: rotating hub axes x, y, z.
HUB_DOFS: tuple[str, ...] = ("x", "y", "z", "rx", "ry", "rz")
#: Discretisation schemes of a blade into rigid bodies.
SCHEMES: tuple[str, ...] = ("hencky", "uniform")


@dataclass(frozen=True)
class BeamSection:
    """Uniform beam cross-section, principal axes aligned with the blade frame.

    The blade axis is x (root to tip), flap is out of plane along z, lag is
    in plane along y.

    Parameters
    ----------
    ea : float
        Axial stiffness E*A [N].
    ei_flap : float
        Flap bending stiffness E*I_y [N m^2] (bending in the x-z plane).
    ei_lag : float
        Lag bending stiffness E*I_z [N m^2] (bending in the x-y plane).
    gj : float
        Torsional stiffness G*J [N m^2].
    mass_per_length : float
        Mass per unit length mu = rho*A [kg/m].
    rot_inertia_flap : float
        Section rotary inertia per length for flap rotation, rho*I_y [kg m].
    rot_inertia_lag : float
        Section rotary inertia per length for lag rotation, rho*I_z [kg m].
    chord : float
        In-plane width b [m] of the box drawn for each body (geometry only).
    thickness : float
        Out-of-plane height h [m] of the box drawn (geometry only).
    ga : float
        Shear stiffness G*A [N], before the shear coefficient kappa; 0 where
        not known (the FE's Timoshenko option then refuses the section).
    """

    ea: float
    ei_flap: float
    ei_lag: float
    gj: float
    mass_per_length: float
    rot_inertia_flap: float
    rot_inertia_lag: float
    chord: float = 0.1
    thickness: float = 0.02
    ga: float = 0.0

    def __post_init__(self) -> None:
        for f in fields(self):
            object.__setattr__(
                self, f.name, check_positive(f"section.{f.name}", getattr(self, f.name),
                                             allow_zero=f.name == "ga")
            )

    @classmethod
    def rectangle(
        cls,
        chord: float,
        thickness: float,
        youngs_modulus: float,
        shear_modulus: float,
        density: float,
        torsion_coefficient: float,
    ) -> BeamSection:
        """Solid rectangular section b x h of one isotropic material.

        Parameters
        ----------
        chord : float
            In-plane width b [m].
        thickness : float
            Out-of-plane height h [m].
        youngs_modulus : float
            E [N/m^2].
        shear_modulus : float
            G [N/m^2].
        density : float
            rho [kg/m^3].
        torsion_coefficient : float
            Prandtl coefficient eta [-]: J = eta * b * h^3 / 3.
        """
        b = check_positive("section.chord", chord)
        h = check_positive("section.thickness", thickness)
        e = check_positive("section.youngs_modulus", youngs_modulus)
        g = check_positive("section.shear_modulus", shear_modulus)
        rho = check_positive("section.density", density)
        eta = check_positive("section.torsion_coefficient", torsion_coefficient)
        area = b * h
        i_flap = b * h**3 / 12.0
        i_lag = h * b**3 / 12.0
        return cls(
            ea=e * area,
            ei_flap=e * i_flap,
            ei_lag=e * i_lag,
            gj=g * eta * b * h**3 / 3.0,
            mass_per_length=rho * area,
            rot_inertia_flap=rho * i_flap,
            rot_inertia_lag=rho * i_lag,
            chord=b,
            thickness=h,
            ga=g * area,
        )

    @property
    def rot_inertia_polar(self) -> float:
        """Polar rotary inertia per length rho*(I_y + I_z) [kg m]."""
        return self.rot_inertia_flap + self.rot_inertia_lag


@dataclass(frozen=True)
class BladeSpec:
    """A straight blade: a chain of rigid bodies, or one rigid body on hinges.

    The blade is given by exactly one of ``section`` (uniform), ``sections``
    (a span-wise table) or ``rigid`` (mass properties about a hinge, which
    then needs ``hinge``).

    Parameters
    ----------
    section : BeamSection or None
        The uniform cross-section, or None with ``sections`` or ``rigid``.
    length : float
        Blade length L [m], from the root (the hinge, for a rigid blade).
    n_bodies : int
        Number of rigid bodies N (and of joints) of the elastic chain; 1 for
        a rigid blade.
    dofs : tuple of str
        Joint degrees of freedom present at every chain joint, a subset of
        ``("axial", "torsion", "flap", "lag")``; empty for a rigid blade.
    scheme : str
        ``"hencky"`` (default): joints at (i + 1/2) d, d = L/N, a rigid root
        piece of d/2 moving with the hub (or with the hinges) and a
        half-length tip body -- the chain that reproduces the paper's SIMPACK
        column. ``"uniform"``: joints at i d, the first one at the root, N
        equal bodies. With a hinge, L and d refer to the part outboard of it.
    root_offset : float
        Radial distance [m] from the spin axis to the blade root (station 0).
        With a hinge it is at most the hinge offset; the blade inboard of the
        hinge turns with the hub. A rigid blade's root is its hinge.
    damping_time : float
        Stiffness-proportional chain-joint damping beta [s]: every chain
        joint gets damping beta * k (hinges have their own dampers).
    sections : SectionTable or None
        Span-wise section properties ``[blade.sections]``.
    point_masses : tuple of PointMass
        Concentrated masses ``[[blade.point_masses]]``.
    hinge : HingeSpec or None
        Root hinges ``[blade.hinge]``.
    rigid : RigidBlade or None
        A rigid blade ``[blade.rigid]`` (needs ``hinge``).
    """

    section: BeamSection | None
    length: float
    n_bodies: int = 32
    dofs: tuple[str, ...] = DOF_KINDS
    scheme: str = "hencky"
    root_offset: float = 0.0
    damping_time: float = 0.0
    sections: SectionTable | None = None
    point_masses: tuple[PointMass, ...] = ()
    hinge: HingeSpec | None = None
    rigid: RigidBlade | None = None

    def __post_init__(self) -> None:
        given = [n for n in ("section", "sections", "rigid") if getattr(self, n) is not None]
        if len(given) != 1:
            raise SpecError("blade: give exactly one of [blade.section], [blade.sections] and "
                            f"[blade.rigid], got {', '.join(given) or 'none'}")
        for name, cls in (("section", BeamSection), ("sections", SectionTable),
                          ("hinge", HingeSpec), ("rigid", RigidBlade)):
            value = getattr(self, name)
            if value is not None and not isinstance(value, cls):
                raise SpecError(f"blade.{name} must be a {cls.__name__}, got {value!r}")
        object.__setattr__(self, "length", check_positive("blade.length", self.length))
        if isinstance(self.n_bodies, bool) or not isinstance(self.n_bodies, int):
            raise SpecError(f"blade.n_bodies must be an integer, got {self.n_bodies!r}")
        if self.n_bodies < 1:
            raise SpecError(f"blade.n_bodies must be at least 1, got {self.n_bodies!r}")
        if self.scheme not in SCHEMES:
            raise SpecError(
                f"blade.scheme: unknown scheme {self.scheme!r} (choose from {', '.join(SCHEMES)})"
            )
        object.__setattr__(
            self, "root_offset",
            check_positive("blade.root_offset", self.root_offset, allow_zero=True),
        )
        object.__setattr__(
            self,
            "damping_time",
            check_positive("blade.damping_time", self.damping_time, allow_zero=True),
        )
        pms = tuple(self.point_masses)
        if not all(isinstance(p, PointMass) for p in pms):
            raise SpecError(f"blade.point_masses must be PointMass entries, got {pms!r}")
        object.__setattr__(self, "point_masses", tuple(sorted(pms, key=lambda p: p.station)))
        if self.rigid is not None:
            if self.hinge is None:
                raise SpecError("blade.rigid needs a [blade.hinge] to turn about")
            if pms:
                raise SpecError("blade.point_masses: a rigid blade's point masses belong in "
                                "its [blade.rigid] mass properties")
            if "pitch" in self.hinge.dofs and not self.rigid.pitch_inertia > 0:
                # With nothing to turn, the pitch hinge's mode sat at the builder's
                # inertia floor: 34 kHz "torsion" on hinged-rigid with a 5e4 N m spring.
                raise SpecError("blade.rigid.pitch_inertia must be positive on a pitch hinge "
                                f"(blade.hinge.dofs has 'pitch'), got {self.rigid.pitch_inertia!r}")
            # A rigid blade is one body on its hinges: no chain.
            object.__setattr__(self, "n_bodies", 1)
            object.__setattr__(self, "dofs", ())
            object.__setattr__(self, "scheme", "uniform")
            object.__setattr__(self, "root_offset", self.hinge.offset)
            return
        dofs = (self.dofs,) if isinstance(self.dofs, str) else self.dofs
        if not isinstance(dofs, (list, tuple)) or not all(isinstance(d, str) for d in dofs):
            raise SpecError(f"blade.dofs must be a list of DOF names, got {self.dofs!r}")
        dofs = tuple(dofs)
        if not dofs:
            raise SpecError("blade.dofs must name at least one DOF, got []")
        for dof in dofs:
            if dof not in DOF_KINDS:
                raise SpecError(
                    f"blade.dofs: unknown DOF {dof!r} (choose from {', '.join(DOF_KINDS)})"
                )
        if len(set(dofs)) != len(dofs):
            raise SpecError(f"blade.dofs lists a DOF twice: {list(dofs)!r}")
        # Canonical order so equal blades compare (and serialise) equal.
        object.__setattr__(self, "dofs", tuple(k for k in DOF_KINDS if k in dofs))
        if self.hinge is not None:
            tip = self.root_offset + self.length
            if self.hinge.offset < self.root_offset or self.hinge.offset >= tip:
                raise SpecError(f"blade.hinge.offset = {self.hinge.offset!r} m is not on the "
                                f"blade ({self.root_offset!r} ... {tip!r} m from the spin axis)")

    @property
    def table(self) -> SectionTable:
        """The section properties as a table (a uniform section as two stations)."""
        if self.sections is not None:
            return self.sections
        if self.section is None:
            raise SpecError("blade: a rigid blade has no section properties")
        return SectionTable.uniform(self.section)

    @property
    def is_uniform(self) -> bool:
        """A uniform elastic blade clamped at its root: the paper's blade."""
        return (self.section is not None and self.hinge is None and not self.point_masses)

    @property
    def chord(self) -> float:
        """Drawing chord at the root [m]."""
        if self.rigid is not None:
            return 0.1
        return float(self.table.at("chord", 0.0))

    @property
    def hinge_station(self) -> float:
        """Span fraction of the hinge (0 without one, or for a rigid blade)."""
        if self.hinge is None or self.rigid is not None:
            return 0.0
        return (self.hinge.offset - self.root_offset) / self.length

    @property
    def mass(self) -> float:
        """Blade mass [kg]: sections (or the rigid blade) and point masses."""
        if self.rigid is not None:
            return self.rigid.mass
        if self.section is not None:
            m = self.section.mass_per_length * self.length
        else:
            t = self.sections
            m = float(np.trapezoid(t.mass_per_length, t.station)) * self.length
        return m + sum(p.mass for p in self.point_masses)

    def joint_stiffness(self, dof: str) -> float:
        """Spring stiffness of one joint of kind ``dof`` [N/m or N m/rad].

        Only for a uniform blade without a hinge (the paper's chains); other
        blades' joints differ from joint to joint (:mod:`rotorsim.build.discretise`).
        """
        if self.section is None or self.hinge is not None:
            raise SpecError("blade: joint_stiffness needs a uniform [blade.section] without "
                            "a hinge; this blade's joints differ (see rotorsim.build.discretise)")
        seg = self.length / self.n_bodies
        s = self.section
        return {"axial": s.ea, "torsion": s.gj, "flap": s.ei_flap, "lag": s.ei_lag}[dof] / seg


@dataclass(frozen=True)
class HubSpec:
    """Compliant hub node carrying all blades, with six springs rotating with the rotor.

    The stiffness of each DOF is given either as a frequency ``c`` [Hz] (the
    paper's convention: k_i = (2 pi c_i)^2 m_i with m_i the generalised mass
    of the rigid rotor moved in DOF i alone, computed by
    :func:`rotorsim.build.physics.hub_stiffness`) or directly as
    ``stiffness``; exactly one of the two must be set. A DOF whose value is ``inf`` is
    rigid (no joint). Order of both: x, y, z, rx, ry, rz.

    Parameters
    ----------
    frequencies : tuple of 6 float or None
        c_i [Hz], one per hub DOF.
    stiffness : tuple of 6 float or None
        k_i [N/m for translations, N m/rad for rotations].
    shaft_offset : float
        Height [m] of the rotor plane above the hub node (the length of the
        rigid shaft between them).
    mass : float
        Mass of the hub node itself [kg], 0 in the paper's cases.
    inertia : tuple of 3 float
        Principal moments of inertia of the hub node [kg m^2] about x, y, z.
    damping : tuple of 6 float
        Viscous damping of each hub spring [N s/m or N m s/rad]. These
        dampers turn with the rotor: they are **not** landing-gear damping,
        which is fixed-frame and belongs in the support
        (:class:`~rotorsim.support.SupportSpec`, ``[support]``).
    """

    frequencies: tuple[float, ...] | None = None
    stiffness: tuple[float, ...] | None = None
    shaft_offset: float = 0.0
    mass: float = 0.0
    inertia: tuple[float, ...] = (0.0, 0.0, 0.0)
    damping: tuple[float, ...] = (0.0,) * 6

    def __post_init__(self) -> None:
        if (self.frequencies is None) == (self.stiffness is None):
            raise SpecError("hub: give exactly one of hub.frequencies and hub.stiffness")
        for name in ("frequencies", "stiffness"):
            value = getattr(self, name)
            if value is not None:
                object.__setattr__(self, name, self._vector(name, value, 6, allow_inf=True))
        object.__setattr__(self, "inertia", self._vector("inertia", self.inertia, 3))
        object.__setattr__(self, "damping", self._vector("damping", self.damping, 6))
        object.__setattr__(
            self, "shaft_offset", check_finite("hub.shaft_offset", self.shaft_offset)
        )
        object.__setattr__(self, "mass", check_positive("hub.mass", self.mass, allow_zero=True))

    @staticmethod
    def _vector(name: str, value: Any, n: int, *, allow_inf: bool = False) -> tuple[float, ...]:
        try:
            items = list(value)
        except TypeError:
            raise SpecError(f"hub.{name} must be a list of {n} numbers, got {value!r}") from None
        if len(items) != n:
            raise SpecError(f"hub.{name} must have {n} entries, got {len(items)}: {items!r}")
        out = []
        for i, v in enumerate(items):
            label = f"hub.{name}[{HUB_DOFS[i] if n == 6 else 'xyz'[i]}]"
            if allow_inf and isinstance(v, (int, float)) and v == math.inf:
                out.append(math.inf)
            else:
                out.append(check_positive(label, v, allow_zero=name != "frequencies"))
        return tuple(out)


@dataclass(frozen=True)
class RotorSpec:
    """A rotor: blades spaced evenly in azimuth on one hub.

    Parameters
    ----------
    blade : BladeSpec
        The nominal blade; blade k sits at azimuth 2 pi k / n_blades.
    n_blades : int
        Number of blades (1 for a single clamped blade).
    hub : HubSpec or None
        Compliant hub, or None for blades clamped to the rigid shaft.
    name : str
        Case name, used in file names and reports.
    description : str
        Free text (not part of equality).
    blade_overrides : tuple of (int, BladeSpec)
        Blades that differ from the nominal one (``[blades.K]``): blade
        index K (0-based) and its blade. Entries equal to the nominal blade
        are dropped, so :attr:`identical_blades` means what it says.
    support : SupportSpec or None
        The airframe at the hub in the fixed frame (``[support]``): springs,
        dampers and effective masses between the world and the drive; None
        for a rotor on a fixed shaft.
    """

    blade: BladeSpec
    n_blades: int = 1
    hub: HubSpec | None = None
    name: str = "rotor"
    description: str = field(default="", compare=False)
    blade_overrides: tuple[tuple[int, BladeSpec], ...] = ()
    support: SupportSpec | None = None

    def __post_init__(self) -> None:
        if not isinstance(self.blade, BladeSpec):
            raise SpecError(f"rotor.blade must be a BladeSpec, got {self.blade!r}")
        if isinstance(self.n_blades, bool) or not isinstance(self.n_blades, int):
            raise SpecError(f"rotor.n_blades must be an integer, got {self.n_blades!r}")
        if self.n_blades < 1:
            raise SpecError(f"rotor.n_blades must be at least 1, got {self.n_blades!r}")
        if self.hub is not None and not isinstance(self.hub, HubSpec):
            raise SpecError(f"rotor.hub must be a HubSpec or absent, got {self.hub!r}")
        if self.support is not None and not isinstance(self.support, SupportSpec):
            raise SpecError(f"rotor.support must be a SupportSpec or absent, got "
                            f"{self.support!r}")
        if not isinstance(self.name, str) or not self.name:
            raise SpecError(f"rotor.name must be a non-empty string, got {self.name!r}")
        if not isinstance(self.description, str):
            raise SpecError(f"rotor.description must be a string, got {self.description!r}")
        items = dict(self.blade_overrides)  # pairs or a mapping
        out = []
        for k, b in sorted(items.items()):
            if isinstance(k, bool) or not isinstance(k, int) or not 0 <= k < self.n_blades:
                raise SpecError(f"blades.{k}: no blade {k!r} (blade indices run from 0 to "
                                f"{self.n_blades - 1})")
            if not isinstance(b, BladeSpec):
                raise SpecError(f"blades.{k} must be a BladeSpec, got {b!r}")
            if b != self.blade:
                out.append((k, b))
        object.__setattr__(self, "blade_overrides", tuple(out))

    def blade_at(self, k: int) -> BladeSpec:
        """Blade ``k`` (0-based): its override, or the nominal blade."""
        return dict(self.blade_overrides).get(k, self.blade)

    @property
    def blades(self) -> tuple[BladeSpec, ...]:
        """Every blade, in azimuth order."""
        return tuple(self.blade_at(k) for k in range(self.n_blades))

    @property
    def identical_blades(self) -> bool:
        """Whether all blades are the nominal one (cyclic symmetry holds)."""
        return not self.blade_overrides

    def _map_blades(self, f: Any) -> RotorSpec:
        return replace(self, blade=f(self.blade),
                       blade_overrides=tuple((k, f(b)) for k, b in self.blade_overrides))

    def with_bodies(self, n_bodies: int) -> RotorSpec:
        """The same rotor with ``n_bodies`` rigid bodies per elastic blade."""
        return self._map_blades(
            lambda b: b if b.rigid is not None else replace(b, n_bodies=n_bodies))

    def with_dofs(self, dofs: tuple[str, ...]) -> RotorSpec:
        """The same rotor with only the given chain-joint DOFs on elastic blades."""
        return self._map_blades(
            lambda b: b if b.rigid is not None else replace(b, dofs=tuple(dofs)))
