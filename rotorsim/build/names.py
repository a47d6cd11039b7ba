"""The naming scheme of every generated model: names are the API.

Classification, logging and replay read DOFs by name, so the scheme is fixed:

=========================  ===================================================
``support``                airframe body at the roll/pitch centre (only with a
                           ``[support]``), between the world and ``rotor``
``support/{axis}``         support joints, fixed frame: slides ``x``, ``y``,
                           ``z``, hinges ``roll`` (about x), ``pitch`` (about
                           y), ``yaw`` (about z), chained in that order
``rotor``                  body spinning about z on the ``drive`` hinge
``drive``                  spin hinge (z), carries the ``drive`` actuator
``hub``                    hub node body (only with a compliant hub)
``hub/x`` ... ``hub/rz``   hub spring joints: slides along and hinges about the
                           rotating hub axes x, y, z
``blade{k}/``              prefix of everything of blade k (k = 0 .. N-1, at
                           azimuth 2 pi k / N), attached at frame ``blade{k}``
``blade{k}/inboard``       body of the blade inboard of its hinge, welded to the
                           hub (only with a hinge outboard of the blade root)
``blade{k}/root``          rigid root piece (Hencky scheme), its body and geom;
                           with a hinge it carries the hinge joints
``blade{k}/hinge/{dof}``   root hinge joint, dof one of ``flap`` (hinge -y),
                           ``lag`` (hinge z), ``pitch`` (hinge x), chained in
                           that order; on ``blade{k}/root`` (Hencky) or on
                           ``blade{k}/seg00`` (uniform scheme, rigid blade)
``blade{k}/seg{i}``        rigid body i of blade k (i = 00 .. N-1, root first,
                           zero padded to at least two digits)
``blade{k}/seg{i}/{dof}``  joint at the inboard end of body i, dof one of
                           ``axial`` (slide x), ``torsion`` (hinge x), ``flap``
                           (hinge -y: positive = tip up), ``lag`` (hinge z:
                           positive = tip forward in the direction of rotation)
``blade{k}/tip``           site at the blade tip
=========================  ===================================================

A rigid blade (``[blade.rigid]``) is the one body ``blade{k}/seg00`` on its
hinge joints. :func:`parse_dof` reads a hinge as kind ``flap``, ``lag`` or
``torsion`` (pitch) with ``hinge=True`` and ``segment=-1``, and a support
joint as kind ``support`` with its ``axis``.
"""

from __future__ import annotations

import functools
import re
from collections.abc import Sequence
from dataclasses import dataclass

__all__ = [
    "DRIVE_JOINT",
    "HUB_BODY",
    "ROTOR_BODY",
    "SUPPORT_BODY",
    "DofName",
    "blade_prefix",
    "hinge_joint",
    "hub_joint",
    "lag_joints",
    "parse_dof",
    "segment_body",
    "segment_joint",
    "segment_width",
    "support_joint",
]

ROTOR_BODY = "rotor"
DRIVE_JOINT = "drive"
DRIVE_ACTUATOR = "drive"
HUB_BODY = "hub"
SUPPORT_BODY = "support"
INBOARD_BODY = "inboard"
ROOT_BODY = "root"
#: Kind (family) of each hinge: a pitch hinge moves like blade torsion.
HINGE_KIND = {"flap": "flap", "lag": "lag", "pitch": "torsion"}


def segment_width(n_bodies: int) -> int:
    """Digits used for segment numbers of a blade with ``n_bodies`` bodies."""
    return max(2, len(str(n_bodies - 1)))


def blade_prefix(k: int) -> str:
    """Name prefix of blade ``k``, e.g. ``"blade2/"``."""
    return f"blade{k}/"


def segment_body(i: int, width: int = 2) -> str:
    """Unprefixed body name of segment ``i``, e.g. ``"seg07"``."""
    return f"seg{i:0{width}d}"


def segment_joint(i: int, dof: str, width: int = 2) -> str:
    """Unprefixed joint name, e.g. ``"seg07/flap"``."""
    return f"{segment_body(i, width)}/{dof}"


def hinge_joint(dof: str) -> str:
    """Unprefixed root-hinge joint name, e.g. ``"hinge/lag"``."""
    return f"hinge/{dof}"


def hub_joint(dof: str) -> str:
    """Hub spring joint name, e.g. ``"hub/rx"``."""
    return f"{HUB_BODY}/{dof}"


def support_joint(axis: str) -> str:
    """Support joint name, e.g. ``"support/x"`` (axes: :data:`rotorsim.support.SUPPORT_AXES`)."""
    return f"{SUPPORT_BODY}/{axis}"


_BLADE_RE = re.compile(r"^blade(\d+)/seg(\d+)/(axial|torsion|flap|lag)$")
_HINGE_RE = re.compile(r"^blade(\d+)/hinge/(flap|lag|pitch)$")
_HUB_RE = re.compile(r"^hub/(x|y|z|rx|ry|rz)$")
_SUPPORT_RE = re.compile(r"^support/(x|y|z|roll|pitch|yaw)$")


@dataclass(frozen=True)
class DofName:
    """A parsed joint name.

    Attributes
    ----------
    kind : str
        ``"axial"``, ``"torsion"``, ``"flap"``, ``"lag"``, ``"hub"``,
        ``"support"`` or ``"drive"``.
    blade : int
        Blade index, -1 for support, hub and drive joints.
    segment : int
        Segment index, -1 for support, hub and drive joints.
    axis : str
        Hub DOF (``"x"`` ... ``"rz"``) for hub joints, support axis (``"x"``
        ... ``"yaw"``) for support joints, the hinge (``"flap"``, ``"lag"``,
        ``"pitch"``) for root hinges, else ``""``.
    hinge : bool
        A root hinge joint (``blade{k}/hinge/{dof}``; ``segment`` is -1).
    """

    kind: str
    blade: int = -1
    segment: int = -1
    axis: str = ""
    hinge: bool = False


# Cached: labelling parses every DOF name of a model once per mode set, and
# the result is a frozen value of the string alone.
@functools.lru_cache(maxsize=65536)
def parse_dof(name: str) -> DofName:
    """Parse a joint name of the scheme; ``ValueError`` for any other name."""
    if name == DRIVE_JOINT:
        return DofName("drive")
    m = _BLADE_RE.match(name)
    if m:
        return DofName(m.group(3), int(m.group(1)), int(m.group(2)))
    m = _HINGE_RE.match(name)
    if m:
        return DofName(HINGE_KIND[m.group(2)], int(m.group(1)), -1, axis=m.group(2), hinge=True)
    m = _HUB_RE.match(name)
    if m:
        return DofName("hub", axis=m.group(1))
    m = _SUPPORT_RE.match(name)
    if m:
        return DofName("support", axis=m.group(1))
    raise ValueError(f"joint name {name!r} is not in rotorsim's naming scheme")


def lag_joints(names: Sequence[str], blade: int) -> list[tuple[int, str, bool]]:
    """(index, name, is_hinge) of blade ``blade``'s lag joints among ``names``.

    The lag hinge (``blade{k}/hinge/lag``) and the chain's lag joints, in the
    order of ``names`` (e.g. qpos order); names outside the scheme are skipped.
    """
    out = []
    for i, n in enumerate(names):
        try:
            d = parse_dof(n)
        except ValueError:
            continue
        if d.blade == blade and d.kind == "lag":
            out.append((i, n, d.hinge))
    return out
