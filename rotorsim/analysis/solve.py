"""One call from a model and a speed to labelled modes."""

from __future__ import annotations

import mujoco

from rotorsim.analysis.equilibrium import equilibrium
from rotorsim.analysis.linearise import FD_EPS, LINEARISE_DT, linearise
from rotorsim.analysis.modal import modes
from rotorsim.build.rotor import RotorLike, model_of
from rotorsim.common.modes import Modes

__all__ = ["mbs_modes"]


def mbs_modes(
    model: RotorLike | mujoco.MjModel,
    speed_hz: float,
    *,
    n_modes: int = 20,
    linearisation: str = "transition",
    eps: float = FD_EPS,
    dt: float = LINEARISE_DT,
    eigen_method: str = "exact",
) -> Modes:
    """Equilibrium, linearisation and eigen-solution at one rotor speed.

    Parameters
    ----------
    model : Rotor, RotorSpec or mujoco.MjModel
        The rotor (see :mod:`rotorsim.build.rotor`), or its model from
        :func:`rotorsim.build.build_model`.
    speed_hz : float
        Rotor speed n [Hz].
    n_modes : int
        Number of lowest modes returned.
    linearisation : str
        ``"transition"`` or ``"inverse"`` (see :func:`rotorsim.analysis.linearise`).
    eps : float
        Finite-difference step [m or rad].
    dt : float
        Euler step [s] differentiated by the transition path.
    eigen_method : str
        ``"exact"`` or ``"log"`` (see :func:`rotorsim.analysis.modal.eigen`).
    """
    model = model_of(model)
    eq = equilibrium(model, speed_hz)
    return modes(linearise(model, eq, linearisation=linearisation, eps=eps, dt=dt), n_modes=n_modes,
                 eigen_method=eigen_method)
