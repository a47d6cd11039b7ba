"""Builders: rotor descriptions to MuJoCo specs, models and MJCF."""

from rotorsim.build.builder import (
    DRIVE_ARMATURE,
    blade_layout,
    build_model,
    build_spec,
    fingerprint,
    omega_max_estimate,
    sim_timestep,
    to_xml,
)
from rotorsim.build.physics import hub_stiffness, rigid_inertia

__all__ = [
    "DRIVE_ARMATURE",
    "blade_layout",
    "build_model",
    "build_spec",
    "fingerprint",
    "hub_stiffness",
    "omega_max_estimate",
    "rigid_inertia",
    "sim_timestep",
    "to_xml",
]
