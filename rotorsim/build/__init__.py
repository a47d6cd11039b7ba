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

__all__ = [
    "DRIVE_ARMATURE",
    "blade_layout",
    "build_model",
    "build_spec",
    "fingerprint",
    "omega_max_estimate",
    "sim_timestep",
    "to_xml",
]
