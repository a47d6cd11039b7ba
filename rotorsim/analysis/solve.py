"""One call from a model and a speed to labelled modes."""

from __future__ import annotations

import dataclasses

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
    linearisation: str | None = None,
    eps: float = FD_EPS,
    dt: float = LINEARISE_DT,
    eigen_method: str = "exact",
    analysis: str = "auto",
    frame: str = "rotating",
    cyclic: bool | None = None,
) -> Modes:
    """Equilibrium, linearisation and eigen-solution at one rotor speed.

    A rotor on a fixed-frame support (``support/...`` joints) is periodic in
    MuJoCo's coordinates: it goes through
    :func:`rotorsim.analysis.periodic.periodic_modes`, and the modes come
    back as seen in ``frame`` (:meth:`PeriodicModes.to_modes`); the analysis
    used and why are the first entry of :attr:`Modes.solver_notes`. Use
    :func:`~rotorsim.analysis.periodic.periodic_modes` itself for both
    frames at once.

    Parameters
    ----------
    model : Rotor, RotorSpec or mujoco.MjModel
        The rotor (see :mod:`rotorsim.build.rotor`), or its model from
        :func:`rotorsim.build.build_model`.
    speed_hz : float
        Rotor speed n [Hz].
    n_modes : int
        Number of lowest modes returned.
    linearisation : str, optional
        ``"analytic_vel"``, ``"transition"`` or ``"inverse"`` (see
        :func:`rotorsim.analysis.linearise`); None (default): ``"transition"``
        for a rotor on a support (its periodic analyses are validated on
        that path) and for ``eigen_method="log"``, else ``"analytic_vel"``.
    eps : float
        Finite-difference step [m or rad].
    dt : float
        Euler step [s] differentiated by the transition path.
    eigen_method : str
        ``"exact"`` or ``"log"`` (see :func:`rotorsim.analysis.modal.eigen`).
    analysis : str
        Supported rotors: ``auto`` or one of ``rotating``, ``multiblade``,
        ``floquet`` (:mod:`rotorsim.analysis.periodic`).
    frame : str
        ``rotating`` or (supported rotors only) ``fixed``: the frame of the
        frequencies.
    cyclic : bool, optional
        Use the cyclic symmetry of identical blades (see
        :func:`rotorsim.analysis.linearise`): None (default) where the rotor
        has it, False never (the full linearisation and one eigenproblem).
    """
    model = model_of(model)
    from rotorsim.analysis import periodic

    if periodic.has_support(model):
        if linearisation not in (None, "transition") or eigen_method != "exact":
            raise ValueError("a rotor on a support is analysed with the transition path and "
                             "the exact recovery only (linearisation='transition', "
                             "eigen_method='exact')")
        res = periodic.periodic_modes(model, speed_hz, analysis=analysis, n_modes=n_modes)
        out = res.to_modes(frame)
        note = f"{res.analysis} analysis: {res.reason}"
        return dataclasses.replace(out, solver_notes=(note,) + out.solver_notes)
    if frame != "rotating" or analysis not in ("auto", "rotating"):
        raise ValueError("frame='fixed' and the multiblade and Floquet analyses need a rotor on "
                         "a fixed-frame support; this one has none")
    eq = equilibrium(model, speed_hz)
    if linearisation is None:
        # log(z)/dt needs the Euler step's transition matrix.
        linearisation = "transition" if eigen_method == "log" else "analytic_vel"
    return modes(linearise(model, eq, linearisation=linearisation, eps=eps, dt=dt,
                           cyclic=cyclic), n_modes=n_modes,
                 eigen_method=eigen_method)
