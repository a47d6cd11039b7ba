"""Checks and floors on a chain body's inertia before MuJoCo sees it (pure numpy).

MuJoCo refuses a moving body whose principal inertias break the triangle
inequality or fall below ``mjMINVAL`` (1e-15). A section table without
rotary inertia (the BModes / ElastoDyn kind: ``rot_inertia_flap`` =
``rot_inertia_lag`` = 0, mass centre on the axis) leaves every chain body
with none about the blade axis. Where nothing turns about that axis (no
torsion joint, no pitch hinge) a floor of :data:`AXIAL_FLOOR` of the body's
largest inertia stands in for it and changes no frequency measurably (it
enters only the centrifugal flap term (I_zz - I_xx) Omega^2, at 1e-9);
where a torsion joint turns it, the joint would be massless, which a chain
of rigid bodies cannot integrate, and the description is refused.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from rotorsim.spec import SpecError

__all__ = ["AXIAL_FLOOR", "axial_inertia", "check_triangle", "floored", "refuse_massless_torsion"]

#: Principal inertia, relative to the body's largest, below which a body has none.
AXIAL_FLOOR = 1.0e-9


def check_triangle(inertia: NDArray[np.float64], name: str) -> None:
    """Refuse point-mass inertias that make a body's inertia impossible (MuJoCo would)."""
    p = np.linalg.eigvalsh(inertia)
    if p[0] + p[1] < p[2] * (1.0 - 1e-9):
        raise SpecError(f"blade.point_masses: body {name!r} gets principal inertias "
                        f"{p.tolist()} kg m^2, which no rigid body has (A + B < C); check the "
                        "point masses' inertia")


def axial_inertia(mass: float, com: NDArray[np.float64], inertia: NDArray[np.float64]) -> float:
    """Inertia [kg m^2] about the blade axis (x, through y = z = 0) of a body.

    ``inertia`` is about the mass centre ``com`` [m]; the offset of the mass
    centre from the axis adds m (y^2 + z^2).
    """
    return float(inertia[0, 0] + mass * (com[1] ** 2 + com[2] ** 2))


def floored(inertia: NDArray[np.float64]) -> NDArray[np.float64]:
    """``inertia`` (3, 3) [kg m^2], raised isotropically where a principal value vanishes."""
    p = np.linalg.eigvalsh(inertia)
    if p[0] > AXIAL_FLOOR * p[2]:
        return inertia
    return inertia + AXIAL_FLOOR * p[2] * np.eye(3)


def refuse_massless_torsion(axial: list[float], largest: list[float], names: list[str],
                            twisting: list[bool], dofs: tuple[str, ...], pitch: bool) -> None:
    """Refuse torsion joints (or a pitch hinge) that would turn no inertia.

    Parameters
    ----------
    axial : list of float
        Each moving body's inertia about the blade axis [kg m^2] (:func:`axial_inertia`).
    largest : list of float
        Each body's largest principal inertia [kg m^2], the scale of "none".
    names : list of str
        The bodies' names.
    twisting : list of bool
        Whether a torsion joint of the chain turns the body (the chain's
        segments do, the root piece moves with the hub or the hinges).
    dofs : tuple of str
        The chain's DOFs (``blade.dofs``): a torsion joint turns the bodies
        outboard of it, so each body needs inertia of its own about the axis.
    pitch : bool
        The blade has a pitch hinge, which turns all the bodies together.
    """
    why = ("rot_inertia_flap + rot_inertia_lag is 0 there and the mass centre is on the axis: "
           "give the section's rotary inertia, or drop torsion from blade.dofs")
    if "torsion" in dofs:
        for value, top, name, turns in zip(axial, largest, names, twisting, strict=True):
            if turns and not value > AXIAL_FLOOR * top:
                raise SpecError(f"blade.dofs has torsion but body {name!r} has no inertia about "
                                f"the blade axis ({value:.3g} kg m^2): {why}")
    if pitch and not sum(axial) > AXIAL_FLOOR * max(largest, default=0.0):
        raise SpecError(f"blade.hinge.dofs has pitch but the blade has no inertia about its axis "
                        f"({sum(axial):.3g} kg m^2): {why}")
