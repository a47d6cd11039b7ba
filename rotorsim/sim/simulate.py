"""Time simulation of a rotor: spin-up, hold, perturbation, free response.

A run has three phases (``docs/simulation.md``):

1. **spin-up** over ``spinup_s``: the target of the drive's velocity servo
   (``ctrl``) follows a quintic "smootherstep" from 0 to Omega, and the
   drive follows it through its governor (time constant 0.05 s);
2. **hold** at speed for ``hold_s``;
3. **perturbation** at t_p = spinup_s + hold_s, then the free response up to
   ``duration_s`` (total simulated time, counted from t = 0).

The state is sampled every ``log_every`` steps into a :class:`SimResult`
and, with ``out``, into an MCAP log (:mod:`rotorsim.sim.log`). A NaN, a
MuJoCo warning or an amplitude beyond the bounds stops the run with status
``"diverged"`` and a reason; the log is closed properly in every case.
"""

from __future__ import annotations

import json
import math
import platform
import sys
import time
from dataclasses import dataclass
from importlib.metadata import PackageNotFoundError, version
from pathlib import Path

import mujoco
import numpy as np

from rotorsim.build import blade_layout, fingerprint, omega_max_estimate, sim_timestep, to_xml
from rotorsim.build.names import DRIVE_JOINT, HUB_BODY, ROTOR_BODY
from rotorsim.sim.log import DEFAULT_CHUNK_SIZE, LogWriter
from rotorsim.spec import RotorSpec, dumps_toml

__all__ = ["INTEGRATORS", "Perturbation", "SimResult", "TrajectoryViews", "simulate"]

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
#: Default interval between logged samples [s] (rounded to whole steps).
LOG_INTERVAL = 0.02
# 50 Hz: 12-25 samples per period of the ground-resonance whirl (2-4 Hz), and
# the logging cost (~100 us a sample, mostly the mcap writer) stays under 20 %
# of the 4 x 4 demo model's run (measured 1 %; 54 % at 5 ms).
#: Highest rate [Hz] of ``/tf`` messages by default.
TF_RATE = 25.0
_PULSE_S = 0.01


def _version(dist: str) -> str:
    try:
        return version(dist)
    except PackageNotFoundError:
        return "unknown"


@dataclass(frozen=True)
class Perturbation:
    """The disturbance applied at t_p = spinup_s + hold_s.

    Text form (``--perturb``): ``none``; ``hub:J[:DEG]`` -- a force pulse of
    impulse J [N s] on the hub node, in the fixed-frame direction DEG
    [degrees from x, default 0], lasting ``pulse_s`` (10 ms); ``lag:K:RAD``
    -- an initial lag deflection of blade K: its lag joints are turned by
    angles proportional to (L - x_i) (the static tip-load shape, mostly the
    first lag mode) summing to RAD [rad], velocities unchanged.

    Attributes
    ----------
    kind : str
        ``"none"``, ``"hub"`` or ``"lag"``.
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
    pulse_s: float = _PULSE_S
    blade: int = 0
    angle_rad: float = 0.0

    @classmethod
    def parse(cls, text: str) -> Perturbation:
        """Parse ``none``, ``hub:J[:DEG]`` or ``lag:K:RAD``; ValueError otherwise."""
        parts = [p.strip() for p in str(text).strip().split(":")]
        kind = parts[0].lower()
        try:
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
        raise ValueError(f"bad perturbation {text!r}: use none, hub:IMPULSE_Ns[:DIRECTION_deg] "
                         "or lag:BLADE:RAD")

    def __str__(self) -> str:
        if self.kind == "hub":
            return f"hub:{self.impulse_ns!r}:{self.direction_deg!r}"
        if self.kind == "lag":
            return f"lag:{self.blade}:{self.angle_rad!r}"
        return "none"


class TrajectoryViews:
    """Views shared by simulated and replayed runs (on their ``hub``, ``tip``,
    ``qpos`` and ``joint_names`` fields)."""

    hub: np.ndarray
    tip: np.ndarray
    qpos: np.ndarray
    joint_names: tuple[str, ...]

    @property
    def hub_radius(self) -> np.ndarray:
        """In-plane hub displacement magnitude sqrt(x^2 + y^2) (n,) [m]."""
        return np.hypot(self.hub[:, 0], self.hub[:, 1])

    @property
    def tip_lag(self) -> np.ndarray:
        """Lag tip deflection (n, n_blades) [m]."""
        return self.tip[:, :, 1]

    def joint(self, name: str) -> np.ndarray:
        """Position history (n,) [m or rad] of the joint called ``name``."""
        try:
            return self.qpos[:, list(self.joint_names).index(name)]
        except ValueError:
            raise ValueError(f"no joint {name!r} in this run") from None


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
        (n, 3) hub node displacement in the fixed frame [m].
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

    @property
    def sim_per_wall(self) -> float:
        """Simulated seconds per wall-clock second."""
        return self.steps * self.dt / self.wall_s if self.wall_s > 0 else math.inf


def _smootherstep(s: float) -> float:
    s = min(max(s, 0.0), 1.0)
    return s * s * s * (s * (6.0 * s - 15.0) + 10.0)


def _quat_mul(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    w1, x1, y1, z1 = a.T
    w2, x2, y2, z2 = b.T
    return np.stack([w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2,
                     w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
                     w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2,
                     w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2], axis=1)


class _Probe:
    """Indices and rest geometry for sampling a rotor model's state."""

    def __init__(self, model: mujoco.MjModel, rotor: RotorSpec) -> None:
        if not (model.nq == model.nv == model.njnt):
            raise ValueError("rotorsim models have one hinge or slide per joint (nq == nv)")
        obj = mujoco.mjtObj
        self.names = [mujoco.mj_id2name(model, obj.mjOBJ_JOINT, j) for j in range(model.njnt)]
        self.drive = self.names.index(DRIVE_JOINT)
        self.hub_body = mujoco.mj_name2id(model, obj.mjOBJ_BODY, HUB_BODY)
        self.hub_joints = [(n, i) for i, n in enumerate(self.names) if n.startswith("hub/")]
        attach = self.hub_body if self.hub_body >= 0 else mujoco.mj_name2id(
            model, obj.mjOBJ_BODY, ROTOR_BODY)
        self.attach = attach
        self.n_blades = rotor.n_blades
        self.tips = np.array([mujoco.mj_name2id(model, obj.mjOBJ_SITE, f"blade{k}/tip")
                              for k in range(rotor.n_blades)])
        psi = 2.0 * np.pi * np.arange(rotor.n_blades) / rotor.n_blades
        self.cos, self.sin = np.cos(psi), np.sin(psi)
        self.parents = model.body_parentid[1:].copy()
        body = [mujoco.mj_id2name(model, obj.mjOBJ_BODY, b) or f"body{b}"
                for b in range(model.nbody)]
        body[0] = "world"
        self.frames = [(body[b], body[int(model.body_parentid[b])]) for b in range(1, model.nbody)]
        data = mujoco.MjData(model)
        mujoco.mj_kinematics(model, data)
        self.hub0 = data.xpos[self.hub_body].copy() if self.hub_body >= 0 else np.zeros(3)
        self.tip0 = self._local_tips(data)

    def _local_tips(self, data: mujoco.MjData) -> np.ndarray:
        rot = data.xmat[self.attach].reshape(3, 3)
        return (data.site_xpos[self.tips] - data.xpos[self.attach]) @ rot

    def hub(self, data: mujoco.MjData) -> np.ndarray:
        """Hub node displacement in the fixed frame [m]."""
        if self.hub_body < 0:
            return np.zeros(3)
        return data.xpos[self.hub_body] - self.hub0

    def tip(self, data: mujoco.MjData) -> np.ndarray:
        """(n_blades, 3) radial, lag, flap tip deflections [m]."""
        d = self._local_tips(data) - self.tip0
        return np.stack([self.cos * d[:, 0] + self.sin * d[:, 1],
                         -self.sin * d[:, 0] + self.cos * d[:, 1], d[:, 2]], axis=1)

    def transforms(self, data: mujoco.MjData) -> tuple[list[list[float]], list[list[float]]]:
        """Every body's pose relative to its parent: translations [m], quaternions (w, x, y, z)."""
        par = self.parents
        rot = data.xmat.reshape(-1, 3, 3)[par]
        trans = np.einsum("nji,nj->ni", rot, data.xpos[1:] - data.xpos[par])
        conj = data.xquat[par] * np.array([1.0, -1.0, -1.0, -1.0])
        return trans.tolist(), _quat_mul(conj, data.xquat[1:]).tolist()


class _Progress:
    """A one-line progress bar on stderr, redrawn at most five times a second."""

    def __init__(self, total_s: float, enabled: bool) -> None:
        self.total, self.enabled = total_s, enabled
        self.start = self.last = time.perf_counter()

    def update(self, t: float, force: bool = False) -> None:
        now = time.perf_counter()
        if not self.enabled or (now - self.last < 0.2 and not force):
            return
        self.last = now
        frac = min(t / self.total, 1.0) if self.total > 0 else 1.0
        bar = "#" * int(30 * frac)
        rate = t / (now - self.start) if now > self.start else 0.0
        sys.stderr.write(f"\r[{bar:<30}] {100 * frac:5.1f}%  t = {t:.3f} / {self.total:g} s  "
                         f"{rate:.3g} sim-s/s ")
        sys.stderr.flush()

    def close(self, t: float) -> None:
        if self.enabled:
            self.update(t, force=True)
            sys.stderr.write("\n")


def _check_number(name: str, value: float, *, positive: bool = False) -> float:
    v = float(value)
    if not math.isfinite(v) or v < 0 or (positive and v == 0):
        raise ValueError(f"{name} must be a finite {'positive' if positive else 'non-negative'}"
                         f" number, got {value!r}")
    return v


def _lag_offsets(model: mujoco.MjModel, rotor: RotorSpec, names: list[str],
                 p: Perturbation) -> list[tuple[int, float]]:
    if "lag" not in rotor.blade.dofs:
        raise ValueError("perturbation lag:...: the blades have no lag DOF")
    if p.blade >= rotor.n_blades:
        raise ValueError(f"perturbation lag:{p.blade}:...: the rotor has blades 0 .. "
                         f"{rotor.n_blades - 1}")
    prefix = f"blade{p.blade}/"
    idx = [i for i, n in enumerate(names) if n.startswith(prefix) and n.endswith("/lag")]
    _, bodies = blade_layout(rotor.blade)
    weights = np.array([rotor.blade.length - x for x, _ in bodies])
    weights *= p.angle_rad / weights.sum()
    return list(zip(idx, weights.tolist(), strict=True))


def simulate(
    rotor: RotorSpec,
    speed_hz: float,
    duration_s: float,
    *,
    spinup_s: float = 5.0,
    hold_s: float = 0.5,
    perturb: str | Perturbation = "hub:10",
    dt: float | None = None,
    integrator: str = "rk4",
    log_every: int | None = None,
    tf_every: int | None = None,
    max_hub_m: float = 1.0,
    max_angle_rad: float = 1.0,
    out: str | Path | None = None,
    chunk_size: int = DEFAULT_CHUNK_SIZE,
    progress: bool = False,
) -> SimResult:
    """Simulate a spin-up, a hold at speed, a perturbation and the free response.

    Parameters
    ----------
    rotor : RotorSpec
        The rotor; the model is compiled from ``to_xml(rotor)`` (the text
        attached to the log).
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
        See :class:`Perturbation` (default ``"hub:10"``: 10 N s along x).
    dt : float, optional
        Time step [s]; default ``sim_timestep(rotor)`` = 0.5 / omega_max.
    integrator : str
        ``"rk4"`` (default), ``"euler"``, ``"implicit"`` or ``"implicitfast"``;
        see ``docs/simulation.md`` for why RK4: semi-implicit Euler adds a
        spurious growth of about 2 Omega^2 dt [1/s] to the whirl modes.
    log_every : int, optional
        Steps between samples; default: the whole number of steps closest
        to 20 ms (at least 1).
    tf_every : int, optional
        Samples between ``/tf`` messages; default: at most 50 per second.
    max_hub_m : float
        Bound on the hub displacement [m]; beyond it the run diverged.
    max_angle_rad : float
        Bound on every hinge angle except the drive [rad].
    out : str or pathlib.Path, optional
        MCAP log to write.
    chunk_size : int
        Uncompressed MCAP chunk size [bytes].
    progress : bool
        Draw a progress bar on stderr.

    Returns
    -------
    SimResult

    Raises
    ------
    ValueError
        For bad numbers, a perturbation after the end of the run, a step
        beyond the integrator's stability limit, or an unknown integrator.
    """
    speed_hz = _check_number("speed_hz", speed_hz)
    duration_s = _check_number("duration_s", duration_s, positive=True)
    spinup_s = _check_number("spinup_s", spinup_s)
    hold_s = _check_number("hold_s", hold_s)
    max_hub_m = _check_number("max_hub_m", max_hub_m, positive=True)
    max_angle_rad = _check_number("max_angle_rad", max_angle_rad, positive=True)
    pert = perturb if isinstance(perturb, Perturbation) else Perturbation.parse(perturb)
    if integrator not in INTEGRATORS:
        raise ValueError(f"unknown integrator {integrator!r} "
                         f"(choose from {', '.join(INTEGRATORS)})")
    mj_integrator, limit = INTEGRATORS[integrator]
    # RK4 is explicit in the joint damping too; the Euler family is not.
    damped = integrator == "rk4"
    dt = sim_timestep(rotor, damped=damped) if dt is None else _check_number("dt", dt,
                                                                             positive=True)
    w_max = omega_max_estimate(rotor, damped=damped)
    if dt * w_max > limit:
        raise ValueError(f"dt = {dt:g} s is beyond the {integrator} stability limit "
                         f"{limit:g} / omega_max = {limit / w_max:.3g} s")
    n_total = int(round(duration_s / dt))
    if n_total < 1:
        raise ValueError(f"duration_s = {duration_s:g} s is shorter than one step ({dt:g} s)")
    log_every = max(1, int(round(LOG_INTERVAL / dt))) if log_every is None else int(log_every)
    if log_every < 1:
        raise ValueError(f"log_every must be at least 1, got {log_every}")
    if tf_every is None:
        tf_every = max(1, math.ceil(1.0 / (TF_RATE * log_every * dt)))
    n_spin = int(round(spinup_s / dt))
    n_pert = int(round((spinup_s + hold_s) / dt))
    if pert.kind != "none" and n_pert >= n_total:
        raise ValueError(f"the perturbation at t = {spinup_s + hold_s:g} s comes after the end "
                         f"of the run (duration {duration_s:g} s)")
    n_pulse = max(1, int(round(pert.pulse_s / dt)))

    xml = to_xml(rotor)
    model = mujoco.MjModel.from_xml_string(xml)
    model.opt.timestep = dt
    model.opt.integrator = mj_integrator
    probe = _Probe(model, rotor)
    if pert.kind == "hub" and probe.hub_body < 0:
        raise ValueError("perturbation hub:...: the rotor has no compliant hub")
    lag = _lag_offsets(model, rotor, probe.names, pert) if pert.kind == "lag" else []
    hinge = np.array([i for i, n in enumerate(probe.names) if i != probe.drive
                      and model.jnt_type[i] == mujoco.mjtJoint.mjJNT_HINGE], dtype=int)
    omega = 2.0 * math.pi * speed_hz
    t_pert = n_pert * dt

    writer = None
    if out is not None:
        run = {
            "format": "rotorsim-sim/1", "case": rotor.name, "spec_toml": dumps_toml(rotor),
            "fingerprint": fingerprint(model), "rotorsim_version": _version("rotorsim"),
            "mujoco_version": mujoco.__version__, "mcap_version": _version("mcap"),
            "numpy_version": np.__version__, "python_version": platform.python_version(),
            "integrator": integrator, "timestep_s": repr(dt), "log_every": str(log_every),
            "log_interval_s": repr(log_every * dt), "tf_every": str(tf_every),
            "speed_hz": repr(speed_hz), "omega_rad_s": repr(omega),
            "duration_s": repr(duration_s), "spinup_s": repr(spinup_s), "hold_s": repr(hold_s),
            "perturb": str(pert), "perturb_time_s": repr(t_pert), "n_steps": str(n_total),
            "max_hub_m": repr(max_hub_m), "max_angle_rad": repr(max_angle_rad),
            "n_blades": str(rotor.n_blades), "joint_names": json.dumps(probe.names),
            "governor": "drive servo target: smootherstep 0 -> omega over spinup_s",
        }
        writer = LogWriter(Path(out), run_metadata=run, mjcf=xml, joint_names=probe.names,
                           hub_joints=probe.hub_joints, drive_index=probe.drive,
                           n_blades=rotor.n_blades, frames=probe.frames, chunk_size=chunk_size)

    data = mujoco.MjData(model)
    rec: dict[str, list] = {"t": [], "qpos": [], "qvel": [], "hub": [], "tip": []}

    def ns(step: int) -> int:
        return int(round(step * dt * 1e9))

    def sample(step: int) -> str:
        """Record (and log) the state; returns a divergence reason or ""."""
        mujoco.mj_kinematics(model, data)  # poses of the current qpos, not the step's start
        t_ns = ns(step)
        qpos, qvel = data.qpos.tolist(), data.qvel.tolist()
        hub, tip = probe.hub(data), probe.tip(data)
        rec["t"].append(t_ns)
        rec["qpos"].append(qpos)
        rec["qvel"].append(qvel)
        rec["hub"].append(hub.tolist())
        rec["tip"].append(tip.tolist())
        if writer is not None:
            tf = probe.transforms(data) if (len(rec["t"]) - 1) % tf_every == 0 else None
            writer.sample(t_ns, qpos, qvel, rec["hub"][-1], rec["tip"][-1], tf)
        r = float(np.hypot(hub[0], hub[1]))
        if r > max_hub_m or abs(hub[2]) > max_hub_m:
            return (f"hub displacement {max(r, abs(hub[2])):.4g} m exceeds max_hub_m = "
                    f"{max_hub_m:g} m at t = {t_ns / 1e9:.4f} s")
        if hinge.size:
            a = np.abs(data.qpos[hinge])
            j = int(np.argmax(a))
            if a[j] > max_angle_rad:
                return (f"joint {probe.names[hinge[j]]} at {data.qpos[hinge[j]]:.4g} rad exceeds "
                        f"max_angle_rad = {max_angle_rad:g} rad at t = {t_ns / 1e9:.4f} s")
        return ""

    def health(step: int) -> str:
        # MuJoCo checks qpos, qvel and qacc for NaN / huge values in every
        # step, warns and resets the state; a non-zero count means it blew up.
        counts = data.warning.number
        if counts.any():
            name = mujoco.mjtWarning(int(np.argmax(counts > 0))).name
            return f"MuJoCo warning {name} (the state blew up) by t = {ns(step) / 1e9:.4f} s"
        if not math.isfinite(float(data.qpos.sum() + data.qvel.sum())):
            return f"NaN or Inf in the state by t = {ns(step) / 1e9:.4f} s"
        return ""

    bar = _Progress(n_total * dt, progress)
    status, reason, i = "ok", "", 0
    wall0 = time.perf_counter()
    try:
        if writer is not None:
            writer.event(0, "spinup", f"drive target 0 -> {omega:.6g} rad/s over {spinup_s:g} s")
        reason = sample(0)
        bounds = sorted({n_spin, n_pert, n_pert + n_pulse, n_total})
        while i < n_total and not reason:
            if i < n_spin:
                data.ctrl[0] = omega * _smootherstep(i / n_spin)
                nstep = 1
            else:
                data.ctrl[0] = omega
                nxt = (i // log_every + 1) * log_every
                nstep = min([nxt] + [b for b in bounds if b > i]) - i
            if i == n_spin and writer is not None:
                writer.event(ns(i), "at_speed", f"drive target {omega:.6g} rad/s")
            if i == n_pert and pert.kind != "none":
                if pert.kind == "hub":
                    force = pert.impulse_ns / (n_pulse * dt)
                    ang = math.radians(pert.direction_deg)
                    data.xfrc_applied[probe.hub_body, :3] = [force * math.cos(ang),
                                                             force * math.sin(ang), 0.0]
                else:
                    for j, dq in lag:
                        data.qpos[j] += dq
                if writer is not None:
                    writer.event(ns(i), "perturb", str(pert))
            if i == n_pert + n_pulse and pert.kind == "hub":
                data.xfrc_applied[probe.hub_body, :3] = 0.0
            mujoco.mj_step(model, data, nstep)
            i += nstep
            reason = health(i)
            if reason:
                break
            if i % log_every == 0 or i == n_total:
                reason = sample(i)
                bar.update(i * dt)
        if reason:
            status = "diverged"
    except KeyboardInterrupt:
        status, reason = "interrupted", f"interrupted by the user at t = {ns(i) / 1e9:.4f} s"
    finally:
        if writer is not None:
            if status != "ok":
                writer.event(ns(i), status, reason)
            else:
                writer.event(ns(i), "end", f"{i} steps")
            writer.close({"status": status, "reason": reason, "end_time_s": repr(ns(i) / 1e9),
                          "steps": str(i)})
        wall = time.perf_counter() - wall0
        bar.close(i * dt)
    n = len(rec["t"])
    return SimResult(
        case=rotor.name, speed_hz=float(speed_hz), dt=dt, integrator=integrator,
        log_every=log_every, perturb=str(pert), perturb_time_s=t_pert,
        time=np.array(rec["t"], dtype=np.int64) / 1e9, joint_names=tuple(probe.names),
        qpos=np.array(rec["qpos"], dtype=float).reshape(n, model.nq),
        qvel=np.array(rec["qvel"], dtype=float).reshape(n, model.nv),
        hub=np.array(rec["hub"], dtype=float).reshape(n, 3),
        tip=np.array(rec["tip"], dtype=float).reshape(n, rotor.n_blades, 3),
        status=status, reason=reason, steps=i, wall_s=wall,
        log_path=Path(out) if out is not None else None,
    )
