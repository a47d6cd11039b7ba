"""Replay of a logged run from the MCAP file alone: arrays, growth fit, plot, video.

:func:`replay` reads nothing but the log: the rotor spec comes from the
``rotorsim.run`` metadata, the model from the ``model.xml`` attachment, the
arrays from the state channels. The exponential growth rate of the hub
motion after the perturbation is fitted by :func:`fit_growth`: the window
is cut into bins, the peak of the in-plane hub displacement
r(t) = sqrt(x^2 + y^2) in each bin is taken, and ln(peak) is fitted by
linear least squares against the peak times; the slope is the growth rate
[1/s], exp(intercept) the envelope. A rotor with a support (``[support]``)
is fitted on the support's in-plane motion instead, read from the
``/rotorsim/support`` channel: r(t) = sqrt(x^2 + y^2) of the support joints
in the fixed frame (:attr:`ReplayResult.fit_signal` says which). A rotor
whose hub does not move (blades cantilevered or hinged to a rigid hub) is
fitted on the lag tip deflection of the perturbed blade (blade 0 unless the
perturbation names another), taken from its value at the perturbation.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import mujoco
import numpy as np

from rotorsim.build.names import lag_joints
from rotorsim.sim.lineargrowth import LinearGrowth
from rotorsim.sim.log import LogData, read_log
from rotorsim.sim.video import find_ffmpeg, iter_frames, render_frames, write_video
from rotorsim.sim.views import TrajectoryViews
from rotorsim.spec import RotorSpec
from rotorsim.spec_toml import loads_toml

__all__ = ["DEFAULT_BIN_S", "GrowthFit", "ReplayResult", "fit_growth", "fit_signal", "replay"]

#: The blade signal a rotor without hub motion is fitted on (``blade{K}/tip_lag``).
TIP_LAG = "tip_lag"
#: Default bin width [s] for the envelope peaks.
DEFAULT_BIN_S = 0.5
#: Fewest bins a window is cut into (a short window gets shorter bins).
MIN_BINS = 6



def relative_to_linear(rate: float, linear: LinearGrowth) -> float | None:
    """Fitted / linear growth rate - 1, or None where it means nothing.

    None without either number, and where the linear rate is within the
    neutral modes' finite-difference noise (|rate| <= ``NOISE_GROWTH``,
    1e-6 1/s): a neutrally stable model's 6e-11 1/s made a bounded run's
    fitted -6e-4 1/s read as -9.6e6.
    """
    from rotorsim.common.eigsolve import NOISE_GROWTH

    if not (linear.ok and linear.rate_per_s is not None and math.isfinite(rate)):
        return None
    if abs(linear.rate_per_s) <= NOISE_GROWTH:
        return None
    return rate / linear.rate_per_s - 1.0

@dataclass(frozen=True, eq=False)
class GrowthFit:
    """An exponential envelope A(t) = exp(log_amplitude + rate (t - t0)) fitted to peaks.

    Attributes
    ----------
    rate_per_s : float
        Growth rate sigma [1/s]; NaN when there is no fit (fewer than 3 peaks,
        or a log that ends before the perturbation): ``note`` says why.
    log_amplitude : float
        ln of the envelope [ln m] at the window start t0.
    window_s : tuple of float
        (t0, t1) [s], the fitted window.
    bin_s : float
        Bin width [s].
    peak_times : numpy.ndarray
        Time of the peak in each bin [s].
    peak_amplitudes : numpy.ndarray
        The peaks [m].
    rms_log_residual : float
        RMS of the residuals of ln(peak) [-] (0.1 = envelope within ~10 %).
    note : str
        Why there is no fit (``rate_per_s`` NaN), one line; empty otherwise.
    """

    rate_per_s: float
    log_amplitude: float
    window_s: tuple[float, float]
    bin_s: float
    peak_times: np.ndarray
    peak_amplitudes: np.ndarray
    rms_log_residual: float
    note: str = ""

    @classmethod
    def none(cls, window: tuple[float, float], note: str) -> GrowthFit:
        """No fit over ``window`` [s], for the reason ``note``."""
        empty = np.zeros(0)
        return cls(math.nan, math.nan, (float(window[0]), float(window[1])), math.nan, empty,
                   empty, math.nan, note)

    @property
    def ok(self) -> bool:
        """Whether there is a fit (a finite growth rate)."""
        return math.isfinite(self.rate_per_s)

    def envelope(self, t: np.ndarray | float) -> np.ndarray:
        """The fitted envelope [m] at times ``t`` [s]."""
        return np.exp(self.log_amplitude + self.rate_per_s * (np.asarray(t) - self.window_s[0]))

    def growth_over(self, span_s: float) -> float:
        """Relative growth exp(rate * span) - 1 of the envelope over ``span_s`` [s]."""
        return math.expm1(self.rate_per_s * span_s)


def fit_growth(time: np.ndarray, amplitude: np.ndarray, window: tuple[float, float],
               bin_s: float = DEFAULT_BIN_S) -> GrowthFit:
    """Fit an exponential envelope to the bin peaks of ``amplitude`` in ``window``.

    Parameters
    ----------
    time : numpy.ndarray
        Sample times [s], ascending.
    amplitude : numpy.ndarray
        Non-negative amplitude samples [m] (e.g. the in-plane hub displacement).
    window : tuple of float
        (t0, t1) [s]; cut into max(6, floor((t1 - t0) / bin_s)) equal bins,
        so a short window (a run stopped early) gets shorter bins.
    bin_s : float
        Target bin width [s]: longer than the beat periods of the modes that
        do not grow, so that each bin holds a peak of the envelope.

    Returns
    -------
    GrowthFit
    """
    t0, t1 = float(window[0]), float(window[1])
    if not (bin_s > 0) or not (t1 > t0):
        raise ValueError(f"bad fit window {window!r} or bin width {bin_s!r}")
    n_bins = max(MIN_BINS, int((t1 - t0) / bin_s + 1e-9))
    edges = np.linspace(t0, t1, n_bins + 1)
    pt, pa = [], []
    for a, b in zip(edges[:-1], edges[1:], strict=True):
        sel = np.flatnonzero((time >= a) & (time <= b))
        if sel.size:
            k = sel[int(np.argmax(amplitude[sel]))]
            if amplitude[k] > 0 and math.isfinite(amplitude[k]):
                pt.append(time[k])
                pa.append(amplitude[k])
    peak_t, peak_a = np.array(pt), np.array(pa)
    if peak_t.size < 3:
        return GrowthFit(math.nan, math.nan, (t0, t1), (t1 - t0) / n_bins, peak_t, peak_a,
                         math.nan, f"the fit window {t0:g} .. {t1:g} s holds {peak_t.size} "
                                   "envelope peak(s) above zero; a fit needs 3")
    design = np.column_stack([peak_t - t0, np.ones_like(peak_t)])
    (rate, lna), *_ = np.linalg.lstsq(design, np.log(peak_a), rcond=None)
    resid = np.log(peak_a) - design @ np.array([rate, lna])
    return GrowthFit(float(rate), float(lna), (t0, t1), (t1 - t0) / n_bins, peak_t, peak_a,
                     float(np.sqrt(np.mean(resid**2))))


@dataclass(frozen=True, eq=False)
class ReplayResult(TrajectoryViews):
    """A run read back from its log (array names as in :class:`SimResult`).

    Attributes
    ----------
    path : pathlib.Path
        The log.
    rotor : RotorSpec
        The rotor, from the spec TOML in the metadata.
    model : mujoco.MjModel
        Rebuilt from the ``model.xml`` attachment, time step and integrator
        set as in the run.
    run : dict of str to str
        The ``rotorsim.run`` metadata.
    status : str
        ``"ok"``, ``"diverged"``, ``"interrupted"``, or ``"unknown"`` for a
        truncated log (no result record).
    reason : str
        Why the run stopped early.
    truncated : bool
        The log ended before its footer; data up to the last complete chunk.
    speed_hz, dt, perturb_time_s : float
        Rotor speed [Hz], time step [s], perturbation time [s].
    spinup_end_s : float
        End of the spin-up ramp [s] (the ``at_speed`` event).
    integrator, perturb : str
        As in the run.
    time, qpos, qvel, hub, tip : numpy.ndarray
        See :class:`rotorsim.sim.SimResult`.
    joint_names : tuple of str
        Joint names in qpos order.
    events : tuple of (float, str, str)
        (time [s], kind, text).
    fit : GrowthFit
        Growth fit of the in-plane support displacement (a rotor with a
        support), of the hub's, or of a blade's lag tip deflection (neither
        moves); none (NaN rate, a ``note`` saying why) for a rotor with
        neither and no lag DOF on that blade.
    fit_signal : str
        What was fitted: ``"support"``, ``"hub"``, ``"blade{K}/tip_lag"``,
        or ``""`` (nothing that moves).
    """

    path: Path
    rotor: RotorSpec
    model: mujoco.MjModel
    run: dict[str, str]
    status: str
    reason: str
    truncated: bool
    speed_hz: float
    dt: float
    integrator: str
    perturb: str
    perturb_time_s: float
    spinup_end_s: float
    time: np.ndarray
    joint_names: tuple[str, ...]
    qpos: np.ndarray
    qvel: np.ndarray
    hub: np.ndarray
    tip: np.ndarray
    events: tuple[tuple[float, str, str], ...]
    fit: GrowthFit
    fit_signal: str = "hub"

    @property
    def growth_rate_per_s(self) -> float:
        """Fitted growth rate of the :attr:`fit_signal` motion [1/s]."""
        return self.fit.rate_per_s

    @property
    def linear(self) -> LinearGrowth:
        """The linear growth rate of the simulated model, from the log (``absent`` if none)."""
        return LinearGrowth.from_metadata(self.run)

    @property
    def discretisation(self) -> dict[str, Any] | None:
        """The ``sim_discretisation`` metadata (bodies, DOFs, rule), None in older logs."""
        try:
            out = json.loads(self.run["sim_discretisation"])
        except (KeyError, ValueError):
            return None
        return out if isinstance(out, dict) else None

    @property
    def fit_window_s(self) -> tuple[float, float]:
        """The fitted window (t0, t1) [s]."""
        return self.fit.window_s

    @property
    def duration_s(self) -> float:
        """Time span of the logged samples [s]."""
        return float(self.time[-1] - self.time[0]) if self.time.size else 0.0

    @property
    def fit_amplitude(self) -> np.ndarray:
        """(n,) magnitude [m] of :attr:`fit_signal` that the fit takes (zeros for ``""``)."""
        if not self.fit_signal:
            return np.zeros(self.time.size)
        return _amplitude(self.fit_signal, self.time, self.perturb_time_s, self.support_radius,
                          self.hub_radius, self.tip_lag)[0]

    def refit(self, window: tuple[float, float] | None = None,
              bin_s: float = DEFAULT_BIN_S) -> GrowthFit:
        """Fit the growth again over another window [s] (default as in :func:`replay`).

        Raises
        ------
        ValueError
            For a window outside the log's time span.
        """
        amplitude, signed = _amplitude(self.fit_signal, self.time, self.perturb_time_s,
                                       self.support_radius, self.hub_radius, self.tip_lag)
        return _fit(self.time, amplitude, window, bin_s, self.perturb_time_s,
                    self.truncated, bool(self.fit_signal), signed)

    def fit_warnings(self) -> list[str]:
        """Why the fitted rate may not be the rotor's growth (one line each; may be empty).

        A window that starts in the spin-up fits the motion the drive's
        acceleration excites; one that starts before the perturbation fits
        round-off (the hub is at rest until then). A rate whose change of
        ln(amplitude) over the window is within twice the peaks' scatter about
        the line is no measured growth: the beating of modes that only ring
        gave +0.0095 1/s on an undamped blade.
        """
        t0, t1 = self.fit_window_s
        if not self.fit.ok:
            return [f"no growth rate: {self.fit.note}"]
        if t0 < self.spinup_end_s:
            return [f"the fit window {t0:.4g} .. {t1:.4g} s starts in the spin-up (0 .. "
                    f"{self.spinup_end_s:.4g} s), before the perturbation at "
                    f"{self.perturb_time_s:.4g} s: its rate is not the rotor's growth"]
        if t0 < self.perturb_time_s:
            return [f"the fit window {t0:.4g} .. {t1:.4g} s starts before the perturbation at "
                    f"{self.perturb_time_s:.4g} s: its rate is not the rotor's growth"]
        change = abs(self.fit.rate_per_s) * (t1 - t0)
        if change < 2.0 * self.fit.rms_log_residual:
            return [f"the fitted rate {self.fit.rate_per_s:.3g} 1/s changes ln(amplitude) by "
                    f"{change:.2g} over {t0:.4g} .. {t1:.4g} s, within twice the peaks' scatter "
                    f"about the line (rms {self.fit.rms_log_residual:.2g}): the growth is not "
                    "distinguishable from 0 in this window"]
        return []

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready summary: growth rate, window, duration, status, truncation.

        No NaN: without a fit the rate and residual are None and
        ``fit_reason`` says why; ``fit_warnings`` as :meth:`fit_warnings`.
        The linear growth rate of the simulated model (:attr:`linear`) is in
        the ``linear_*`` fields (None without a number, the status and note
        say why), ``growth_rate_relative_to_linear`` is fitted / linear - 1
        (None unless both exist and the linear rate is above the neutral
        modes' noise, see :func:`relative_to_linear`), and ``sim_model`` /
        ``discretisation`` say
        which model was simulated.
        """
        rate = self.growth_rate_per_s
        rel = relative_to_linear(rate, self.linear)
        lin = self.linear
        return {
            "growth_rate_per_s": rate if math.isfinite(rate) else None,
            "fit_reason": self.fit.note or None,
            "fit_warnings": self.fit_warnings(),
            "fit_window_s": list(self.fit_window_s) if self.fit.ok else None,
            "fit_signal": self.fit_signal or None,
            "duration_s": self.duration_s,
            "status": self.status,
            "truncated": self.truncated,
            "reason": self.reason,
            "case": self.rotor.name,
            "speed_hz": self.speed_hz,
            "samples": int(self.time.size),
            "fit_rms_log_residual": (self.fit.rms_log_residual
                                     if math.isfinite(self.fit.rms_log_residual) else None),
            **lin.to_dict(),
            "growth_rate_relative_to_linear": rel,
            "sim_model": self.run.get("sim_model"),
            "discretisation": self.discretisation,
        }

    def plot(self, ax: Any = None) -> tuple[Any, Any]:
        """Hub motion and blade lag vs time with the fitted envelope.

        See :func:`rotorsim.plotting.time.plot_time`; returns (figure, axes).
        """
        from rotorsim.plotting.time import plot_time

        return plot_time(self, ax=ax)

    def video(self, path: str | Path, *, fps: float = 30.0, speed: float = 1.0,
              width: int = 640, height: int = 480, start_s: float | None = None,
              end_s: float | None = None) -> Path:
        """Render the run with MuJoCo's offscreen renderer to ``.gif`` or ``.mp4``.

        Parameters
        ----------
        path : str or pathlib.Path
            Output file; the suffix picks the format. ``.mp4`` needs an
            ``ffmpeg`` executable (on PATH or from imageio-ffmpeg).
        fps : float
            Frames per second of the video [1/s].
        speed : float
            Simulated seconds per video second.
        width, height : int
            Frame size [pixels], at most 1280 x 720.
        start_s, end_s : float, optional
            Time span to render [s] (default: the whole log).

        Returns
        -------
        pathlib.Path
            The file written.
        """
        path = Path(path)
        suffix = path.suffix.lower()
        ffmpeg = None
        if suffix == ".mp4":
            ffmpeg = find_ffmpeg()
            if ffmpeg is None:
                raise ValueError("writing .mp4 needs ffmpeg (install ffmpeg or "
                                 "'pip install imageio-ffmpeg'), or write a .gif instead")
        elif suffix != ".gif":
            raise ValueError(f"video file must end in .gif or .mp4, got {str(path)!r}")
        if not (fps > 0 and speed > 0 and math.isfinite(fps) and math.isfinite(speed)):
            raise ValueError(f"fps and speed must be positive, got {fps!r}, {speed!r}")
        t0 = float(self.time[0]) if start_s is None else float(start_s)
        t1 = float(self.time[-1]) if end_s is None else float(end_s)
        if not t1 >= t0:
            raise ValueError(f"empty time span {t0:g} .. {t1:g} s")
        times = np.arange(t0, t1 + 1e-12, speed / fps)
        idx = np.clip(np.searchsorted(self.time, times), 0, self.time.size - 1)
        # Rendered one at a time as the writer takes them: a list of 640 x 480
        # frames of an 8 s run at 30 fps held 841 MB.
        extent = max(b.length + b.root_offset for b in self.rotor.blades)
        frames = iter_frames(self.model, self.qpos[idx], width=width, height=height,
                             extent=extent)
        write_video(path, frames, fps, ffmpeg)
        return path


def _span_check(time: np.ndarray, window: tuple[float, float]) -> None:
    """Refuse a fit window [s] that is not within the logged samples."""
    lo, hi = float(time[0]), float(time[-1])
    # Half a sample of slack: a run of 8 s logs its last sample at 7.9998 s or 8.0002 s.
    slack = 0.5 * float(np.median(np.diff(time))) if time.size > 1 else 0.0
    t0, t1 = float(window[0]), float(window[1])
    if t0 < lo - slack or t1 > hi + slack:
        raise ValueError(f"fit window {t0:g} .. {t1:g} s is not within the log's time span "
                         f"{lo:.4g} .. {hi:.4g} s")


def fit_signal(joint_names: tuple[str, ...], perturb: str = "") -> str:
    """What a replay fits: ``"support"``, ``"hub"``, ``"blade{K}/tip_lag"`` or ``""``.

    The support where it has in-plane joints, else the hub where it moves;
    else the lag tip deflection of blade K, the blade a ``lag:K:RAD``
    perturbation deflected (blade 0 for any other), where it has a lag DOF.
    """
    if any(n in ("support/x", "support/y") for n in joint_names):
        return "support"
    if any(n.startswith(("hub/", "support/")) for n in joint_names):
        return "hub"
    parts = perturb.split(":")
    blade = int(parts[1]) if parts[0] == "lag" and len(parts) == 3 else 0
    return f"blade{blade}/{TIP_LAG}" if lag_joints(joint_names, blade) else ""


def _amplitude(signal: str, time: np.ndarray, perturb_time_s: float, support_radius: np.ndarray,
               hub_radius: np.ndarray, tip_lag: np.ndarray) -> tuple[np.ndarray, np.ndarray | None]:
    """The fitted amplitude (n,) [m] of ``signal`` (see :func:`fit_signal`), and the
    signed deflection it is the magnitude of (None for the hub and support radii,
    which a whirl keeps from oscillating)."""
    if signal == "support":
        return support_radius, None
    if signal.endswith(f"/{TIP_LAG}"):
        lag = tip_lag[:, int(signal.split("/")[0].removeprefix("blade"))]
        # About the deflection held before the perturbation: the blade's static
        # lag at speed (a mass-centre offset bends it) is not a vibration.
        i = max(int(np.searchsorted(time, perturb_time_s)) - 1, 0)
        return np.abs(lag - lag[i]), lag - lag[i]
    return hub_radius, None


def _too_slow(fit: GrowthFit, time: np.ndarray, signed: np.ndarray | None) -> GrowthFit:
    """``fit``, or none where ``signed`` oscillates too slowly for its bins.

    A bin shorter than half the oscillation's period may hold no peak of the
    magnitude, only the rise or fall of one swing, and the line through those
    is no growth rate (a 0.65 s window on a 1.1 Hz lag decay fitted +0.05
    1/s). Each bin needs half a period: one sign change. A deflection that
    does not change sign in the window (an overdamped creep) is its own
    envelope and is kept.
    """
    if signed is None or not fit.ok:
        return fit
    t0, t1 = fit.window_s
    x = signed[(time >= t0) & (time <= t1)]
    changes = int(np.count_nonzero(np.diff(np.sign(x[x != 0])) != 0))
    n_bins = int(round((t1 - t0) / fit.bin_s))
    if 0 < changes < n_bins:
        return GrowthFit.none(fit.window_s, f"the fit window {t0:.4g} .. {t1:.4g} s holds "
                              f"{changes} sign change(s) of the lag, fewer than its {n_bins} "
                              "bins: the oscillation is too slow for the window; simulate "
                              "longer or give a longer window")
    return fit


def _fit(time: np.ndarray, amplitude: np.ndarray, window: tuple[float, float] | None,
         bin_s: float, perturb_time_s: float, truncated: bool, moves: bool = True,
         signed: np.ndarray | None = None) -> GrowthFit:
    """:func:`fit_growth` over ``window``, checked against the span, or the default window.

    ``moves``: :func:`fit_signal` found something to fit; without it the fit
    says why rather than that it found no peaks. ``signed``: see :func:`_too_slow`.
    """
    if not moves:
        if window is not None:
            _span_check(time, window)
        return GrowthFit.none(window or default_window(time, perturb_time_s),
                              "the rotor has no compliant hub and no support, and the blade "
                              "has no lag DOF, so there is no hub or lag motion to fit (the "
                              "joint histories are in the log)")
    if window is not None:
        _span_check(time, window)
        return _too_slow(fit_growth(time, amplitude, window, bin_s), time, signed)
    default = default_window(time, perturb_time_s)
    if time[-1] <= perturb_time_s:
        cut = "is truncated: it " if truncated else ""
        return GrowthFit.none(default, f"the log {cut}ends at {float(time[-1]):.4g} s, before "
                                       f"the perturbation at {perturb_time_s:.4g} s")
    return _too_slow(fit_growth(time, amplitude, default, bin_s), time, signed)


def default_window(time: np.ndarray, perturb_time_s: float) -> tuple[float, float]:
    """Default fit window [s]: the second half of the data after the perturbation.

    By then the fastest-growing mode dominates the modes that merely ring,
    so ln(peak) is a straight line; before, their beating bends it.
    """
    t_end = float(time[-1]) if time.size else perturb_time_s
    t_p = min(perturb_time_s, t_end)
    return (t_p + 0.5 * (t_end - t_p), t_end) if t_end > t_p else (t_p, t_p + 1.0)


def replay(path: str | Path, *, window: tuple[float, float] | None = None,
           bin_s: float = DEFAULT_BIN_S) -> ReplayResult:
    """Read a log and fit the growth rate of the support (or hub) motion after the perturbation.

    Parameters
    ----------
    path : str or pathlib.Path
        MCAP log written by :func:`rotorsim.sim.simulate` (possibly truncated).
    window : tuple of float, optional
        Fit window (t0, t1) [s]; default :func:`default_window` (second half
        of the data after the perturbation).
    bin_s : float
        Bin width [s] of the envelope peaks.

    Returns
    -------
    ReplayResult

    Raises
    ------
    ValueError
        For a file that is not a (readable) rotorsim log, a log whose joints
        do not match its model, or a ``window`` outside the log's time span.
        A log that ends before the perturbation gives a fit with NaN rate
        and a ``note`` saying so.
    """
    data: LogData = read_log(path)
    run = data.run
    try:
        rotor = loads_toml(run["spec_toml"], source=f"{data.path} (spec metadata)")
        model = mujoco.MjModel.from_xml_string(data.mjcf)
        speed = float(run["speed_hz"])
        dt = float(run["timestep_s"])
        t_p = float(run["perturb_time_s"])
    except KeyError as exc:
        raise ValueError(f"{data.path}: metadata lacks {exc.args[0]!r}") from None
    except (TypeError, mujoco.FatalError) as exc:
        raise ValueError(f"{data.path}: cannot rebuild the model: {exc}") from None
    names = tuple(mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_JOINT, j)
                  for j in range(model.njnt))
    if names != data.joint_names:
        raise ValueError(f"{data.path}: logged joints do not match the attached model")
    model.opt.timestep = dt
    from rotorsim.sim.simulate import INTEGRATORS

    integrator = run.get("integrator", "euler")
    if integrator in INTEGRATORS:
        model.opt.integrator = INTEGRATORS[integrator][0]
    if data.time.size == 0:
        raise ValueError(f"{data.path}: the log holds no samples")
    signal = fit_signal(data.joint_names, run.get("perturb", ""))
    # The support channel's own numbers: what a reader of the log sees.
    x, y = (data.support[:, data.support_axes.index(a)] if a in data.support_axes
            else np.zeros(data.time.size) for a in ("x", "y"))
    amplitude, signed = _amplitude(signal, data.time, t_p, np.hypot(x, y),
                                   np.hypot(data.hub[:, 0], data.hub[:, 1]), data.tip[:, :, 1])
    fit = _fit(data.time, amplitude, window, bin_s, t_p, data.truncated, bool(signal), signed)
    at_speed = [t for t, kind, _ in data.events if kind == "at_speed"]
    spinup_end = at_speed[0] if at_speed else float(run.get("spinup_s", 0.0))
    status = data.result.get("status", "unknown")
    return ReplayResult(
        path=data.path, rotor=rotor, model=model, run=run, status=status,
        reason=data.result.get("reason", "log truncated: no result record" if data.truncated
                               else ""),
        truncated=data.truncated, speed_hz=speed, dt=dt, integrator=integrator,
        perturb=run.get("perturb", ""), perturb_time_s=t_p, spinup_end_s=spinup_end,
        time=data.time,
        joint_names=data.joint_names, qpos=data.qpos, qvel=data.qvel, hub=data.hub,
        tip=data.tip, events=data.events, fit=fit, fit_signal=signal,
    )


__all__ += ["default_window", "find_ffmpeg", "iter_frames", "render_frames", "write_video"]
