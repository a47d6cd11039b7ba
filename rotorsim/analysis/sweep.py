"""Speed sweeps: modes at many rotor speeds, in parallel, warm-started.

Each worker process rebuilds the model from its MJCF and walks a fixed
chunk of consecutive speeds, warm-starting every equilibrium from the
previous speed's state and Jacobian. Chunks have a fixed size, so results
do not depend on the number of workers.
"""

from __future__ import annotations

import multiprocessing as mp
import os
import sys
import time
from collections.abc import Callable, Sequence

import mujoco
import numpy as np

from rotorsim.analysis.equilibrium import equilibrium
from rotorsim.analysis.linearise import linearise
from rotorsim.analysis.modal import Modes, modes
from rotorsim.blas import one_blas_thread

__all__ = ["default_workers", "local_solver", "progress_bar", "speed_grid", "sweep"]

_CHUNK = 6


def default_workers() -> int:
    """Worker processes for sweeps: the cores this process may use."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:  # pragma: no cover
        return max(1, os.cpu_count() or 1)


def progress_bar(total: int, label: str = "") -> Callable[[int], None]:
    """A minimal stderr progress bar; returns ``update(done)``."""
    width = 30

    def update(done: int) -> None:
        frac = done / total if total else 1.0
        bar = "#" * int(width * frac)
        sys.stderr.write(f"\r{label} [{bar:<{width}}] {done}/{total}")
        if done >= total:
            sys.stderr.write("\n")
        sys.stderr.flush()

    return update


def _chunk(args: tuple[str, list[float], int]) -> list[Modes]:
    xml, speeds, n_modes = args
    model = mujoco.MjModel.from_xml_string(xml)
    # One BLAS thread per worker: multi-threaded OpenBLAS on a loaded
    # machine is up to 15x slower on these eigen-solves (measured, 2 cores).
    with one_blas_thread():
        return _walk(model, speeds, n_modes)


def _walk(model: mujoco.MjModel, speeds: Sequence[float], n_modes: int) -> list[Modes]:
    out = []
    guess = jac = None
    for n in speeds:
        t0 = time.perf_counter()
        eq = equilibrium(model, n, qpos_guess=guess, accel_jacobian=jac)
        t1 = time.perf_counter()
        lin = linearise(model, eq)
        t2 = time.perf_counter()
        m = modes(lin, n_modes)
        t3 = time.perf_counter()
        # Phase timings [s] for the benchmarks (not part of the results' identity).
        m.extra["timing"] = {"equilibrium": t1 - t0, "linearise": t2 - t1, "eigen": t3 - t2}
        out.append(m)
        guess, jac = eq.qpos, lin.accel_jacobian()
    return out


def local_solver(xml: str, n_modes: int) -> Callable[[list[float]], list[Modes]]:
    """``solve(speeds) -> list[Modes]`` in this process, on one model compiled once.

    For the few extra speeds of refinements (tracking, resonances), where a
    process pool would cost more than it saves.
    """
    model = mujoco.MjModel.from_xml_string(xml)

    def solve(speeds: list[float]) -> list[Modes]:
        with one_blas_thread():
            return _walk(model, speeds, n_modes)

    return solve


def sweep(
    model: mujoco.MjModel | str,
    speeds_hz: Sequence[float],
    *,
    n_modes: int = 20,
    workers: int | None = None,
    progress: bool = False,
) -> list[Modes]:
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

    Returns
    -------
    list of Modes
        One per speed, in the order given.
    """
    speeds = [float(s) for s in speeds_hz]
    if not speeds:
        return []
    chunks = [speeds[i:i + _CHUNK] for i in range(0, len(speeds), _CHUNK)]
    update = progress_bar(len(speeds), "modes") if progress else None
    results: list[Modes] = []
    workers = default_workers() if workers is None else workers
    if isinstance(model, str) and workers > 1 and len(chunks) > 1:
        ctx = mp.get_context("fork") if sys.platform.startswith("linux") else mp.get_context()
        with ctx.Pool(min(workers, len(chunks))) as pool:
            for part in pool.imap(_chunk, [(model, c, n_modes) for c in chunks]):
                results.extend(part)
                if update:
                    update(len(results))
        return results
    compiled = mujoco.MjModel.from_xml_string(model) if isinstance(model, str) else model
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
