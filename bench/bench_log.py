"""Cost of MCAP logging per sample against the simulation's own cost per sample.

Usage::

    python bench/bench_log.py                  # simulate's default, 4, 8, 16 flap + lag; 10 s
    python bench/bench_log.py --span 20 --repeat 5

For rotor4-soft as ``simulate`` integrates it by default (the reduced chain
of ``rotorsim.sim.discretisation``: 20 lag bodies per blade, RK4 at
1 / omega_max) and reduced to 4, 8 and 16 flap + lag bodies per blade (RK4
at the default step; default sampling: ~20 ms, ``/tf`` at <= 25 Hz), one run
without a log gives the simulation's wall time per sample; the states it
sampled are then written again through :class:`rotorsim.sim.LogWriter`
exactly as :func:`rotorsim.sim.simulate` writes them (``/tf`` poses from
``Probe.transforms`` included, ``mj_kinematics`` excluded: a run does it
with or without a log), which gives the logging time per sample on real
numbers. Best of ``--repeat``. Timing the writer alone is used because the
difference of two whole runs is lost in the noise of a shared machine; the
last column gives it anyway (wall(log) - wall(no log), per sample). The
target is log / sim <= 10 % at the default rate.
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

import mujoco

from rotorsim import load_case
from rotorsim.build import to_xml
from rotorsim.sim import SimResult, simulate
from rotorsim.sim.discretisation import sim_discretisation
from rotorsim.sim.probe import Probe
from rotorsim.sim.simulate import _open_log, _plan
from rotorsim.spec import RotorSpec

SPEED_HZ = 5.0


def _run(rotor: RotorSpec, span: float, out: Path | None) -> SimResult:
    # model="full": the rotor as given (the default one is already reduced).
    return simulate(rotor, SPEED_HZ, span, spinup_s=0.2 * span, hold_s=0.05 * span,
                    perturb="hub:1", out=out, model="full", linear=False,
                    dt=_dt(rotor))


def _dt(rotor: RotorSpec) -> float | None:
    """simulate's default step for the default model, None (the usual default) otherwise."""
    d = sim_discretisation(load_case("rotor4-soft"))
    return d.dt_s if rotor == d.rotor else None


def _log_us(rotor: RotorSpec, res: SimResult, span: float, out: Path) -> float:
    """us per sample of writing ``res``'s samples as ``simulate`` does (writer closed)."""
    plan = _plan(rotor, SPEED_HZ, span, 0.2 * span, 0.05 * span, "hub:1", _dt(rotor), "rk4",
                 None, None, 1.0, 1.0)
    xml = to_xml(rotor)
    model = mujoco.MjModel.from_xml_string(xml)
    probe = Probe(model, rotor)
    data = mujoco.MjData(model)
    writer = _open_log(out, rotor, plan, xml, model, probe, 256 * 1024)
    busy = 0.0
    for k in range(res.time.size):
        data.qpos[:], data.qvel[:] = res.qpos[k], res.qvel[k]
        mujoco.mj_kinematics(model, data)
        t0 = time.perf_counter()
        tf = probe.transforms(data) if k % plan.tf_every == 0 else None
        writer.sample(round(res.time[k] * 1e9), res.qpos[k], res.qvel[k], res.hub[k],
                      res.tip[k], tf)
        busy += time.perf_counter() - t0
    t0 = time.perf_counter()
    writer.close({"status": "ok"})
    return 1e6 * (busy + time.perf_counter() - t0) / res.time.size


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--span", type=float, default=10.0, help="simulated time per run [s]")
    parser.add_argument("--repeat", type=int, default=3, help="runs per variant, best kept")
    parser.add_argument("--bodies", default="4,8,16",
                        help="flap + lag bodies per blade, comma-separated (after the default)")
    args = parser.parse_args()
    base = load_case("rotor4-soft")
    head = (f"{'model':<28} {'samples':>8} {'sim us/sample':>14} {'log us/sample':>14} "
            f"{'log/sim':>8} {'whole-run diff us':>18}")
    print(head)
    print("-" * len(head))
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "bench.mcap"
        rows = [("default: 4x20 lag, 1/w", sim_discretisation(base).rotor)] + [
            (f"rotor4-soft 4x{b} flap+lag", base.with_bodies(b).with_dofs(("flap", "lag")))
            for b in (int(x) for x in args.bodies.split(",") if x)]
        for label, rotor in rows:
            sim = logged = log = float("inf")
            res = None
            for _ in range(args.repeat):
                r = _run(rotor, args.span, None)
                if r.wall_s < sim:
                    sim, res = r.wall_s, r
                logged = min(logged, _run(rotor, args.span, out).wall_s)
            assert res is not None
            for _ in range(args.repeat):
                log = min(log, _log_us(rotor, res, args.span, out))
            n = res.time.size
            sim_us = 1e6 * sim / n
            print(f"{label:<28} {n:>8} {sim_us:>14.1f} {log:>14.1f} "
                  f"{100 * log / sim_us:>7.1f}% {1e6 * (logged - sim) / n:>18.1f}")


if __name__ == "__main__":
    main()
