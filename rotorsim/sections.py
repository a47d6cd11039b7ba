"""Description layer, blade parts: section tables, point masses, root hinges, rigid blades.

These are the non-uniform and articulated parts of a
:class:`rotorsim.spec.BladeSpec`, each frozen and validated like the rest of
the description (a refusal names the TOML key and the value):

- :class:`SectionTable` -- ``[blade.sections]``: span-wise property arrays
  over ``station`` (x / length from the blade root, 0 ... 1), interpolated
  linearly; also read from a CSV file with the same column names;
- :class:`PointMass` -- ``[[blade.point_masses]]``: a concentrated mass at a
  station (tip weights);
- :class:`HingeSpec` -- ``[blade.hinge]``: flap, lag and pitch hinges at an
  offset from the spin axis, with springs and (lag) dampers;
- :class:`RigidBlade` -- ``[blade.rigid]``: a rigid blade given by its mass
  properties about the hinge (Coleman-Feingold and Hammond data).
"""

from __future__ import annotations

import csv
import math
from dataclasses import dataclass, fields
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from rotorsim.spec_checks import SpecError, check_finite, check_positive

__all__ = [
    "HINGE_DOFS",
    "OPTIONAL_COLUMNS",
    "HingeSpec",
    "PointMass",
    "RigidBlade",
    "SectionTable",
    "read_sections_csv",
]

#: Root-hinge degrees of freedom, in the order the hinges are chained
#: (flap innermost, pitch outermost, as on most articulated hubs).
HINGE_DOFS: tuple[str, ...] = ("flap", "lag", "pitch")

#: Required columns of a section table: physical properties of the section.
_REQUIRED = ("mass_per_length", "ea", "ei_flap", "ei_lag", "gj", "rot_inertia_flap",
             "rot_inertia_lag")
#: Optional columns: properties that may be negative (twist, cg offset) or
#: that only draw the blade (chord, thickness), and the shear stiffness.
OPTIONAL_COLUMNS: tuple[str, ...] = ("twist_deg", "cg_offset", "chord", "thickness", "ga")
_SIGNED = ("twist_deg", "cg_offset")


def _array(name: str, value: Any, *, signed: bool = False) -> tuple[float, ...]:
    if isinstance(value, (str, bytes)) or not hasattr(value, "__iter__"):
        raise SpecError(f"{name} must be an array of numbers, got {value!r}")
    if signed:
        return tuple(check_finite(f"{name}[{i}]", v) for i, v in enumerate(value))
    return tuple(check_positive(f"{name}[{i}]", v, allow_zero=True) for i, v in enumerate(value))


@dataclass(frozen=True)
class SectionTable:
    """Span-wise section properties, linear between stations.

    All arrays have one value per station. The principal axes of stiffness
    and of mass are those of the blade frame (x span, y lag/chordwise toward
    the leading edge, z flap) turned by ``twist_deg`` about x.

    Parameters
    ----------
    station : tuple of float
        x / length from the blade root [-], strictly ascending, from 0 to 1.
    mass_per_length : tuple of float
        mu [kg/m].
    ea : tuple of float
        Axial stiffness E*A [N].
    ei_flap, ei_lag : tuple of float
        Flap (out of plane) and lag (in plane) bending stiffness [N m^2].
    gj : tuple of float
        Torsional stiffness G*J [N m^2].
    rot_inertia_flap, rot_inertia_lag : tuple of float
        Section rotary inertia per length rho*I_y, rho*I_z [kg m].
    twist_deg : tuple of float or None
        Structural twist of the principal axes [deg], nose-up positive
        (leading edge toward +z); None for none.
    cg_offset : tuple of float or None
        Chordwise offset of the mass centre ahead of the elastic axis [m]
        (toward the leading edge); None for none.
    chord, thickness : tuple of float or None
        Drawing size of each body [m]; not physics.
    ga : tuple of float or None
        Shear stiffness G*A [N] (times the shear coefficient kappa for a
        Timoshenko beam); None where not known (Euler-Bernoulli only).
    """

    station: tuple[float, ...]
    mass_per_length: tuple[float, ...]
    ea: tuple[float, ...]
    ei_flap: tuple[float, ...]
    ei_lag: tuple[float, ...]
    gj: tuple[float, ...]
    rot_inertia_flap: tuple[float, ...]
    rot_inertia_lag: tuple[float, ...]
    twist_deg: tuple[float, ...] | None = None
    cg_offset: tuple[float, ...] | None = None
    chord: tuple[float, ...] | None = None
    thickness: tuple[float, ...] | None = None
    ga: tuple[float, ...] | None = None

    def __post_init__(self) -> None:
        st = _array("blade.sections.station", self.station, signed=True)
        if len(st) < 2:
            raise SpecError(f"blade.sections.station needs at least 2 stations, got {list(st)}")
        if st[0] != 0.0 or st[-1] != 1.0:
            raise SpecError("blade.sections.station must run from 0 to 1 (x / length), "
                            f"got {st[0]!r} ... {st[-1]!r}")
        for i in range(1, len(st)):
            if not st[i] > st[i - 1]:
                raise SpecError(f"blade.sections.station must be strictly ascending: "
                                f"station[{i}] = {st[i]!r} after {st[i - 1]!r}")
        object.__setattr__(self, "station", st)
        for f in fields(self):
            if f.name == "station":
                continue
            value = getattr(self, f.name)
            if value is None:
                if f.name in _REQUIRED:
                    raise SpecError(f"blade.sections: missing key {f.name!r}")
                continue
            arr = _array(f"blade.sections.{f.name}", value, signed=f.name in _SIGNED)
            if len(arr) != len(st):
                raise SpecError(f"blade.sections.{f.name} has {len(arr)} values for "
                                f"{len(st)} stations")
            object.__setattr__(self, f.name, arr)
        for name in ("mass_per_length", "ea", "ei_flap", "ei_lag", "gj"):
            if min(getattr(self, name)) <= 0.0:
                i = int(np.argmin(getattr(self, name)))
                raise SpecError(f"blade.sections.{name}[{i}] must be positive, got "
                                f"{getattr(self, name)[i]!r}")

    @classmethod
    def uniform(cls, section: Any) -> SectionTable:
        """The two-station table of a uniform :class:`~rotorsim.spec.BeamSection`."""
        def two(v: float) -> tuple[float, float]:
            return (v, v)
        return cls(station=(0.0, 1.0), mass_per_length=two(section.mass_per_length),
                   ea=two(section.ea), ei_flap=two(section.ei_flap), ei_lag=two(section.ei_lag),
                   gj=two(section.gj), rot_inertia_flap=two(section.rot_inertia_flap),
                   rot_inertia_lag=two(section.rot_inertia_lag), chord=two(section.chord),
                   thickness=two(section.thickness),
                   ga=two(section.ga) if section.ga > 0.0 else None)

    def has(self, name: str) -> bool:
        """Whether the optional column ``name`` is given."""
        return getattr(self, name) is not None

    def at(self, name: str, eta: float | NDArray[np.float64]) -> NDArray[np.float64]:
        """Property ``name`` at span fractions ``eta`` (0 ... 1), interpolated linearly.

        Optional columns that are not given read as 0 (twist, cg offset,
        shear stiffness) or as the drawing defaults (chord 0.1 m, thickness
        0.02 m).
        """
        values = getattr(self, name)
        if values is None:
            default = {"chord": 0.1, "thickness": 0.02}.get(name, 0.0)
            return np.full(np.shape(eta), default, dtype=float)
        return np.interp(eta, self.station, values)

    def breakpoints(self, a: float, b: float) -> NDArray[np.float64]:
        """Stations strictly inside (a, b), with a and b: where the integrands kink."""
        st = np.asarray(self.station)
        return np.concatenate([[a], st[(st > a) & (st < b)], [b]])

    def to_dict(self) -> dict[str, list[float]]:
        """The ``[blade.sections]`` table (given columns only)."""
        return {f.name: list(getattr(self, f.name)) for f in fields(self)
                if getattr(self, f.name) is not None}


def read_sections_csv(path: str | Path) -> dict[str, list[float]]:
    """The columns of a section-table CSV file (header row of column names).

    Lines starting with ``#`` are comments. Column names are those of
    ``[blade.sections]``.

    Raises
    ------
    SpecError
        Naming the file: unreadable, no header, a cell that is not a number,
        rows of unequal length.
    """
    path = Path(path)
    try:
        text = path.read_text()
    except OSError as exc:
        raise SpecError(f"blade.sections: cannot read {str(path)!r}: {exc.strerror}") from None
    rows = [r for r in csv.reader(line for line in text.splitlines()
                                  if line.strip() and not line.lstrip().startswith("#"))]
    if not rows:
        raise SpecError(f"blade.sections: {str(path)!r} has no header row")
    header = [h.strip() for h in rows[0]]
    cols: dict[str, list[float]] = {h: [] for h in header}
    for n, row in enumerate(rows[1:], start=2):
        if len(row) != len(header):
            raise SpecError(f"blade.sections: {str(path)!r} row {n} has {len(row)} cells, "
                            f"the header {len(header)}")
        for h, cell in zip(header, row, strict=True):
            try:
                cols[h].append(float(cell))
            except ValueError:
                raise SpecError(f"blade.sections: {str(path)!r} row {n}, column {h!r}: "
                                f"{cell.strip()!r} is not a number") from None
    return cols


def sections_from_dict(value: Any, base_dir: Path | None = None) -> SectionTable:
    """A :class:`SectionTable` from the TOML value of ``blade.sections``.

    ``value`` is a table of arrays, or a string naming a CSV file (relative
    to ``base_dir``, the directory of the case file).
    """
    if isinstance(value, str):
        path = Path(value)
        if not path.is_absolute() and base_dir is not None:
            path = base_dir / path
        value = read_sections_csv(path)
    if not isinstance(value, dict):
        raise SpecError(f"blade.sections must be a table of arrays or a CSV file name, "
                        f"got {value!r}")
    known = {f.name for f in fields(SectionTable)}
    extra = sorted(set(value) - known)
    if extra:
        raise SpecError(f"blade.sections: unknown keys {extra}")
    for name in ("station", *_REQUIRED):
        if name not in value:
            raise SpecError(f"blade.sections: missing key {name!r}")
    return SectionTable(**value)


@dataclass(frozen=True)
class PointMass:
    """A concentrated mass on the blade's elastic axis.

    Parameters
    ----------
    station : float
        x / length from the blade root [-], 0 ... 1.
    mass : float
        Mass [kg].
    inertia : tuple of 3 float
        Moments of inertia about its own centre [kg m^2] about the blade
        axes x (pitch), y (flap), z (lag); a single number gives all three.
    """

    station: float
    mass: float
    inertia: tuple[float, float, float] = (0.0, 0.0, 0.0)

    def __post_init__(self) -> None:
        st = check_finite("blade.point_masses.station", self.station)
        if not 0.0 <= st <= 1.0:
            raise SpecError(f"blade.point_masses.station must lie on the blade (0 ... 1), "
                            f"got {self.station!r}")
        object.__setattr__(self, "station", st)
        object.__setattr__(self, "mass", check_positive("blade.point_masses.mass", self.mass))
        inertia = self.inertia
        if isinstance(inertia, (int, float)) and not isinstance(inertia, bool):
            inertia = (inertia,) * 3
        inertia = _array("blade.point_masses.inertia", inertia)
        if len(inertia) != 3:
            raise SpecError(f"blade.point_masses.inertia must be a number or 3 numbers, "
                            f"got {list(inertia)}")
        object.__setattr__(self, "inertia", inertia)

    def to_dict(self) -> dict[str, Any]:
        """The ``[[blade.point_masses]]`` entry."""
        out: dict[str, Any] = {"station": self.station, "mass": self.mass}
        if any(self.inertia):
            out["inertia"] = list(self.inertia)
        return out


@dataclass(frozen=True)
class HingeSpec:
    """Root hinges of an articulated (or hingeless, with springs) blade.

    Parameters
    ----------
    offset : float
        Hinge position e [m] from the spin axis; it must lie on the blade.
    dofs : tuple of str
        The hinges that exist, a non-empty subset of ``("flap", "lag",
        "pitch")``, chained in that order (flap innermost).
    flap_stiffness, lag_stiffness, pitch_stiffness : float
        Hinge springs [N m/rad].
    flap_damping, lag_damping, pitch_damping : float
        Hinge dampers [N m s/rad]; ``lag_damping`` is the lag damper.
    """

    offset: float
    dofs: tuple[str, ...] = ("flap", "lag")
    flap_stiffness: float = 0.0
    lag_stiffness: float = 0.0
    pitch_stiffness: float = 0.0
    flap_damping: float = 0.0
    lag_damping: float = 0.0
    pitch_damping: float = 0.0

    def __post_init__(self) -> None:
        object.__setattr__(self, "offset",
                           check_positive("blade.hinge.offset", self.offset, allow_zero=True))
        dofs = (self.dofs,) if isinstance(self.dofs, str) else self.dofs
        if not isinstance(dofs, (list, tuple)) or not all(isinstance(d, str) for d in dofs):
            raise SpecError(f"blade.hinge.dofs must be a list of hinge names, got {self.dofs!r}")
        if not dofs:
            raise SpecError("blade.hinge.dofs must name at least one hinge, got []")
        for d in dofs:
            if d not in HINGE_DOFS:
                raise SpecError(f"blade.hinge.dofs: unknown hinge {d!r} "
                                f"(choose from {', '.join(HINGE_DOFS)})")
        if len(set(dofs)) != len(dofs):
            raise SpecError(f"blade.hinge.dofs lists a hinge twice: {list(dofs)!r}")
        object.__setattr__(self, "dofs", tuple(d for d in HINGE_DOFS if d in dofs))
        for d in HINGE_DOFS:
            for what in ("stiffness", "damping"):
                name = f"{d}_{what}"
                v = check_positive(f"blade.hinge.{name}", getattr(self, name), allow_zero=True)
                if v != 0.0 and d not in self.dofs:
                    raise SpecError(f"blade.hinge.{name} = {v!r} given, but {d!r} is not in "
                                    f"blade.hinge.dofs {list(self.dofs)}")
                object.__setattr__(self, name, v)

    def stiffness(self, dof: str) -> float:
        """Spring of hinge ``dof`` [N m/rad]."""
        return float(getattr(self, f"{dof}_stiffness"))

    def damping(self, dof: str) -> float:
        """Damper of hinge ``dof`` [N m s/rad]."""
        return float(getattr(self, f"{dof}_damping"))

    def to_dict(self) -> dict[str, Any]:
        """The ``[blade.hinge]`` table."""
        out: dict[str, Any] = {"offset": self.offset, "dofs": list(self.dofs)}
        for d in self.dofs:
            out[f"{d}_stiffness"] = self.stiffness(d)
            out[f"{d}_damping"] = self.damping(d)
        return out


@dataclass(frozen=True)
class RigidBlade:
    """A rigid blade by its mass properties about the hinge.

    Its mass centre lies on the blade axis at ``first_moment / mass`` from
    the hinge. Flap and lag inertia about the hinge are both ``inertia``
    (a thin blade); the pitch inertia is ``pitch_inertia``.

    Parameters
    ----------
    mass : float
        Blade mass m [kg].
    first_moment : float
        S = integral of r dm about the hinge [kg m].
    inertia : float
        I = integral of r^2 dm about the hinge [kg m^2]; at least S^2 / m.
    pitch_inertia : float
        Moment of inertia about the blade axis [kg m^2] (0: a thin blade).
    """

    mass: float
    first_moment: float
    inertia: float
    pitch_inertia: float = 0.0

    def __post_init__(self) -> None:
        m = check_positive("blade.rigid.mass", self.mass)
        s = check_positive("blade.rigid.first_moment", self.first_moment, allow_zero=True)
        i = check_positive("blade.rigid.inertia", self.inertia)
        if i < s * s / m * (1.0 - 1e-12):
            raise SpecError(f"blade.rigid.inertia = {self.inertia!r} is less than "
                            f"first_moment^2 / mass = {s * s / m!r} (a negative inertia "
                            "about the mass centre)")
        ip = check_positive("blade.rigid.pitch_inertia", self.pitch_inertia, allow_zero=True)
        for name, v in (("mass", m), ("first_moment", s), ("inertia", i), ("pitch_inertia", ip)):
            object.__setattr__(self, name, v)

    @property
    def cg(self) -> float:
        """Mass-centre distance from the hinge S / m [m]."""
        return self.first_moment / self.mass

    @property
    def inertia_about_cg(self) -> float:
        """Flap and lag inertia about the mass centre I - S^2/m [kg m^2]."""
        return max(self.inertia - self.first_moment**2 / self.mass, 0.0)

    def to_dict(self) -> dict[str, float]:
        """The ``[blade.rigid]`` table."""
        out = {"mass": self.mass, "first_moment": self.first_moment, "inertia": self.inertia}
        if self.pitch_inertia:
            out["pitch_inertia"] = self.pitch_inertia
        return out


def check_table_keys(name: str, table: Any, cls: type) -> dict[str, Any]:
    """``table`` as a dict, refusing keys that ``cls`` does not have, naming ``name``."""
    if not isinstance(table, dict):
        raise SpecError(f"{name} must be a table, got {table!r}")
    known = {f.name for f in fields(cls)}
    extra = sorted(set(table) - known)
    if extra:
        raise SpecError(f"{name}: unknown keys {extra}")
    return {k: tuple(v) if isinstance(v, list) else v for k, v in table.items()}


def is_close(a: float, b: float) -> bool:
    """Equal to 1e-12 relative (hinge offset against root offset)."""
    return math.isclose(a, b, rel_tol=1e-12, abs_tol=1e-12)
