"""Builders: rotor descriptions to MuJoCo specs, models and MJCF."""

from rotorsim.build.builder import (
    DRIVE_ARMATURE,
    HINGE_OMEGA_FLOOR,
    build_model,
    build_spec,
    fingerprint,
    hinge_floor,
    omega_max_estimate,
    sim_timestep,
    support_omega,
    to_xml,
)
from rotorsim.build.discretise import blade_inertial, blade_layout, plan_blade
from rotorsim.build.physics import hub_stiffness, rigid_inertia

__all__ = [
    "DRIVE_ARMATURE",
    "HINGE_OMEGA_FLOOR",
    "blade_inertial",
    "blade_layout",
    "build_model",
    "build_spec",
    "fingerprint",
    "hinge_floor",
    "hub_stiffness",
    "omega_max_estimate",
    "plan_blade",
    "rigid_inertia",
    "sim_timestep",
    "support_omega",
    "to_xml",
]
