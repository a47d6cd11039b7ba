"""Simulation speed with and without MCAP logging: simulated seconds per wall second.

Usage::

    python bench/bench_sim.py                 # full model 0.05 s, demo model 30 s
    python bench/bench_sim.py --full-span 0.02 --demo-span 5

Rows: rotor4-soft with 32 bodies and all DOFs (RK4 and semi-implicit Euler
at dt = sim_timestep = 0.5 / omega_max, a short span only; ``model="full"``),
``simulate``'s default model of it (20 lag bodies per blade, RK4 at
1 / omega_max: ``rotorsim.sim.discretisation``), and the reduced demo model
(4 bodies, flap + lag, RK4) used by tests/test_sim.py, each
without a log, with the default log (a sample every ~20 ms, /tf at 25 Hz)
and with a denser (32-body Euler: every 41 steps, ~0.5 ms) or sparser
(default and demo: every 5 steps) log. The overhead column
is wall(log) / wall(no log) - 1; the target is at most 20 %.
"""

from __future__ import annotations

import argparse
import tempfile
from pathlib import Path

from rotorsim import load_case
from rotorsim.sim import simulate
from rotorsim.spec import RotorSpec


def _run(rotor: RotorSpec | str, span: float, integrator: str, out: Path | None,
         log_every: int | None, repeat: int) -> tuple[float, float, int, float]:
    """Best wall time [s] of ``repeat`` runs; also sim span [s], log_every, dt [s].

    ``rotor`` "default": rotor4-soft as ``simulate`` integrates it by default.
    """
    best = None
    model = "reduced" if rotor == "default" else "full"
    spec = load_case("rotor4-soft") if isinstance(rotor, str) else rotor
    for _ in range(repeat):
        res = simulate(spec, 5.0, span, spinup_s=0.4 * span, hold_s=0.1 * span,
                       perturb="hub:1", integrator=integrator, out=out, log_every=log_every,
                       model=model, linear=False)
        best = res if best is None or res.wall_s < best.wall_s else best
    assert best is not None
    return best.wall_s, best.steps * best.dt, best.log_every, best.dt


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--full-span", type=float, default=0.05,
                        help="simulated time of the 32-body runs [s] (default 0.05)")
    parser.add_argument("--demo-span", type=float, default=30.0,
                        help="simulated time of the demo runs [s] (default 30)")
    parser.add_argument("--default-span", type=float, default=3.0,
                        help="simulated time of the default-model runs [s] (default 3)")
    parser.add_argument("--repeat", type=int, default=3,
                        help="runs per row, the fastest kept (default 3)")
    args = parser.parse_args()

    full = load_case("rotor4-soft")
    demo = full.with_bodies(4).with_dofs(("flap", "lag"))
    cases = [
        ("rotor4-soft 4x32 all DOFs", full, "rk4", args.full_span, args.repeat, [None, 405]),
        ("rotor4-soft 4x32 all DOFs", full, "euler", args.full_span, args.repeat, [None, 41]),
        ("default 4x20 lag", "default", "rk4", args.default_span, args.repeat, [None, 5]),
        ("demo 4x4 flap+lag", demo, "rk4", args.demo_span, args.repeat, [None, 5]),
    ]
    head = (f"{'model':<26} {'integrator':<10} {'dt [s]':>9} {'log every':>14} "
            f"{'sim [s]':>8} {'wall [s]':>9} {'sim-s/wall-s':>13} {'overhead':>9}")
    print(head)
    print("-" * len(head))
    with tempfile.TemporaryDirectory() as tmp:
        for label, rotor, integ, span, repeat, log_rates in cases:
            # Interleave the runs with and without a log (best of each), so
            # that drifts of the machine's speed hit both alike.
            variants = [("base", None, None)] + [
                (f"log{i}", Path(tmp) / "bench.mcap", every) for i, every in enumerate(log_rates)]
            best: dict = {}
            for _ in range(repeat):
                for key, out, every in variants:
                    r = _run(rotor, span, integ, out, every, 1)
                    if key not in best or r[0] < best[key][0]:
                        best[key] = r
            base, sim, _, dt = best["base"]
            print(f"{label:<26} {integ:<10} {dt:>9.3g} {'no log':>14} {sim:>8.3g} "
                  f"{base:>9.3f} {sim / base:>13.4g} {'':>9}")
            for i in range(len(log_rates)):
                wall, sim, n, dt = best[f"log{i}"]
                interval = f"{n} ({1e3 * n * dt:.3g} ms)"
                print(f"{label:<26} {integ:<10} {dt:>9.3g} {interval:>14} {sim:>8.3g} "
                      f"{wall:>9.3f} {sim / wall:>13.4g} {100 * (wall / base - 1):>8.1f}%")

if __name__ == "__main__":
    main()
