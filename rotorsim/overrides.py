"""``--set KEY=VALUE``: override keys of a rotor description before it is validated.

Keys are dotted TOML keys of the case file's layout (``hub.mass``,
``blade.section.ea``, ``blade.damping_time``); values use TOML value syntax
(``2e4``, ``[0, 0, 1e7]``, ``"hencky"``, ``true``), a bare word being taken
as a string. A key must exist in the layout: either in the case file itself
or among the keys the format defines (what :func:`rotorsim.spec.rotor_to_dict`
writes, defaults included, and the optional tables ``blade.hinge``,
``blade.rigid`` and every ``support`` axis: ``support.x.damping=0``). The
result is validated like the file, so a bad value is refused naming its key.
"""

from __future__ import annotations

import copy
import re
import sys
from collections.abc import Sequence
from typing import Any

from rotorsim.sections import OPTIONAL_COLUMNS
from rotorsim.spec import SpecError
from rotorsim.spec_toml import rotor_from_dict, rotor_to_dict
from rotorsim.support import SUPPORT_AXES, TRANSLATIONS

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover
    import tomli as tomllib

__all__ = ["apply_overrides", "parse_setting"]

_BARE = re.compile(r"[A-Za-z_][A-Za-z0-9_\-]*")


def parse_setting(text: str) -> tuple[tuple[str, ...], Any]:
    """``"a.b.c=VALUE"`` as (("a", "b", "c"), value).

    Raises
    ------
    SpecError
        For a missing ``=``, an empty key part, or a value that is not TOML.
    """
    key, sep, raw = text.partition("=")
    key, raw = key.strip(), raw.strip()
    parts = tuple(p.strip() for p in key.split("."))
    if not sep or not key or not all(parts):
        raise SpecError(f"--set {text!r}: expected KEY=VALUE with a dotted key, "
                        "e.g. hub.mass=200")
    if not raw:
        raise SpecError(f"--set {key}: no value given")
    try:
        value = tomllib.loads(f"v = {raw}")["v"]
    except tomllib.TOMLDecodeError:
        if not _BARE.fullmatch(raw):
            raise SpecError(f"--set {key}={raw}: not a TOML value (strings with spaces or "
                            "symbols need quotes)") from None
        value = raw
    return parts, value


def _has(node: Any, key: str) -> bool:
    return isinstance(node, dict) and key in node


#: Optional tables of the format that a case may lack but ``--set`` may create
#: (the key names only; the values are validated after the overrides).
_OPTIONAL_BLADE_KEYS: dict[str, Any] = {
    "hinge": dict.fromkeys(("offset", "dofs", "flap_stiffness", "lag_stiffness",
                            "pitch_stiffness", "flap_damping", "lag_damping",
                            "pitch_damping")),
    "rigid": dict.fromkeys(("mass", "first_moment", "inertia", "pitch_inertia")),
}


#: Every key of ``[support]`` (an axis table may be added by ``--set`` too;
#: the result is validated as a whole, so a new axis needs its mass or inertia).
_SUPPORT_KEYS: dict[str, Any] = {
    "height": None,
    **{a: dict.fromkeys(("mass" if a in TRANSLATIONS else "inertia", "stiffness", "damping"))
       for a in SUPPORT_AXES},
}


def _layout(data: dict[str, Any]) -> dict[str, Any]:
    """Every key a ``--set`` may name: the case's layout with defaults, and the optional tables."""
    known = rotor_to_dict(rotor_from_dict(data))
    blade = known.setdefault("blade", {})
    for key, sub in _OPTIONAL_BLADE_KEYS.items():
        blade[key] = {**sub, **blade.get(key, {})}
    if isinstance(blade.get("sections"), dict):  # a table (not a CSV file): its optional columns
        blade["sections"] = {**dict.fromkeys(OPTIONAL_COLUMNS), **blade["sections"]}
    if "rigid" not in data.get("blade", {}):  # a rigid blade's masses are in [blade.rigid]
        blade.setdefault("point_masses", None)
    support = known.get("support", {})
    known["support"] = {k: {**v, **support.get(k, {})} if isinstance(v, dict)
                        else support.get(k, v) for k, v in _SUPPORT_KEYS.items()}
    return known


def _blade_index(parts: tuple[str, ...], n_blades: int) -> None:
    where = ".".join(parts)
    if len(parts) < 3:
        raise SpecError(f"--set {where}: expected blades.K.KEY (K a blade index, KEY a key "
                        "of [blade])")
    try:
        k = int(parts[1])
    except ValueError:
        raise SpecError(f"--set {where}: {parts[1]!r} is not a blade index") from None
    if str(k) != parts[1] or not 0 <= k < n_blades:
        raise SpecError(f"--set {where}: no blade {parts[1]} (n_blades = {n_blades}: "
                        f"indices 0 ... {n_blades - 1})")


def apply_overrides(data: dict[str, Any], settings: Sequence[str]) -> dict[str, Any]:
    """A copy of the TOML dict ``data`` with each ``KEY=VALUE`` of ``settings`` applied.

    ``blades.K.KEY`` sets ``KEY`` of blade K alone (a ``[blades.K]`` table,
    merged over ``[blade]``).

    Parameters
    ----------
    data : dict
        A rotor description in its TOML layout (as read from the file).
    settings : sequence of str
        ``KEY=VALUE`` overrides, applied in order.

    Raises
    ------
    SpecError
        Naming the key: one that the layout does not have, a blade index out
        of range, or a value that is not TOML. (Invalid values are refused
        later, by the validation.)
    """
    out = copy.deepcopy(data)
    known = _layout(data)
    for text in settings:
        parts, value = parse_setting(text)
        node, ref = out, known
        start = 0
        if parts[0] == "blades":
            n_blades = out.get("n_blades", known.get("n_blades", 1))
            _blade_index(parts, n_blades if isinstance(n_blades, int) else 1)
            blades = out.setdefault("blades", {})
            if not isinstance(blades, dict):
                raise SpecError(f"--set {'.'.join(parts)}: blades is a value, not a table")
            node = blades.setdefault(parts[1], {})
            # The layout's tables merged with what the file (and earlier --set) holds:
            # a column the file lacks stays settable per blade.
            ref = {**known["blade"]}
            for k, v in out.get("blade", {}).items():
                ref[k] = {**ref[k], **v} if isinstance(v, dict) and isinstance(ref.get(k), dict) \
                    else v
            start = 2
        for i in range(start, len(parts)):
            part = parts[i]
            last = i == len(parts) - 1
            if not (_has(node, part) or _has(ref, part)):
                where = ".".join(parts[:i]) or "the case"
                raise SpecError(f"--set {'.'.join(parts)}: no key {part!r} in {where} "
                                "(see docs/toml-reference.md)")
            if last:
                node[part] = value
                break
            ref = ref.get(part) if isinstance(ref, dict) else None
            if not isinstance(node.get(part), dict):
                if not isinstance(ref, dict):
                    raise SpecError(f"--set {'.'.join(parts)}: {'.'.join(parts[:i + 1])} "
                                    "is a value, not a table")
                node[part] = {}
            node = node[part]
    return out
