"""FE eigen-solve: ARPACK basis 3 nev + 1 (rotorsim) against ARPACK's minimum 2 nev + 1.

The tapered fixture without its tip mass at 96 elements, parked and at 4 Hz, for
several mode counts and DOF sets: wall time of ``fe_modes`` and the number of
operator products, both rules in the same run (the baseline by patching
``rotorsim.reference.fe_solve.arnoldi_basis``). Frequencies agree between the rules
to the printed digits (the solver's tolerance is 1e-13).

    OPENBLAS_NUM_THREADS=1 python bench/bench_fe_solve.py
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from rotorsim.reference import fe_solve  # noqa: E402
from rotorsim.reference.beam_fe import fe_modes  # noqa: E402
from rotorsim.spec_toml import rotor_from_dict  # noqa: E402
from tests.data.pybmodes import make_reference  # noqa: E402
from tests.helpers import counted_fe_products  # noqa: E402

RULES = {
    "2 nev + 1 (ARPACK's minimum)": lambda nev, size: min(size, max(2 * nev + 1, 40)),
    "3 nev + 1 (rotorsim)": fe_solve.arnoldi_basis,
}
RUNS = [(("torsion", "flap", "lag"), 0.0, 7), (("torsion", "flap", "lag"), 0.0, 14),
        (("torsion", "flap", "lag"), 4.0, 7), (("axial", "torsion", "flap", "lag"), 0.0, 10),
        (("axial", "torsion", "flap", "lag"), 4.0, 10)]


def main() -> None:
    rotor = rotor_from_dict(make_reference.case_data("tapered-blade-no-tip-mass"))
    rule = fe_solve.arnoldi_basis
    print(f"{'dofs':>22} {'n [Hz]':>6} {'modes':>5} | {'baseline s':>10} {'products':>8} | "
          f"{'rotorsim s':>10} {'products':>8} | {'ratio':>6} | highest frequency [Hz]")
    for dofs, speed, n_modes in RUNS:
        row = []
        for name, basis in RULES.items():
            fe_solve.arnoldi_basis = basis
            t = time.perf_counter()
            with counted_fe_products() as products:
                f = fe_modes(rotor.with_dofs(dofs), speed, n_elements=96, n_modes=n_modes,
                             axial_force="exact").frequencies_hz
            row.append((time.perf_counter() - t, products[0], f[-1], name))
        fe_solve.arnoldi_basis = rule
        (tb, pb, fb, _), (tr, pr, fr, _) = row
        print(f"{','.join(dofs):>22} {speed:6g} {n_modes:5d} | {tb:10.2f} {pb:8d} | "
              f"{tr:10.2f} {pr:8d} | {tr / tb:6.3f} | {fb:.6f} / {fr:.6f}")


if __name__ == "__main__":
    main()
