"""Compiled models and the MJCF text they came from.

:func:`load_model` compiles MJCF text and remembers it by the model's
:func:`fingerprint` and name table, so that an analysis handed only the
compiled model can build a sub-model of it (the one-blade companion of a
cyclic rotor, :mod:`rotorsim.analysis.companion`).
"""

from __future__ import annotations

import hashlib
from collections import OrderedDict

import mujoco
import numpy as np


def fingerprint(model: mujoco.MjModel) -> str:
    """Short SHA-256 of everything that defines a compiled model's dynamics."""
    h = hashlib.sha256()
    for name in ("qpos0", "body_mass", "body_inertia", "body_pos", "body_quat", "body_ipos",
                 "body_iquat", "jnt_stiffness", "jnt_stiffnesspoly", "jnt_axis", "jnt_pos",
                 "dof_armature", "dof_damping", "jnt_type", "body_parentid"):
        h.update(np.ascontiguousarray(getattr(model, name)).tobytes())
    h.update(np.array([model.opt.timestep, model.opt.integrator]).tobytes())
    return h.hexdigest()[:16]


#: MJCF texts of the models :func:`load_model` compiled lately, by
#: :func:`fingerprint` and name table: the analyses build sub-models from
#: them (the one-blade companion of a cyclic rotor).
_SOURCES: OrderedDict[tuple[str, bytes], str] = OrderedDict()
_SOURCES_KEPT = 8


def load_model(xml: str) -> mujoco.MjModel:
    """Compile a model from MJCF text and remember the text (see :func:`source_xml`)."""
    model = mujoco.MjModel.from_xml_string(xml)
    key = (fingerprint(model), bytes(model.names))
    _SOURCES[key] = xml
    _SOURCES.move_to_end(key)
    while len(_SOURCES) > _SOURCES_KEPT:
        _SOURCES.popitem(last=False)
    return model


def source_xml(model: mujoco.MjModel) -> str | None:
    """The MJCF text a model with ``model``'s dynamics and names came from, if known.

    Known for models :func:`load_model` compiled in this process, unless
    one of the arrays :func:`fingerprint` covers was changed since; None
    otherwise. Other changes (gravity, actuators) are not seen: users of
    the text check what they derive from it against ``model``.
    """
    return _SOURCES.get((fingerprint(model), bytes(model.names)))
