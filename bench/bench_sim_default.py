"""Which discretisation should ``simulate`` use by default? Linear accuracy against cost.

Usage::

    python bench/bench_sim_default.py            # all candidates, the 32-body onset too (~5 min)
    python bench/bench_sim_default.py --quick    # 32-body onset/growth taken as cited

For rotor4-soft reduced to each candidate chain (bodies per blade, blade
DOFs, RK4 step as a multiple of 1 / omega_max), one line with:

- ``onset``: the linear ground-resonance onset [Hz] from rotorsim's own
  stability analysis (``rotorsim.analysis.stability``, scan 4.3 .. 5.2 Hz,
  edges bisected to 2e-4 Hz) and its error against the 32-body all-DOF
  chain (the target: within 0.5 %);
- ``g(5 Hz)``: the largest linear growth rate at 5 Hz [1/s] (rightmost
  eigenvalue of the whole spectrum) and its error against the 32-body chain
  (target: within 5 %);
- ``|lam|dt``: the largest |eigenvalue| at 5 Hz times the step (RK4 is
  stable on the imaginary axis up to 2.83), and ``RK4 g``: the growth rate
  of the discrete RK4 map at that step, max log|R(lambda dt)| / dt [1/s]
  (what the time simulation itself grows at, linearly);
- ``sim-s/s``: simulated seconds per wall second of ``simulate`` (no log, one
  core, best of ``--repeat``) over a short span at 5 Hz, and the ratio to
  the full model's, measured in the same run.

Ratios come from one run on one machine; nothing here is asserted.
``--quick`` skips the 32-body onset and growth (about 2 min) and uses the
cited 4.4824 Hz and 2.06 1/s.
"""

from __future__ import annotations

import argparse
import math
import time

import numpy as np

from rotorsim import load_case
from rotorsim.analysis.equilibrium import equilibrium
from rotorsim.analysis.linearise import linearise
from rotorsim.analysis.stability import least_stable, stability
from rotorsim.blas import one_blas_thread
from rotorsim.build import omega_max_estimate
from rotorsim.build.rotor import model_of
from rotorsim.sim import simulate
from rotorsim.sim.discretisation import sim_discretisation
from rotorsim.spec import RotorSpec

SPEED_HZ = 5.0
RANGE_HZ = (4.3, 5.2)
#: The 32-body all-DOF chain (issue 12), used by --quick.
CITED_ONSET_HZ, CITED_GROWTH_PER_S = 4.4824, 2.06
ALL = ("axial", "torsion", "flap", "lag")
FL = ("flap", "lag")
#: (label, bodies per blade, DOFs, RK4 step x omega_max).
CANDIDATES: list[tuple[str, int, tuple[str, ...], float]] = [
    ("full (32 all DOFs)", 32, ALL, 0.5),
    ("demo 4 flap+lag", 4, FL, 0.5),
    ("8 flap+lag", 8, FL, 0.5),
    ("16 flap+lag", 16, FL, 0.5),
    ("16 lag", 16, ("lag",), 0.5),
    ("20 flap+lag", 20, FL, 0.5),
    ("20 lag", 20, ("lag",), 0.5),
    ("20 lag, 1/w (default)", 20, ("lag",), 1.0),
    ("20 lag, 1.5/w", 20, ("lag",), 1.5),
    ("24 lag, 1/w", 24, ("lag",), 1.0),
    ("32 lag, 1/w", 32, ("lag",), 1.0),
]


def _rk4(z: np.ndarray) -> np.ndarray:
    """RK4's amplification factor R(z) = 1 + z + z^2/2 + z^3/6 + z^4/24."""
    return 1 + z * (1 + z / 2 * (1 + z / 3 * (1 + z / 4)))


def _linear(rotor: RotorSpec, dt: float, onset: bool) -> dict[str, float]:
    """Onset [Hz] (NaN if not asked), growth at 5 Hz [1/s], |lambda|max dt, RK4 growth [1/s]."""
    model = model_of(rotor)
    with one_blas_thread():
        lin = linearise(model, equilibrium(model, SPEED_HZ))
        g5 = least_stable(lin).real
        lam = np.linalg.eigvals(lin.state_matrix())
        st = stability(model, RANGE_HZ, step_hz=0.15, tol_hz=2e-4) if onset else None
    r = np.abs(_rk4(lam * dt))
    return {"onset": math.nan if st is None or st.onset_hz is None else st.onset_hz,
            "g5": g5, "lamdt": float(np.abs(lam).max() * dt),
            "rk4": float(np.log(r).max() / dt)}


def _speed(rotor: RotorSpec, dt: float, span: float, repeat: int) -> float:
    """Best simulated seconds per wall second over ``span`` [s] at 5 Hz, no log."""
    best = 0.0
    for _ in range(repeat):
        res = simulate(rotor, SPEED_HZ, span, spinup_s=0.4 * span, hold_s=0.1 * span,
                       perturb="hub:1", dt=dt, model="full", linear=False)
        best = max(best, res.sim_per_wall)
    return best


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--span", type=float, default=0.5,
                        help="simulated time of each reduced timing run [s] (default 0.5)")
    parser.add_argument("--full-span", type=float, default=0.04,
                        help="simulated time of the full model's timing run [s] (default 0.04)")
    parser.add_argument("--repeat", type=int, default=2, help="timing runs, best kept")
    parser.add_argument("--quick", action="store_true",
                        help="skip the 32-body linear analysis; use the cited values")
    args = parser.parse_args()
    base = load_case("rotor4-soft")
    chosen = sim_discretisation(base)
    print(f"simulate's default for rotor4-soft: {chosen.describe()}; {chosen.rule}")
    rows = []
    t_start = time.perf_counter()
    for label, n, dofs, factor in CANDIDATES:
        rotor = base.with_bodies(n).with_dofs(dofs)
        dt = factor / omega_max_estimate(rotor, damped=True)
        if "(default)" in label:  # simulate's own choice, which the row must be
            assert rotor == chosen.rotor and chosen.dt_s is not None
            dt = chosen.dt_s
        is_full = label.startswith("full")
        if is_full and args.quick:
            lin = {"onset": CITED_ONSET_HZ, "g5": CITED_GROWTH_PER_S, "lamdt": math.nan,
                   "rk4": math.nan}
        else:
            lin = _linear(rotor, dt, onset=True)
        rate = _speed(rotor, dt, args.full_span if is_full else args.span, args.repeat)
        rows.append((label, n, dofs, dt, lin, rate))
        print(f"  ... {label}: done at {time.perf_counter() - t_start:.0f} s", flush=True)
    ref = rows[0][4]
    full_rate = rows[0][5]
    head = (f"{'candidate':<24} {'bodies':>6} {'dofs':<22} {'dt [s]':>9} {'onset [Hz]':>10} "
            f"{'err':>7} {'g(5Hz)':>7} {'err':>7} {'|lam|dt':>7} {'RK4 g':>7} "
            f"{'sim-s/s':>8} {'x full':>7}")
    print()
    print(f"errors against the 32-body all-DOF chain: onset {ref['onset']:.4f} Hz, "
          f"g(5 Hz) {ref['g5']:.4f} 1/s" + (" (cited)" if args.quick else " (computed)"))
    print(head)
    print("-" * len(head))
    for label, n, dofs, dt, lin, rate in rows:
        e_on = 100 * (lin["onset"] / ref["onset"] - 1)
        e_g = 100 * (lin["g5"] / ref["g5"] - 1)
        print(f"{label:<24} {n:>6} {','.join(dofs):<22} {dt:>9.3g} {lin['onset']:>10.4f} "
              f"{e_on:>+6.2f}% {lin['g5']:>7.4f} {e_g:>+6.1f}% {lin['lamdt']:>7.3f} "
              f"{lin['rk4']:>7.4f} {rate:>8.4g} {rate / full_rate:>7.1f}")


if __name__ == "__main__":
    main()
