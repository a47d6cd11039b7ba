"""The disturbance of a simulated run: its text form, and what it does to the model.

:class:`Perturbation` is the user's description (``--perturb``);
:func:`prepare_kick` turns it into a :class:`Kick` for one compiled model
and time step -- the force on the hub node and the steps it lasts, or the
joint angles added to one blade -- refusing a perturbation the rotor cannot
take (a hub impulse without a compliant hub or a support, a lag deflection
without lag joints or of a blade that does not exist). A blade on a lag
hinge is deflected on its hinge. On a rotor with a support and no compliant
hub the hub impulse acts on the rotor body, which rides on the support.
``auto`` (the default) is the hub impulse where the hub moves and a lag
deflection of blade 0 where it does not (a blade cantilevered to a rigid
hub), made concrete by :func:`resolve` once the model is known.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import mujoco
import numpy as np

from rotorsim.build.discretise import plan_blade
from rotorsim.build.names import lag_joints
from rotorsim.spec import RotorSpec

__all__ = ["AUTO_LAG_RAD", "PULSE_S", "Kick", "Perturbation", "lag_offsets", "prepare_kick",
           "resolve"]

#: Default duration of the hub force pulse [s].
PULSE_S = 0.01

#: Lag deflection [rad] that ``auto`` gives blade 0 of a rotor whose hub does not move.
AUTO_LAG_RAD = 0.01


@dataclass(frozen=True)
class Perturbation:
    """The disturbance applied at t_p = spinup_s + hold_s.

    Text form (``--perturb``): ``auto`` -- ``hub:10`` where the hub moves (a
    compliant hub or a support), else ``lag:0:0.01`` (see :func:`resolve`);
    ``none``; ``hub:J[:DEG]`` -- a force pulse of
    impulse J [N s] on the hub node (without a compliant hub: on the rotor
    body carried by the support), in the fixed-frame direction DEG
    [degrees from x, default 0], lasting ``pulse_s`` (10 ms); ``lag:K:RAD``
    -- an initial lag deflection of blade K: its lag joints are turned by
    angles proportional to (L - x_i) (the static tip-load shape, mostly the
    first lag mode) summing to RAD [rad], velocities unchanged; a blade with
    a lag hinge is turned by RAD on its hinge instead (its first lag mode is
    the rigid lag about the hinge).

    Attributes
    ----------
    kind : str
        ``"none"``, ``"hub"``, ``"lag"`` or ``"auto"``.
    impulse_ns : float
        Hub impulse J [N s].
    direction_deg : float
        Direction of the hub impulse in the fixed frame [deg].
    pulse_s : float
        Duration of the hub force pulse [s] (rounded to whole steps, at
        least one; the force is J / (steps * dt), so the impulse is exact).
    blade : int
        Blade deflected by a lag perturbation.
    angle_rad : float
        Sum of the lag joint angles added [rad].
    """

    kind: str = "hub"
    impulse_ns: float = 10.0
    direction_deg: float = 0.0
    pulse_s: float = PULSE_S
    blade: int = 0
    angle_rad: float = 0.0

    @classmethod
    def parse(cls, text: str) -> Perturbation:
        """Parse ``auto``, ``none``, ``hub:J[:DEG]`` or ``lag:K:RAD``; ValueError otherwise."""
        parts = [p.strip() for p in str(text).strip().split(":")]
        kind = parts[0].lower()
        try:
            if kind == "auto" and len(parts) == 1:
                return cls(kind="auto")
            if kind == "none" and len(parts) == 1:
                return cls(kind="none", impulse_ns=0.0)
            if kind == "hub" and len(parts) in (2, 3):
                vals = [float(p) for p in parts[1:]]
                if not all(math.isfinite(v) for v in vals):
                    raise ValueError
                return cls(kind="hub", impulse_ns=vals[0],
                           direction_deg=vals[1] if len(vals) > 1 else 0.0)
            if kind == "lag" and len(parts) == 3:
                angle = float(parts[2])
                if not math.isfinite(angle) or int(parts[1]) < 0:
                    raise ValueError
                return cls(kind="lag", impulse_ns=0.0, blade=int(parts[1]), angle_rad=angle)
        except ValueError:
            pass
        raise ValueError(f"bad perturbation {text!r}: use auto, none, "
                         "hub:IMPULSE_Ns[:DIRECTION_deg] or lag:BLADE:RAD")

    @classmethod
    def of(cls, perturb: str | Perturbation) -> Perturbation:
        """``perturb`` itself, or parsed from its text form."""
        return perturb if isinstance(perturb, Perturbation) else cls.parse(perturb)

    def __str__(self) -> str:
        if self.kind == "hub":
            return f"hub:{self.impulse_ns!r}:{self.direction_deg!r}"
        if self.kind == "lag":
            return f"lag:{self.blade}:{self.angle_rad!r}"
        return "auto" if self.kind == "auto" else "none"

    def pulse_steps(self, dt: float) -> int:
        """Steps of the hub force pulse at time step ``dt`` [s] (at least one)."""
        return max(1, int(round(self.pulse_s / dt)))


@dataclass(frozen=True)
class Kick:
    """A perturbation made concrete for one model and time step.

    Attributes
    ----------
    text : str
        The perturbation in text form (logged with the event).
    kind : str
        ``"none"``, ``"hub"`` or ``"lag"``.
    step : int
        Step at which it is applied.
    pulse_steps : int
        Steps the hub force lasts.
    hub_body : int
        MuJoCo id of the body the hub force acts on: the hub node, or the
        rotor body on a support (-1 when neither moves).
    force : tuple of 3 float
        Hub force in the fixed frame during the pulse [N].
    lag : tuple of (int, float)
        (qpos index, angle added [rad]) of each lag joint deflected.
    """

    text: str
    kind: str
    step: int
    pulse_steps: int
    hub_body: int
    force: tuple[float, float, float] = (0.0, 0.0, 0.0)
    lag: tuple[tuple[int, float], ...] = ()

    @property
    def release_step(self) -> int:
        """Step at which the hub force is removed."""
        return self.step + self.pulse_steps

    def apply(self, data: mujoco.MjData) -> None:
        """Start the perturbation: hub force on, or the blade's lag joints turned."""
        if self.kind == "hub":
            data.xfrc_applied[self.hub_body, :3] = self.force
        for j, dq in self.lag:
            data.qpos[j] += dq

    def release(self, data: mujoco.MjData) -> None:
        """End the hub force pulse."""
        if self.kind == "hub":
            data.xfrc_applied[self.hub_body, :3] = 0.0


def lag_offsets(rotor: RotorSpec, names: list[str], p: Perturbation
                ) -> list[tuple[int, float]]:
    """(qpos index, angle [rad]) of each lag joint of blade ``p.blade`` that is turned.

    A blade with a lag hinge (``blade{k}/hinge/lag``) is turned by the whole
    angle on the hinge: the first lag mode of an articulated blade (and the
    only one of a rigid blade) is the rigid lag about it. Otherwise the chain
    lag joints get angles proportional to (L - x_i), x_i the joint's radius
    from the blade root: the static shape under a tip load, close to the
    first lag mode, so the run starts mostly in that mode.

    Parameters
    ----------
    rotor : RotorSpec
        The rotor.
    names : list of str
        Joint names in qpos order.
    p : Perturbation
        A ``lag`` perturbation.

    Raises
    ------
    ValueError
        For a blade that does not exist or has neither a lag hinge nor lag joints.
    """
    if p.blade >= rotor.n_blades:
        raise ValueError(f"perturbation lag:{p.blade}:...: the rotor has blades 0 .. "
                         f"{rotor.n_blades - 1}")
    blade = rotor.blade_at(p.blade)
    lag = lag_joints(names, p.blade)
    hinge = [i for i, _, is_hinge in lag if is_hinge]
    if hinge:
        return [(hinge[0], p.angle_rad)]
    if not lag:
        which = "the blades have" if rotor.identical_blades else f"blade {p.blade} has"
        raise ValueError(f"perturbation lag:{p.blade}:...: {which} no lag DOF "
                         "(no lag hinge, no lag joints)")
    where = {j.name: body.start for body in plan_blade(blade).bodies for j in body.joints}
    weights = np.array([blade.length - where[n.split("/", 1)[1]] for _, n, _ in lag])
    weights *= p.angle_rad / weights.sum()
    return list(zip([i for i, _, _ in lag], weights.tolist(), strict=True))


def resolve(p: Perturbation, names: list[str], hub_body: int) -> Perturbation:
    """``p``, with ``auto`` made concrete for a model.

    ``auto`` is the default hub impulse (``hub:10``) where the hub moves; on a
    rotor whose hub does not (blades cantilevered or hinged to a rigid hub) a
    hub impulse has nothing to act on, so it is a lag deflection of blade 0 by
    :data:`AUTO_LAG_RAD`, or ``none`` where that blade has no lag DOF.

    Parameters
    ----------
    p : Perturbation
        The perturbation asked for.
    names : list of str
        Joint names in qpos order.
    hub_body : int
        MuJoCo id of the body a hub impulse acts on, -1 when neither a
        compliant hub nor a support moves.
    """
    if p.kind != "auto":
        return p
    if hub_body >= 0:
        return Perturbation()
    if lag_joints(names, 0):
        return Perturbation(kind="lag", impulse_ns=0.0, blade=0, angle_rad=AUTO_LAG_RAD)
    return Perturbation(kind="none", impulse_ns=0.0)


def prepare_kick(p: Perturbation, rotor: RotorSpec, names: list[str], hub_body: int,
                 step: int, dt: float) -> Kick:
    """The :class:`Kick` of ``p`` applied at ``step`` with time step ``dt`` [s].

    Parameters
    ----------
    p : Perturbation
        The perturbation.
    rotor : RotorSpec
        The rotor.
    names : list of str
        Joint names in qpos order.
    hub_body : int
        MuJoCo id of the body the hub impulse acts on (:attr:`rotorsim.sim.probe.Probe.node`:
        the hub node, or the rotor body on a support), -1 without one.
    step : int
        Step of the perturbation.
    dt : float
        Time step [s].

    Raises
    ------
    ValueError
        For a hub impulse without a compliant hub or a support, or a lag deflection the
        blades cannot take (see :func:`lag_offsets`).
    """
    p = resolve(p, names, hub_body)
    n_pulse = p.pulse_steps(dt)
    force: tuple[float, float, float] = (0.0, 0.0, 0.0)
    lag: tuple[tuple[int, float], ...] = ()
    if p.kind == "hub":
        if hub_body < 0:
            raise ValueError("perturbation hub:...: the rotor has no compliant hub and no "
                             "support (use --perturb lag:BLADE:RAD, auto or none)")
        # J / (steps * dt) rather than J / pulse_s: the impulse is exact
        # whatever the rounding of the pulse to whole steps.
        f = p.impulse_ns / (n_pulse * dt)
        ang = math.radians(p.direction_deg)
        force = (f * math.cos(ang), f * math.sin(ang), 0.0)
    elif p.kind == "lag":
        lag = tuple(lag_offsets(rotor, names, p))
    return Kick(text=str(p), kind=p.kind, step=step, pulse_steps=n_pulse, hub_body=hub_body,
                force=force, lag=lag)
