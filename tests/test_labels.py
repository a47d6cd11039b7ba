"""Mode and branch labels: whirl only where it exists, unique branch names (docs/labels.md)."""

from __future__ import annotations

import dataclasses
from collections import Counter

import numpy as np
import pytest

from rotorsim import load_case
from rotorsim.analysis.fan import fan
from rotorsim.analysis.track import Branch, branch_names, track
from rotorsim.common.labels import ModeLabel, label_modes, symmetry_adapt
from rotorsim.common.modes import Modes

N_BLADES = 4
PSI = 2 * np.pi * np.arange(N_BLADES) / N_BLADES


def _wave(k: int) -> np.ndarray:
    """Blade parts (N, 1) of the wave exp(i (w t - k psi)): progressive for k > 0."""
    return np.exp(-1j * k * PSI)[:, None]


def _label(k: int | None, whirl: str | None = None, family: str = "lag") -> ModeLabel:
    return ModeLabel(family=family, order=1, nodal_diameter=k, shares={family: 1.0},
                     whirl=whirl)


def _modes(speed_hz: float, labels: list[ModeLabel], freqs_hz: list[float]) -> Modes:
    """Synthetic modes: one orthogonal shape per mode, the same at every speed."""
    m = len(labels)
    return Modes(speed_hz=speed_hz, method="synthetic",
                 eigenvalues=2j * np.pi * np.asarray(freqs_hz, dtype=float),
                 dof_names=tuple(f"q{i}" for i in range(m)), shapes=np.eye(m, dtype=complex),
                 labels=tuple(labels), n_blades=N_BLADES, fingerprint="", weights=np.ones(m))


def _branch(freqs_hz: list[float], whirls: tuple[str | None, ...], k: int | None = 1,
            whirl: str | None = "regressive", family: str = "hub") -> Branch:
    n = len(freqs_hz)
    return Branch(family=family, order=1, nodal_diameter=k, whirl=whirl,
                  frequency_hz=np.asarray(freqs_hz, dtype=float), growth_rate_per_s=np.zeros(n),
                  ambiguous=np.zeros(n, dtype=bool), indices=np.zeros(n, dtype=int),
                  whirls=whirls)


# --- per mode: whirl only for 0 < K < N/2 and a turning rotor ---------------------------


def test_label_modes_whirl_only_for_travelling_classes():
    vectors = np.array([_wave(0), _wave(1), _wave(-1), _wave(2)])
    labels = label_modes(np.array([1.0, 2.0, 2.0, 3.0]), {"lag": np.ones(4)}, vectors,
                         np.ones(1))
    assert [(lab.nodal_diameter, lab.whirl) for lab in labels] == [
        (0, None), (1, "progressive"), (1, "regressive"), (2, None)]


def test_label_modes_no_whirl_at_rest():
    # The degenerate 1K pair at n = 0: symmetry_adapt hands one progressive and
    # one regressive wave, but at rest neither direction is distinguished.
    vectors = np.array([_wave(1), _wave(-1)])
    labels = label_modes(np.array([2.0, 2.0]), {"lag": np.ones(2)}, vectors, np.ones(1),
                         speed_hz=0.0)
    assert [lab.whirl for lab in labels] == [None, None]
    assert [(lab.nodal_diameter, lab.order) for lab in labels] == [(1, 1), (1, 1)]


@pytest.mark.parametrize("order", [(1, 2, -1), (2, -1, 1), (-1, 1, 2)])
def test_symmetry_adapt_keeps_each_eigenvalue_with_its_shape(order):
    # Regression: three pure modes (K1 progressive, K2, K1 regressive) within
    # rtol of each other but not equal (rotor4-soft at 2.9 Hz has a lag K1 and a
    # lag K2 mode 2.9e-7 Hz apart) came back ordered by the re-basing's own
    # scores, so a K1 label landed on the K2 frequency.
    shapes = np.array([_wave(k)[:, 0] for k in order])
    lam = 2j * np.pi * (2.8326086 + np.array([0.0, 2.9e-7, 5.8e-7]))
    out = symmetry_adapt(lam, shapes, np.arange(N_BLADES)[:, None], np.ones(N_BLADES))
    # Each row still spans its own input (the re-basing may rescale it).
    overlap = np.abs(np.einsum("md,md->m", shapes.conj(), out))
    np.testing.assert_allclose(overlap, np.linalg.norm(shapes, axis=1)
                               * np.linalg.norm(out, axis=1), rtol=1e-12, atol=0)


def test_near_coincident_modes_of_different_k_keep_their_branches():
    # Regression: a K1 and a K2 mode within 1e-6 of each other formed one
    # degenerate cluster, so the frequency tie-break, not the shapes, decided
    # which branch got which, and the K1 branch went on with the K2 mode.
    # Modes of different K do not mix.
    k1, k2 = _label(1, "regressive"), _label(2)
    shapes = {1: np.array([1.0, 0.0], dtype=complex), 2: np.array([0.0, 1.0], dtype=complex)}

    def at(speed, freqs_by_k):
        order = sorted(freqs_by_k, key=lambda k: freqs_by_k[k])
        return Modes(speed_hz=speed, method="synthetic",
                     eigenvalues=2j * np.pi * np.array([freqs_by_k[k] for k in order]),
                     dof_names=("q0", "q1"), shapes=np.array([shapes[k] for k in order]),
                     labels=tuple(k1 if k == 1 else k2 for k in order), n_blades=N_BLADES,
                     fingerprint="", weights=np.ones(2))

    # rotor4-soft's lag K1 regressive and lag K2 frequencies [Hz] from 2.5 to
    # 3.1 Hz (fan, 32 bodies): K1 stays below K2, within 1e-6 of it at 2.7,
    # 2.8 and 2.9 Hz, where by frequency alone the pair would rather swap.
    speeds = [2.5, 2.6, 2.7, 2.8, 2.9, 3.0, 3.1]
    f1 = [2.76870293920158, 2.7842021444263656, 2.8000157336478844, 2.8161538184714034,
          2.832608633052487, 2.849356228802316, 2.8663571987950927]
    f2 = [2.7687775578247096, 2.7842183928078543, 2.800017131133084, 2.8161538194240103,
          2.832608918075389, 2.849363345093352, 2.866398514054227]
    found = [at(s, {1: a, 2: b}) for s, a, b in zip(speeds, f1, f2, strict=True)]
    diagram = track("synthetic", speeds, found, n_modes=2)
    by_k = {b.nodal_diameter: b for b in diagram.branches}
    np.testing.assert_allclose(by_k[1].frequency_hz, f1, rtol=1e-14, atol=0)
    np.testing.assert_allclose(by_k[2].frequency_hz, f2, rtol=1e-14, atol=0)
    assert by_k[1].whirls == ("regressive",) * 7 and not by_k[1].ambiguous.any()


# --- per branch --------------------------------------------------------------------------


def test_branch_of_half_n_has_no_whirl_and_rest_gives_none():
    speeds = [0.0, 1.0, 2.0, 3.0]
    # Mode 0 starts K2 (= N/2) and is labelled K1 progressive at two speeds (a
    # hand-over); mode 1 is K1, "progressive" at rest as modal.py labels it today.
    per_speed = [
        [_label(2), _label(1, "progressive")],
        [_label(1, "progressive"), _label(1, "regressive")],
        [_label(1, "progressive"), _label(1, "regressive")],
        [_label(2), _label(1, "regressive")],
    ]
    diagram = track("synthetic", speeds, [_modes(s, labs, [1.0, 2.0])
                                          for s, labs in zip(speeds, per_speed, strict=True)],
                    n_modes=2)
    half, cyclic = diagram.branches
    assert half.nodal_diameter == 2 and half.whirl is None and half.name == "lag 1 K2"
    assert cyclic.whirls == (None, "regressive", "regressive", "regressive")
    assert cyclic.whirl == "regressive"


def test_branch_whirl_tie_is_none():
    speeds = [0.0, 1.0, 2.0]
    per_speed = [[_label(1)], [_label(1, "progressive")], [_label(1, "regressive")]]
    diagram = track("synthetic", speeds, [_modes(s, labs, [2.0])
                                          for s, labs in zip(speeds, per_speed, strict=True)])
    (b,) = diagram.branches
    assert b.whirl is None and b.name == "lag 1 K1"


def test_branch_names_tell_apart_whirl_frequency_then_number():
    speeds = np.array([0.0, 0.5, 1.0])
    modes = [_modes(s, [_label(1, "regressive", "hub")] * 6, [1.0] * 6) for s in speeds]
    branches = [
        _branch([1.0, 0.5, 0.2], (None, "progressive", "regressive")),  # turns once
        _branch([1.0, 1.5, 2.0], (None, "regressive", "regressive")),
        _branch([1.0, 1.5, 2.0], (None, "regressive", "regressive"), family="lag"),
        _branch([1.0, 2.5, 3.0], (None, "regressive", "regressive"), family="lag"),
        _branch([4.0, 4.0, 4.0], (None, None, None), k=2, whirl=None, family="flap"),
        _branch([4.0, 4.0, 4.0], (None, None, None), k=2, whirl=None, family="flap"),
        _branch([5.0, 5.0, 5.0], (None, "regressive", "regressive"), family="torsion"),
    ]
    assert branch_names(branches, speeds, modes) == [
        "hub 1 K1 progressive then regressive",
        "hub 1 K1 regressive",
        "lag 1 K1 regressive (1.5 Hz at n=0.5 Hz)",
        "lag 1 K1 regressive (2.5 Hz at n=0.5 Hz)",
        "flap 1 K2 #1",
        "flap 1 K2 #2",
        "torsion 1 K1 regressive",
    ]


# --- real fans ---------------------------------------------------------------------------


@pytest.fixture(scope="module")
def soft_fan():
    # The brief's `rotorsim fan rotor4-soft --bodies 8 --dofs flap,lag
    # --speeds 0:5.5:0.25 --modes 12`: two "hub 1 K1 regressive" before.
    rotor = load_case("rotor4-soft").with_bodies(8).with_dofs(("flap", "lag"))
    return fan(rotor, np.round(np.arange(0.0, 5.51, 0.25), 6), n_modes=12, workers=1)


def _assert_unique(diagram):
    names = [b.name for b in diagram.branches]
    assert not [n for n, c in Counter(names).items() if c > 1], names
    assert [b["name"] for b in diagram.to_dict()["branches"]] == names


def test_soft_fan_names_unique_and_say_what_differs(soft_fan):
    _assert_unique(soft_fan)
    names = [b.name for b in soft_fan.branches]
    hub = [n for n in names if n.startswith("hub 1 K1")]
    assert sorted(hub) == ["hub 1 K1 progressive then regressive", "hub 1 K1 regressive"]
    # Names that were unique keep their form (users select them with --branch).
    assert {"flap 1 K0", "lag 1 K0", "lag 1 K1 regressive", "lag 1 K1 progressive"} <= set(names)


def test_soft_fan_whirl_none_at_rest_and_for_k0_and_half_n(soft_fan):
    assert soft_fan.speeds_hz[0] == 0.0
    for b in soft_fan.branches:
        assert b.whirls[0] is None, b.name
        if b.nodal_diameter in (0, N_BLADES // 2):
            assert b.whirl is None, b.name
        else:
            # Starting at rest, the whirl comes from the turning speeds.
            assert b.whirl in ("progressive", "regressive"), b.name


def test_three_blade_fan_names_unique():
    # Two "lag 1 K1 regressive" before: a hub-coupled mode and the lag mode
    # both count as 1st 1K regressive lag at 0.5 Hz.
    rotor = load_case("rotor4-soft").with_bodies(8).with_dofs(("flap", "lag"))
    rotor = dataclasses.replace(rotor, n_blades=3)
    diagram = fan(rotor, np.round(np.arange(0.5, 5.51, 0.5), 6), n_modes=12, workers=1)
    _assert_unique(diagram)
    lag = sorted(b.name for b in diagram.branches if b.name.startswith("lag 1 K1 regressive"))
    assert len(lag) == 2 and all(n.endswith("at n=0.5 Hz)") for n in lag), lag
