"""Speed sweeps: modes at many rotor speeds, in parallel, warm-started.

Each worker process rebuilds the model from its MJCF and walks a fixed
chunk of consecutive speeds, warm-starting every equilibrium from the
previous speed's state and Jacobian. Chunks have a fixed size, so results
do not depend on the number of workers.
"""

from __future__ import annotations

import importlib
import multiprocessing as mp
import os
import sys
import threading
import time
from collections.abc import Callable, Sequence
from concurrent.futures import ProcessPoolExecutor
from concurrent.futures.process import BrokenProcessPool
from dataclasses import dataclass, replace

import mujoco
import numpy as np

from rotorsim.analysis.equilibrium import equilibrium
from rotorsim.analysis.linearise import linearise
from rotorsim.analysis.modal import modes
from rotorsim.blas import one_blas_thread
from rotorsim.build.sources import load_model
from rotorsim.common.modes import Modes, Timing
from rotorsim.errors import AnalysisError, SweepError
from rotorsim.progress import progress_bar

__all__ = [
    "FailedSpeed",
    "default_workers",
    "local_solver",
    "worker_pool",
    "progress_bar",
    "speed_grid",
    "sweep",
]

#: Speeds per task. A cold equilibrium costs no more than a continued one
#: (22 against 25 ms on rotor4-soft at 4.45 Hz), so small tasks lose nothing
#: and balance the workers: the fan of rotor4-soft took 9.3 s with 2, 11.0 s
#: with 6, whose last task ran alone for 0.9 s.
_CHUNK = 2


def default_workers() -> int:
    """Worker processes for sweeps: the cores this process may use."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:  # pragma: no cover
        return max(1, os.cpu_count() or 1)


@dataclass(frozen=True)
class FailedSpeed:
    """A sweep speed whose equilibrium or eigen-solution failed.

    Attributes
    ----------
    speed_hz : float
        Rotor speed [Hz].
    error : str
        One-line reason.
    """

    speed_hz: float
    error: str


#: Models compiled in this (worker) process, by MJCF text: a sweep sends its
#: speeds in chunks, and compiling the 4 x 32 rotor costs 0.15 s a chunk.
_MODELS: dict[str, mujoco.MjModel] = {}


def _model(xml: str) -> mujoco.MjModel:
    if xml not in _MODELS:
        _MODELS.clear()  # one model at a time: sweeps do not interleave models
        _MODELS[xml] = load_model(xml)
    return _MODELS[xml]


def share_model(xml: str, model: mujoco.MjModel) -> None:
    """Hand workers forked after this call ``model``, compiled from ``xml``, ready.

    Each worker would otherwise compile the text again (0.17 s for the
    4 x 32 rotor, at the start of its first task).
    """
    _MODELS.clear()
    _MODELS[xml] = model


def _chunk(args: tuple[str, list[float], int]) -> list[Modes | FailedSpeed] | SweepError:
    xml, speeds, n_modes = args
    # Whatever goes wrong comes back as a value, never as an exception: an
    # exception the parent cannot unpickle kills the pool's result thread and
    # leaves the parent waiting for ever.
    try:
        model = _model(xml)
        # One BLAS thread per worker: multi-threaded OpenBLAS on a loaded
        # machine is up to 15x slower on these eigen-solves (measured, 2 cores).
        with one_blas_thread():
            return _walk(model, speeds, n_modes)
    except SweepError as exc:
        return SweepError(str(exc))
    except BaseException as exc:  # noqa: BLE001 - reported to the parent as one line
        return SweepError(f"sweep worker failed at {speeds[0]:g}-{speeds[-1]:g} Hz: "
                          f"{type(exc).__name__}: {_one_line(exc)}")


def _one_line(exc: BaseException) -> str:
    text = str(exc).strip().splitlines()
    return text[0] if text else repr(exc)


def _walk(model: mujoco.MjModel, speeds: Sequence[float], n_modes: int
          ) -> list[Modes | FailedSpeed]:
    out: list[Modes | FailedSpeed] = []
    guess = jac = None
    for n in speeds:
        try:
            t0 = time.perf_counter()
            eq = equilibrium(model, n, qpos_guess=guess, accel_jacobian=jac)
            t1 = time.perf_counter()
            lin = linearise(model, eq)
            t2 = time.perf_counter()
            m = modes(lin, n_modes)
            t3 = time.perf_counter()
        except AnalysisError as exc:
            # Flagged, not fatal: the other speeds are still computed, and the
            # next one starts cold rather than from a state that failed.
            out.append(FailedSpeed(float(n), _one_line(exc)))
            guess = jac = None
            continue
        except Exception as exc:
            raise SweepError(f"at {n:g} Hz: {type(exc).__name__}: {_one_line(exc)}") from exc
        # Phase timings [s] for the benchmarks (not part of the results' identity).
        out.append(replace(m, timing=Timing(equilibrium=t1 - t0, linearise=t2 - t1,
                                            eigen=t3 - t2)))
        guess, jac = eq.qpos, lin.accel_jacobian()
    return out


def local_solver(xml: str, n_modes: int) -> Callable[[list[float]], list[Modes | FailedSpeed]]:
    """``solve(speeds) -> list[Modes | FailedSpeed]`` in this process, model compiled once.

    For the few extra speeds of refinements (tracking, resonances), where a
    process pool would cost more than it saves.
    """
    model = load_model(xml)

    def solve(speeds: list[float]) -> list[Modes | FailedSpeed]:
        with one_blas_thread():
            return _walk(model, speeds, n_modes)

    return solve


def worker_pool(workers: int) -> ProcessPoolExecutor:
    """Worker processes for :func:`sweep` (forked on Linux).

    concurrent.futures, not multiprocessing.Pool: a worker that dies (or
    whose result cannot be unpickled) raises in the caller instead of hanging.
    """
    ctx = mp.get_context("fork") if sys.platform.startswith("linux") else mp.get_context()
    return ProcessPoolExecutor(max(1, workers), mp_context=ctx)


def start_workers(pool: ProcessPoolExecutor) -> None:
    """Start all of ``pool``'s processes now, not at its first task.

    With the fork start method every worker is forked at the first
    submission and none later, so after this call threads of the parent are
    safe (no child inherits a lock one of them holds).
    """
    try:
        pool.submit(int).result()
    except BrokenProcessPool as exc:
        raise SweepError(f"sweep worker died: {_one_line(exc)}") from None


def import_in_background(name: str) -> threading.Thread:
    """Import module ``name`` in a daemon thread (after :func:`start_workers`)."""
    thread = threading.Thread(target=importlib.import_module, args=(name,), daemon=True,
                              name=f"import {name}")
    thread.start()
    return thread


def sweep(
    model: mujoco.MjModel | str,
    speeds_hz: Sequence[float],
    *,
    n_modes: int = 20,
    workers: int | None = None,
    progress: bool = False,
    pool: ProcessPoolExecutor | None = None,
    chunk: int | None = None,
) -> list[Modes | FailedSpeed]:
    """Modes at each rotor speed.

    Parameters
    ----------
    model : mujoco.MjModel or str
        The rotor model, or its MJCF text (needed for parallel workers; a
        model is run in this process only).
    speeds_hz : sequence of float
        Rotor speeds [Hz], any order.
    n_modes : int
        Modes kept per speed.
    workers : int, optional
        Processes (default: the cores available); 1 runs in this process.
    progress : bool
        Draw a progress bar on stderr.
    pool : concurrent.futures.ProcessPoolExecutor, optional
        Worker processes to use (and leave running) instead of a pool made
        for this call; ``model`` must then be MJCF text.
    chunk : int, optional
        Speeds per task (default 2: a worker walks them in order, each from
        the previous one's equilibrium).

    Returns
    -------
    list of Modes or FailedSpeed
        One per speed, in the order given; a :class:`FailedSpeed` where the
        equilibrium or the eigen-solution failed. Any other failure raises
        :class:`~rotorsim.errors.SweepError` naming the speed, and stops the
        workers.
    """
    speeds = [float(s) for s in speeds_hz]
    if not speeds:
        return []
    size = _CHUNK if chunk is None else max(1, int(chunk))
    chunks = [speeds[i:i + size] for i in range(0, len(speeds), size)]
    update = progress_bar(len(speeds), "modes") if progress else None
    results: list[Modes | FailedSpeed] = []
    workers = default_workers() if workers is None else workers
    if isinstance(model, str) and (pool is not None or (workers > 1 and len(chunks) > 1)):
        own = pool is None
        if pool is None:
            pool = worker_pool(min(workers, len(chunks)))
        try:
            for part in pool.map(_chunk, [(model, c, n_modes) for c in chunks]):
                if isinstance(part, SweepError):
                    raise part
                results.extend(part)
                if update:
                    update(len(results))
        except BrokenProcessPool as exc:
            raise SweepError(f"sweep worker died: {_one_line(exc)}") from None
        finally:
            if own:
                pool.shutdown(wait=False, cancel_futures=True)
        return results
    compiled = load_model(model) if isinstance(model, str) else model
    with one_blas_thread():
        for c in chunks:
            results.extend(_walk(compiled, c, n_modes))
            if update:
                update(len(results))
    return results


def speed_grid(start: float, stop: float, step: float) -> np.ndarray:
    """Speeds start, start+step, ... up to and including stop (to 1e-9 step)."""
    if not (step > 0):
        raise ValueError(f"speed step must be positive, got {step!r}")
    if stop < start:
        raise ValueError(f"speed range must not be reversed, got {start}:{stop}")
    if start < 0:
        raise ValueError(f"speeds must be non-negative, got start {start}")
    n = int(np.floor((stop - start) / step + 1e-9)) + 1
    return np.round(start + step * np.arange(n), 12)
