"""The discretisation a time simulation uses by default: a reduced chain where it is valid.

The built-in rotors are described at the resolution of the linear analyses
(rotor4-soft: 32 bodies per blade, axial, torsion, flap and lag). Their
axial and torsion joints set the explicit time step (the axial zig-zag mode
is the fastest) and barely touch ground resonance, which is the hub's
in-plane motion coupled with the blades' cyclic lag. :func:`sim_discretisation`
gives the model that :func:`rotorsim.sim.simulate` integrates by default
(``model="reduced"``):

- **when**: a rotor with at least two blades, a hub that moves in its plane
  (a compliant hub with an x or y spring) or a fixed-frame support, and every
  blade an elastic chain with a lag DOF that is finer than the reduced chain
  (more than :data:`REDUCED_BODIES` bodies, or a DOF other than flap and
  lag). Anything else -- a single blade, a rotor on a rigid shaft, rigid
  blades, blades without lag, a rotor already at or below the reduced chain
  (e.g. the 4-body flap + lag demo) -- is simulated as described;
- **bodies**: at most :data:`REDUCED_BODIES` (20) per blade;
- **DOFs**: lag alone when flap cannot couple linearly with the in-plane
  motion (uniform ``[blade.section]``: no twist, no mass-centre offset; no
  root hinge; no shaft offset; no support), otherwise flap and lag (those of
  them the blade has);
- **step** (RK4 only): ``min(REDUCED_DT_FACTOR / omega_max, REDUCED_LAMBDA_DT /
  |lambda|_max)``, |lambda|_max the spectral radius of the reduced model
  linearised at rest (:func:`spectral_radius`). On rotor4-soft that is
  1.0 / omega_max, twice the all-purpose ``sim_timestep``: |lambda|_max =
  1.17 omega_max, so |lambda| dt = 1.17, far inside RK4's stability limit
  2.83, and the ground-resonance modes (|lambda| dt ~ 1e-3) are integrated
  exactly. A stiff hub with a massless hub node (rotor4-stiff, rotor6-offset)
  has a hub mode at 4.0 omega_max, which ``omega_max_estimate`` does not
  see: there the spectrum sets the step (0.30 / omega_max); at
  1.0 / omega_max RK4 blew up within 2 ms.

Measured on rotor4-soft (``bench/bench_sim_default.py``, ``docs/simulation.md``):
20 lag bodies per blade give the linear onset 4.5000 Hz (+0.39 % against the
32-body, all-DOF 4.4824 Hz) and the 5 Hz growth 2.0276 1/s (-1.5 % against
2.0580 1/s), at about 100x the full model's simulated seconds per wall second.
``model="full"`` simulates the rotor as described.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

from rotorsim.spec import BladeSpec, RotorSpec

__all__ = ["REDUCED_BODIES", "REDUCED_DT_FACTOR", "REDUCED_LAMBDA_DT", "SIM_MODELS",
           "SimDiscretisation", "sim_discretisation", "spectral_radius"]

#: What ``simulate(..., model=...)`` accepts.
SIM_MODELS: tuple[str, ...] = ("reduced", "full")
#: Bodies per blade of the reduced chain (rotor4-soft: onset +0.39 %, 5 Hz growth -1.5 %).
REDUCED_BODIES = 20
#: Longest default RK4 step of the reduced chain, as a multiple of 1 / omega_max [-].
REDUCED_DT_FACTOR = 1.0
#: Largest |lambda| dt [-] of the reduced chain's default RK4 step (RK4's limit: 2.83).
REDUCED_LAMBDA_DT = 1.2
#: The all-purpose default (``rotorsim.build.sim_timestep``): 0.5 / omega_max.
FULL_DT_FACTOR = 0.5


@dataclass(frozen=True)
class SimDiscretisation:
    """The rotor a simulation integrates, and why.

    Attributes
    ----------
    model : str
        What was asked for: ``"reduced"`` or ``"full"``.
    rotor : RotorSpec
        The rotor to simulate (the given one when nothing was reduced).
    reduced : bool
        Whether the rule changed the rotor (bodies, DOFs or step).
    n_bodies : int
        Bodies per elastic blade of ``rotor`` (of the nominal blade).
    dofs : tuple of str
        Chain DOFs of ``rotor``'s nominal blade.
    from_bodies : int
        Bodies per blade of the rotor as described.
    from_dofs : tuple of str
        Chain DOFs of the rotor as described.
    dt_factor : float
        Default RK4 step as a multiple of 1 / omega_max [-] (the Euler family
        keeps 0.5: its spurious growth is proportional to dt).
    rule : str
        One line: what the rule did and why.
    dt_s : float or None
        The default RK4 step [s] of a reduced rotor (None: ``sim_timestep``).
    lambda_max_per_s : float or None
        Spectral radius [1/s] of the reduced rotor linearised at rest.
    """

    model: str
    rotor: RotorSpec
    reduced: bool
    n_bodies: int
    dofs: tuple[str, ...]
    from_bodies: int
    from_dofs: tuple[str, ...]
    dt_factor: float
    rule: str
    dt_s: float | None = None
    lambda_max_per_s: float | None = None

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready form (the log's ``sim_discretisation`` metadata, the summaries)."""
        return {"model": self.model, "reduced": self.reduced, "n_bodies": self.n_bodies,
                "dofs": list(self.dofs), "from_bodies": self.from_bodies,
                "from_dofs": list(self.from_dofs), "dt_factor": self.dt_factor,
                "dt_s": self.dt_s, "lambda_max_per_s": self.lambda_max_per_s,
                "rule": self.rule}

    def describe(self) -> str:
        """Short text, e.g. ``reduced: 20 bodies/blade, lag (from 32, axial,torsion,flap,lag)``."""
        what = f"{self.n_bodies} bodies/blade, {','.join(self.dofs) or 'rigid'}"
        if self.reduced:
            return (f"{self.model}: {what} (from {self.from_bodies}, "
                    f"{','.join(self.from_dofs)})")
        return f"{self.model}: {what} (as described)"


def _in_plane_motion(rotor: RotorSpec) -> bool:
    """Whether the hub can move in its plane: a support, or a hub with an x or y spring."""
    if rotor.support is not None:
        return True
    hub = rotor.hub
    if hub is None:
        return False
    values = hub.frequencies if hub.frequencies is not None else hub.stiffness
    return values is not None and any(math.isfinite(v) for v in values[:2])


def _blades(rotor: RotorSpec) -> list[BladeSpec]:
    return [rotor.blade] + [b for _, b in rotor.blade_overrides]


def _flap_couples(rotor: RotorSpec, blades: list[BladeSpec]) -> str:
    """Why flap may couple with the in-plane motion ("" when it cannot, linearly)."""
    if rotor.support is not None:
        return "a support (its roll and pitch tilt the rotor plane)"
    if rotor.hub is not None and rotor.hub.shaft_offset != 0.0:
        return "a shaft offset (hub tilt moves the rotor plane in-plane)"
    for b in blades:
        if b.section is None:
            return "a section table (twist or mass-centre offsets couple flap and lag)"
        if b.hinge is not None:
            return "root hinges"
    return ""


def spectral_radius(rotor: RotorSpec) -> float:
    """Largest |eigenvalue| [1/s] of ``rotor`` linearised about rest (the whole spectrum)."""
    import numpy as np

    from rotorsim.analysis.equilibrium import equilibrium
    from rotorsim.analysis.linearise import linearise
    from rotorsim.blas import one_blas_thread
    from rotorsim.build import build_model

    model = build_model(rotor)
    with one_blas_thread():
        lin = linearise(model, equilibrium(model, 0.0))
        return float(np.abs(np.linalg.eigvals(lin.state_matrix())).max())


def _reduced_step(rotor: RotorSpec, speed_hz: float) -> tuple[float, float | None, str]:
    """Default RK4 step [s] of a reduced rotor run at ``speed_hz`` [Hz], its spectral
    radius [1/s], and a note."""
    from rotorsim.build import omega_max_estimate
    from rotorsim.errors import AnalysisError

    w = omega_max_estimate(rotor, damped=True, speed_hz=speed_hz)
    try:
        rho = spectral_radius(rotor)
    except (AnalysisError, ValueError, ArithmeticError) as exc:
        return FULL_DT_FACTOR / w, None, f"step 0.5 / omega_max (no spectrum at rest: {exc})"
    dt = min(REDUCED_DT_FACTOR / w, REDUCED_LAMBDA_DT / rho)
    return dt, rho, (f"RK4 step {dt * w:.3g} / omega_max = min({REDUCED_DT_FACTOR:g} / "
                     f"omega_max, {REDUCED_LAMBDA_DT:g} / |lambda|max), |lambda|max = "
                     f"{rho / w:.3g} omega_max")


def _unchanged(rotor: RotorSpec, model: str, rule: str) -> SimDiscretisation:
    b = rotor.blade
    return SimDiscretisation(model=model, rotor=rotor, reduced=False, n_bodies=b.n_bodies,
                             dofs=b.dofs, from_bodies=b.n_bodies, from_dofs=b.dofs,
                             dt_factor=FULL_DT_FACTOR, rule=rule)


def sim_discretisation(rotor: RotorSpec, model: str = "reduced", *,
                       speed_hz: float = 0.0) -> SimDiscretisation:
    """The discretisation :func:`rotorsim.sim.simulate` integrates (rule: module docstring).

    Parameters
    ----------
    rotor : RotorSpec
        The rotor as described.
    model : str
        ``"reduced"`` (default): the reduced chain where it is valid;
        ``"full"``: the rotor as described.
    speed_hz : float
        Rotor speed [Hz] of the run (its hinge floor, see
        :func:`rotorsim.build.builder.hinge_floor`).

    Returns
    -------
    SimDiscretisation

    Raises
    ------
    ValueError
        For an unknown ``model``.
    """
    if model not in SIM_MODELS:
        raise ValueError(f"model must be one of {', '.join(SIM_MODELS)}, got {model!r}")
    if model == "full":
        return _unchanged(rotor, model, "the rotor as described (model full)")
    blades = _blades(rotor)
    why = ""
    if rotor.n_blades < 2:
        why = "a single blade (no ground resonance)"
    elif not _in_plane_motion(rotor):
        why = "no in-plane hub motion (no compliant hub x/y and no support)"
    elif any(b.rigid is not None for b in blades):
        why = "rigid blades (no chain to reduce)"
    elif any("lag" not in b.dofs for b in blades):
        why = "a blade without lag joints"
    elif all(b.n_bodies <= REDUCED_BODIES and set(b.dofs) <= {"flap", "lag"} for b in blades):
        why = (f"already at or below the reduced chain ({REDUCED_BODIES} bodies, flap and "
               "lag)")
    if why:
        return _unchanged(rotor, model, f"simulated as described: {why}")
    couples = _flap_couples(rotor, blades)
    keep = ("flap", "lag") if couples else ("lag",)
    n = min(max(b.n_bodies for b in blades), REDUCED_BODIES)

    def reduce(b: BladeSpec) -> tuple[str, ...]:
        return tuple(d for d in b.dofs if d in keep)

    dofs = reduce(rotor.blade)
    out = rotor.with_bodies(n)
    if all(reduce(b) == dofs for b in blades):
        out = out.with_dofs(dofs)
    else:  # blades that differ in their DOFs keep their own subsets
        from dataclasses import replace

        out = out._map_blades(lambda b: replace(b, dofs=reduce(b)))
    flap = (f"flap kept: {couples}" if couples else
            "flap dropped: it cannot couple linearly with the in-plane motion")
    from rotorsim.build import omega_max_estimate

    dt, rho, step = _reduced_step(out, speed_hz)
    return SimDiscretisation(
        model=model, rotor=out, reduced=True, n_bodies=n, dofs=dofs,
        from_bodies=rotor.blade.n_bodies, from_dofs=rotor.blade.dofs,
        dt_factor=dt * omega_max_estimate(out, damped=True, speed_hz=speed_hz),
        rule=f"reduced to {n} bodies per blade, DOFs {','.join(dofs)} ({flap}); {step}",
        dt_s=dt, lambda_max_per_s=rho)
