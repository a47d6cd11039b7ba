"""Description layer: frozen, validated rotor descriptions in SI units.

A rotor is described by four dataclasses, innermost first:

- :class:`BeamSection` -- stiffness and mass properties of a blade section;
- :class:`BladeSpec` -- a straight blade made of one section, its rigid-body
  discretisation and the joint degrees of freedom that exist;
- :class:`HubSpec` -- the six hub springs (rotating with the rotor) and the
  shaft offset;
- :class:`RotorSpec` -- blade count, blade, hub.

All of them are immutable, refuse invalid values with :class:`SpecError`
naming the field and the value, and round-trip through TOML
(:func:`load_toml`, :func:`dump_toml`). What follows from a description
by physics -- the rigid rotor's inertia, the hub springs of a hub given as
frequencies -- is the builder's: :mod:`rotorsim.build.physics`.
"""

from __future__ import annotations

import math
import sys
from dataclasses import MISSING, dataclass, field, fields, replace
from pathlib import Path
from typing import Any

import tomli_w

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover
    import tomli as tomllib

__all__ = [
    "DOF_KINDS",
    "HUB_DOFS",
    "BeamSection",
    "BladeSpec",
    "HubSpec",
    "RotorSpec",
    "SpecError",
    "dump_toml",
    "load_toml",
    "rotor_from_dict",
    "rotor_to_dict",
    "toml_data",
]

#: Joint degrees of freedom a blade joint can have, in the order they are
#: chained inside one joint (outboard of the previous body).
DOF_KINDS: tuple[str, ...] = ("axial", "torsion", "flap", "lag")
#: Hub spring degrees of freedom: translations along and rotations about the
#: rotating hub axes x, y, z.
HUB_DOFS: tuple[str, ...] = ("x", "y", "z", "rx", "ry", "rz")
#: Discretisation schemes of a blade into rigid bodies.
SCHEMES: tuple[str, ...] = ("hencky", "uniform")


class SpecError(ValueError):
    """An invalid value in a rotor description; the message names the field."""


def _check_positive(name: str, value: Any, *, allow_zero: bool = False) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise SpecError(f"{name} must be a number, got {value!r}")
    v = float(value)
    if math.isnan(v) or math.isinf(v):
        raise SpecError(f"{name} must be finite, got {value!r}")
    if v < 0 or (v == 0 and not allow_zero):
        need = "non-negative" if allow_zero else "positive"
        raise SpecError(f"{name} must be {need}, got {value!r}")
    return v


def _check_finite(name: str, value: Any) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise SpecError(f"{name} must be a number, got {value!r}")
    v = float(value)
    if not math.isfinite(v):
        raise SpecError(f"{name} must be finite, got {value!r}")
    return v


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

    def __post_init__(self) -> None:
        for f in fields(self):
            object.__setattr__(
                self, f.name, _check_positive(f"section.{f.name}", getattr(self, f.name))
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
        b = _check_positive("section.chord", chord)
        h = _check_positive("section.thickness", thickness)
        e = _check_positive("section.youngs_modulus", youngs_modulus)
        g = _check_positive("section.shear_modulus", shear_modulus)
        rho = _check_positive("section.density", density)
        eta = _check_positive("section.torsion_coefficient", torsion_coefficient)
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
        )

    @property
    def rot_inertia_polar(self) -> float:
        """Polar rotary inertia per length rho*(I_y + I_z) [kg m]."""
        return self.rot_inertia_flap + self.rot_inertia_lag


@dataclass(frozen=True)
class BladeSpec:
    """A straight, uniform blade discretised into a chain of rigid bodies.

    Parameters
    ----------
    section : BeamSection
        The blade's cross-section.
    length : float
        Blade length L [m], measured from the root.
    n_bodies : int
        Number of rigid bodies N (and of joints) per blade.
    dofs : tuple of str
        Joint degrees of freedom present at every joint, a subset of
        ``("axial", "torsion", "flap", "lag")``.
    scheme : str
        ``"hencky"`` (default): joints at (i + 1/2) L/N, a rigid root piece of
        L/(2N) moving with the hub and a half-length tip body -- the chain that
        reproduces the paper's SIMPACK column. ``"uniform"``: joints at i L/N,
        the first one at the root, N equal bodies (an articulated blade for
        N = 1).
    root_offset : float
        Radial distance e [m] from the spin axis to the blade root.
    damping_time : float
        Stiffness-proportional joint damping beta [s]: every blade joint gets
        damping beta * k.
    """

    section: BeamSection
    length: float
    n_bodies: int = 32
    dofs: tuple[str, ...] = DOF_KINDS
    scheme: str = "hencky"
    root_offset: float = 0.0
    damping_time: float = 0.0

    def __post_init__(self) -> None:
        if not isinstance(self.section, BeamSection):
            raise SpecError(f"blade.section must be a BeamSection, got {self.section!r}")
        object.__setattr__(self, "length", _check_positive("blade.length", self.length))
        if isinstance(self.n_bodies, bool) or not isinstance(self.n_bodies, int):
            raise SpecError(f"blade.n_bodies must be an integer, got {self.n_bodies!r}")
        if self.n_bodies < 1:
            raise SpecError(f"blade.n_bodies must be at least 1, got {self.n_bodies!r}")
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
        if self.scheme not in SCHEMES:
            raise SpecError(
                f"blade.scheme: unknown scheme {self.scheme!r} (choose from {', '.join(SCHEMES)})"
            )
        object.__setattr__(
            self, "root_offset",
            _check_positive("blade.root_offset", self.root_offset, allow_zero=True),
        )
        object.__setattr__(
            self,
            "damping_time",
            _check_positive("blade.damping_time", self.damping_time, allow_zero=True),
        )

    @property
    def mass(self) -> float:
        """Blade mass mu*L [kg]."""
        return self.section.mass_per_length * self.length

    def joint_stiffness(self, dof: str) -> float:
        """Spring stiffness of one joint of kind ``dof`` [N/m or N m/rad]."""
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
        Viscous damping of each hub spring [N s/m or N m s/rad].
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
            self, "shaft_offset", _check_finite("hub.shaft_offset", self.shaft_offset)
        )
        object.__setattr__(self, "mass", _check_positive("hub.mass", self.mass, allow_zero=True))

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
                out.append(_check_positive(label, v, allow_zero=name != "frequencies"))
        return tuple(out)


@dataclass(frozen=True)
class RotorSpec:
    """A rotor: identical blades spaced evenly in azimuth on one hub.

    Parameters
    ----------
    blade : BladeSpec
        The blade; blade k sits at azimuth 2 pi k / n_blades.
    n_blades : int
        Number of blades (1 for a single clamped blade).
    hub : HubSpec or None
        Compliant hub, or None for blades clamped to the rigid shaft.
    name : str
        Case name, used in file names and reports.
    """

    blade: BladeSpec
    n_blades: int = 1
    hub: HubSpec | None = None
    name: str = "rotor"
    description: str = field(default="", compare=False)

    def __post_init__(self) -> None:
        if not isinstance(self.blade, BladeSpec):
            raise SpecError(f"rotor.blade must be a BladeSpec, got {self.blade!r}")
        if isinstance(self.n_blades, bool) or not isinstance(self.n_blades, int):
            raise SpecError(f"rotor.n_blades must be an integer, got {self.n_blades!r}")
        if self.n_blades < 1:
            raise SpecError(f"rotor.n_blades must be at least 1, got {self.n_blades!r}")
        if self.hub is not None and not isinstance(self.hub, HubSpec):
            raise SpecError(f"rotor.hub must be a HubSpec or absent, got {self.hub!r}")
        if not isinstance(self.name, str) or not self.name:
            raise SpecError(f"rotor.name must be a non-empty string, got {self.name!r}")
        if not isinstance(self.description, str):
            raise SpecError(f"rotor.description must be a string, got {self.description!r}")

    def with_bodies(self, n_bodies: int) -> RotorSpec:
        """The same rotor with ``n_bodies`` rigid bodies per blade."""
        return replace(self, blade=replace(self.blade, n_bodies=n_bodies))

    def with_dofs(self, dofs: tuple[str, ...]) -> RotorSpec:
        """The same rotor with only the given blade joint DOFs."""
        return replace(self, blade=replace(self.blade, dofs=tuple(dofs)))


# --------------------------------------------------------------------- TOML io


def rotor_to_dict(rotor: RotorSpec) -> dict[str, Any]:
    """Plain-dict form of a rotor (the TOML layout)."""
    s = rotor.blade.section
    out: dict[str, Any] = {
        "name": rotor.name,
        "description": rotor.description,
        "n_blades": rotor.n_blades,
        "blade": {
            "length": rotor.blade.length,
            "n_bodies": rotor.blade.n_bodies,
            "dofs": list(rotor.blade.dofs),
            "scheme": rotor.blade.scheme,
            "root_offset": rotor.blade.root_offset,
            "damping_time": rotor.blade.damping_time,
            "section": {f.name: getattr(s, f.name) for f in fields(s)},
        },
    }
    if rotor.hub is not None:
        h = rotor.hub
        hub: dict[str, Any] = {
            "shaft_offset": h.shaft_offset,
            "mass": h.mass,
            "inertia": list(h.inertia),
            "damping": list(h.damping),
        }
        if h.frequencies is not None:
            hub["frequencies"] = list(h.frequencies)
        if h.stiffness is not None:
            hub["stiffness"] = list(h.stiffness)
        out["hub"] = hub
    return out


_SECTION_RECT_KEYS = {
    "chord",
    "thickness",
    "youngs_modulus",
    "shear_modulus",
    "density",
    "torsion_coefficient",
}


def _table(name: str, value: Any) -> dict[str, Any]:
    if not isinstance(value, dict):
        raise SpecError(f"{name} must be a table, got {value!r}")
    return dict(value)


def _check_keys(name: str, table: dict[str, Any], known: set[str], required: set[str]) -> None:
    """Refuse unknown and missing keys of a table, naming the table and the keys.

    Checked here because the dataclass constructors' ``TypeError`` would
    name the Python class and argument, not the TOML table and key.
    """
    extra, missing = sorted(set(table) - known), sorted(required - set(table))
    if extra:
        raise SpecError(f"{name}: unknown keys {extra}")
    if missing:
        raise SpecError(f"{name}: missing key {missing[0]!r}" if len(missing) == 1
                        else f"{name}: missing keys {missing}")


def _fields(cls: type) -> tuple[set[str], set[str]]:
    """All field names of a dataclass, and those without a default."""
    return ({f.name for f in fields(cls)},
            {f.name for f in fields(cls) if f.default is MISSING and f.default_factory is MISSING})


def _section_from_dict(d: Any) -> BeamSection:
    d = _table("blade.section", d)
    if "youngs_modulus" in d:
        _check_keys("blade.section (rectangle)", d, _SECTION_RECT_KEYS | {"poisson"},
                    _SECTION_RECT_KEYS)
        return BeamSection.rectangle(**{k: d[k] for k in _SECTION_RECT_KEYS})
    _check_keys("blade.section", d, *_fields(BeamSection))
    return BeamSection(**d)


def rotor_from_dict(d: dict[str, Any]) -> RotorSpec:
    """Build a :class:`RotorSpec` from its plain-dict (TOML) form.

    Raises
    ------
    SpecError
        Naming the table and the key: an unknown or missing key, a table
        that is not a table, an invalid value.
    """
    d = _table("rotor description", d)
    if "blade" not in d:
        raise SpecError("rotor: missing [blade] table")
    _check_keys("rotor", d, *_fields(RotorSpec))
    bd = _table("blade", d["blade"])
    if "section" not in bd:
        raise SpecError("blade: missing [blade.section] table")
    section = _section_from_dict(bd.pop("section"))
    known, required = _fields(BladeSpec)
    _check_keys("blade", bd, known - {"section"}, required - {"section"})
    bd.update({k: tuple(v) for k, v in bd.items() if isinstance(v, list)})  # TOML arrays
    blade = BladeSpec(section=section, **bd)
    hub = None
    if "hub" in d:
        hd = _table("hub", d["hub"])
        _check_keys("hub", hd, *_fields(HubSpec))
        hd.update({k: tuple(v) for k, v in hd.items() if isinstance(v, list)})
        hub = HubSpec(**hd)
    kwargs = {k: d[k] for k in ("name", "description", "n_blades") if k in d}
    return RotorSpec(blade=blade, hub=hub, **kwargs)


def dumps_toml(rotor: RotorSpec) -> str:
    """The rotor as TOML text.

    Deterministic for one tomli-w version (keys in :func:`rotor_to_dict`'s
    order), and exact: tomli-w writes floats with ``repr``, so the text
    parses back to the same rotor (``inf`` included).
    """
    return tomli_w.dumps(rotor_to_dict(rotor))


def dump_toml(rotor: RotorSpec, path: str | Path) -> None:
    """Write the rotor to a TOML file (atomically: no half-written file)."""
    path = Path(path)
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_text(dumps_toml(rotor))
    tmp.replace(path)


def toml_data(text: str, *, source: str = "<string>") -> dict[str, Any]:
    """The plain dict of TOML text (before validation); errors name ``source``."""
    try:
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise SpecError(f"{source}: not valid TOML: {exc}") from None


def loads_toml(text: str, *, source: str = "<string>") -> RotorSpec:
    """Parse a rotor from TOML text."""
    data = toml_data(text, source=source)
    try:
        return rotor_from_dict(data)
    except SpecError as exc:
        raise SpecError(f"{source}: {exc}") from None


def load_toml(path: str | Path) -> RotorSpec:
    """Read a rotor from a TOML file; errors name the file and the field."""
    path = Path(path)
    try:
        text = path.read_text()
    except OSError as exc:
        raise SpecError(f"cannot read rotor file {str(path)!r}: {exc.strerror}") from None
    return loads_toml(text, source=str(path))
