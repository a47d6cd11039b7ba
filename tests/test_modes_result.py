"""The one modal result (rotorsim.common.modes.Modes): immutable, comparable, shared."""

from __future__ import annotations

import copy
import dataclasses
import pickle

import numpy as np
import pytest

from rotorsim import build_model, load_case, mbs_modes
from rotorsim.analysis.track import mac_matrix, track
from rotorsim.common.labels import ModeLabel
from rotorsim.common.modes import Modes, Timing
from rotorsim.compare.methods import reference_modes
from rotorsim.examples import princeton_blade
from rotorsim.reference.beam_fe import fe_modes
from rotorsim.reference.double_pendulum import DoublePendulumParams, double_pendulum_frequencies


def _synthetic(freqs=(1.0, 2.0), weights=True) -> Modes:
    m = len(freqs)
    lab = ModeLabel(family="lag", order=1, nodal_diameter=None, shares={"lag": 1.0})
    return Modes(speed_hz=1.0, method="synthetic",
                 eigenvalues=2j * np.pi * np.asarray(freqs, dtype=float),
                 dof_names=tuple(f"q{i}" for i in range(m)), shapes=np.eye(m, dtype=complex),
                 labels=(lab,) * m, weights=np.ones(m) if weights else None)


@pytest.fixture(scope="module")
def fe() -> Modes:
    return fe_modes(load_case("rotor4-stiff"), 3.0, n_modes=8, n_elements=8)


def test_every_method_returns_modes(fe):
    blade = princeton_blade(n_bodies=4)
    mbs = mbs_modes(build_model(blade), 0.0, n_modes=4)
    analytic = reference_modes(load_case("double-pendulum"), 1.0, method="analytic", n_modes=4)
    closed = double_pendulum_frequencies(DoublePendulumParams.paper(), 0.5)
    for m in (mbs, fe, analytic, closed):
        assert type(m) is Modes
    assert mbs.weights is not None and fe.weights is not None and analytic.weights is not None
    # eigenvalues only: no shapes, labels or weights, still a table
    assert closed.shapes.shape == (len(closed), 0) and closed.labels == ()
    assert closed.weights is None
    assert closed.method == "analytic-double-pendulum" and len(closed.table().splitlines()) > 2


def test_arrays_are_read_only_copies(fe):
    src = np.eye(2, dtype=complex)
    m = dataclasses.replace(_synthetic(), shapes=src)
    src[0, 0] = 5.0  # the caller's array stays writable and is not shared
    assert m.shapes[0, 0] == 1.0
    for arr in (m.eigenvalues, m.shapes, m.weights, m.aperiodic_eigenvalues, fe.node_x,
                fe.fe_shapes["u"]):
        assert not arr.flags.writeable
        with pytest.raises(ValueError):
            arr.flat[0] = 0.0
    with pytest.raises(TypeError):
        fe.fe_shapes["u"] = np.zeros(1)  # type: ignore[index]
    with pytest.raises(dataclasses.FrozenInstanceError):
        m.method = "other"  # type: ignore[misc]


def test_equality_compares_arrays_and_ignores_timing(fe):
    a, b = _synthetic(), _synthetic()
    assert a == b and not (a != b)
    assert a != _synthetic((1.0, 2.5)) and a != _synthetic((1.0,))
    assert a != _synthetic(weights=False)
    assert dataclasses.replace(a, timing=Timing(1.0, 2.0, 3.0)) == a
    assert fe == fe_modes(load_case("rotor4-stiff"), 3.0, n_modes=8, n_elements=8)
    assert fe != a and a != "modes"
    with pytest.raises(TypeError):
        hash(a)


def test_pickle_and_copy_keep_it_frozen(fe):
    for m in (fe, dataclasses.replace(_synthetic(), timing=Timing(eigen=0.5))):
        for back in (pickle.loads(pickle.dumps(m)), copy.deepcopy(m)):
            assert back == m and back.timing == m.timing
            assert not back.shapes.flags.writeable and not back.eigenvalues.flags.writeable
    back = pickle.loads(pickle.dumps(fe))
    assert not back.fe_shapes["w"].flags.writeable


def test_inconsistent_fields_are_refused():
    m = _synthetic()
    with pytest.raises(ValueError, match="rows"):
        dataclasses.replace(m, shapes=np.eye(3, dtype=complex))
    with pytest.raises(ValueError, match="labels"):
        dataclasses.replace(m, labels=m.labels[:1])
    with pytest.raises(ValueError, match="weights"):
        dataclasses.replace(m, weights=np.ones(3))


def test_tracking_without_weights_is_an_error():
    with_w, without = _synthetic(), _synthetic(weights=False)
    assert np.allclose(mac_matrix(with_w, with_w), np.eye(2))
    with pytest.raises(ValueError, match="no energy weights"):
        mac_matrix(without, with_w)
    with pytest.raises(ValueError, match="no energy weights"):
        track("t", [0.0, 1.0], [with_w, without])


def test_json_rows_carry_the_support_axis():
    # `axis` was on ModeLabel but missing from to_dict (modes --json): a
    # support mode's row now names its axis, every other row has null.
    m = mbs_modes(build_model(load_case("hammond-1974")), 3.0, n_modes=8)
    rows = m.to_dict()["modes"]
    assert [r["axis"] for r in rows] == [lab.axis for lab in m.labels]
    support = [r for r in rows if r["family"] == "support"]
    assert support and all(r["axis"] in ("x", "y") for r in support)
    assert all(r["axis"] is None for r in rows if r["family"] != "support")
