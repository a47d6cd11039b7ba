"""What a simulated run samples from a rotor model: hub, support and tip motion, body poses.

:class:`Probe` finds, once per model, the joints, bodies and sites named by
:mod:`rotorsim.build.names` and the rest geometry, so that sampling a step
is a few array operations.
"""

from __future__ import annotations

import mujoco
import numpy as np

from rotorsim.build.names import DRIVE_JOINT, HUB_BODY, ROTOR_BODY, SUPPORT_BODY, parse_dof
from rotorsim.spec import RotorSpec

__all__ = ["Probe", "spinup_hint"]


# Hamilton product a * b = L(a) b: L's rows pick and sign a's components
# (two array operations instead of sixteen, on the /tf path of every sample).
_L_INDEX = np.array([[0, 1, 2, 3], [1, 0, 3, 2], [2, 3, 0, 1], [3, 2, 1, 0]])
_L_SIGN = np.array([[1, -1, -1, -1], [1, 1, -1, 1], [1, 1, 1, -1], [1, -1, 1, 1]], dtype=float)
_CONJ = np.array([1.0, -1.0, -1.0, -1.0])


def _quat_mul(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Row-wise Hamilton products of (n, 4) quaternions (w, x, y, z)."""
    return np.matmul(a[:, _L_INDEX] * _L_SIGN, b[:, :, None])[:, :, 0]


class Probe:
    """Indices and rest geometry for sampling a rotor model's state.

    Parameters
    ----------
    model : mujoco.MjModel
        A model built by :mod:`rotorsim.build` from ``rotor``.
    rotor : RotorSpec
        Its description (for the blade count).

    Attributes
    ----------
    names : list of str
        Joint names in qpos order.
    drive : int
        Index of the drive joint.
    hub_body : int
        MuJoCo id of the hub node body, -1 without a compliant hub.
    node : int
        MuJoCo id of the body whose fixed-frame displacement is the "hub"
        motion: the hub node, or without one the rotor body when it rides
        on a support; -1 when nothing carries the blades but the fixed shaft.
    hub_joints : list of (str, int)
        Name and qpos index of each hub spring joint.
    support_joints : list of (str, int)
        Name and qpos index of each support joint (``support/x`` ...).
    hinges : numpy.ndarray
        qpos indices of every hinge but the drive (the angles bounded by
        ``max_angle_rad``).
    frames : list of (str, str)
        (body, parent) names of every body but the world, for ``/tf``.
    """

    def __init__(self, model: mujoco.MjModel, rotor: RotorSpec) -> None:
        if not (model.nq == model.nv == model.njnt):
            raise ValueError("rotorsim models have one hinge or slide per joint (nq == nv)")
        obj = mujoco.mjtObj
        self.names = [mujoco.mj_id2name(model, obj.mjOBJ_JOINT, j) for j in range(model.njnt)]
        self.drive = self.names.index(DRIVE_JOINT)
        self.hub_body = mujoco.mj_name2id(model, obj.mjOBJ_BODY, HUB_BODY)
        self.hub_joints = [(n, i) for i, n in enumerate(self.names) if n.startswith("hub/")]
        self.support_joints = [(n, i) for i, n in enumerate(self.names)
                               if n.startswith(f"{SUPPORT_BODY}/")]
        self.node = self.hub_body
        if self.node < 0 and self.support_joints:
            self.node = mujoco.mj_name2id(model, obj.mjOBJ_BODY, ROTOR_BODY)
        self.hinges = np.array([i for i in range(model.njnt) if i != self.drive
                                and model.jnt_type[i] == mujoco.mjtJoint.mjJNT_HINGE], dtype=int)
        # Tips are measured in the frame of the body the blades hang from.
        self.attach = self.hub_body if self.hub_body >= 0 else mujoco.mj_name2id(
            model, obj.mjOBJ_BODY, ROTOR_BODY)
        self.n_blades = rotor.n_blades
        self.tips = np.array([mujoco.mj_name2id(model, obj.mjOBJ_SITE, f"blade{k}/tip")
                              for k in range(rotor.n_blades)])
        psi = 2.0 * np.pi * np.arange(rotor.n_blades) / rotor.n_blades
        self.cos, self.sin = np.cos(psi), np.sin(psi)
        self.parents = model.body_parentid[1:].copy()
        body = [mujoco.mj_id2name(model, obj.mjOBJ_BODY, b) or f"body{b}"
                for b in range(model.nbody)]
        body[0] = "world"
        self.frames = [(body[b], body[int(model.body_parentid[b])]) for b in range(1, model.nbody)]
        data = mujoco.MjData(model)
        mujoco.mj_kinematics(model, data)
        self.hub0 = data.xpos[self.node].copy() if self.node >= 0 else np.zeros(3)
        self.tip0 = self._local_tips(data)

    def _local_tips(self, data: mujoco.MjData) -> np.ndarray:
        rot = data.xmat[self.attach].reshape(3, 3)
        return (data.site_xpos[self.tips] - data.xpos[self.attach]) @ rot

    def hub(self, data: mujoco.MjData) -> np.ndarray:
        """Hub node displacement in the fixed frame [m] (of :attr:`node`; zero without one)."""
        if self.node < 0:
            return np.zeros(3)
        return data.xpos[self.node] - self.hub0

    def tip(self, data: mujoco.MjData) -> np.ndarray:
        """(n_blades, 3) radial, lag, flap tip deflections [m]."""
        d = self._local_tips(data) - self.tip0
        return np.stack([self.cos * d[:, 0] + self.sin * d[:, 1],
                         -self.sin * d[:, 0] + self.cos * d[:, 1], d[:, 2]], axis=1)

    def transforms(self, data: mujoco.MjData) -> tuple[np.ndarray, np.ndarray]:
        """Every body's pose relative to its parent.

        Returns (n, 3) translations [m] and (n, 4) quaternions (w, x, y, z).
        """
        par = self.parents
        rot = data.xmat.reshape(-1, 3, 3)[par]
        # R^T d as the row vector d R, for every body at once.
        trans = np.matmul((data.xpos[1:] - data.xpos[par])[:, None, :], rot)[:, 0, :]
        return trans, _quat_mul(data.xquat[par] * _CONJ, data.xquat[1:])


def spinup_hint(joint: str, t_s: float, start: str, spinup_s: float) -> str:
    """What to try when a root hinge ``joint`` leaves its bounds at ``t_s`` [s]
    during a spin-up from rest (``start``, ``spinup_s`` [s]), else "".

    A blade on a soft or free lag hinge lags behind the drive's acceleration
    (the centrifugal stiffness that holds it grows with the speed squared, the
    inertial torque with the acceleration), so a spin-up from rest can swing it
    past the bound where the spun-up rotor is sound.
    """
    if start != "rest" or t_s > spinup_s or not parse_dof(joint).hinge:
        return ""
    return (" during the spin-up from rest (a blade on a soft or free hinge lags behind "
            "the drive's acceleration: --start equilibrium starts at speed, or --spinup "
            "longer)")
