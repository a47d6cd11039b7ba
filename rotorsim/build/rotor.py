"""One way in: a rotor description together with its MJCF and compiled model.

Every entry point (:func:`rotorsim.mbs_modes`, :func:`rotorsim.fan`,
:func:`rotorsim.stability`, :func:`rotorsim.simulate`, the FE and analytic
references through :mod:`rotorsim.compare`) takes a :class:`Rotor` or a
:class:`~rotorsim.spec.RotorSpec`; the ones that only need the compiled model
also take a ``mujoco.MjModel``, as they always did. :func:`as_rotor` builds
the model once, so a script analysing one rotor many ways compiles it once.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import mujoco

from rotorsim.build.builder import to_xml
from rotorsim.build.sources import load_model
from rotorsim.spec import RotorSpec

__all__ = ["Rotor", "RotorLike", "as_rotor", "model_of", "spec_of"]


@dataclass(frozen=True, eq=False)
class Rotor:
    """A rotor description, its MJCF and the model compiled from that MJCF.

    Attributes
    ----------
    spec : RotorSpec
        The description (SI units).
    xml : str
        Its MJCF text (what ``mjcf/``, the viewer and the logs hold).
    model : mujoco.MjModel
        The model compiled from ``xml``: the one every analysis works on.
    """

    spec: RotorSpec
    xml: str = field(repr=False)
    model: mujoco.MjModel = field(repr=False)

    @classmethod
    def from_spec(cls, spec: RotorSpec) -> Rotor:
        """Build the MJCF and compile it (the model is loaded from the XML text)."""
        xml = to_xml(spec)
        return cls(spec=spec, xml=xml, model=load_model(xml))

    @property
    def name(self) -> str:
        """The case name."""
        return self.spec.name


#: What the entry points accept.
RotorLike = Rotor | RotorSpec


def as_rotor(rotor: RotorLike) -> Rotor:
    """``rotor`` as a :class:`Rotor` (built once from a spec)."""
    if isinstance(rotor, Rotor):
        return rotor
    if isinstance(rotor, RotorSpec):
        return Rotor.from_spec(rotor)
    raise TypeError(f"expected a Rotor or a RotorSpec, got {type(rotor).__name__}")


def spec_of(rotor: RotorLike) -> RotorSpec:
    """The description of a :class:`Rotor` or a :class:`RotorSpec`."""
    if isinstance(rotor, Rotor):
        return rotor.spec
    if isinstance(rotor, RotorSpec):
        return rotor
    raise TypeError(f"expected a Rotor or a RotorSpec, got {type(rotor).__name__}")


def model_of(rotor: RotorLike | mujoco.MjModel) -> mujoco.MjModel:
    """The compiled model of a :class:`Rotor`, a :class:`RotorSpec` or a model itself."""
    if isinstance(rotor, mujoco.MjModel):
        return rotor
    return as_rotor(rotor).model
