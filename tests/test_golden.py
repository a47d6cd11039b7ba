"""Golden results and determinism (regenerate: python tests/golden/regenerate.py)."""

from __future__ import annotations

import json

import numpy as np
import pytest

from rotorsim import build_model, mbs_modes, to_xml
from rotorsim.examples import princeton_rotor
from tests.golden.regenerate import CASES, golden_name, produce


@pytest.mark.parametrize(("case", "speed", "n_modes", "extra"), CASES)
def test_modes_match_golden(case, speed, n_modes, extra):
    golden = json.loads(golden_name(case, speed, extra).read_text())
    now = produce(case, speed, n_modes, extra)
    assert [m["family"] for m in now["modes"]] == [m["family"] for m in golden["modes"]]
    assert [(m["order"], m["nodal_diameter"]) for m in now["modes"]] == \
        [(m["order"], m["nodal_diameter"]) for m in golden["modes"]]
    # Across BLAS builds the last digits may move; the physics may not.
    np.testing.assert_allclose([m["frequency_hz"] for m in now["modes"]],
                               [m["frequency_hz"] for m in golden["modes"]], rtol=1e-9, atol=0)
    np.testing.assert_allclose([m["growth_rate_per_s"] for m in now["modes"]],
                               [m["growth_rate_per_s"] for m in golden["modes"]],
                               rtol=0, atol=1e-6)


def test_same_inputs_identical_results():
    rotor = princeton_rotor(n_bodies=4)
    assert to_xml(rotor) == to_xml(rotor)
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
