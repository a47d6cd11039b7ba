"""Spun-up equilibrium at a prescribed rotor speed.

At constant rotor speed the blades settle where the joint springs balance
the centrifugal loads. In joint coordinates this is the state with all
non-drive joint accelerations zero while the drive turns at Omega; it is
found directly by Newton's method on the inverse-dynamics residual
``qfrc_inverse(q, v, a=0)`` with the Jacobian from ``mjd_inverseFD``.
"""

from __future__ import annotations

import copy
import math
import warnings
from collections.abc import Callable
from dataclasses import dataclass

import mujoco
import numpy as np
import scipy.linalg

from rotorsim.build import fingerprint
from rotorsim.build.names import DRIVE_JOINT
from rotorsim.errors import AnalysisError

__all__ = ["Equilibrium", "EquilibriumError", "drive_dof", "equilibrium", "state_data"]


class EquilibriumError(AnalysisError):
    """Newton's method did not reach the spun-up equilibrium."""


@dataclass(frozen=True)
class Equilibrium:
    """A spun-up equilibrium.

    Attributes
    ----------
    speed_hz : float
        Rotor speed n [Hz]; Omega = 2 pi n [rad/s].
    qpos : numpy.ndarray
        Joint positions [m, rad]; the drive angle is the azimuth asked for
        (0 unless :func:`equilibrium` was given ``azimuth``).
    qvel : numpy.ndarray
        Joint velocities [m/s, rad/s]: Omega on the drive, zero elsewhere.
    residual : float
        Largest non-drive joint acceleration left [m/s^2 or rad/s^2].
    iterations : int
        Newton iterations taken.
    fingerprint : str
        Fingerprint of the model it belongs to.
    """

    speed_hz: float
    qpos: np.ndarray
    qvel: np.ndarray
    residual: float
    iterations: int
    fingerprint: str

    @property
    def omega(self) -> float:
        """Rotor speed Omega [rad/s]."""
        return 2.0 * math.pi * self.speed_hz


def drive_dof(model: mujoco.MjModel) -> int:
    """DOF index of the drive joint."""
    jid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, DRIVE_JOINT)
    if jid < 0:
        raise ValueError("model has no 'drive' joint: was it built by rotorsim?")
    return int(model.jnt_dofadr[jid])


def state_data(model: mujoco.MjModel, eq: Equilibrium, data: mujoco.MjData | None = None
               ) -> mujoco.MjData:
    """An ``MjData`` set to the equilibrium state (controls hold the speed).

    ``data``: one to reuse (its state is overwritten), else a fresh one; a
    fresh ``MjData`` costs more than a linearisation of a small model.
    """
    if data is None:
        data = mujoco.MjData(model)
    data.qpos[:] = eq.qpos
    data.qvel[:] = eq.qvel
    data.ctrl[:] = 0.0
    if model.nu:
        data.ctrl[0] = eq.omega
    mujoco.mj_forward(model, data)
    return data


def _accel_residual(model: mujoco.MjModel, data: mujoco.MjData, keep: np.ndarray) -> float:
    mujoco.mj_forward(model, data)
    return float(np.max(np.abs(data.qacc[keep]))) if keep.size else 0.0


def _chord(model: mujoco.MjModel, data: mujoco.MjData, keep: np.ndarray, residual: float,
           tol: float, step: Callable[[mujoco.MjData], np.ndarray], max_steps: int = 8
           ) -> tuple[float, int]:
    """q -= step(data) while each step at least halves the residual.

    Returns the residual and the steps kept; a step that does not contract
    is undone.
    """
    n = 0
    while residual > tol and n < max_steps:
        saved = data.qpos.copy()
        data.qpos[keep] -= step(data)
        new = _accel_residual(model, data, keep)
        if not new < 0.5 * residual:
            data.qpos[:] = saved
            _accel_residual(model, data, keep)
            break
        residual, n = new, n + 1
    return residual, n


def _newton_step(jac: np.ndarray, force: np.ndarray) -> np.ndarray:
    """The Newton step J^-1 f, least squares where J is singular.

    A DOF without a spring whose force does not change with position (a
    hub axis given stiffness 0, which the builder leaves free) makes J
    singular; the minimum-norm step leaves it where no force pushes it. It
    raised numpy's bare "Singular matrix" on a rotor with such a hub and a
    mass-centre offset (the offset's lag bending needs Newton steps).
    """
    try:
        return np.linalg.solve(jac, force)
    except np.linalg.LinAlgError:
        return np.linalg.lstsq(jac, force, rcond=None)[0]


def _damped_step(model: mujoco.MjModel, data: mujoco.MjData, keep: np.ndarray,
                 step: np.ndarray, residual: float) -> float:
    """q -= step, backtracking where the full step makes things worse; the new residual.

    Where the full step raises the residual (a stale chord Jacobian, axes only
    the centrifugal forces hold), the first of 1/2, 1/4, ... 1/64 of it that
    lowers the residual is taken; if none does, the full step.
    """
    start = data.qpos[keep].copy()
    data.qpos[keep] = start - step
    new = _accel_residual(model, data, keep)
    if new < residual:
        return new
    for k in range(1, 7):
        data.qpos[keep] = start - step / 2.0**k
        trial = _accel_residual(model, data, keep)
        if trial < residual:
            return trial
    data.qpos[keep] = start - step
    return _accel_residual(model, data, keep)


def _free_dofs(model: mujoco.MjModel, keep: np.ndarray) -> str:
    """``"; the hub has no spring on ..."`` naming free hub and support axes (or "").

    Hinges without springs are the blades' own (centrifugal stiffness holds
    them); a hub or support axis without one is held by the centrifugal
    forces alone, if at all, and an unbalanced rotor (one blade, an offset
    mass centre) pushes it.
    """
    free = []
    for i in keep:
        j = int(model.dof_jntid[i])
        name = mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_JOINT, j) or ""
        if name.startswith(("hub/", "support/")) and not model.jnt_stiffness[j] > 0:
            free.append(name)
    if not free:
        return ""
    return (f"; no spring on {', '.join(free)}: only the centrifugal forces hold those axes, "
            "and an unbalanced rotor may have no equilibrium there (give them stiffness)")


def equilibrium(
    model: mujoco.MjModel,
    speed_hz: float,
    *,
    tol: float = 1e-8,
    max_iter: int = 25,
    qpos_guess: np.ndarray | None = None,
    accel_jacobian: np.ndarray | None = None,
    azimuth: float = 0.0,
) -> Equilibrium:
    """Solve for the equilibrium at rotor speed ``speed_hz``.

    Parameters
    ----------
    model : mujoco.MjModel
        A rotor model built by :func:`rotorsim.build.build_model`.
    speed_hz : float
        Rotor speed n [Hz].
    tol : float
        Convergence tolerance on the largest non-drive joint acceleration
        [m/s^2 or rad/s^2].
    max_iter : int
        Newton iterations allowed before :class:`EquilibriumError`.
    qpos_guess : numpy.ndarray, optional
        Starting joint positions (e.g. the equilibrium at a nearby speed).
    accel_jacobian : numpy.ndarray, optional
        d(qacc)/dq of the non-drive DOFs at a nearby state (e.g. from the
        previous speed's :class:`~rotorsim.analysis.linearise.LinearSystem`);
        used for chord steps, which saves the finite-difference Jacobian in
        speed sweeps. Falls back to Newton when it stops contracting.
    azimuth : float
        Drive angle psi [rad] (blade 0's azimuth) at which the rotor is posed.
        Without a fixed-frame support it changes nothing but the pose; with
        one, a balanced rotor has the same equilibrium (support at rest) at
        every azimuth, and the linearisation there is A(psi) of the periodic
        system (:mod:`rotorsim.analysis.periodic`).

    Returns
    -------
    Equilibrium
    """
    if not math.isfinite(speed_hz):
        raise ValueError(f"speed_hz must be finite, got {speed_hz!r}")
    if not math.isfinite(azimuth):
        raise ValueError(f"azimuth must be finite, got {azimuth!r}")
    nv = model.nv
    if model.nq != nv:
        raise ValueError("rotorsim models have only hinge and slide joints (nq == nv)")
    if model.opt.integrator == mujoco.mjtIntegrator.mjINT_RK4:
        # mjd_inverseFD refuses RK4 (a simulation's model); the equilibrium
        # does not depend on the integrator, so a copy with Euler solves it.
        model = copy.copy(model)
        model.opt.integrator = mujoco.mjtIntegrator.mjINT_EULER
    drive = drive_dof(model)
    keep = np.array([i for i in range(nv) if i != drive], dtype=int)
    omega = 2.0 * math.pi * speed_hz
    data = mujoco.MjData(model)
    data.qpos[:] = model.qpos0 if qpos_guess is None else qpos_guess
    data.qpos[drive] = azimuth
    data.qvel[:] = 0.0
    data.qvel[drive] = omega
    if model.nu:
        data.ctrl[0] = omega

    dfdq = np.zeros((nv, nv))
    jac = None
    residual = _accel_residual(model, data, keep)
    it = 0
    lu = None
    if accel_jacobian is not None:
        # A previous speed's Jacobian is singular where free hinges had no
        # stiffness (0 Hz): skip the chord steps then rather than warn.
        with warnings.catch_warnings():
            warnings.simplefilter("error", scipy.linalg.LinAlgWarning)
            try:
                lu = scipy.linalg.lu_factor(accel_jacobian)
            except (scipy.linalg.LinAlgWarning, ValueError):
                lu = None
    if lu is not None:
        # Chord steps on the accelerations with a nearby Jacobian.
        residual, it = _chord(model, data, keep, residual, tol,
                              lambda d: scipy.linalg.lu_solve(lu, d.qacc[keep]))
    springs = model.jnt_stiffness[model.dof_jntid[keep]]
    if residual > tol and np.all(springs > 0):
        # Chord steps with the joint springs alone: the spun-up blade only
        # stretches, and the centrifugal softening of the stiff axial joints
        # is ~1e-3 of their springs, so this converges in a few cheap steps
        # where it applies; otherwise it stops at once and Newton takes over.
        def spring_step(d: mujoco.MjData) -> np.ndarray:
            d.qacc[:] = 0.0
            mujoco.mj_inverse(model, d)
            return d.qfrc_inverse[keep] / springs

        residual, n = _chord(model, data, keep, residual, tol, spring_step)
        it += n
    while residual > tol:
        if it >= max_iter:
            raise EquilibriumError(
                f"equilibrium at {speed_hz} Hz did not converge in {max_iter} iterations "
                f"(largest joint acceleration {residual:.3g}, tolerance {tol:.3g})"
                + _free_dofs(model, keep))
        data.qacc[:] = 0.0
        mujoco.mj_inverse(model, data)
        force = data.qfrc_inverse[keep].copy()
        if jac is None or it % 4 == 3:
            # A chord (modified Newton) step reuses the Jacobian: the
            # geometry changes little, so it still converges in a few steps.
            mujoco.mjd_inverseFD(model, data, 1e-6, 0, dfdq, None, None, None, None, None, None)
            jac = dfdq.T[np.ix_(keep, keep)]
        new = _damped_step(model, data, keep, _newton_step(jac, force), residual)
        it += 1
        if not math.isfinite(new):
            raise EquilibriumError(f"equilibrium at {speed_hz} Hz diverged (NaN state)"
                                   + _free_dofs(model, keep))
        residual = new
    return Equilibrium(
        speed_hz=float(speed_hz),
        qpos=data.qpos.copy(),
        qvel=data.qvel.copy(),
        residual=residual,
        iterations=it,
        fingerprint=fingerprint(model),
    )
