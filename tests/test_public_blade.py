"""The NREL 5-MW reference blade (built-in case ``nrel5mw-blade``) against published codes.

The case carries NREL/TP-500-38060's distributed blade properties as the OpenFAST
regression tests distribute them (ElastoDyn and BeamDyn blade files; see the case
file's comments and ``docs/public-blade.md``). Its frequencies, cantilevered at the
1.5 m hub radius, are compared with the isolated-blade frequencies other codes
publish for the same table:

- **BeamDyn** (OpenFAST): the module-level linearisations of the three blades of
  OpenFAST/r-test ``glue-codes/openfast/5MW_Land_BD_Linear`` at 12.1 rpm, frequencies
  as r-test lists them in ``frequencies.txt`` (commit
  f2004b4733a6f55fe84b9205e266cec34d45187a). The file gives no mode names; they
  follow from the order (flap 1, edge 1, flap 2, edge 2, flap 3, torsion 1), the
  order rotorsim finds too.
- **pyBModes** (a finite-element port of NREL's BModes): SMI-Lab-Inha/pyBModes,
  ``src/pybmodes/_examples/sample_inputs/reference_turbines/01_nrel5mw_land/README.md``
  (commit 6e4fa83aee402232ef6bc8f27414f08890d06590), the same table at 12.1 rpm.
  Its deck has 20 uniform elements; pyBModes itself converges to edge 1 = 1.1194 Hz
  (not 1.1083) on it, and agrees with rotorsim's FE under BModes' assumptions to
  2e-5 (``tests/test_public_blade_pybmodes.py``). The published value is used as
  published.
- **ElastoDyn** (OpenFAST's assumed-mode blade, routine Coeff, with the blade
  file's polynomial mode shapes), as re-implemented and regression-tested by
  ebranlard/welib ``welib/fast/tests/test_elastodyn.py::test_ED_10_bld_NoBldAdj``
  (commit d68b027bbd157b4c3eb7b8d6261b28f219c30c34): AdjBlMs = 1 (the table's mass,
  as here), parked and at Omega = 1 rad/s.

The spread of a mode is min .. max of the published values at 12.1 rpm (BeamDyn's three
blades and pyBModes), with no margin: flap 1 and flap 2 of both the chain and the FE lie
inside it. Edge 1 does not: rotorsim is 0.19 % above the largest published value (FE
and chain agree to 0.04 %; BeamDyn's placeholder shear stiffness GA = 0.1 EA and its
gravity and precone are not in rotorsim's model, see docs/public-blade.md). That is a
known, reported discrepancy: ``test_edge_1_at_rated_speed_known_discrepancy`` pins it
(a regression test, 0.25 % stated when it was measured), it is not an acceptance pass.
Parked and at 1 rad/s only one code (ElastoDyn) publishes values; there the test
asserts 0.5 %, ElastoDyn's assumed modes being an approximation themselves (measured:
within 0.3 %). Edge 2, flap 3 and torsion 1 are published by BeamDyn alone, whose
r-test model is one 5th-order element; they are reported in the doc and not asserted.

MBS: the case's 48 bodies (within 0.05 % of 96 bodies for these modes), about 1 s
per rotor speed, with the builder's drive armature: it scales with the rotor
(``rotorsim.build.builder.drive_armature_for``). Before it did, the fixed 1e9 kg m^2 was
only 81 times this blade's spin inertia and lag 1 came out 0.5 % above the FE
(``test_default_drive_armature_holds_the_rotor``, the regression test of that fix).
FE: ``fe_modes`` with 48 elements.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from rotorsim.analysis import mbs_modes
from rotorsim.build import build_model
from rotorsim.cases import load_case
from tests.helpers import freq_of

CASE = "nrel5mw-blade"
RATED_HZ = 12.1 / 60.0            # rated rotor speed 12.1 rpm
ONE_RAD_S_HZ = 1.0 / (2.0 * math.pi)
#: Relative tolerance where a single code publishes the value (ElastoDyn).
SINGLE_SOURCE_RTOL = 5e-3

# BeamDyn, r-test 5MW_Land_BD_Linear/frequencies.txt: blades 1, 2, 3 at 12.1 rpm [Hz].
BEAMDYN_RATED = {
    ("flap", 1): (0.740438615, 0.747847739, 0.738975804),
    ("lag", 1): (1.111274933, 1.115626950, 1.110355322),
    ("flap", 2): (2.088817603, 2.096841543, 2.087324059),
    ("lag", 2): (3.785403199, 3.789916179, 3.785142507),
    ("flap", 3): (4.954502781, 4.960876364, 4.953143272),
    ("torsion", 1): (5.658668464, 5.662767055, 5.656140930),
}
# pyBModes README, 01_nrel5mw_land, blade at 12.1 rpm [Hz].
PYBMODES_RATED = {("flap", 1): 0.7343, ("lag", 1): 1.1083, ("flap", 2): 2.0177}

# ElastoDyn (welib test_ED_10_bld_NoBldAdj): generalised masses [kg] and stiffnesses
# [N/m] of the uncoupled shape functions, and the frequencies it asserts [Hz].
_ED_MBF = (884.8557898849025, 537.0972116447014)
_ED_KBF = (1.669817537559324e04, 8.495748847887896e04)
ELASTODYN_PARKED = {
    ("flap", 1): math.sqrt(_ED_KBF[0] / _ED_MBF[0]) / (2.0 * math.pi),  # 0.6914
    ("flap", 2): math.sqrt(_ED_KBF[1] / _ED_MBF[1]) / (2.0 * math.pi),  # 2.0017
    ("lag", 1): 1.112056253877955,                                      # FreqBE(1, 1)
}
ELASTODYN_1RADS = {("flap", 1): 0.723649838650248, ("flap", 2): 2.038385218375959}


@pytest.fixture(scope="module")
def rotor():
    return load_case(CASE)


@pytest.fixture(scope="module")
def model(rotor):
    return build_model(rotor)


def _check_in_spread(result, published: dict, what: str, margin: float = 0.0) -> None:
    for key, values in published.items():
        values = np.atleast_1d(values)
        lo, hi = values.min() * (1 - margin), values.max() * (1 + margin)
        f = freq_of(result, *key)
        assert lo <= f <= hi, (f"{what} {key[0]} {key[1]}: rotorsim {f:.4f} Hz outside the "
                               f"published {values.min():.4f} .. {values.max():.4f} Hz "
                               f"(+-{margin:.1%})")


_FLAP_RATED = {k: BEAMDYN_RATED[k] + (PYBMODES_RATED[k],) for k in (("flap", 1), ("flap", 2))}


def test_case_is_the_published_table(rotor):
    b = rotor.blade
    t = b.sections
    assert rotor.n_blades == 1 and rotor.hub is None
    assert b.length == 61.5 and b.root_offset == 1.5          # TipRad 63 - HubRad 1.5
    assert len(t.station) == 49 and t.station[1] == 0.00325   # NBlInpSt = 49
    # Root row of the ElastoDyn and BeamDyn blade files.
    assert (t.mass_per_length[0], t.ei_flap[0], t.ei_lag[0]) == (678.935, 1.811e10, 1.81136e10)
    assert (t.ea[0], t.gj[0]) == (9.72948e9, 5.5644e9)
    assert (t.rot_inertia_flap[0], t.rot_inertia_lag[0]) == (972.86, 973.04)
    assert t.twist_deg[0] == -13.308 and t.twist_deg[-1] == 0.0
    # Tip row.
    assert (t.mass_per_length[-1], t.ei_flap[-1], t.ei_lag[-1]) == (10.319, 1.7e5, 5.01e6)
    # "Blade mass (kg) 16844.752" in the BeamDyn summary of r-test
    # glue-codes/fast/5MW_Land_BD_DLL_WTurb (trapezoidal over the same stations).
    assert b.mass == pytest.approx(16844.752, rel=1e-7, abs=0)


def test_rated_speed_within_beamdyn_and_pybmodes(model):
    result = mbs_modes(model, RATED_HZ, n_modes=8)
    _check_in_spread(result, _FLAP_RATED, "12.1 rpm")
    # The mode sequence BeamDyn's list implies (by frequency).
    order = [(lab.family, lab.order) for lab in result.labels[:6]]
    assert order == list(BEAMDYN_RATED), order


def test_parked_and_one_rad_per_s_within_elastodyn(model):
    _check_in_spread(mbs_modes(model, 0.0, n_modes=6), ELASTODYN_PARKED, "parked",
                     SINGLE_SOURCE_RTOL)
    _check_in_spread(mbs_modes(model, ONE_RAD_S_HZ, n_modes=6), ELASTODYN_1RADS, "1 rad/s",
                     SINGLE_SOURCE_RTOL)


def test_edge_1_at_rated_speed_known_discrepancy(model, rotor):
    """Regression test, not acceptance: edge 1 at 12.1 rpm is 0.19 % above the spread."""
    from rotorsim.reference.beam_fe import fe_modes

    top = max(max(BEAMDYN_RATED[("lag", 1)]), PYBMODES_RATED[("lag", 1)])
    for result in (mbs_modes(model, RATED_HZ, n_modes=4),
                   fe_modes(rotor, RATED_HZ, n_elements=48, n_modes=4)):
        f = freq_of(result, "lag", 1)
        assert top < f <= top * 1.0025, f


def test_fe_reference_within_the_same_spread(rotor):
    from rotorsim.reference.beam_fe import fe_modes

    rated = fe_modes(rotor, RATED_HZ, n_elements=48, n_modes=8)
    _check_in_spread(rated, _FLAP_RATED, "FE 12.1 rpm")
    _check_in_spread(fe_modes(rotor, 0.0, n_elements=48, n_modes=6), ELASTODYN_PARKED,
                     "FE parked", SINGLE_SOURCE_RTOL)


def test_mbs_and_fe_agree(model, rotor):
    """The chain (48 bodies) and the FE (48 elements) of the same table, every mode to 0.2 %."""
    from rotorsim.reference.beam_fe import fe_modes

    for speed in (0.0, RATED_HZ):
        a = mbs_modes(model, speed, n_modes=8)
        b = fe_modes(rotor, speed, n_elements=48, n_modes=8)
        for lab, f in zip(a.labels, a.frequencies_hz, strict=True):
            assert freq_of(b, lab.family, lab.order) == pytest.approx(f, rel=2e-3, abs=0), lab


def test_default_drive_armature_holds_the_rotor(rotor):
    """Regression test: a fixed 1e9 kg m^2 drive let lag 1 come out 0.5 % above the FE."""
    from rotorsim.reference.beam_fe import fe_modes

    a = mbs_modes(build_model(rotor), 0.0, n_modes=4)
    b = fe_modes(rotor, 0.0, n_elements=48, n_modes=4)
    assert freq_of(a, "lag", 1) == pytest.approx(freq_of(b, "lag", 1), rel=2e-3, abs=0)
