"""Wall time of a fan diagram, split into linearisation, eigen-solve and tracking.

The case of the issue: rotor4-soft (4 x 32 bodies), 0-5.5 Hz in 0.1 Hz steps,
the lowest 40 modes, on all cores. Also run with one worker in the same
process as the baseline, so the parallel speed-up is a ratio measured here.

    python bench/bench_fan.py [--bodies N] [--modes M] [--skip-serial]
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from rotorsim import load_case
from rotorsim.analysis.fan import fan
from rotorsim.analysis.sweep import default_workers


def run(rotor, speeds, n_modes: int, workers: int) -> dict:
    t = time.perf_counter()
    diagram = fan(rotor, speeds, n_modes=n_modes, workers=workers)
    wall = time.perf_counter() - t
    timing = [m.timing for m in diagram.modes if m.timing is not None]
    eq = sum(x.equilibrium for x in timing)
    lin = sum(x.linearise for x in timing)
    eig = sum(x.eigen for x in timing)
    # Compute time is spread over the workers; what is left of the wall
    # time is start-up, transfer and the tracking (done in this process).
    t0 = time.perf_counter()
    from rotorsim.analysis.track import track

    track(diagram.case, diagram.speeds_hz, list(diagram.modes), n_modes=n_modes)
    t_track = time.perf_counter() - t0
    return {"workers": workers, "wall": wall, "speeds": len(diagram.speeds_hz),
            "equilibrium": eq, "linearise": lin, "eigen": eig, "track": t_track,
            "unstable": sum(int(b.growth_rate_per_s.max() > 1e-4) for b in diagram.branches)}


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--bodies", type=int, default=32)
    p.add_argument("--modes", type=int, default=40)
    p.add_argument("--skip-serial", action="store_true", help="no one-worker baseline")
    args = p.parse_args()
    rotor = load_case("rotor4-soft").with_bodies(args.bodies)
    speeds = np.round(np.arange(0.0, 5.5 + 1e-9, 0.1), 6)
    rows = [run(rotor, speeds, args.modes, default_workers())]
    if not args.skip_serial:
        rows.append(run(rotor, speeds, args.modes, 1))
    print(f"rotor4-soft, 4 x {args.bodies} bodies, {len(speeds)} speeds 0-5.5 Hz, "
          f"{args.modes} modes")
    head = (f"{'workers':>7} {'speeds':>7} {'wall s':>8} {'equil s':>8} {'linear s':>9} "
            f"{'eigen s':>8} {'track s':>8} {'unstable':>9}")
    print(head)
    print("-" * len(head))
    for r in rows:
        print(f"{r['workers']:>7} {r['speeds']:>7} {r['wall']:>8.1f} {r['equilibrium']:>8.1f} "
              f"{r['linearise']:>9.1f} {r['eigen']:>8.1f} {r['track']:>8.2f} {r['unstable']:>9}")
    if len(rows) > 1:
        print(f"parallel speed-up: {rows[1]['wall'] / rows[0]['wall']:.2f}x "
              f"on {rows[0]['workers']} workers")
    print("phase columns are compute seconds summed over workers; target: wall <= 60 s")


if __name__ == "__main__":
    main()
