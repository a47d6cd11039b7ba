"""A mass centre off the elastic axis (``cg_offset``): FE against the chain, and the
FE's note at speed.

The blade is the issue's tapered fixture without its tip mass, its mass centre
20 mm ahead of the elastic axis, and its radii of gyration the root's all along
(``tests/data/pybmodes/make_reference.py``, case ``tapered-blade-cg``; pyBModes'
flap and torsion modes of it are compared in ``tests/test_public_blade_pybmodes.py``).
The offset moves the parked frequencies by -5.8e-4 to +5e-5 relative; the FE
(96 elements) and the chain (64 bodies) move by the same amounts to 1e-6
(measured), two independent discretisations of the same offset. At speed the
offset's centrifugal force also bends the blade statically in lag; the chain,
linearised about MuJoCo's equilibrium, includes that, the FE, linearised about the
undeformed blade, does not (measured at 4 Hz: the two shifts differ by up to
3.4e-4; pyBModes, also about the undeformed blade, differs from both), and says so
in its result.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from rotorsim.analysis import mbs_modes
from rotorsim.build import build_model
from rotorsim.reference.beam_fe import CG_OFFSET_NOTE, fe_modes
from rotorsim.spec import RotorSpec
from rotorsim.spec_toml import rotor_from_dict
from tests.data.pybmodes import make_reference


def _rotor(offset_m: float) -> RotorSpec:
    rotor = rotor_from_dict(make_reference.case_data("tapered-blade-cg"))
    s = rotor.blade.sections
    sections = dataclasses.replace(s, cg_offset=tuple(offset_m for _ in s.station))
    return dataclasses.replace(rotor, blade=dataclasses.replace(rotor.blade,
                                                                sections=sections))


def test_parked_offset_moves_fe_and_chain_alike() -> None:
    """The relative shift by the 20 mm offset, FE (96 elements) against chain (64
    bodies), first seven modes: within 3e-6 (measured 1e-6)."""
    shifts = []
    for method in ("fe", "mbs"):
        f = {}
        for e in (0.0, 0.02):
            rotor = _rotor(e)
            if method == "fe":
                f[e] = np.asarray(fe_modes(rotor, 0.0, n_elements=96, n_modes=7,
                                           axial_force="exact").frequencies_hz)
            else:
                f[e] = np.asarray(mbs_modes(build_model(rotor), 0.0,
                                            n_modes=7).frequencies_hz)
        shifts.append(f[0.02] / f[0.0] - 1.0)
    fe, chain = shifts
    assert np.max(np.abs(fe)) > 5e-4          # the offset does move the modes
    np.testing.assert_allclose(fe, chain, rtol=0.0, atol=3e-6)


@pytest.mark.parametrize(("offset_m", "speed_hz", "noted"),
                         [(0.02, 4.0, True), (0.02, 0.0, False), (0.0, 4.0, False)])
def test_fe_says_it_leaves_out_the_offsets_static_bending(offset_m: float, speed_hz: float,
                                                          noted: bool) -> None:
    """An FE result at speed of a blade with an offset mass centre carries the note."""
    res = fe_modes(_rotor(offset_m), speed_hz, n_elements=16, n_modes=4)
    assert (CG_OFFSET_NOTE in res.solver_notes) is noted


def test_cli_prints_the_note(tmp_path, capsys) -> None:
    """``rotorsim modes --method fe`` prints the note on stderr, once."""
    from rotorsim.cli import main
    from rotorsim.spec_toml import dump_toml

    path = tmp_path / "cg.toml"
    dump_toml(_rotor(0.02), path)
    assert main(["modes", str(path), "--speed", "4", "--method", "fe", "--elements", "8",
                 "--modes", "3"]) == 0
    err = capsys.readouterr().err
    assert err.count(f"rotorsim: note: {CG_OFFSET_NOTE}") == 1
