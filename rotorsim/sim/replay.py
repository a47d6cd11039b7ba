"""Replay of a logged run from the MCAP file alone: arrays, growth fit, plot, video.

:func:`replay` reads nothing but the log: the rotor spec comes from the
``rotorsim.run`` metadata, the model from the ``model.xml`` attachment, the
arrays from the state channels. The exponential growth rate of the hub
motion after the perturbation is fitted by :func:`fit_growth`: the window
is cut into bins, the peak of the in-plane hub displacement
r(t) = sqrt(x^2 + y^2) in each bin is taken, and ln(peak) is fitted by
linear least squares against the peak times; the slope is the growth rate
[1/s], exp(intercept) the envelope.
"""

from __future__ import annotations

import importlib
import math
import os
import shutil
import subprocess
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import mujoco
import numpy as np

from rotorsim.sim.log import LogData, read_log
from rotorsim.sim.simulate import TrajectoryViews
from rotorsim.spec import RotorSpec, loads_toml

__all__ = ["DEFAULT_BIN_S", "GrowthFit", "ReplayResult", "fit_growth", "replay"]

#: Default bin width [s] for the envelope peaks.
DEFAULT_BIN_S = 0.5
#: Fewest bins a window is cut into (a short window gets shorter bins).
MIN_BINS = 6


@dataclass(frozen=True, eq=False)
class GrowthFit:
    """An exponential envelope A(t) = exp(log_amplitude + rate (t - t0)) fitted to peaks.

    Attributes
    ----------
    rate_per_s : float
        Growth rate sigma [1/s]; NaN when the window held fewer than 3 peaks.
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
    """

    rate_per_s: float
    log_amplitude: float
    window_s: tuple[float, float]
    bin_s: float
    peak_times: np.ndarray
    peak_amplitudes: np.ndarray
    rms_log_residual: float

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
                         math.nan)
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
    integrator, perturb : str
        As in the run.
    time, qpos, qvel, hub, tip : numpy.ndarray
        See :class:`rotorsim.sim.SimResult`.
    joint_names : tuple of str
        Joint names in qpos order.
    events : tuple of (float, str, str)
        (time [s], kind, text).
    fit : GrowthFit
        Growth fit of the in-plane hub displacement.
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
    time: np.ndarray
    joint_names: tuple[str, ...]
    qpos: np.ndarray
    qvel: np.ndarray
    hub: np.ndarray
    tip: np.ndarray
    events: tuple[tuple[float, str, str], ...]
    fit: GrowthFit

    @property
    def growth_rate_per_s(self) -> float:
        """Fitted growth rate of the hub motion [1/s]."""
        return self.fit.rate_per_s

    @property
    def fit_window_s(self) -> tuple[float, float]:
        """The fitted window (t0, t1) [s]."""
        return self.fit.window_s

    @property
    def duration_s(self) -> float:
        """Time span of the logged samples [s]."""
        return float(self.time[-1] - self.time[0]) if self.time.size else 0.0

    def refit(self, window: tuple[float, float] | None = None,
              bin_s: float = DEFAULT_BIN_S) -> GrowthFit:
        """Fit the growth again over another window [s] (default as in :func:`replay`)."""
        return fit_growth(self.time, self.hub_radius,
                          window or default_window(self.time, self.perturb_time_s), bin_s)

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready summary: growth rate, window, duration, status, truncation."""
        rate = self.growth_rate_per_s
        return {
            "growth_rate_per_s": rate if math.isfinite(rate) else None,
            "fit_window_s": list(self.fit_window_s),
            "duration_s": self.duration_s,
            "status": self.status,
            "truncated": self.truncated,
            "reason": self.reason,
            "case": self.rotor.name,
            "speed_hz": self.speed_hz,
            "samples": int(self.time.size),
            "fit_rms_log_residual": (self.fit.rms_log_residual
                                     if math.isfinite(self.fit.rms_log_residual) else None),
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
        frames = render_frames(self.model, self.qpos[idx], width=width, height=height,
                               extent=self.rotor.blade.length + self.rotor.blade.root_offset)
        write_video(path, frames, fps, ffmpeg)
        return path


def find_ffmpeg() -> str | None:
    """Path of an ffmpeg executable (PATH, then imageio-ffmpeg), or None."""
    exe = shutil.which("ffmpeg")
    if exe:
        return exe
    try:
        import imageio_ffmpeg  # type: ignore[import-not-found]

        return str(imageio_ffmpeg.get_ffmpeg_exe())
    except Exception:
        return None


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
    """Read a log and fit the growth rate of the hub motion after the perturbation.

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
        For a file that is not a (readable) rotorsim log, or a log whose
        joints do not match its model.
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
    hub_r = np.hypot(data.hub[:, 0], data.hub[:, 1])
    fit = fit_growth(data.time, hub_r, window or default_window(data.time, t_p), bin_s)
    status = data.result.get("status", "unknown")
    return ReplayResult(
        path=data.path, rotor=rotor, model=model, run=run, status=status,
        reason=data.result.get("reason", "log truncated: no result record" if data.truncated
                               else ""),
        truncated=data.truncated, speed_hz=speed, dt=dt, integrator=integrator,
        perturb=run.get("perturb", ""), perturb_time_s=t_p, time=data.time,
        joint_names=data.joint_names, qpos=data.qpos, qvel=data.qvel, hub=data.hub,
        tip=data.tip, events=data.events, fit=fit,
    )


def _has_display() -> bool:
    return bool(os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY"))


def _offscreen_gl() -> None:
    """Give ``mujoco.Renderer`` an offscreen OpenGL context where none is configured.

    MuJoCo picks its GL backend from ``MUJOCO_GL`` when it is imported. With
    neither ``MUJOCO_GL`` nor a display, EGL and then OSMesa (Debian package
    libosmesa6) are tried and the first that opens a context is used.
    """
    if os.environ.get("MUJOCO_GL") or _has_display():
        return
    from mujoco.rendering.classic import gl_context

    for name in ("egl", "osmesa"):
        try:
            module = importlib.import_module(f"mujoco.{name}")
            ctx = module.GLContext(16, 16)
            ctx.free()
        except Exception:
            continue
        gl_context.GLContext = module.GLContext
        os.environ["MUJOCO_GL"] = name
        return
    raise ValueError("no offscreen OpenGL for the video: install libosmesa6 (or EGL drivers) "
                     "and set MUJOCO_GL=osmesa (or egl)")


def render_frames(model: mujoco.MjModel, qpos: np.ndarray, *, width: int = 640,
                  height: int = 480, extent: float = 8.0) -> list[np.ndarray]:
    """RGB frames (height, width, 3) of the model at each row of ``qpos``.

    Parameters
    ----------
    model : mujoco.MjModel
        The model (its offscreen buffer is at most 1280 x 720).
    qpos : numpy.ndarray
        (n_frames, nq) joint positions [m, rad].
    width, height : int
        Frame size [pixels].
    extent : float
        Rotor radius [m]; sets the camera distance.
    """
    if not (0 < width <= model.vis.global_.offwidth and 0 < height <= model.vis.global_.offheight):
        raise ValueError(f"frame size {width} x {height} must be within "
                         f"{model.vis.global_.offwidth} x {model.vis.global_.offheight}")
    _offscreen_gl()
    data = mujoco.MjData(model)
    cam = mujoco.MjvCamera()
    cam.type = mujoco.mjtCamera.mjCAMERA_FREE
    cam.lookat[:] = [0.0, 0.0, 0.0]
    cam.distance, cam.elevation, cam.azimuth = 2.4 * extent, -35.0, 135.0
    try:
        renderer = mujoco.Renderer(model, height, width)
    except Exception as exc:
        raise ValueError(f"cannot open the offscreen renderer: {exc}") from None
    frames = []
    try:
        for q in qpos:
            data.qpos[:] = q
            mujoco.mj_forward(model, data)
            renderer.update_scene(data, camera=cam)
            frames.append(renderer.render().copy())
    finally:
        try:
            renderer.close()
        except Exception:  # OSMesa contexts may fail to free; harmless
            pass
    return frames


def write_video(path: Path, frames: list[np.ndarray], fps: float, ffmpeg: str | None) -> None:
    """Write frames to a ``.gif`` (Pillow) or, with ``ffmpeg``, an ``.mp4`` (H.264)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    if not frames:
        raise ValueError("no frames to write")
    if ffmpeg is None:
        from PIL import Image

        images = [Image.fromarray(f) for f in frames]
        images[0].save(path, save_all=True, append_images=images[1:],
                       duration=max(1, round(1000.0 / fps)), loop=0)
        return
    h, w = frames[0].shape[:2]
    cmd = [ffmpeg, "-y", "-loglevel", "error", "-f", "rawvideo", "-pix_fmt", "rgb24",
           "-s", f"{w}x{h}", "-r", f"{fps:g}", "-i", "-", "-vf",
           "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-pix_fmt", "yuv420p", str(path)]
    proc = subprocess.run(cmd, input=b"".join(f.tobytes() for f in frames),
                          capture_output=True, check=False)
    if proc.returncode != 0:
        raise ValueError(f"ffmpeg failed: {proc.stderr.decode(errors='replace').strip()}")


__all__ += ["default_window", "find_ffmpeg", "render_frames", "write_video"]
