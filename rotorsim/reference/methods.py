"""Every method behind one result type: MBS, FE and analytic modes as :class:`Modes`.

``rotorsim modes CASE --method fe|analytic`` prints the same table and JSON
as the MuJoCo chain, with labels from the same classifier
(:mod:`rotorsim.analysis.classify`), so methods compare with one flag.
"""

from __future__ import annotations

import numpy as np

from rotorsim.analysis.classify import label_modes, symmetry_adapt
from rotorsim.analysis.modal import Modes
from rotorsim.reference.beam_fe import fe_assemble, fe_modes
from rotorsim.reference.fe_assembly import NODE_DOFS
from rotorsim.spec import HUB_DOFS, RotorSpec

__all__ = ["fe_as_modes", "reference_modes"]


def fe_as_modes(rotor: RotorSpec, speed_hz: float, *, n_modes: int = 20,
                n_elements: int = 32, axial_force: str = "midpoint") -> Modes:
    """The rotating-beam FE's modes as a labelled :class:`Modes`.

    Parameters
    ----------
    rotor : RotorSpec
        The rotor (its blade discretisation is ignored: ``n_elements`` is used).
    speed_hz : float
        Rotor speed [Hz].
    n_modes : int
        Lowest modes.
    n_elements : int
        FE elements per blade.
    axial_force : str
        ``"midpoint"`` or ``"exact"`` rule for the centrifugal axial force.
    """
    fe = fe_modes(rotor, speed_hz, n_elements=n_elements, axial_force=axial_force,
                  n_modes=n_modes)
    nm = len(fe.eigenvalues)
    n_nodes = fe.blade_vectors.shape[2] // len(NODE_DOFS)
    names = [f"hub/{d}" for d in HUB_DOFS] if fe.hub_vectors is not None else []
    for k in range(rotor.n_blades):
        names += [f"blade{k}/node{i + 1:02d}/{d}" for i in range(n_nodes) for d in NODE_DOFS]
    blades = fe.blade_vectors.reshape(nm, -1)
    shapes = blades if fe.hub_vectors is None else np.hstack([fe.hub_vectors, blades])
    hub_kinetic = None
    if fe.hub_vectors is not None:
        asm = fe_assemble(rotor, speed_hz, n_elements=n_elements, axial_force=axial_force)
        full = shapes.T  # (n_full, nm), hub first, as the assembly's DOF vector
        q = full[asm.free]
        mq = asm.mass @ q
        total = np.real(np.sum(q.conj() * mq, axis=0))
        hub_free = asm.free < 6
        qh = np.zeros_like(q)
        qh[hub_free] = q[hub_free]
        hub_kinetic = np.real(np.sum(qh.conj() * (asm.mass @ qh), axis=0)) / total
    # MAC metric for tracking: elastic stiffness diagonal (hub springs, blades).
    weights = np.tile(np.asarray(fe.blade_weights, dtype=float), rotor.n_blades)
    if fe.hub_vectors is not None:
        k_hub = np.array([0.0 if np.isinf(k) else k for k in rotor.hub_stiffness()])
        weights = np.concatenate([k_hub, weights])
    blade_vectors = np.array(fe.blade_vectors)
    if rotor.n_blades > 1:
        off = 0 if fe.hub_vectors is None else 6
        nbd = blade_vectors.shape[2]
        index = off + np.arange(rotor.n_blades * nbd).reshape(rotor.n_blades, nbd)
        shapes = symmetry_adapt(np.array(fe.eigenvalues), shapes, index, weights)
        blade_vectors = shapes[:, index]
    labels = label_modes(
        fe.frequencies_hz, dict(fe.shares),
        blade_vectors if rotor.n_blades > 1 else None,
        fe.blade_weights if rotor.n_blades > 1 else None,
        hub_kinetic,
        speed_hz=float(speed_hz),
    )
    return Modes(
        speed_hz=float(speed_hz), method=f"fe-{n_elements}", eigenvalues=np.array(fe.eigenvalues),
        dof_names=tuple(names), shapes=np.array(shapes), labels=tuple(labels),
        n_blades=rotor.n_blades, fingerprint="", dt=0.0,
        extra={"node_x": np.array(fe.node_x), "fe_shapes": fe.shapes, "weights": weights},
    )


def reference_modes(rotor: RotorSpec, speed_hz: float, *, method: str, n_modes: int = 20,
                    n_elements: int = 32) -> Modes:
    """Modes by a reference method: ``"fe"`` or ``"analytic"``."""
    if method == "fe":
        return fe_as_modes(rotor, speed_hz, n_modes=n_modes, n_elements=n_elements)
    if method == "analytic":
        from rotorsim.reference.analytic import analytic_as_modes

        return analytic_as_modes(rotor, speed_hz, n_modes=n_modes)
    raise ValueError(f"unknown method {method!r} (choose mbs, fe or analytic)")
