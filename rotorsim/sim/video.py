"""Offscreen rendering of a model's poses, and video files written frame by frame.

:func:`iter_frames` renders one pose at a time with MuJoCo's offscreen
renderer (EGL or OSMesa when there is no display); :func:`write_video`
hands each frame to the writer as it comes -- Pillow for ``.gif``, an
``ffmpeg`` process (the system's, or the one shipped by imageio-ffmpeg) for
``.mp4`` -- so a long run is never held in memory as a list of frames.
"""

from __future__ import annotations

import importlib
import itertools
import os
import shutil
import subprocess
import tempfile
from collections.abc import Iterable, Iterator
from contextlib import suppress
from pathlib import Path

import mujoco
import numpy as np

__all__ = ["find_ffmpeg", "iter_frames", "render_frames", "write_video"]


def find_ffmpeg() -> str | None:
    """Path of an ffmpeg executable (PATH, then imageio-ffmpeg's), or None."""
    exe = shutil.which("ffmpeg")
    if exe:
        return exe
    try:
        import imageio_ffmpeg  # type: ignore[import-not-found]

        return str(imageio_ffmpeg.get_ffmpeg_exe())
    except Exception:  # not installed, or no binary for this platform
        return None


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


def iter_frames(model: mujoco.MjModel, qpos: np.ndarray, *, width: int = 640,
                height: int = 480, extent: float = 8.0) -> Iterator[np.ndarray]:
    """RGB frames (height, width, 3) of the model at each row of ``qpos``, one at a time.

    The renderer is opened at the first frame and closed when the iterator
    is exhausted or closed.

    Parameters
    ----------
    model : mujoco.MjModel
        The model (its offscreen buffer is at most 1280 x 720 by default).
    qpos : numpy.ndarray
        (n_frames, nq) joint positions [m, rad].
    width, height : int
        Frame size [pixels].
    extent : float
        Rotor radius [m]; sets the camera distance.

    Yields
    ------
    numpy.ndarray
        A new uint8 array per frame.

    Raises
    ------
    ValueError
        At the first frame: a frame size beyond the offscreen buffer, or no
        offscreen OpenGL.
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
    try:
        for q in qpos:
            data.qpos[:] = q
            mujoco.mj_forward(model, data)
            renderer.update_scene(data, camera=cam)
            yield renderer.render()  # a new array each call: safe to keep
    finally:
        try:
            renderer.close()
        except Exception:  # OSMesa contexts may fail to free; harmless
            pass


def render_frames(model: mujoco.MjModel, qpos: np.ndarray, *, width: int = 640,
                  height: int = 480, extent: float = 8.0) -> list[np.ndarray]:
    """All frames of :func:`iter_frames` as a list (for a few frames only: ~1 MB each)."""
    return list(iter_frames(model, qpos, width=width, height=height, extent=extent))


def write_video(path: str | Path, frames: Iterable[np.ndarray], fps: float,
                ffmpeg: str | None) -> None:
    """Write RGB frames to a ``.gif`` (Pillow) or, with ``ffmpeg``, an ``.mp4`` (H.264).

    Each frame is handed to the writer as it comes, so ``frames`` can be a
    generator such as :func:`iter_frames`. The file is written beside
    ``path`` under a temporary name and moved onto it at the end: a failure
    (no OpenGL, ffmpeg error, Ctrl-C) leaves nothing behind.

    Parameters
    ----------
    path : str or pathlib.Path
        Output file; parent folders are created.
    frames : iterable of numpy.ndarray
        (height, width, 3) uint8 RGB frames, all of one size.
    fps : float
        Frames per second [1/s].
    ffmpeg : str or None
        ffmpeg executable for an ``.mp4``; None writes a GIF.

    Raises
    ------
    ValueError
        No frames, or ffmpeg failed (its message on one line).
    OSError
        The output path cannot be written.
    """
    path = Path(path)
    tmp = path.with_name(path.name + ".tmp")
    it = iter(frames)
    try:
        # The first frame comes before any file or process: a renderer that
        # cannot start leaves nothing to clean up.
        first = next(it, None)
        if first is None:
            raise ValueError("no frames to write")
        path.parent.mkdir(parents=True, exist_ok=True)
        if ffmpeg is None:
            _write_gif(tmp, first, it, fps)
        else:
            _write_mp4(tmp, first, it, fps, ffmpeg)
        tmp.replace(path)
    except BaseException:
        with suppress(OSError):
            tmp.unlink()
        raise
    finally:
        close = getattr(it, "close", None)
        if close is not None:
            close()  # a generator's renderer is freed now, not at garbage collection


def _write_gif(tmp: Path, first: np.ndarray, rest: Iterator[np.ndarray], fps: float) -> None:
    from PIL import Image

    # A generator for append_images: Pillow converts each frame to a
    # palette image as it reads it, so the RGB frames are never all alive.
    Image.fromarray(first).save(tmp, format="GIF", save_all=True,
                                append_images=(Image.fromarray(f) for f in rest),
                                duration=max(1, round(1000.0 / fps)), loop=0)


def _write_mp4(tmp: Path, first: np.ndarray, rest: Iterator[np.ndarray], fps: float,
               ffmpeg: str) -> None:
    h, w = first.shape[:2]
    # -f mp4: the temporary name's suffix does not tell ffmpeg the format.
    cmd = [ffmpeg, "-y", "-loglevel", "error", "-f", "rawvideo", "-pix_fmt", "rgb24",
           "-s", f"{w}x{h}", "-r", f"{fps:g}", "-i", "-", "-vf",
           "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-pix_fmt", "yuv420p", "-f", "mp4", str(tmp)]
    # ffmpeg's messages go to a file, not a pipe: a pipe nobody reads while
    # frames are written could fill up and stall both processes.
    with tempfile.TemporaryFile() as err:
        proc = subprocess.Popen(cmd, stdin=subprocess.PIPE, stdout=subprocess.DEVNULL,
                                stderr=err)
        assert proc.stdin is not None
        try:
            try:
                for frame in itertools.chain([first], rest):
                    proc.stdin.write(np.ascontiguousarray(frame, dtype=np.uint8).data)
                proc.stdin.close()
            except BrokenPipeError:
                pass  # ffmpeg quit early: its status and message below say why
            code = proc.wait()
        except BaseException:
            proc.kill()
            proc.wait()
            raise
        finally:
            with suppress(OSError):
                proc.stdin.close()
        if code != 0:
            err.seek(0)
            text = err.read().decode(errors="replace")
            msg = "; ".join(line.strip() for line in text.splitlines() if line.strip())
            raise ValueError(f"ffmpeg failed (exit status {code}): {msg or 'no message'}")
