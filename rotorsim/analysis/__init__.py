"""Analyses on compiled models: equilibrium, linearisation, modes."""

from rotorsim.analysis.classify import ModeLabel, label_modes, nodal_diameter
from rotorsim.analysis.equilibrium import Equilibrium, EquilibriumError, equilibrium
from rotorsim.analysis.linearise import LinearSystem, linearise
from rotorsim.analysis.modal import Modes, modes
from rotorsim.analysis.solve import mbs_modes

__all__ = [
    "Equilibrium",
    "EquilibriumError",
    "LinearSystem",
    "ModeLabel",
    "Modes",
    "equilibrium",
    "label_modes",
    "linearise",
    "mbs_modes",
    "modes",
    "nodal_diameter",
]
