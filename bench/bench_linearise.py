"""Per-speed cost of the core pipeline: equilibrium, linearisation, eigen-solve.

Prints, for the Princeton blade at 32/64/128 bodies and a 4 x 32-body rotor
from the same builder, the median wall time [ms] per rotor speed of each
phase and the ratio of the linearisation's time to the time of the 2 nv + 1
model evaluations (mj_step) that a one-sided difference needs -- the floor
of any finite-difference linearisation, measured in the same run -- and the
time of the ``analytic_vel`` linearisation (analytic velocity derivatives,
differences in q only, the default) against the ``transition`` one, timed
alternately in the same run, with its largest relative frequency change.
A last table gives the per-speed cost (equilibrium, linearisation, 20 modes)
of the 4 x 32 rotor over the 32-body blade (target <= 4), timed in turn in
one loop, with the cyclic symmetry (default: blade 0 differenced on its
one-blade companion, solved per nodal diameter) and without it
(``cyclic=False``).

    python bench/bench_linearise.py [--repeat N]
"""

from __future__ import annotations

import argparse
import statistics
import time

import mujoco
import numpy as np
import threadpoolctl

from rotorsim import build_model, equilibrium, linearise, modes
from rotorsim.analysis.linearise import LINEARISE_DT
from rotorsim.examples import princeton_blade, princeton_rotor

SPEED_HZ = 6.0


def _median(f, repeat: int) -> tuple[float, object]:
    times, out = [], None
    for _ in range(repeat):
        t = time.perf_counter()
        out = f()
        times.append(time.perf_counter() - t)
    return statistics.median(times), out


def bench(name: str, rotor, repeat: int) -> dict:
    model = build_model(rotor)
    t_eq, eq = _median(lambda: equilibrium(model, SPEED_HZ), repeat)
    t_lin, lin = _median(lambda: linearise(model, eq), repeat)
    t_eig, _ = _median(lambda: modes(lin, 20), repeat)
    # Old and new alternately, so that load on the shared cores hits both.
    t_old, t_new, fast = [], [], None
    for _ in range(repeat):
        t_old.append(_median(lambda: linearise(model, eq, linearisation="transition"), 1)[0])
        t, fast = _median(lambda: linearise(model, eq, linearisation="analytic_vel"), 1)
        t_new.append(t)
    f_old = modes(linearise(model, eq, linearisation="transition"), 20).frequencies_hz
    f_new = modes(fast, 20).frequencies_hz
    d_freq = float(np.max(np.abs(f_new - f_old) / f_old))

    # The floor: 2 nv + 1 Euler steps from the equilibrium state.
    saved = (model.opt.timestep, model.opt.integrator)
    model.opt.timestep, model.opt.integrator = LINEARISE_DT, mujoco.mjtIntegrator.mjINT_EULER
    data = mujoco.MjData(model)
    n_eval = 2 * model.nv + 1

    def evals() -> None:
        for _ in range(n_eval):
            data.qpos[:], data.qvel[:] = eq.qpos, eq.qvel
            mujoco.mj_step(model, data)

    t_evals, _ = _median(evals, repeat)
    model.opt.timestep, model.opt.integrator = saved
    return {"case": name, "nv": model.nv, "eq": t_eq, "lin": t_lin,
            "eig": t_eig,
            "total": t_eq + t_lin + t_eig, "evals": t_evals, "ratio": t_lin / t_evals,
            "old": statistics.median(t_old), "new": statistics.median(t_new),
            "speedup": statistics.median(t_new) / statistics.median(t_old), "d_freq": d_freq}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--threads", type=int, default=1, help="BLAS threads (default 1)")
    args = parser.parse_args()
    cases = [(f"princeton-blade x{n}", princeton_blade(n_bodies=n), args.repeat)
             for n in (32, 64, 128)]
    cases.append(("rotor 4 x 32 (stiff hub)", princeton_rotor(), max(1, args.repeat // 2)))
    print(f"rotor speed {SPEED_HZ} Hz, median of {args.repeat} runs, BLAS threads {args.threads}")
    head = (f"{'case':<26} {'nv':>5} {'equil ms':>9} {'linear ms':>10} {'eigen ms':>9} "
            f"{'total ms':>9} {'2nv+1 evals ms':>15} {'lin/evals':>10}")
    print(head)
    print("-" * len(head))
    rows = []
    with threadpoolctl.threadpool_limits(args.threads):
        for name, rotor, rep in cases:
            r = bench(name, rotor, rep)
            rows.append(r)
            print(f"{r['case']:<26} {r['nv']:>5} {1e3 * r['eq']:>9.1f} {1e3 * r['lin']:>10.1f} "
                  f"{1e3 * r['eig']:>9.1f} {1e3 * r['total']:>9.1f} {1e3 * r['evals']:>15.1f} "
                  f"{r['ratio']:>10.2f}")
    print()
    head = (f"{'case':<26} {'transition ms':>14} {'analytic_vel ms':>16} {'new/old':>8} "
            f"{'max |df|/f':>11}")
    print(head)
    print("-" * len(head))
    for r in rows:
        print(f"{r['case']:<26} {1e3 * r['old']:>14.1f} {1e3 * r['new']:>16.1f} "
              f"{r['speedup']:>8.2f} {r['d_freq']:>11.1e}")
    print("target: total <= 50 ms per speed for 32 bodies; lin/evals ~2 means centred "
          "differences (4 nv + 1 evaluations) at the cost of plain model evaluations")
    print()
    # The ratio from one interleaved loop, blade and rotor in turn, so that
    # the shared cores' drifting load hits both; then the rotor without the
    # symmetry against the blade, likewise.
    models = [build_model(princeton_blade(n_bodies=32)), build_model(princeton_rotor())]
    t_blade, t_rotor, t_blade2, t_full = [], [], [], []
    with threadpoolctl.threadpool_limits(args.threads):
        for _ in range(max(3, 3 * args.repeat)):
            t_blade.append(_median(lambda: _per_speed(models[0]), 1)[0])
            t_rotor.append(_median(lambda: _per_speed(models[1]), 1)[0])
        for _ in range(max(3, args.repeat)):
            t_blade2.append(_median(lambda: _per_speed(models[0]), 1)[0])
            t_full.append(_median(lambda: _per_speed(models[1], cyclic=False), 1)[0])
    blade, rotor = statistics.median(t_blade), statistics.median(t_rotor)
    full = statistics.median(t_full)
    full_ratio = full / statistics.median(t_blade2)
    pairs = sorted(r / b for r, b in zip(t_rotor, t_blade, strict=True))
    print(f"per speed, defaults (median of {len(t_blade)} interleaved runs; rotor/blade of "
          f"the pairs: {pairs[0]:.2f} ... {pairs[-1]:.2f})")
    print(f"{'':<34} {'ms':>8} {'/ 32-body blade':>16}")
    print(f"{'32-body blade':<34} {1e3 * blade:>8.1f} {1.0:>16.2f}")
    print(f"{'4 x 32 rotor, cyclic (default)':<34} {1e3 * rotor:>8.1f} {rotor / blade:>16.2f}")
    print(f"{'4 x 32 rotor, cyclic=False':<34} {1e3 * full:>8.1f} {full_ratio:>16.2f}")
    print("target: the rotor <= 4x the blade")


def _per_speed(model: mujoco.MjModel, cyclic: bool | None = None) -> None:
    """Equilibrium, linearisation and 20 modes at SPEED_HZ: what a fan does per speed."""
    modes(linearise(model, equilibrium(model, SPEED_HZ), cyclic=cyclic), 20)


if __name__ == "__main__":
    main()
