"""Blade 0 on the hub alone: the one-blade companion of a cyclic rotor model.

In a tree, blade k's forces depend on its own DOFs and on the motion of
its parents (hub, support, drive) only. So the columns of the linearisation
for a DOF j of blade 0, dG/dq_j and dG/dv_j, are non-zero in the rows of
blade 0, the hub, the support and the drive only, and they equal the
columns of the model with blades 1 ... N-1 removed, evaluated at the same
state (positions, velocities and the accelerations a* of ``G = F - M a*``).
That model costs a quarter of the 4-blade rotor per evaluation, and its
analytic velocity derivatives (``qDeriv``) a sixth.

The companion is built from the MJCF text the model was compiled from
(:func:`rotorsim.build.sources.source_xml`), so a model compiled otherwise
has none. What it gives is checked against the full model by
:func:`rotorsim.analysis.linearise.linearise` (blade 0's root and tip
columns differenced on both), which falls back to the full model when
they differ.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from types import SimpleNamespace

import mujoco
import numpy as np

from rotorsim.build.names import blade_prefix
from rotorsim.build.sources import fingerprint, source_xml

#: Companions built, by the full model's fingerprint and name table (a
#: sweep linearises one model at many speeds).
_BUILT: dict[tuple[str, bytes], Companion | None] = {}

_DIMS = {mujoco.mjtJoint.mjJNT_FREE: (7, 6), mujoco.mjtJoint.mjJNT_BALL: (4, 3),
         mujoco.mjtJoint.mjJNT_SLIDE: (1, 1), mujoco.mjtJoint.mjJNT_HINGE: (1, 1)}


@dataclass(frozen=True)
class Companion:
    """The model of blade 0 on the hub, and where its coordinates sit in the full model.

    Attributes
    ----------
    model : mujoco.MjModel
        The full model with blades 1 ... N-1 removed.
    qpos, dof, actuator : numpy.ndarray
        Full-model index of each companion qpos address, DOF and actuator.
    """

    model: mujoco.MjModel
    qpos: np.ndarray
    dof: np.ndarray
    actuator: np.ndarray


def companion(model: mujoco.MjModel, n_blades: int) -> Companion | None:
    """The one-blade companion of ``model`` (N = ``n_blades``), or None where it has none."""
    key = (fingerprint(model), bytes(model.names))
    if key not in _BUILT:
        if len(_BUILT) > 4:
            _BUILT.clear()
        _BUILT[key] = _build(model, n_blades)
    return _BUILT[key]


def _build(model: mujoco.MjModel, n_blades: int) -> Companion | None:
    xml = source_xml(model)
    if xml is None:
        return None
    spec = mujoco.MjSpec.from_string(xml)
    others = tuple(blade_prefix(k) for k in range(1, n_blades))
    for body in list(spec.bodies):
        parent = body.parent.name if body.parent is not None else ""
        if body.name.startswith(others) and not parent.startswith(others):
            spec.delete(body)
    sub = spec.compile()
    obj = mujoco.mjtObj
    qpos, dof = np.zeros(sub.nq, dtype=int), np.zeros(sub.nv, dtype=int)
    for j in range(sub.njnt):
        full = mujoco.mj_name2id(model, obj.mjOBJ_JOINT, mujoco.mj_id2name(sub, obj.mjOBJ_JOINT, j))
        if full < 0 or model.jnt_type[full] != sub.jnt_type[j]:
            return None
        nq, nv = _DIMS[mujoco.mjtJoint(int(sub.jnt_type[j]))]
        qpos[sub.jnt_qposadr[j]:sub.jnt_qposadr[j] + nq] = model.jnt_qposadr[full] + np.arange(nq)
        dof[sub.jnt_dofadr[j]:sub.jnt_dofadr[j] + nv] = model.jnt_dofadr[full] + np.arange(nv)
    act = np.array([mujoco.mj_name2id(model, obj.mjOBJ_ACTUATOR,
                                      mujoco.mj_id2name(sub, obj.mjOBJ_ACTUATOR, a))
                    for a in range(sub.nu)], dtype=int)
    if (act < 0).any():
        return None
    return Companion(sub, qpos, dof, act)


def residual_force(model: mujoco.MjModel, data: mujoco.MjData, state: SimpleNamespace,
                   dx: np.ndarray, scale: float, *, velocity: bool = False) -> np.ndarray:
    """G = qfrc_passive + qfrc_actuator + qfrc_applied - (M a + bias) [N, N m].

    At ``state`` (``qpos``, ``qvel``) with ``scale dx`` added to the
    positions (or, with ``velocity``, to the velocities [m/s, rad/s]). Only
    the stages G depends on are run (kinematics, com, tendons, transmission,
    velocities, passive and actuator forces, RNE with the acceleration in
    ``data.qacc``): no mass matrix, no factorisation.
    """
    data.qpos[:] = state.qpos
    data.qvel[:] = state.qvel
    if scale and velocity:
        data.qvel[:] += scale * dx
    elif scale:
        mujoco.mj_integratePos(model, data.qpos, dx, scale)
    mujoco.mj_kinematics(model, data)
    mujoco.mj_comPos(model, data)
    mujoco.mj_tendon(model, data)
    mujoco.mj_transmission(model, data)
    mujoco.mj_fwdVelocity(model, data)
    mujoco.mj_fwdActuation(model, data)
    inertial = np.empty(model.nv)
    mujoco.mj_rne(model, data, 1, inertial)
    return data.qfrc_passive + data.qfrc_actuator + data.qfrc_applied - inertial


def smooth_vel(model: mujoco.MjModel, data: mujoco.MjData) -> np.ndarray:
    """d(qfrc_smooth)/dqvel (nv x nv) [N s/m, N m s/rad], MuJoCo's analytic qDeriv.

    The bindings do not expose ``mjd_smooth_vel``; the implicit integrator
    calls it (with the Coriolis terms, ``flg_bias = 1``; ``implicitfast``
    drops them) and leaves the result in ``data.qDeriv``. The step itself
    advances ``data``, which the caller resets.
    """
    saved, time = model.opt.integrator, data.time
    model.opt.integrator = mujoco.mjtIntegrator.mjINT_IMPLICIT
    try:
        mujoco.mj_implicit(model, data)
    finally:
        model.opt.integrator = saved
        data.time = time
    deriv = np.zeros((model.nv, model.nv))
    mujoco.mju_sparse2dense(deriv, data.qDeriv, model.D_rownnz, model.D_rowadr, model.D_colind)
    return deriv


def velocity_step(speed_rad_s: float) -> float:
    """Step [m/s, rad/s] of the centred velocity differences.

    G is quadratic in the velocities (Coriolis and centrifugal terms) plus
    linear damping, so centred differences are exact but for round-off,
    which a step of 1e-3 Omega keeps below 1e-10 of the gyroscopic terms.
    """
    return 1e-3 * max(abs(speed_rad_s), 1.0)


def blade0_columns(comp: Companion, model: mujoco.MjModel, data: mujoco.MjData,
                   state: SimpleNamespace, dofs: np.ndarray, eps: float, centered: bool
                   ) -> tuple[np.ndarray, np.ndarray]:
    """dG/dq and dG/dv [N/m ..., N s/m ...] of the full model's blade-0 ``dofs``, as rows.

    ``data`` is the full model's, at the state whose accelerations a* enter
    G (its ``qacc``) and whose controls drive the actuators. Rows are
    indexed like ``dofs``, columns like the full model's DOFs; the entries
    of blades 1 ... N-1 are 0.
    """
    sub = comp.model
    sd = mujoco.MjData(sub)
    sub_state = SimpleNamespace(qpos=state.qpos[comp.qpos].copy(),
                                qvel=state.qvel[comp.dof].copy())
    sd.qpos[:], sd.qvel[:] = sub_state.qpos, sub_state.qvel
    sd.ctrl[:] = data.ctrl[comp.actuator]
    mujoco.mj_forward(sub, sd)
    deriv = smooth_vel(sub, sd)
    sd.qacc[:] = data.qacc[comp.dof]
    where = np.full(model.nv, -1, dtype=int)
    where[comp.dof] = np.arange(sub.nv)
    local = where[dofs]
    if (local < 0).any():
        raise ValueError("blade0_columns: a DOF asked for is not in the companion")
    out_q, out_v = np.zeros((dofs.size, model.nv)), np.zeros((dofs.size, model.nv))
    out_q[:, comp.dof] = difference_rows(sub, sd, sub_state, local, eps, centered=centered)
    out_v[:, comp.dof] = deriv.T[local]
    return out_q, out_v


def difference_rows(model: mujoco.MjModel, data: mujoco.MjData, state: SimpleNamespace,
                    dofs: np.ndarray, step: float, *, centered: bool = True,
                    velocity: bool = False) -> np.ndarray:
    """dG/dx_j of each of ``dofs``, as rows (len(dofs) x nv), by finite differences.

    x is the positions (``velocity`` False, :func:`residual_force`'s
    mj_integratePos) or the velocities, stepped by ``step`` [m or rad, or
    per s]; centred, or one-sided forward.
    """
    out = np.zeros((len(dofs), model.nv))
    dx = np.zeros(model.nv)
    for row, j in enumerate(dofs):
        dx[j] = step
        plus = residual_force(model, data, state, dx, 1.0, velocity=velocity)
        minus = residual_force(model, data, state, dx, -1.0 if centered else 0.0,
                               velocity=velocity)
        out[row] = (plus - minus) / ((2.0 if centered else 1.0) * step)
        dx[j] = 0.0
    return out


def full_velocity_rows(model: mujoco.MjModel, data: mujoco.MjData, state: SimpleNamespace,
                       dofs: np.ndarray, speed_rad_s: float) -> np.ndarray:
    """dG/dv_j [N s/m, N m s/rad] of the full model for ``dofs``, as rows (centred differences)."""
    return difference_rows(model, data, state, dofs, velocity_step(speed_rad_s), velocity=True)


def critical_scale(stiffness_diag: np.ndarray, mass_diag: np.ndarray, speed_rad_s: float
                   ) -> np.ndarray:
    """Per-DOF damping scale sqrt(|K_ii| M_ii) + Omega M_ii [N s/m, N m s/rad].

    The size of the damping and gyroscopic entries a velocity column's
    entry is measured against: critical damping, and the Coriolis terms
    2 Omega M of a spinning body.
    """
    k, m = np.abs(stiffness_diag), np.abs(mass_diag)
    return np.sqrt(k * m) + abs(speed_rad_s) * m + math.ulp(1.0)
