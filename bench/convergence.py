"""Convergence of the rigid-body chain: 32, 64, 128 bodies against the continuum.

For the Princeton blade at 0 and 6 Hz, prints each of the 17 lowest
frequencies' error [%] against the paper's GYRBLAD (32 FE elements) and
against a converged continuum value (rotorsim's FE with the exact axial-force
rule on 64/128/256 elements, Richardson-extrapolated), and the ratio of
successive errors (4 = second-order convergence).

    python bench/convergence.py [--max-bodies 128]
"""

from __future__ import annotations

import argparse

import numpy as np

from rotorsim import build_model, mbs_modes
from rotorsim.examples import princeton_blade
from rotorsim.reference.beam_fe import converged_blade_frequencies
from rotorsim.reference.tables import match_modes, read_table

TABLES = {0.0: "table7_blade_n0", 6.0: "table9_blade_n6"}


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--max-bodies", type=int, default=128)
    args = p.parse_args()
    counts = [n for n in (32, 64, 128, 256) if n <= args.max_bodies]
    for speed, table in TABLES.items():
        rows = sorted(read_table(table), key=lambda r: r.gyrblad_hz)
        cont = np.sort(converged_blade_frequencies(princeton_blade(), speed, n_modes=17))
        per_n = {}
        for n in counts:
            res = mbs_modes(build_model(princeton_blade(n_bodies=n)), speed, n_modes=17)
            pairs = match_modes(rows, list(res.labels), list(res.frequencies_hz))
            per_n[n] = {r.index: f for r, f in pairs}
        print(f"\n### n = {speed:g} Hz (errors in %, MBS minus reference)\n")
        head = "| mode | GYRBLAD Hz | continuum Hz | " + " | ".join(
            f"{n} vs GYR | {n} vs cont" for n in counts) + " | ratio " + " | ratio ".join(
            f"{a}/{b}" for a, b in zip(counts, counts[1:], strict=False)) + " |"
        print(head)
        print("|" + "---|" * (head.count("|") - 1))
        worst_ratio = []
        for i, r in enumerate(rows):
            c = cont[i]
            cells = []
            errs = []
            for n in counts:
                f = per_n[n][r.index]
                errs.append(f / c - 1)
                cells.append(f"{100 * (f / r.gyrblad_hz - 1):+.4f} | {100 * (f / c - 1):+.4f}")
            ratios = [errs[k] / errs[k + 1] if errs[k + 1] != 0 else float("inf")
                      for k in range(len(errs) - 1)]
            worst_ratio += ratios
            print(f"| {r.family} {r.order} | {r.gyrblad_hz:.4f} | {c:.4f} | " + " | ".join(cells)
                  + " | " + " | ".join(f"{x:.2f}" for x in ratios) + " |")
        print(f"\nratio of successive errors: median {np.median(worst_ratio):.2f}, "
              f"range {min(worst_ratio):.2f} - {max(worst_ratio):.2f}")


if __name__ == "__main__":
    main()
