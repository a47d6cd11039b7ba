"""Pieces of the periodic analyses shared by the analysis and its result.

The equilibrium of a rotor on a support, its linearisation at any azimuth,
the frames it admits (:class:`PeriodicSetup`, :func:`setup`) and the record
of which analysis fits (:class:`AnalysisChoice`); see
:mod:`rotorsim.analysis.periodic`.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import mujoco
import numpy as np

from rotorsim.analysis.equilibrium import Equilibrium, drive_dof, equilibrium, state_data
from rotorsim.analysis.frames import RotorFrames, rotor_frames
from rotorsim.analysis.linearise import LinearSystem, linearise
from rotorsim.analysis.modal import blade_differences
from rotorsim.errors import AnalysisError

__all__ = [
    "ANALYSES",
    "ANALYSIS_FRAME",
    "EQ_TOL",
    "MIN_SAMPLES",
    "N_AZIMUTHS",
    "N_SAMPLES",
    "SAMPLES_TOL",
    "SPREAD_TOL",
    "UNBALANCE_TOL",
    "AnalysisChoice",
    "PeriodicSetup",
    "has_support",
    "linearise_at",
    "setup",
]

ANALYSES = ("rotating", "multiblade", "floquet")
#: Frame of the eigenvalues each analysis solves for.
ANALYSIS_FRAME = {"rotating": "rotating", "multiblade": "fixed"}
#: Largest relative spread [-] of transformed state matrices over the
#: azimuths that still counts as time-invariant. FD noise measured: 2e-10
#: (Hammond's rotor, hand-built model, 3.7 Hz); a failed damper: 5e-2.
SPREAD_TOL = 1e-7
#: Support displacement [m or rad] at the equilibrium above which the rotor
#: counts as unbalanced (the equilibrium's own error is ~1e-10 m).
UNBALANCE_TOL = 1e-8
#: Tolerance [m/s^2 or rad/s^2] of the equilibrium (:func:`equilibrium`'s default).
EQ_TOL = 1e-8
#: Azimuths of the invariance check (the issue asks for 5).
N_AZIMUTHS = 5
#: Default azimuth samples per revolution for Floquet, and the fewest allowed.
N_SAMPLES, MIN_SAMPLES = 24, 8
#: Exponent change [1/s] from M/2 to M samples above which Floquet warns.
SAMPLES_TOL = 1e-6


def has_support(model: mujoco.MjModel) -> bool:
    """Whether the model has fixed-frame support joints (``support/...``)."""
    return any((mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_JOINT, j) or "").startswith(
        "support/") for j in range(model.njnt))


@dataclass(frozen=True)
class AnalysisChoice:
    """Which analysis fits, and why.

    Attributes
    ----------
    analysis : str
        ``rotating``, ``multiblade`` or ``floquet``.
    reason : str
        One sentence: what was measured.
    spreads : dict of str to float
        Relative azimuth spread [-] of the state matrix in each frame tried
        (``rotating``, ``fixed``); NaN where the frame cannot be formed.
    azimuths : tuple of float
        Drive angles [rad] of the linearisations.
    speed_hz : float
        Speed [Hz] at which it was measured.
    """

    analysis: str
    reason: str
    spreads: dict[str, float]
    azimuths: tuple[float, ...]
    speed_hz: float


@dataclass(frozen=True, eq=False)
class PeriodicSetup:
    """The equilibrium, linearisation and frames of a supported rotor at one speed."""

    model: mujoco.MjModel
    eq: Equilibrium
    lin: LinearSystem
    frames: RotorFrames
    blades_differ: str
    scratch: mujoco.MjData | None = None

    @property
    def omega(self) -> float:
        """Rotor speed [rad/s]."""
        return self.eq.omega

    def state_at(self, psi: float) -> np.ndarray:
        """Continuous state matrix [1/s] linearised at drive angle ``psi`` [rad]."""
        if psi == 0.0:
            return self.lin.state_matrix()
        return linearise_at(self.model, self.eq, psi, data=self.scratch).state_matrix()


def linearise_at(model: mujoco.MjModel, eq: Equilibrium, psi: float, *,
                 data: mujoco.MjData | None = None) -> LinearSystem:
    """Linearise about ``eq`` posed at drive angle ``psi`` [rad].

    A balanced rotor's equilibrium does not depend on the azimuth (the
    rotating-frame joints are where they were, the support at rest); that
    is checked on the joint accelerations there, to ten times the
    equilibrium's tolerance. ``data``: scratch data to reuse.
    """
    drive = drive_dof(model)
    qpos = eq.qpos.copy()
    qpos[drive] = float(psi)
    posed = dataclasses.replace(eq, qpos=qpos)
    data = state_data(model, posed, data)
    acc = np.delete(np.asarray(data.qacc), drive)
    if float(np.max(np.abs(acc), initial=0.0)) > 10.0 * EQ_TOL:
        raise AnalysisError(f"at {eq.speed_hz:g} Hz the equilibrium moves with the azimuth "
                            "(rotor unbalanced): its periodic steady state is not implemented")
    return linearise(model, posed, linearisation="transition", data=data)


def setup(model: mujoco.MjModel, speed_hz: float, *, qpos_guess: np.ndarray | None = None
          ) -> PeriodicSetup:
    """Equilibrium at drive angle 0, its linearisation, the frames; refuses an unbalanced rotor.

    Raises
    ------
    AnalysisError
        When the support is displaced at the equilibrium: the rotor is
        unbalanced, has no steady state in any frame (the airframe whirls
        once per revolution) and its periodic steady state is not
        implemented; nothing is reported for it.
    """
    eq = equilibrium(model, speed_hz, qpos_guess=qpos_guess)
    lin = linearise(model, eq, linearisation="transition")
    frames = rotor_frames(model, eq, lin.dof_names)
    keep = np.array([i for i in range(model.nv) if i != drive_dof(model)])
    disp = eq.qpos[keep][list(frames.support)] if frames.support else np.zeros(0)
    worst = float(np.max(np.abs(disp), initial=0.0))
    if worst > UNBALANCE_TOL:
        raise AnalysisError(
            f"at {speed_hz:g} Hz the support is displaced by {worst:.3g} (m or rad) at the "
            "equilibrium: the rotor is unbalanced, has no steady state in any frame (the "
            "airframe whirls once per revolution), and its periodic steady state is not "
            "implemented")
    return PeriodicSetup(model=model, eq=eq, lin=lin, frames=frames,
                         blades_differ=blade_differences(lin), scratch=mujoco.MjData(model))
