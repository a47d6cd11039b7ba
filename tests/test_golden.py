"""Golden results and determinism (regenerate: python tests/golden/regenerate.py).

The golden files pin the code's own output (regression, not validation):
the paper's tables are checked by tests/test_blade_modes.py and by
regenerate.py before it writes a file.
"""

from __future__ import annotations

import json
import re
from types import SimpleNamespace

import numpy as np
import pytest

import rotorsim.validate
from rotorsim import build_model, mbs_modes
from rotorsim.examples import princeton_rotor
from tests.golden import regenerate as regen
from tests.golden.regenerate import CASES, differences, golden_name, produce


@pytest.mark.regression
@pytest.mark.parametrize(("case", "speed", "n_modes", "extra"), CASES)
def test_modes_match_golden(case, speed, n_modes, extra):
    golden = json.loads(golden_name(case, speed, extra).read_text())
    now = produce(case, speed, n_modes, extra)
    assert differences(golden, now) == []


@pytest.mark.parametrize(("case", "speed", "n_modes", "extra"), CASES)
def test_golden_files_record_their_provenance(case, speed, n_modes, extra):
    prov = json.loads(golden_name(case, speed, extra).read_text())["provenance"]
    assert set(prov) >= regen.PROVENANCE_KEYS
    assert prov["command"] == "rotorsim " + " ".join(regen.argv(case, speed, n_modes, extra))
    assert set(prov["versions"]) >= set(regen.DISTRIBUTIONS)
    assert re.fullmatch(r"\d{4}-\d\d-\d\d", prov["date"])
    assert set(prov["paper_checks"]) == set(regen.PAPER_TABLES)


def test_regenerate_refuses_when_the_paper_check_fails(monkeypatch, tmp_path):
    bad = SimpleNamespace(index=1, mode="lag 1", mbs_hz=3.5, simpack_hz=3.4219,
                          gyrblad_hz=3.4146, mbs_ok=False)
    table = SimpleNamespace(rows=(bad,), max_mbs_vs_simpack_pct=2.3)
    monkeypatch.setattr(rotorsim.validate, "check_table", lambda name, **kw: table)
    monkeypatch.setattr(regen, "GOLDEN", tmp_path)

    def no_produce(*args):
        raise AssertionError("computed golden results although the paper check failed")

    monkeypatch.setattr(regen, "produce", no_produce)
    assert regen.main([]) == 1
    assert list(tmp_path.iterdir()) == []


def test_same_inputs_identical_results():
    rotor = princeton_rotor(n_bodies=4)
    # Two independent builds and solves: bit-identical.
    a = mbs_modes(build_model(rotor), 3.0, n_modes=12)
    b = mbs_modes(build_model(rotor), 3.0, n_modes=12)
    np.testing.assert_array_equal(a.eigenvalues, b.eigenvalues)
    np.testing.assert_array_equal(a.shapes, b.shapes)
    assert a.labels == b.labels and a.fingerprint == b.fingerprint


def test_fan_does_not_depend_on_worker_count():
    from rotorsim import fan, load_case

    rotor = load_case("rotor4-soft").with_bodies(3).with_dofs(("flap", "lag"))
    speeds = np.round(np.arange(3.0, 5.01, 0.25), 6)
    one = fan(rotor, speeds, n_modes=6, workers=1).to_dict()
    two = fan(rotor, speeds, n_modes=6, workers=2).to_dict()
    assert one == two
