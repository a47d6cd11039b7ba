"""The one progress bar of rotorsim: a single line on stderr, redrawn in place.

Used by the speed sweeps (``done / total`` speeds) and by the time
simulation (simulated time against the run's length, with the rate). Only
the standard library: every layer may use it without loading anything.
"""

from __future__ import annotations

import sys
import time
from collections.abc import Callable
from typing import TextIO

__all__ = ["ProgressBar", "progress_bar", "time_bar"]

#: Width of the bar in characters.
WIDTH = 30

#: ``describe(done, total, elapsed_s)``: the text after the bar.
Describe = Callable[[float, float, float], str]


def _count(done: float, total: float, elapsed_s: float) -> str:
    return f"{done}/{total}"


class ProgressBar:
    """A one-line progress bar: ``\\r[LABEL ][#####     ] TEXT``.

    Parameters
    ----------
    total : float
        Amount of work at 100 % (speeds, simulated seconds, ...); 0 or less
        draws a full bar.
    label : str
        Written before the bar.
    describe : callable, optional
        ``describe(done, total, elapsed_s)`` -> the text after the bar
        (elapsed wall time in seconds); default ``"done/total"``.
    min_interval_s : float
        Fewest wall seconds between two redraws by :meth:`update` [s]: a
        bar updated every time step must not cost more than the step.
    enabled : bool
        False: draw nothing (callers need not branch on it).
    stream : file, optional
        Where to draw; default ``sys.stderr`` at the time of each write.
    """

    def __init__(self, total: float, label: str = "", *, describe: Describe | None = None,
                 min_interval_s: float = 0.0, enabled: bool = True,
                 stream: TextIO | None = None) -> None:
        self.total, self.label, self.enabled = total, label, enabled
        self.describe = describe or _count
        self.min_interval_s = min_interval_s
        self.stream = stream
        self.start = self._last = time.perf_counter()

    def update(self, done: float, *, force: bool = False) -> None:
        """Redraw at ``done``, unless drawn less than ``min_interval_s`` ago."""
        now = time.perf_counter()
        if not self.enabled or (now - self._last < self.min_interval_s and not force):
            return
        self._last = now
        frac = min(done / self.total, 1.0) if self.total > 0 else 1.0
        bar = "#" * int(WIDTH * frac)
        head = f"{self.label} " if self.label else ""
        out = self.stream or sys.stderr
        out.write(f"\r{head}[{bar:<{WIDTH}}] {self.describe(done, self.total, now - self.start)}")
        out.flush()

    def close(self, done: float) -> None:
        """Draw the final state and end the line."""
        if self.enabled:
            self.update(done, force=True)
            out = self.stream or sys.stderr
            out.write("\n")
            out.flush()


def progress_bar(total: int, label: str = "") -> Callable[[int], None]:
    """A counting bar drawn on every call; returns ``update(done)``.

    The line is ended once ``done`` reaches ``total``.

    Parameters
    ----------
    total : int
        Number of items.
    label : str
        Written before the bar.
    """
    bar = ProgressBar(total, label)

    def update(done: int) -> None:
        if done >= total:
            bar.close(done)
        else:
            bar.update(done)

    return update


def time_bar(total_s: float, enabled: bool = True) -> ProgressBar:
    """A time simulation's bar: simulated time [s] against the run's length, and the rate.

    Both times to the ms: the length is whole steps (0.999988 s for a 1 s
    run), and "t = 1.000 / 0.999988 s" read as a run cut short.

    Parameters
    ----------
    total_s : float
        Simulated length of the run [s].
    enabled : bool
        False: draw nothing.
    """

    def describe(t: float, total: float, elapsed_s: float) -> str:
        frac = min(t / total, 1.0) if total > 0 else 1.0
        rate = t / elapsed_s if elapsed_s > 0 else 0.0
        return f"{100 * frac:5.1f}%  t = {t:.3f} / {total:.3f} s  {rate:.3g} sim-s/s "

    # At most five redraws a second: one per sample costs more than a small model's sample.
    return ProgressBar(total_s, describe=describe, min_interval_s=0.2, enabled=enabled)
