"""Section tables solved by a second code: pyBModes (a port of NREL's BModes).

``tests/data/pybmodes/frequencies.json`` holds pyBModes' frequencies for the section
tables of the built-in cases ``nrel5mw-blade`` (parked and 12.1 rpm) and
``iea15mw-blade`` (parked and 7.56 rpm) and of the issue's fixture
``tests/cases/tapered-blade.toml``: parked; without its tip mass, parked, at 4 and at
8 Hz; without it on unsprung flap and lag hinges at 0.5 m from the spin axis
(BModes' pinned-free root) at 4 and 8 Hz; and without it, parked, with its mass
centre 20 mm ahead of the elastic axis (flap and torsion modes compared: ``COMPARED``;
within 1.6e-5). They were computed by
``tests/data/pybmodes/make_reference.py`` with pyBModes at commit 977b3d8 on decks
written from the case files (read as TOML; the script imports nothing from
rotorsim, and the test reads the same TOML data with rotorsim's parser). The values
used are Richardson extrapolations of two meshes (element boundaries at the
stations, 128 to 512 elements; the two differ by at most 4e-4 relative). pyBModes'
ARPACK solve makes them precise to about 1.5e-5 (``tests/data/pybmodes/README.md``).

BModes' beam has no bending rotary inertia (the section inertias enter torsion only)
and solves K x = omega^2 M x without a gyroscopic matrix, so the Coriolis coupling of
lag with elongation is absent. rotorsim's FE reproduces both assumptions with
``rotary_inertia=False`` and the axial dof left out; the bending frequencies then agree
with pyBModes to 2e-5 (measured at 96 elements: at most 2.0e-5, IEA blade at
7.56 rpm; 1.6e-6 or less for the NREL and tapered blades, hinged too), parked and
rotating. The test asserts 5e-5. With the axial dof (the cases' own model) the NREL
blade's lag 1 at 12.1 rpm drops by 3.6e-4: that is the Coriolis coupling, which
pyBModes does not have.

pyBModes leaves a tip mass out of the centrifugal tension (its tension sums the
distributed mass only, ``cfe`` in its ``fem/assembly.py``): on the tapered blade at
4 Hz its flap 1 is 3 % below rotorsim's with the 3 kg tip mass, and equal to 1e-6
without it. So the tip mass is compared parked only, and the rotating tapered blade
without it.

This checks rotorsim's solution of the tables, not the tables: both codes read the
same numbers (``docs/public-blade.md``).

Torsion differs for another reason: pyBModes interpolates the ratio polar inertia /
mass between the stations, not the inertia, so its torsion is 6.4e-4 (NREL), 1.4e-3
(IEA) and 1.2 % (tapered) above rotorsim's. ``_torsion_only`` (below, a 600-element
linear torsion FE written for this test) gives rotorsim's torsion with the inertia
interpolated and pyBModes' with the ratio interpolated.

The chain (the case's bodies: 48, 48 and 64; section rotary inertia replaced by
1e-3 kg m, the axial dof left out) is within 0.2 % of pyBModes for the first eight
bending modes (measured: 0.18 % at most, tapered blade at 8 Hz; 0.12 % hinged).
"""

from __future__ import annotations

import dataclasses
import json
from pathlib import Path

import numpy as np
import pytest
import scipy.linalg

from rotorsim.analysis import mbs_modes
from rotorsim.build import build_model
from rotorsim.reference.beam_fe import dominant_kinds, fe_modes
from rotorsim.spec import RotorSpec
from rotorsim.spec_toml import rotor_from_dict
from tests.data.pybmodes import make_reference

DATA = Path(__file__).parent / "data" / "pybmodes"
REF = json.loads((DATA / "frequencies.json").read_text())
RUNS = [(case, key) for case, speeds in REF["cases"].items() for key in speeds]
#: FE (BModes' assumptions, 96 elements) against pyBModes, bending modes.
FE_RTOL = 5e-5
#: The case's chain (48 or 64 bodies) against pyBModes, first eight bending modes.
CHAIN_RTOL = 2e-3


def _load(case: str) -> RotorSpec:
    """The case of ``make_reference.CASES``, read by rotorsim from the same TOML data."""
    return rotor_from_dict(make_reference.case_data(case))


def _bmodes_model(rotor: RotorSpec) -> RotorSpec:
    """The case without its axial dof (BModes has no Coriolis coupling)."""
    return rotor.with_dofs(tuple(d for d in rotor.blade.dofs if d != "axial"))


def _pybmodes(case: str, key: str) -> np.ndarray:
    return np.asarray(REF["cases"][case][key]["extrapolated"])


#: Mode families compared with pyBModes: its bending modes, except where a mass
#: centre offset couples flap with torsion; there the lag modes carry the
#: offset's rotary inertia m e^2, which BModes (no bending rotary inertia) lacks.
COMPARED = {"tapered-blade-cg": ("flap", "torsion")}


def _fe_bending(case: str, key: str, n_elements: int = 96) -> np.ndarray:
    """rotorsim's FE with BModes' assumptions: the frequencies [Hz] compared, in order."""
    rpm = REF["cases"][case][key]["rpm"]
    modes = fe_modes(_bmodes_model(_load(case)), rpm / 60.0, n_elements=n_elements,
                     n_modes=14, rotary_inertia=False, axial_force="exact")
    kinds = COMPARED.get(case, ("flap", "lag"))
    return np.array([f for f, kind in zip(modes.frequencies_hz, dominant_kinds(modes),
                                          strict=True) if kind in kinds])


def _matched(case: str, key: str, ours: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``ours`` within the range pyBModes lists, and pyBModes' frequency nearest to
    each (each used once).

    pyBModes lists frequencies without names, and its list also holds axial and
    torsion modes (read differently, see the module docstring), so its bending
    modes are found by frequency; the assertions' tolerances are far below the
    spacing of the modes.
    """
    ref = _pybmodes(case, key)
    ours = ours[ours < 0.99 * ref.max()]
    idx = np.abs(ref[None, :] - ours[:, None]).argmin(axis=1)
    assert len(set(idx.tolist())) == idx.size, (ours, ref)
    return ours, ref[idx]


def test_decks_are_made_from_the_committed_cases() -> None:
    """The decks pyBModes solved are the ones the committed cases give today."""
    for case, (_, speeds, _) in make_reference.CASES.items():
        blade = make_reference.read_case(case)
        deck = (DATA / "decks" / f"{case}_sec_props.dat").read_text()
        assert deck == make_reference.sec_props(case, blade), case
        for rpm in speeds:
            for k in make_reference.levels(blade["sections"]["station"]):
                bmi = (DATA / "decks" / f"{case}_{rpm:g}rpm_k{k}.bmi").read_text()
                assert bmi == make_reference.bmi(case, blade, rpm, k), (case, rpm, k)


@pytest.mark.parametrize(("case", "key"), RUNS)
def test_fe_bending_matches_pybmodes(case: str, key: str) -> None:
    """rotorsim's FE with BModes' assumptions reproduces pyBModes' bending modes."""
    ours, ref = _matched(case, key, _fe_bending(case, key))
    assert ours.size >= 8, ours
    np.testing.assert_allclose(ours, ref, rtol=FE_RTOL, atol=0.0)


@pytest.mark.parametrize(("case", "key"), [r for r in RUNS if r[0] not in COMPARED])
def test_chain_bending_matches_pybmodes(case: str, key: str) -> None:
    """The case's chain, rotary inertia made negligible, against pyBModes.

    Not for an offset mass centre: there the negligible section inertia would
    change the torsional inertia, which the flap modes couple with."""
    rpm = REF["cases"][case][key]["rpm"]
    rotor = _bmodes_model(_load(case))
    s = rotor.blade.sections
    tiny = tuple(1e-3 for _ in s.station)
    rotor = dataclasses.replace(rotor, blade=dataclasses.replace(
        rotor.blade, sections=dataclasses.replace(s, rot_inertia_flap=tiny,
                                                  rot_inertia_lag=tiny)))
    res = mbs_modes(build_model(rotor), rpm / 60.0, n_modes=12)
    kinds = COMPARED.get(case, ("flap", "lag"))
    chain = np.array([f for f, lab in zip(res.frequencies_hz, res.labels, strict=True)
                      if lab is not None and lab.family in kinds][:8])
    _, ref = _matched(case, key, _fe_bending(case, key, n_elements=48)[:8])
    np.testing.assert_allclose(chain, ref, rtol=CHAIN_RTOL, atol=0.0)


def _torsion_only(case: str, n: int = 600, *, ratio: bool = False) -> np.ndarray:
    """Torsion 1 and 2 [Hz] of the case's table, parked: linear elements, 2-point Gauss.

    G J is linear between the stations, and so is the polar inertia
    rot_inertia_flap + rot_inertia_lag (rotorsim's reading of the table), or,
    with ``ratio``, the product of the linearly interpolated mass per length and
    the linearly interpolated ratio polar inertia / mass (pyBModes' reading: it
    interpolates the squared radii of gyration, ``sq_km1`` and ``sq_km2``).
    """
    blade = make_reference.read_case(case)
    s = blade["sections"]
    st = np.asarray(s["station"], dtype=float)
    gj = np.asarray(s["gj"], dtype=float)
    mu = np.asarray(s["mass_per_length"], dtype=float)
    ip = np.asarray(s["rot_inertia_flap"], dtype=float) + np.asarray(s["rot_inertia_lag"],
                                                                      dtype=float)
    length = float(blade["length"])
    x = np.linspace(0.0, 1.0, n + 1)
    h = length / n
    g = np.array([-1.0, 1.0]) / np.sqrt(3.0)
    shape = np.stack([(1.0 - g) / 2.0, (1.0 + g) / 2.0])       # (node, gauss point)
    k = np.zeros((n + 1, n + 1))
    m = np.zeros((n + 1, n + 1))
    for e in range(n):
        xg = 0.5 * (x[e] + x[e + 1]) + g * 0.5 / n
        inertia = (np.interp(xg, st, mu) * np.interp(xg, st, ip / mu) if ratio
                   else np.interp(xg, st, ip))
        k[e:e + 2, e:e + 2] += np.interp(xg, st, gj).mean() / h * np.array([[1.0, -1.0],
                                                                            [-1.0, 1.0]])
        m[e:e + 2, e:e + 2] += h * 0.5 * (shape * inertia) @ shape.T
    w2 = scipy.linalg.eigh(k[1:, 1:], m[1:, 1:], eigvals_only=True, subset_by_index=[0, 1])
    return np.sqrt(w2) / (2.0 * np.pi)


@pytest.mark.parametrize("case", [c for c, speeds in REF["cases"].items()
                                  if "0" in speeds and c not in COMPARED])
def test_torsion_is_the_tables_torsion_and_pybmodes_reads_the_inertia_otherwise(
        case: str) -> None:
    """Torsion 1 and 2, parked (torsion on for every case).

    rotorsim's FE equals the plain torsion FE of the table (linear polar
    inertia). pyBModes differs (+6.4e-4 NREL, +1.4e-3 IEA, +1.2 % tapered) because it
    interpolates polar inertia / mass instead: the plain FE with that reading
    gives pyBModes' values."""
    rotor = _load(case).with_dofs(("axial", "torsion", "flap", "lag"))
    fe = fe_modes(rotor, 0.0, n_elements=192, n_modes=20, rotary_inertia=False)
    torsion = np.array([f for f, kind in zip(fe.frequencies_hz, dominant_kinds(fe),
                                             strict=True) if kind == "torsion"][:2])
    np.testing.assert_allclose(torsion, _torsion_only(case), rtol=1e-4, atol=0.0)
    ratio, pyb = _matched(case, "0", _torsion_only(case, ratio=True))
    assert ratio.size >= 1
    np.testing.assert_allclose(pyb, ratio, rtol=2e-5, atol=0.0)
