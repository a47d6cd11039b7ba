"""Rigid-rotor physics the builder needs: inertia about the hub node and hub springs.

Pure functions of a :class:`~rotorsim.spec.RotorSpec` (no MuJoCo), so the
reference solvers may use the same hub convention as the builder without
importing anything that compiles a model. The convention itself (the
paper's: a hub frequency c_i stands for k_i = (2 pi c_i)^2 m_i) is in
``docs/paper-conventions.md``.
"""

from __future__ import annotations

import math

from rotorsim.spec import RotorSpec

__all__ = ["hub_stiffness", "rigid_inertia"]


def rigid_inertia(rotor: RotorSpec) -> tuple[float, tuple[float, float, float]]:
    """Mass and inertia diagonal of the rigid rotor about the hub node.

    Blades rigid, hub node mass and inertia included; the axes are the
    rotating hub axes with blade 0 along x, the rotor plane
    ``hub.shaft_offset`` above the node.

    Parameters
    ----------
    rotor : RotorSpec
        The rotor.

    Returns
    -------
    mass : float
        Total mass [kg].
    inertia : tuple of 3 float
        (I_xx, I_yy, I_zz) about the hub node [kg m^2].
    """
    b = rotor.blade
    s = b.section
    mu = s.mass_per_length
    r0, r1 = b.root_offset, b.root_offset + b.length
    height = rotor.hub.shaft_offset if rotor.hub is not None else 0.0
    m_blade = mu * b.length
    ir2 = mu * (r1**3 - r0**3) / 3.0  # integral of mu r^2 dr
    ixx = iyy = izz = 0.0
    for k in range(rotor.n_blades):
        psi = 2.0 * math.pi * k / rotor.n_blades
        c, sn = math.cos(psi), math.sin(psi)
        # Section rotary inertia: rho*J about the blade axis, rho*I_flap
        # about the in-plane normal, rho*I_lag about z.
        sec_xx = b.length * (s.rot_inertia_polar * c * c + s.rot_inertia_flap * sn * sn)
        sec_yy = b.length * (s.rot_inertia_polar * sn * sn + s.rot_inertia_flap * c * c)
        ixx += ir2 * sn * sn + m_blade * height**2 + sec_xx
        iyy += ir2 * c * c + m_blade * height**2 + sec_yy
        izz += ir2 + b.length * s.rot_inertia_lag
    mass = rotor.n_blades * m_blade
    if rotor.hub is not None:
        mass += rotor.hub.mass
        ixx += rotor.hub.inertia[0]
        iyy += rotor.hub.inertia[1]
        izz += rotor.hub.inertia[2]
    return mass, (ixx, iyy, izz)


def hub_stiffness(rotor: RotorSpec) -> tuple[float, ...]:
    """Stiffness of the six hub springs; ``inf`` marks a rigid DOF.

    From ``hub.frequencies`` c_i [Hz] by k_i = (2 pi c_i)^2 m_i, where m_i
    is the generalised mass of the rigid rotor moved in DOF i alone
    (:func:`rigid_inertia`); otherwise ``hub.stiffness`` as given.

    Parameters
    ----------
    rotor : RotorSpec
        The rotor; without a hub every DOF is rigid.

    Returns
    -------
    tuple of 6 float
        k_x, k_y, k_z [N/m] and k_rx, k_ry, k_rz [N m/rad].
    """
    if rotor.hub is None:
        return (math.inf,) * 6
    if rotor.hub.stiffness is not None:
        return rotor.hub.stiffness
    mass, inertia = rigid_inertia(rotor)
    gen = (mass, mass, mass, *inertia)
    return tuple(
        math.inf if c == math.inf else (2.0 * math.pi * c) ** 2 * m
        for c, m in zip(rotor.hub.frequencies, gen, strict=True)
    )
