"""Real rotors in ``rotorsim validate``: the issue's fixtures against their references.

Beyond the paper's uniform blade, the built-in cases of non-uniform and
hinged blades are checked against references that owe nothing to the
MuJoCo chain (``docs/validation.md``, "Real rotors"):

- ``wright-beam``: Wright, Smith, Thresher and Wang (1982), the uniform
  rotating cantilever at lambda = 12, flap frequencies 13.1702, 37.6031,
  79.6145, 140.534 rad/s: the FE (64 elements, exact N_x, no rotary inertia,
  as Wright's beam) within :data:`WRIGHT_FE_RTOL`, the chain (64 bodies,
  rotary inertia made negligible) within :data:`WRIGHT_MBS_RTOL`;
- ``tapered-blade`` (a section table with a tip mass): the chain of 64
  bodies against the FE continuum (:func:`rotorsim.reference.beam_fe.richardson`)
  within :data:`TAPERED_RTOL` for the first 10 modes, and the order of
  convergence from 16, 32 and 64 bodies at rest (second order: 2 within
  :data:`ORDER_RTOL`);
- ``hinged-rigid`` (Hammond's blade on flap and lag hinges with a lag
  damper): the closed forms w_lag^2 = e S W^2 / I, w_flap^2 = (1 + e S / I)
  W^2 and zeta = c / (2 I w_lag) within :data:`HINGED_RTOL`;
- the paper's FEMBS columns (Tables 7 and 9) by the FE with
  :data:`rotorsim.reference.fe_options.FEMBS_OPTIONS`: Table 9 within
  :data:`FEMBS9_RTOL`; Table 7 within :data:`FEMBS7_RTOL`, the accuracy that
  assumption set reaches, with each row's match of the printed digit shown
  (10 of 17 rows; the rest need FEMBS's own section inputs,
  ``docs/fe-reference.md``).
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass

import numpy as np

from rotorsim.validate.results import Compared, ComparedRows

__all__ = ["FEMBS7_RTOL", "FEMBS9_RTOL", "HINGED_RTOL", "ORDER_RTOL", "TAPERED_RTOL",
           "WRIGHT_FE_RTOL", "WRIGHT_MBS_RTOL", "WRIGHT_RAD_S", "RealRotorCheck", "RealRow",
           "check_real_rotors"]

#: Wright et al. (1982), lambda = 12: the first four flap frequencies [rad/s].
WRIGHT_RAD_S = (13.1702, 37.6031, 79.6145, 140.534)
WRIGHT_FE_RTOL = 1e-4  #: FE vs Wright et al. [-] (the issue's 1e-4)
WRIGHT_MBS_RTOL = 3e-3  #: 64-body chain vs Wright et al. [-] (the issue's 0.3 %)
TAPERED_RTOL = 5e-3  #: 64-body chain vs the FE continuum, first 10 modes [-] (the issue's 0.5 %)
ORDER_RTOL = 0.1  #: convergence order of the chain vs 2 [-]
HINGED_RTOL = 1e-4  #: chain vs the rigid hinged blade's closed forms [-] (the issue's 1e-4)
FEMBS9_RTOL = 1e-3  #: FE vs Table 9's FEMBS column [-] (the issue's 1e-3)
FEMBS7_RTOL = 3.5e-5  #: FE vs Table 7's FEMBS column [-]: what FEMBS_OPTIONS reach
_PRINTED_HZ = 5e-5  #: half a printed digit of Tables 7 and 9 [Hz]
_N_TAPERED = 10


@dataclass(frozen=True)
class RealRow(Compared):
    """One compared quantity.

    Attributes
    ----------
    case : str
        The built-in case (or the paper's table).
    quantity : str
        What, with its unit.
    reference : float
        The reference's value.
    value : float or None
        Ours (None: not found).
    method : str
        Ours is from ``"mbs"`` (the MuJoCo chain) or ``"fe"``.
    rtol : float or None
        Relative tolerance [-]; None: shown, not checked.
    source : str
        The reference.
    note : str
        Anything the row's check does not say (e.g. the printed digit).
    """

    case: str
    quantity: str
    reference: float
    value: float | None
    method: str
    rtol: float | None
    source: str
    note: str = ""


@dataclass(frozen=True)
class RealRotorCheck(ComparedRows):
    """All real-rotor comparisons of one validation run."""

    rows: tuple[RealRow, ...]
    wall_s: float = 0.0

    def summary(self) -> str:
        """One line: how many checks, the worst error of each method, pass/fail."""
        def worst(method: str) -> float:  # of the frequencies (not of the orders)
            errs = [abs(r.error) for r in self.rows if r.ok is not None and r.error is not None
                    and r.method == method and "order" not in r.quantity]
            return max(errs, default=0.0)

        n = sum(r.ok is not None for r in self.rows)
        digit = [r for r in self.rows if r.case == "table7 FEMBS"]
        at_digit = sum("printed digit: yes" in r.note for r in digit)
        return (f"{'real rotors':<18} {n} checks (Wright, tapered, hinged, FEMBS), worst "
                f"MBS {worst('mbs'):.2e}, FE {worst('fe'):.2e}; Table 7 FEMBS {at_digit}/"
                f"{len(digit)} rows to the printed digit: {'pass' if self.passed else 'FAIL'}")


def _by_label(modes: object) -> dict[tuple[str, int], float]:
    return {(lab.family, lab.order): float(f)
            for lab, f in zip(modes.labels, modes.frequencies_hz, strict=True)}  # type: ignore[attr-defined]


def _wright() -> list[RealRow]:
    from rotorsim.analysis import mbs_modes
    from rotorsim.cases import load_case
    from rotorsim.reference.beam_fe import fe_modes

    speed = 12.0 / (2.0 * math.pi)
    source = "Wright et al. (1982), lambda = 12"
    fe = fe_modes(load_case("wright-beam"), speed, n_modes=12, n_elements=64,
                  axial_force="exact", rotary_inertia=False)
    # Wright's beam has no rotary inertia; the chain's bodies need some: 1e-9.
    chain = load_case("wright-beam", overrides=[
        "blade.sections.rot_inertia_flap=[1e-9, 1e-9]",
        "blade.sections.rot_inertia_lag=[1e-9, 1e-9]", "blade.dofs=['axial', 'flap']"])
    mbs = mbs_modes(chain, speed, n_modes=8)
    rows = []
    for method, modes, rtol in (("fe", fe, WRIGHT_FE_RTOL), ("mbs", mbs, WRIGHT_MBS_RTOL)):
        got = _by_label(modes)
        for k, ref in enumerate(WRIGHT_RAD_S, 1):
            f = got.get(("flap", k))
            rows.append(RealRow("wright-beam", f"flap {k} [rad/s]", ref,
                                None if f is None else 2.0 * math.pi * f, method, rtol, source))
    return rows


def _tapered(speeds: tuple[float, ...]) -> list[RealRow]:
    from rotorsim.analysis import mbs_modes
    from rotorsim.cases import load_case
    from rotorsim.reference.beam_fe import richardson

    rotor = load_case("tapered-blade")
    source = "FE continuum (Richardson, 64/128/256 elements)"
    rows = []
    for speed in speeds:
        ex = richardson(rotor, speed, _N_TAPERED + 2)
        keys = list(ex.labels[:_N_TAPERED])
        ref = np.asarray(ex.converged_hz)[:_N_TAPERED]
        chains = {n: _by_label(mbs_modes(rotor.with_bodies(n), speed, n_modes=_N_TAPERED + 6))
                  for n in ((16, 32, 64) if speed == 0.0 else (64,))}
        for key, r in zip(keys, ref, strict=True):
            rows.append(RealRow("tapered-blade", f"{key[0]} {key[1]} at {speed:g} Hz [Hz]",
                                float(r), chains[64].get(key), "mbs", TAPERED_RTOL,
                                source + ", 64 bodies"))
        if speed == 0.0:
            err = np.array([[chains[n].get(k, math.nan) / r - 1.0 for k, r in zip(keys, ref,
                                                                                  strict=True)]
                            for n in (16, 32, 64)])
            order = np.log2(np.abs(err[1] / err[2]))
            for what, value in (("lowest", np.nanmin(order)), ("highest", np.nanmax(order))):
                rows.append(RealRow("tapered-blade", f"{what} order of the first 10 modes, 32 "
                                    "to 64 bodies at rest [-]", 2.0, float(value), "mbs",
                                    ORDER_RTOL, "the rule's order (docs/discretisation.md)"))
    return rows


def _hinged(speeds: tuple[float, ...]) -> list[RealRow]:
    from rotorsim.analysis import mbs_modes
    from rotorsim.cases import load_case

    rotor = load_case("hinged-rigid")
    rb, hinge = rotor.blade.rigid, rotor.blade.hinge
    assert rb is not None and hinge is not None
    ratio = hinge.offset * rb.first_moment / rb.inertia
    rows = []
    for speed in speeds:
        big_w = 2.0 * math.pi * speed
        w_lag, w_flap = math.sqrt(ratio) * big_w, math.sqrt(1.0 + ratio) * big_w
        zeta = hinge.lag_damping / (2.0 * rb.inertia * w_lag)
        m = mbs_modes(rotor, speed, n_modes=4)
        got = {lab.family: ev for lab, ev in zip(m.labels, m.eigenvalues, strict=True)}
        lag, flap = got.get("lag"), got.get("flap")
        for what, ref, value, form in (
                ("lag", w_lag, None if lag is None else abs(lag), "e S W^2 / I"),
                ("flap", w_flap, None if flap is None else abs(flap), "(1 + e S / I) W^2"),
                ("lag damping ratio", zeta, None if lag is None else -lag.real / abs(lag),
                 "c / (2 I w_lag)")):
            unit = "[-]" if "ratio" in what else "[rad/s]"
            rows.append(RealRow("hinged-rigid", f"{what} at {speed:g} Hz {unit}", ref, value,
                                "mbs", HINGED_RTOL, f"closed form {form}"))
    return rows


def _fembs() -> list[RealRow]:
    from rotorsim.cases import load_case
    from rotorsim.reference.beam_fe import fe_modes
    from rotorsim.reference.fe_options import FEMBS_OPTIONS
    from rotorsim.reference.tables import read_table

    blade = load_case("princeton-blade")
    rows = []
    for table, speed, rtol in (("table7_blade_n0", 0.0, FEMBS7_RTOL),
                               ("table9_blade_n6", 6.0, FEMBS9_RTOL)):
        paper = read_table(table)
        modes = fe_modes(blade, speed, n_modes=len(paper), **FEMBS_OPTIONS)
        got = [f if lab.family == r.family else None
               for r, lab, f in zip(paper, modes.labels, modes.frequencies_hz, strict=True)]
        name = table.split("_")[0] + " FEMBS"
        for k, (r, f) in enumerate(zip(paper, got, strict=True), 1):
            digit = f is not None and abs(f - r.fembs_hz) <= _PRINTED_HZ
            rows.append(RealRow(name, f"{k}: {r.family} [Hz]", r.fembs_hz,
                                None if f is None else float(f), "fe", rtol,
                                "the paper's FEMBS column, FE with FEMBS_OPTIONS (32 elements)",
                                f"printed digit: {'yes' if digit else 'no'}"))
    return rows


def check_real_rotors(*, fast: bool = False) -> RealRotorCheck:
    """Compare the real-rotor cases with their references.

    Parameters
    ----------
    fast : bool
        The tapered blade at rest only (not at 4 and 8 Hz), the hinged blade
        at 2 and 10 Hz (not at 1, 2.5, 5 and 10 Hz).
    """
    t0 = time.perf_counter()
    rows = _wright()
    rows += _tapered((0.0,) if fast else (0.0, 4.0, 8.0))
    rows += _hinged((2.0, 10.0) if fast else (1.0, 2.5, 5.0, 10.0))
    rows += _fembs()
    return RealRotorCheck(tuple(rows), time.perf_counter() - t0)
