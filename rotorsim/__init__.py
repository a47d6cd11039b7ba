"""rotorsim: structural dynamics of helicopter rotors on MuJoCo.

The data's way through the package: a case (TOML) becomes a
:class:`RotorSpec`; :func:`build_model` turns it into a MuJoCo model; the
analyses take the model and a rotor speed and return frozen results
(:class:`Equilibrium`, :class:`LinearSystem`, :class:`Modes`,
:class:`FanDiagram`, :class:`Stability`, :class:`SimResult`,
:class:`ReplayResult`).
"""

from rotorsim.analysis import (
    Equilibrium,
    EquilibriumError,
    LinearSystem,
    ModeLabel,
    Modes,
    equilibrium,
    linearise,
    mbs_modes,
    modes,
)
from rotorsim.analysis.fan import fan, fan_resonances
from rotorsim.analysis.resonance import Resonance, find_resonances
from rotorsim.analysis.stability import Stability, stability
from rotorsim.analysis.track import Branch, FanDiagram
from rotorsim.build import build_model, build_spec, to_xml
from rotorsim.cases import case_names, load_case
from rotorsim.examples import princeton_blade, princeton_rotor, princeton_section
from rotorsim.sim import ReplayResult, SimResult, replay, simulate
from rotorsim.spec import (
    BeamSection,
    BladeSpec,
    HubSpec,
    RotorSpec,
    SpecError,
    dump_toml,
    load_toml,
)

__version__ = "0.1.0"

__all__ = [
    "BeamSection",
    "BladeSpec",
    "Branch",
    "FanDiagram",
    "ReplayResult",
    "Resonance",
    "SimResult",
    "Stability",
    "fan",
    "fan_resonances",
    "find_resonances",
    "replay",
    "simulate",
    "stability",
    "Equilibrium",
    "EquilibriumError",
    "HubSpec",
    "LinearSystem",
    "ModeLabel",
    "Modes",
    "RotorSpec",
    "SpecError",
    "build_model",
    "build_spec",
    "case_names",
    "dump_toml",
    "equilibrium",
    "linearise",
    "load_case",
    "load_toml",
    "mbs_modes",
    "modes",
    "princeton_blade",
    "princeton_rotor",
    "princeton_section",
    "to_xml",
]
