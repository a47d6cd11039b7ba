"""Example factories: small, documented rotors for tests, docs and notebooks."""

from __future__ import annotations

from rotorsim.spec import BeamSection, BladeSpec, HubSpec, RotorSpec

__all__ = ["STIFF_HUB", "SOFT_HUB", "princeton_blade", "princeton_rotor", "princeton_section"]

#: The paper's hub frequencies c_i [Hz] (x, y, z, rx, ry, rz).
STIFF_HUB = (20.0, 20.0, 30.0, 40.0, 40.0, 50.0)
SOFT_HUB = (2.0, 2.0, 3.0, 4.0, 4.0, 5.0)


def princeton_section() -> BeamSection:
    """Section of the modified Princeton beam (0.20 x 0.05 m aluminium)."""
    return BeamSection.rectangle(
        chord=0.20, thickness=0.05, youngs_modulus=71.73e9, shear_modulus=26.90e9,
        density=2796.0, torsion_coefficient=0.843,
    )


def princeton_blade(n_bodies: int = 32, dofs: tuple[str, ...] | None = None) -> RotorSpec:
    """The 8 m modified Princeton blade clamped on the spin axis.

    Parameters
    ----------
    n_bodies : int
        Rigid bodies in the chain.
    dofs : tuple of str, optional
        Blade joint DOFs (default all four).
    """
    kw = {} if dofs is None else {"dofs": tuple(dofs)}
    blade = BladeSpec(section=princeton_section(), length=8.0, n_bodies=n_bodies, **kw)
    return RotorSpec(blade=blade, n_blades=1, name="princeton-blade")


def princeton_rotor(
    n_blades: int = 4,
    hub_frequencies: tuple[float, ...] = STIFF_HUB,
    n_bodies: int = 32,
    shaft_offset: float = 0.0,
    dofs: tuple[str, ...] | None = None,
) -> RotorSpec:
    """A rotor of Princeton blades on the paper's six-spring hub.

    Parameters
    ----------
    n_blades : int
        Blade count.
    hub_frequencies : tuple of 6 float
        Hub frequencies c_i [Hz].
    n_bodies : int
        Rigid bodies per blade.
    shaft_offset : float
        Rotor plane above the hub node [m].
    dofs : tuple of str, optional
        Blade joint DOFs (default all four).
    """
    blade = princeton_blade(n_bodies, dofs).blade
    hub = HubSpec(frequencies=hub_frequencies, shaft_offset=shaft_offset)
    return RotorSpec(blade=blade, n_blades=n_blades, hub=hub,
                     name=f"princeton-rotor{n_blades}")
