"""Analytic models as labelled :class:`rotorsim.Modes` (``--method analytic``).

The closed-form matrices of :mod:`.double_pendulum`, :mod:`.articulated` and
:mod:`.coleman` are solved for eigenvectors here so that their modes carry
the same labels (family from strain-energy shares, order, nodal diameter)
as the MuJoCo chain's.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import scipy.linalg

from rotorsim.common.labels import KINDS, ModeLabel, label_modes
from rotorsim.common.modes import Modes
from rotorsim.reference.articulated import (
    ArticulatedBladeParams,
    analytic_modes,
    articulated_matrices,
)
from rotorsim.reference.double_pendulum import (
    PAPER_DOFS,
    DoublePendulumParams,
    double_pendulum_matrices,
)
from rotorsim.spec import DOF_KINDS, RotorSpec

__all__ = ["analytic_as_modes"]

_KIND_OF = {"u": "axial", "gamma": "lag", "alpha": "torsion", "beta": "flap"}


def _solve(mass: np.ndarray, damping: np.ndarray, stiffness: np.ndarray, springs: np.ndarray,
           kinds: list[str]) -> tuple[np.ndarray, np.ndarray, dict[str, np.ndarray]]:
    n = mass.shape[0]
    a = np.block([[np.zeros((n, n)), np.eye(n)],
                  [-np.linalg.solve(mass, stiffness), -np.linalg.solve(mass, damping)]])
    lam, vec = scipy.linalg.eig(a)
    scale = np.abs(lam) + 1e-12
    real = np.abs(lam.imag) <= 1e-9 * scale
    keep = (lam.imag > 0) | real
    lam, vec = np.where(real, lam.real + 0j, lam)[keep], vec[:n, keep]
    order = np.lexsort((lam.real, lam.imag))
    lam, vec = lam[order], vec[:, order].T
    energy = np.abs(vec) ** 2 * springs
    total = energy.sum(axis=1)
    total[total == 0] = 1.0
    kinds_arr = np.array(kinds)
    shares = {k: energy[:, kinds_arr == k].sum(axis=1) / total for k in KINDS}
    return lam, vec, shares


def analytic_as_modes(rotor: RotorSpec, speed_hz: float, *, n_modes: int = 20) -> Modes:
    """Analytic modes of ``rotor`` (double pendulum, articulated blade, Coleman rotor).

    Parameters
    ----------
    rotor : RotorSpec
        A rotor with a closed-form model (see
        :func:`rotorsim.reference.articulated.analytic_modes`).
    speed_hz : float
        Rotor speed [Hz].
    n_modes : int
        Lowest modes returned.

    Returns
    -------
    Modes
        Labelled modes with shapes over the model's DOFs and the joint springs
        as ``weights``; for Coleman's rotor eigenvalues only (no shapes, no
        weights, placeholder labels).

    Raises
    ------
    ValueError
        When no analytic model exists for the rotor.
    """
    b = rotor.blade
    single = replace(rotor, n_blades=1)
    if rotor.hub is None and b.scheme == "uniform" and b.n_bodies in (1, 2):
        if b.n_bodies == 1:
            params = ArticulatedBladeParams.from_rotor(single)
            mats = articulated_matrices(params, speed_hz)
            names = list(DOF_KINDS)
            kinds = list(DOF_KINDS)
            springs = np.diag(articulated_matrices(params, 0.0).stiffness).copy()
            damping, stiff = mats.gyroscopic + mats.damping, mats.stiffness
            model = "articulated"
        else:
            params = DoublePendulumParams.from_rotor(single)
            mats = double_pendulum_matrices(params, speed_hz)
            names = list(PAPER_DOFS)
            kinds = [_KIND_OF[n[:-1]] for n in PAPER_DOFS]
            springs = np.diag(mats.stiffness).copy()
            damping, stiff = mats.effective_damping, mats.effective_stiffness
            model = "double-pendulum"
        keep = [i for i, k in enumerate(kinds) if k in b.dofs]
        sub = np.ix_(keep, keep)
        lam, vec, shares = _solve(mats.mass[sub], damping[sub], stiff[sub], springs[keep],
                                  [kinds[i] for i in keep])
        labels = label_modes(lam.imag / (2 * np.pi), shares, None, None)
        if rotor.n_blades > 1:
            # Blades on a rigid hub are independent: each mode n_blades times.
            lam = np.repeat(lam, rotor.n_blades)
            vec = np.repeat(vec, rotor.n_blades, axis=0)
            labels = [lab for lab in labels for _ in range(rotor.n_blades)]
        dof_names = tuple(names[i] for i in keep)
        weights = springs[keep]
        method = f"analytic-{model}"
    else:
        try:
            am = analytic_modes(rotor, speed_hz)
        except NotImplementedError as exc:
            raise ValueError(str(exc)) from None
        lam = am.eigenvalues
        vec = np.zeros((len(lam), 0), dtype=complex)
        labels = [ModeLabel(family="lag", order=0, nodal_diameter=None,
                            shares=dict.fromkeys(KINDS, 0.0))
                  for _ in lam]
        dof_names = ()
        weights = None  # nothing to track by: no shapes
        method = am.method
    n = min(n_modes, len(lam))
    return Modes(speed_hz=float(speed_hz), method=method, eigenvalues=lam[:n],
                 dof_names=dof_names, shapes=vec[:n], labels=tuple(labels[:n]),
                 n_blades=rotor.n_blades, weights=weights)

