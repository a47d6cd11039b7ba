"""Time simulation of a rotor: spin-up, hold, perturbation, free response.

A run has three phases (``docs/simulation.md``):

1. **spin-up** over ``spinup_s``: the target of the drive's velocity servo
   (``ctrl``) follows a quintic "smootherstep" from 0 to Omega, and the
   drive follows it through its governor (time constant 0.05 s); with
   ``start="equilibrium"`` there is none: the run starts at speed, in the
   spun-up equilibrium (for blades on free lag hinges, which swing back in a
   spin-up from rest: :func:`rotorsim.sim.probe.spinup_hint`);
2. **hold** at speed for ``hold_s``;
3. **perturbation** at t_p = spinup_s + hold_s, then the free response up to
   ``duration_s`` (total simulated time, counted from t = 0).

The state is sampled every ``log_every`` steps into a :class:`SimResult`
and, with ``out``, into an MCAP log (:mod:`rotorsim.sim.log`). A NaN, a
MuJoCo warning or an amplitude beyond the bounds stops the run with status
``"diverged"`` and a reason; the log is closed properly in every case.

:func:`simulate` checks its arguments into a plan of whole steps, compiles
the model, makes the perturbation concrete (:mod:`rotorsim.sim.perturb`)
and runs the stepping loop, which samples through a
:class:`~rotorsim.sim.probe.Probe`.
"""

from __future__ import annotations

import json
import math
import platform
import time
from dataclasses import dataclass, replace
from importlib.metadata import PackageNotFoundError, version
from pathlib import Path

import mujoco
import numpy as np

from rotorsim.analysis.equilibrium import equilibrium
from rotorsim.build import fingerprint, omega_max_estimate, sim_timestep, to_xml
from rotorsim.build.rotor import Rotor, RotorLike, spec_of
from rotorsim.build.sources import load_model
from rotorsim.progress import ProgressBar, time_bar
from rotorsim.sim.discretisation import SIM_MODELS, SimDiscretisation, sim_discretisation
from rotorsim.sim.lineargrowth import LinearGrowth, linear_growth, skipped
from rotorsim.sim.log import DEFAULT_CHUNK_SIZE, LOG_FORMAT, LogWriter
from rotorsim.sim.logschema import scene_entities
from rotorsim.sim.perturb import Kick, Perturbation, prepare_kick, resolve
from rotorsim.sim.probe import Probe, spinup_hint
from rotorsim.sim.views import TrajectoryViews
from rotorsim.spec import RotorSpec
from rotorsim.spec_toml import dumps_toml

__all__ = ["INTEGRATORS", "SIM_MODELS", "STARTS", "Perturbation", "SimResult", "TrajectoryViews",
           "simulate"]

#: Integrators by name, and the largest dt * omega_max_estimate(rotor) accepted.
#: The limits of the test equation (Euler 2, RK4 2.8) scaled by 0.6: the
#: estimate runs up to 1.4x low on flap + lag chains (measured stability
#: limits 1.4 and 2.1 for 4 bodies; docs/simulation.md).
INTEGRATORS: dict[str, tuple[mujoco.mjtIntegrator, float]] = {
    "rk4": (mujoco.mjtIntegrator.mjINT_RK4, 1.7),
    "euler": (mujoco.mjtIntegrator.mjINT_EULER, 1.2),
    "implicit": (mujoco.mjtIntegrator.mjINT_IMPLICIT, 1.2),
    "implicitfast": (mujoco.mjtIntegrator.mjINT_IMPLICITFAST, 1.2),
}
#: How a run starts: spun up from rest, or at speed in the spun-up equilibrium.
STARTS: tuple[str, ...] = ("rest", "equilibrium")
#: Default interval between logged samples [s] (rounded to whole steps).
LOG_INTERVAL = 0.02
# 50 Hz: 12-25 samples per whirl period (2-4 Hz); costs: bench/bench_log.py.
#: Highest rate [Hz] of ``/tf`` messages by default.
TF_RATE = 25.0


def _version(dist: str) -> str:
    try:
        return version(dist)
    except PackageNotFoundError:
        return "unknown"


@dataclass(frozen=True, eq=False)
class SimResult(TrajectoryViews):
    """A simulated run, sampled every ``log_every`` steps (what the log holds).

    Attributes
    ----------
    case : str
        Rotor name.
    speed_hz : float
        Target rotor speed n [Hz].
    dt : float
        Time step [s].
    integrator : str
        Integrator name (see :data:`INTEGRATORS`).
    log_every : int
        Steps between samples.
    perturb : str
        The perturbation in text form.
    perturb_time_s : float
        Time t_p of the perturbation [s].
    time : numpy.ndarray
        Sample times (n,) [s]: (log time in ns) / 1e9.
    joint_names : tuple of str
        Joint names in qpos order.
    qpos, qvel : numpy.ndarray
        (n, n_joints) joint positions [m, rad] and velocities [m/s, rad/s].
    hub : numpy.ndarray
        (n, 3) hub node displacement in the fixed frame [m] (without a
        compliant hub, the rotor body's on a support; the support's own
        motion is in the ``support/*`` joints: :meth:`support_motion`).
    tip : numpy.ndarray
        (n, n_blades, 3) tip deflection of each blade in its root frame
        (rotating): radial, lag (direction of rotation), flap (up) [m].
    status : str
        ``"ok"``, ``"diverged"`` or ``"interrupted"``.
    reason : str
        Why the run stopped early ("" when ok).
    steps : int
        Steps taken.
    wall_s : float
        Wall-clock time of the stepping loop, logging and closing the log
        included [s] (not logged).
    log_path : pathlib.Path or None
        The MCAP log, if one was written.
    discretisation : SimDiscretisation or None
        The model integrated and why (:func:`rotorsim.sim.discretisation.sim_discretisation`).
    linear : LinearGrowth or None
        The least stable linear mode of that model at ``speed_hz``.
    """

    case: str
    speed_hz: float
    dt: float
    integrator: str
    log_every: int
    perturb: str
    perturb_time_s: float
    time: np.ndarray
    joint_names: tuple[str, ...]
    qpos: np.ndarray
    qvel: np.ndarray
    hub: np.ndarray
    tip: np.ndarray
    status: str
    reason: str
    steps: int
    wall_s: float
    log_path: Path | None
    discretisation: SimDiscretisation | None = None
    linear: LinearGrowth | None = None

    @property
    def sim_per_wall(self) -> float:
        """Simulated seconds per wall-clock second."""
        return self.steps * self.dt / self.wall_s if self.wall_s > 0 else math.inf


def _smootherstep(s: float) -> float:
    s = min(max(s, 0.0), 1.0)
    return s * s * s * (s * (6.0 * s - 15.0) + 10.0)


def _check_number(name: str, value: float, *, positive: bool = False) -> float:
    v = float(value)
    if not math.isfinite(v) or v < 0 or (positive and v == 0):
        raise ValueError(f"{name} must be a finite {'positive' if positive else 'non-negative'}"
                         f" number, got {value!r}")
    return v


@dataclass(frozen=True)
class _Plan:
    """A run's checked numbers: the phases in whole steps, sampling and bounds.

    Times are in steps of ``dt`` [s]: ``n_spin`` ends the spin-up,
    ``n_pert`` is the perturbation, ``n_total`` the end of the run.
    """

    speed_hz: float
    duration_s: float
    spinup_s: float
    hold_s: float
    perturbation: Perturbation
    integrator: str
    mj_integrator: mujoco.mjtIntegrator
    dt: float
    n_total: int
    n_spin: int
    n_pert: int
    log_every: int
    tf_every: int
    max_hub_m: float
    max_angle_rad: float
    start: str = "rest"

    @property
    def omega(self) -> float:
        """Target rotor speed Omega [rad/s]."""
        return 2.0 * math.pi * self.speed_hz

    @property
    def t_pert(self) -> float:
        """Time of the perturbation [s]."""
        return self.n_pert * self.dt

    def ns(self, step: int) -> int:
        """Time of ``step`` [ns], the log's clock."""
        return int(round(step * self.dt * 1e9))


def _timestep(rotor: RotorSpec, integrator: str, dt: float | None, speed_hz: float
              ) -> tuple[mujoco.mjtIntegrator, float]:
    """MuJoCo integrator and step [s] at ``speed_hz`` [Hz], refused past its stability limit."""
    if integrator not in INTEGRATORS:
        raise ValueError(f"unknown integrator {integrator!r} "
                         f"(choose from {', '.join(INTEGRATORS)})")
    mj_integrator, limit = INTEGRATORS[integrator]
    # RK4 is explicit in the joint damping too; the Euler family is not.
    damped = integrator == "rk4"
    # float(): the log records repr(dt), which must read back as a number.
    dt = (float(sim_timestep(rotor, damped=damped, speed_hz=speed_hz)) if dt is None
          else _check_number("dt", dt, positive=True))
    w_max = omega_max_estimate(rotor, damped=damped, speed_hz=speed_hz)
    if dt * w_max > limit:
        raise ValueError(f"dt = {dt:g} s is beyond the {integrator} stability limit "
                         f"{limit:g} / omega_max = {limit / w_max:.3g} s")
    return mj_integrator, dt


def _plan(rotor: RotorSpec, speed_hz: float, duration_s: float, spinup_s: float,
          hold_s: float, perturb: str | Perturbation, dt: float | None, integrator: str,
          log_every: int | None, tf_every: int | None, max_hub_m: float,
          max_angle_rad: float, start: str = "rest") -> _Plan:
    """Check :func:`simulate`'s arguments and turn the times into steps."""
    if start not in STARTS:
        raise ValueError(f"start must be one of {', '.join(STARTS)}, got {start!r}")
    speed_hz = _check_number("speed_hz", speed_hz)
    duration_s = _check_number("duration_s", duration_s, positive=True)
    # Started at speed, the run has no spin-up whatever spinup_s says.
    spinup_s = 0.0 if start == "equilibrium" else _check_number("spinup_s", spinup_s)
    hold_s = _check_number("hold_s", hold_s)
    max_hub_m = _check_number("max_hub_m", max_hub_m, positive=True)
    max_angle_rad = _check_number("max_angle_rad", max_angle_rad, positive=True)
    pert = Perturbation.of(perturb)
    mj_integrator, dt = _timestep(rotor, integrator, dt, speed_hz)
    n_total = int(round(duration_s / dt))
    if n_total < 1:
        raise ValueError(f"duration_s = {duration_s:g} s is shorter than one step ({dt:g} s)")
    log_every = max(1, int(round(LOG_INTERVAL / dt))) if log_every is None else int(log_every)
    if log_every < 1:
        raise ValueError(f"log_every must be at least 1, got {log_every}")
    if tf_every is None:
        tf_every = max(1, math.ceil(1.0 / (TF_RATE * log_every * dt)))
    n_pert = int(round((spinup_s + hold_s) / dt))
    if pert.kind != "none" and n_pert >= n_total:
        raise ValueError(f"the perturbation at t = {spinup_s + hold_s:g} s comes after the end "
                         f"of the run (duration {duration_s:g} s)")
    return _Plan(speed_hz=speed_hz, duration_s=duration_s, spinup_s=spinup_s, hold_s=hold_s,
                 perturbation=pert, integrator=integrator, mj_integrator=mj_integrator, dt=dt,
                 n_total=n_total, n_spin=int(round(spinup_s / dt)), n_pert=n_pert,
                 log_every=log_every, tf_every=tf_every, max_hub_m=max_hub_m,
                 max_angle_rad=max_angle_rad, start=start)


def _run_metadata(rotor: RotorSpec, plan: _Plan, model: mujoco.MjModel,
                  probe: Probe, extra: dict[str, str] | None = None) -> dict[str, str]:
    """The log's ``run`` metadata record (``docs/log-format.md``): all text, in this order."""
    return {
        "format": LOG_FORMAT, "case": rotor.name, "spec_toml": dumps_toml(rotor),
        "fingerprint": fingerprint(model), "rotorsim_version": _version("rotorsim"),
        "mujoco_version": mujoco.__version__, "mcap_version": _version("mcap"),
        "numpy_version": np.__version__, "python_version": platform.python_version(),
        "integrator": plan.integrator, "timestep_s": repr(plan.dt),
        "log_every": str(plan.log_every), "log_interval_s": repr(plan.log_every * plan.dt),
        "tf_every": str(plan.tf_every), "speed_hz": repr(plan.speed_hz),
        "omega_rad_s": repr(plan.omega), "duration_s": repr(plan.duration_s),
        "spinup_s": repr(plan.spinup_s), "hold_s": repr(plan.hold_s),
        "perturb": str(plan.perturbation), "perturb_time_s": repr(plan.t_pert),
        "n_steps": str(plan.n_total), "max_hub_m": repr(plan.max_hub_m),
        "max_angle_rad": repr(plan.max_angle_rad), "n_blades": str(rotor.n_blades),
        "joint_names": json.dumps(probe.names), "start": plan.start,
        "governor": "drive servo target: smootherstep 0 -> omega over spinup_s",
        **(extra or {}),
    }


def _progress(plan: _Plan, enabled: bool) -> ProgressBar:
    """The run's bar: simulated time [s] against the run's length, and the rate."""
    return time_bar(plan.n_total * plan.dt, enabled)


class _Run:
    """One run's stepping loop: drive target, events, samples, divergence checks.

    Parameters
    ----------
    model : mujoco.MjModel
        The compiled model, time step and integrator set.
    probe : Probe
        Its sampling indices.
    plan : _Plan
        The run's numbers.
    kick : Kick
        The perturbation, made concrete for this model.
    writer : LogWriter or None
        The MCAP log, if one is written.
    """

    def __init__(self, model: mujoco.MjModel, probe: Probe, plan: _Plan, kick: Kick,
                 writer: LogWriter | None) -> None:
        self.model, self.probe, self.plan, self.kick, self.writer = (
            model, probe, plan, kick, writer)
        self.data = mujoco.MjData(model)
        self.rec: dict[str, list] = {"t": [], "qpos": [], "qvel": [], "hub": [], "tip": []}
        self.step = 0
        # Steps at which something changes: mj_step may take several steps
        # at once between samples, but never across one of these.
        self.bounds = sorted({plan.n_spin, plan.n_pert, kick.release_step, plan.n_total})

    def _event(self, step: int, kind: str, text: str) -> None:
        if self.writer is not None:
            self.writer.event(self.plan.ns(step), kind, text)

    def sample(self) -> str:
        """Record (and log) the state; returns a divergence reason or ""."""
        data, probe, plan = self.data, self.probe, self.plan
        mujoco.mj_kinematics(self.model, data)  # poses of the current qpos, not the step's start
        t_ns = plan.ns(self.step)
        qpos, qvel = data.qpos.copy(), data.qvel.copy()
        hub, tip = probe.hub(data), probe.tip(data)
        rec = self.rec
        rec["t"].append(t_ns)
        rec["qpos"].append(qpos)
        rec["qvel"].append(qvel)
        rec["hub"].append(hub)
        rec["tip"].append(tip)
        if self.writer is not None:
            tf = probe.transforms(data) if (len(rec["t"]) - 1) % plan.tf_every == 0 else None
            self.writer.sample(t_ns, qpos, qvel, hub, tip, tf)
        return self._out_of_bounds(hub, t_ns)

    def _out_of_bounds(self, hub: np.ndarray, t_ns: int) -> str:
        plan, hinges, q = self.plan, self.probe.hinges, self.data.qpos
        r = float(np.hypot(hub[0], hub[1]))
        if r > plan.max_hub_m or abs(hub[2]) > plan.max_hub_m:
            return (f"hub displacement {max(r, abs(hub[2])):.4g} m exceeds max_hub_m = "
                    f"{plan.max_hub_m:g} m at t = {t_ns / 1e9:.4f} s")
        if hinges.size:
            a = np.abs(q[hinges])
            j = int(np.argmax(a))
            if a[j] > plan.max_angle_rad:
                name = self.probe.names[hinges[j]]
                return (f"joint {name} at {q[hinges[j]]:.4g} rad exceeds max_angle_rad = "
                        f"{plan.max_angle_rad:g} rad at t = {t_ns / 1e9:.4f} s"
                        + spinup_hint(name, t_ns / 1e9, plan.start, plan.spinup_s))
        return ""

    def health(self) -> str:
        """A reason if the state blew up by now, else ""."""
        # MuJoCo checks qpos, qvel and qacc for NaN / huge values in every
        # step, warns and resets the state; a non-zero count means it blew up.
        data, t = self.data, self.plan.ns(self.step) / 1e9
        counts = data.warning.number
        if counts.any():
            name = mujoco.mjtWarning(int(np.argmax(counts > 0))).name
            return f"MuJoCo warning {name} (the state blew up) by t = {t:.4f} s"
        if not math.isfinite(float(data.qpos.sum() + data.qvel.sum())):
            return f"NaN or Inf in the state by t = {t:.4f} s"
        return ""

    def advance(self) -> None:
        """Set the drive target, fire the events due now, step to the next sample or event."""
        plan, data, kick, i = self.plan, self.data, self.kick, self.step
        if i < plan.n_spin:
            # One step at a time during the ramp: the target changes every step.
            data.ctrl[0] = plan.omega * _smootherstep(i / plan.n_spin)
            nstep = 1
        else:
            data.ctrl[0] = plan.omega
            nxt = (i // plan.log_every + 1) * plan.log_every
            nstep = min([nxt] + [b for b in self.bounds if b > i]) - i
        if i == plan.n_spin:
            self._event(i, "at_speed", f"drive target {plan.omega:.6g} rad/s")
        if i == kick.step and kick.kind != "none":
            kick.apply(data)
            self._event(i, "perturb", kick.text)
        if i == kick.release_step:
            kick.release(data)
        mujoco.mj_step(self.model, data, nstep)
        self.step = i + nstep

    def _loop(self, bar: ProgressBar) -> str:
        plan = self.plan
        self._event(0, "spinup", f"drive target 0 -> {plan.omega:.6g} rad/s over "
                    f"{plan.spinup_s:g} s" if plan.start == "rest" else
                    f"started at the equilibrium at {plan.omega:.6g} rad/s (no spin-up)")
        reason = self.sample()
        while self.step < plan.n_total and not reason:
            self.advance()
            reason = self.health()
            if reason:
                break
            if self.step % plan.log_every == 0 or self.step == plan.n_total:
                reason = self.sample()
                bar.update(self.step * plan.dt)
        return reason

    def execute(self, bar: ProgressBar) -> tuple[str, str, float]:
        """Run to the end, a divergence or Ctrl-C; the log is closed in every case.

        Returns
        -------
        status : str
            ``"ok"``, ``"diverged"`` or ``"interrupted"``.
        reason : str
            Why it stopped early ("" when ok).
        wall_s : float
            Wall-clock time of the loop, logging and closing the log [s].
        """
        status, reason = "ok", ""
        wall0 = time.perf_counter()
        try:
            reason = self._loop(bar)
            if reason:
                status = "diverged"
        except KeyboardInterrupt:
            status = "interrupted"
            reason = f"interrupted by the user at t = {self.plan.ns(self.step) / 1e9:.4f} s"
        finally:
            self._close_log(status, reason)
            wall = time.perf_counter() - wall0
            bar.close(self.step * self.plan.dt)
        return status, reason, wall

    def _close_log(self, status: str, reason: str) -> None:
        if self.writer is None:
            return
        t_ns = self.plan.ns(self.step)
        if status != "ok":
            self._event(self.step, status, reason)
        else:
            self._event(self.step, "end", f"{self.step} steps")
        self.writer.close({"status": status, "reason": reason, "end_time_s": repr(t_ns / 1e9),
                           "steps": str(self.step)})

    def result(self, rotor: RotorSpec, status: str, reason: str, wall_s: float,
               log_path: Path | None) -> SimResult:
        """The samples as a :class:`SimResult`."""
        plan, rec, n = self.plan, self.rec, len(self.rec["t"])
        return SimResult(
            case=rotor.name, speed_hz=float(plan.speed_hz), dt=plan.dt,
            integrator=plan.integrator, log_every=plan.log_every,
            perturb=str(plan.perturbation), perturb_time_s=plan.t_pert,
            time=np.array(rec["t"], dtype=np.int64) / 1e9, joint_names=tuple(self.probe.names),
            qpos=np.array(rec["qpos"], dtype=float).reshape(n, self.model.nq),
            qvel=np.array(rec["qvel"], dtype=float).reshape(n, self.model.nv),
            hub=np.array(rec["hub"], dtype=float).reshape(n, 3),
            tip=np.array(rec["tip"], dtype=float).reshape(n, rotor.n_blades, 3),
            status=status, reason=reason, steps=self.step, wall_s=wall_s, log_path=log_path,
        )


def _open_log(path: Path, rotor: RotorSpec, plan: _Plan, xml: str, model: mujoco.MjModel,
              probe: Probe, chunk_size: int, extra: dict[str, str] | None = None) -> LogWriter:
    return LogWriter(path, run_metadata=_run_metadata(rotor, plan, model, probe, extra),
                     mjcf=xml, joint_names=probe.names, hub_joints=probe.hub_joints,
                     support_joints=probe.support_joints,
                     drive_index=probe.drive, n_blades=rotor.n_blades, frames=probe.frames,
                     chunk_size=chunk_size,
                     scene=scene_entities(model, ["world"] + [c for c, _ in probe.frames]))


def simulate(
    rotor: RotorLike,
    speed_hz: float,
    duration_s: float,
    *,
    spinup_s: float = 5.0,
    hold_s: float = 0.5,
    perturb: str | Perturbation = "auto",
    dt: float | None = None,
    integrator: str = "rk4",
    log_every: int | None = None,
    tf_every: int | None = None,
    max_hub_m: float = 1.0,
    max_angle_rad: float = 1.0,
    start: str = "rest",
    out: str | Path | None = None,
    chunk_size: int = DEFAULT_CHUNK_SIZE,
    progress: bool = False,
    model: str = "reduced",
    linear: bool = True,
) -> SimResult:
    """Simulate a spin-up, a hold at speed, a perturbation and the free response.

    Parameters
    ----------
    rotor : Rotor or RotorSpec
        The rotor; the model is compiled from ``to_xml`` of the rotor that
        ``model`` selects (the text attached to the log).
    speed_hz : float
        Target rotor speed n [Hz].
    duration_s : float
        Total simulated time [s], from t = 0 (spin-up included).
    spinup_s : float
        Length of the ramp of the drive target from 0 to Omega [s] (0: the
        target jumps to Omega and the governor alone smooths the start).
    hold_s : float
        Time at speed before the perturbation [s].
    perturb : str or Perturbation
        See :class:`Perturbation` (default ``"auto"``: ``hub:10`` where the hub moves).
    dt : float, optional
        Time step [s]; default ``sim_timestep(rotor)`` = 0.5 / omega_max,
        1.0 / omega_max for a reduced chain integrated by RK4.
    integrator : str
        ``"rk4"`` (default), ``"euler"``, ``"implicit"`` or ``"implicitfast"``;
        see ``docs/simulation.md`` for why RK4: semi-implicit Euler adds a
        spurious growth of about 2 Omega^2 dt [1/s] to the whirl modes.
    log_every : int, optional
        Steps between samples; default: the whole number of steps closest
        to 20 ms (at least 1).
    tf_every : int, optional
        Samples between ``/tf`` messages; default: at most :data:`TF_RATE`
        (25) per second.
    max_hub_m : float
        Bound on the hub displacement [m]; beyond it the run diverged.
    max_angle_rad : float
        Bound on every hinge angle except the drive [rad].
    start : str
        ``"rest"`` (default): spun up from rest over ``spinup_s``;
        ``"equilibrium"``: at speed from t = 0, in the spun-up equilibrium
        (:func:`rotorsim.analysis.equilibrium.equilibrium`), ``spinup_s``
        unused -- for blades on free hinges, which cannot follow a spin-up.
    out : str or pathlib.Path, optional
        MCAP log to write.
    chunk_size : int
        Uncompressed MCAP chunk size [bytes].
    progress : bool
        Draw a progress bar on stderr.
    model : str
        ``"reduced"`` (default): the reduced chain of
        :func:`rotorsim.sim.discretisation.sim_discretisation` where it is
        valid (rotor4-soft: 20 lag bodies per blade instead of 32 with four
        DOFs), the rotor as given otherwise; ``"full"``: the rotor as given.
    linear : bool
        Compute the linear growth rate of the simulated model at
        ``speed_hz`` (:func:`rotorsim.sim.lineargrowth.linear_growth`) and
        log it (default True).

    Returns
    -------
    SimResult

    Raises
    ------
    ValueError
        For bad numbers, a perturbation after the end of the run or one the
        rotor cannot take, a step beyond the integrator's stability limit,
        an unknown integrator or model.
    """
    given = rotor
    disc = sim_discretisation(spec_of(given), model, speed_hz=_check_number("speed_hz", speed_hz))
    rotor = disc.rotor
    if dt is None and disc.reduced and integrator == "rk4":
        dt = disc.dt_s
    plan = _plan(rotor, speed_hz, duration_s, spinup_s, hold_s, perturb, dt, integrator,
                 log_every, tf_every, max_hub_m, max_angle_rad, start)
    # A model of its own: the run changes its timestep and integrator.
    xml = given.xml if isinstance(given, Rotor) and not disc.reduced else to_xml(rotor)
    mjm = mujoco.MjModel.from_xml_string(xml)
    mjm.opt.timestep, mjm.opt.integrator = plan.dt, plan.mj_integrator
    probe = Probe(mjm, rotor)
    plan = replace(plan, perturbation=resolve(plan.perturbation, probe.names, probe.node))
    kick = prepare_kick(plan.perturbation, rotor, probe.names, probe.node, plan.n_pert, plan.dt)
    # Before the log opens: a speed without an equilibrium leaves no file.
    eq = equilibrium(mjm, plan.speed_hz) if plan.start == "equilibrium" else None
    # Compiled afresh from the same MJCF: the analysis never touches the run's model.
    lin = linear_growth(load_model(xml), plan.speed_hz) if linear else \
        skipped(plan.speed_hz)
    extra = {"sim_model": disc.model, "sim_discretisation": json.dumps(disc.to_dict()),
             **lin.metadata()}
    log_path = Path(out) if out is not None else None
    writer = None if log_path is None else _open_log(log_path, rotor, plan, xml, mjm, probe,
                                                      chunk_size, extra)
    run = _Run(mjm, probe, plan, kick, writer)
    if eq is not None:
        run.data.qpos[:], run.data.qvel[:] = eq.qpos, eq.qvel
    status, reason, wall = run.execute(_progress(plan, progress))
    return replace(run.result(rotor, status, reason, wall, log_path), discretisation=disc,
                   linear=lin)
