"""Robustness sweep: every fan and modes call of the README's soft rotor must finish.

Runs ``fan rotor4-soft --speeds 0:5.5:0.1 --modes M`` for M = 10 ... 40 and
``modes rotor4-soft`` at every speed 0:0.1:5.5 for 10 ... 40 modes (through
the sweep, one model), and prints a table: wall time, solver fallbacks,
failed speeds, and whether the unstable 1K branch is present at 5 Hz.

    python bench/bench_robust.py [--m 10:40] [--workers 2] [--skip-modes]
"""

from __future__ import annotations

import argparse
import time

import numpy as np

import rotorsim
from rotorsim.analysis.fan import fan
from rotorsim.analysis.sweep import FailedSpeed, speed_grid, sweep
from rotorsim.build import to_xml


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--m", default="10:40", help="mode counts A:B (inclusive)")
    p.add_argument("--workers", type=int, default=2)
    p.add_argument("--skip-modes", action="store_true", help="fans only")
    args = p.parse_args()
    lo, hi = (int(x) for x in args.m.split(":"))
    rotor = rotorsim.load_case("rotor4-soft")
    speeds = speed_grid(0.0, 5.5, 0.1)
    i5 = int(np.argmin(np.abs(speeds - 5.0)))
    print(f"{'M':>3} {'fan [s]':>8} {'branches':>8} {'unstable 1K at 5 Hz':<22} "
          f"{'modes [s]':>9} {'fallbacks':>9} {'failed':>6}")
    for m in range(lo, hi + 1):
        t0 = time.perf_counter()
        d = fan(rotor, speeds, n_modes=m, workers=args.workers)
        t_fan = time.perf_counter() - t0
        j5 = int(np.argmin(np.abs(d.speeds_hz - 5.0)))
        unst = [b.name for b in d.branches
                if b.nodal_diameter == 1 and b.growth_rate_per_s[j5] > 1e-4]
        t_modes, fallbacks, failed = 0.0, 0, len(d.failed)
        if not args.skip_modes:
            t0 = time.perf_counter()
            res = sweep(to_xml(rotor), speeds, n_modes=m, workers=args.workers)
            t_modes = time.perf_counter() - t0
            failed += sum(isinstance(r, FailedSpeed) for r in res)
            fallbacks = sum(1 for r in res if not isinstance(r, FailedSpeed)
                            and r.solver == "dense" and r.solver_notes)
            assert all(len(r) == m for r in res if not isinstance(r, FailedSpeed))
        print(f"{m:>3} {t_fan:>8.1f} {len(d.branches):>8} {(unst[0] if unst else 'MISSING'):<22} "
              f"{t_modes:>9.1f} {fallbacks:>9} {failed:>6}  (5 Hz is speed {speeds[i5]:g})",
              flush=True)


if __name__ == "__main__":
    main()
