"""Span-wise mode shapes (rotorsim.analysis.shapes) and their figures."""

from __future__ import annotations

import dataclasses
import math

import mujoco
import numpy as np
import pytest

from rotorsim import build_model, equilibrium, mbs_modes
from rotorsim.analysis.shapes import (
    SpanShape,
    blade_stations,
    span_operator,
    spanwise_shapes,
)
from rotorsim.examples import princeton_blade, princeton_rotor
from rotorsim.plotting.pose import blade_frames, blade_points, default_scale, mode_qpos
from rotorsim.reference.beam_fe import fe_modes


@pytest.fixture(scope="module")
def blade_case():
    rotor = princeton_blade(n_bodies=8)
    model = build_model(rotor)
    return rotor, model, mbs_modes(model, 0.0, n_modes=8)


@pytest.fixture(scope="module")
def rotor_case():
    """4 blades x 4 bodies, stiff hub, 2 m shaft offset and 0.5 m root offset at 6 Hz."""
    rotor = princeton_rotor(n_bodies=4, shaft_offset=2.0)
    rotor = dataclasses.replace(rotor, blade=dataclasses.replace(rotor.blade, root_offset=0.5))
    model = build_model(rotor)
    eq = equilibrium(model, 6.0)
    return rotor, model, eq, mbs_modes(model, 6.0, n_modes=20)


def _first(modes, family, k=None):
    for i, lab in enumerate(modes.labels):
        if lab.family == family and lab.order == 1 and (k is None or lab.nodal_diameter == k):
            return i
    raise AssertionError(f"no 1st {family} (K={k}) mode")


def _mujoco_check(rotor, model, eq_qpos, modes, i):
    """Linear prediction vs mj_kinematics, relative worst errors (displacements, twist).

    Displacement errors are relative to the largest predicted displacement,
    twist errors to the largest body rotation (a flap mode has no twist).
    """
    shape = spanwise_shapes(rotor, modes, i)
    amp = np.max(np.abs(np.stack([shape.u, shape.v, shape.w])))
    eps = 1e-4 / amp  # largest displacement 0.1 mm
    q0 = mode_qpos(model, eq_qpos, modes, i, scale=0.0)
    q1 = mode_qpos(model, eq_qpos, modes, i, scale=eps)
    g0, g1 = blade_points(model, rotor, q0), blade_points(model, rotor, q1)
    d0, d1 = mujoco.MjData(model), mujoco.MjData(model)
    d0.qpos[:], d1.qpos[:] = q0, q1
    mujoco.mj_kinematics(model, d0)
    mujoco.mj_kinematics(model, d1)
    _, frames = blade_frames(model, d0, rotor)  # columns: blade x, y, z in world
    # points: root, body origins = joint stations, tip -- the Hencky stations
    assert g0["points"].shape[1] == shape.x.size
    measured = np.einsum("kji,ksj->ksi", frames, g1["points"] - g0["points"])
    predicted = eps * np.real(np.stack([shape.u, shape.v, shape.w], axis=-1))
    err_disp = np.max(np.abs(measured - predicted)) / np.max(np.abs(predicted))
    # torsion: small rotation of each segment body about the blade x axis
    pred_alpha = eps * np.real(shape.alpha)
    worst, biggest = 0.0, 0.0
    for k in range(rotor.n_blades):
        ids = [mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, f"blade{k}/seg{j:02d}")
               for j in range(rotor.blade.n_bodies)]
        for s, b in enumerate(ids, start=1):
            r = d1.xmat[b].reshape(3, 3) @ d0.xmat[b].reshape(3, 3).T
            omega = 0.5 * np.array([r[2, 1] - r[1, 2], r[0, 2] - r[2, 0], r[1, 0] - r[0, 1]])
            worst = max(worst, abs(frames[k][:, 0] @ omega - pred_alpha[k, s]))
            biggest = max(biggest, float(np.linalg.norm(omega)))
    return err_disp, worst / biggest


def test_stations_hencky(blade_case):
    rotor, _, _ = blade_case
    x = blade_stations(rotor)
    d = rotor.blade.length / 8
    np.testing.assert_allclose(x, np.r_[0.0, (np.arange(8) + 0.5) * d, rotor.blade.length])


def test_span_operator_single_joints():
    rotor = princeton_rotor(n_blades=2, n_bodies=2, shaft_offset=1.5)
    names = ("hub/x", "hub/ry", "blade1/seg00/flap", "blade1/seg01/axial", "blade0/seg01/lag")
    op = span_operator(rotor, names)
    x = blade_stations(rotor)  # 0, 2, 6, 8
    # hub x: blade 0 (psi = 0) moves axially, blade 1 (psi = pi) inwards
    np.testing.assert_allclose(op[0, :, :, 0], [[1, 1, 1, 1], [-1, -1, -1, -1]], atol=1e-12)
    # hub ry at the node 1.5 m below: blade 0 dips its tip (w = -x), moves +x by h;
    # blade 1 on the other side rises; neither twists (ry . e_psi = 0)
    np.testing.assert_allclose(op[2, 0, :, 1], -x, atol=1e-12)
    np.testing.assert_allclose(op[2, 1, :, 1], x, atol=1e-12)
    np.testing.assert_allclose(op[0, 0, :, 1], 1.5, atol=1e-12)
    np.testing.assert_allclose(op[3, :, :, 1], 0.0, atol=1e-12)
    np.testing.assert_allclose(op[2, 1, :, 2], np.maximum(x - 2.0, 0.0))
    np.testing.assert_allclose(op[0, 1, :, 3], [0, 0, 1, 1])
    np.testing.assert_allclose(op[1, 0, :, 4], [0, 0, 0, 2])
    assert not op[:, 0, :, 2].any() and not op[:, 1, :, 4].any()
    np.testing.assert_allclose(span_operator(rotor, names, hub=False)[..., :2], 0.0)
    with pytest.raises(ValueError, match="does not fit"):
        span_operator(rotor, ("blade2/seg00/flap",))
    with pytest.raises(ValueError, match="naming scheme"):
        span_operator(rotor, ("blade0/node01/u",))


def test_first_flap_of_clamped_blade(blade_case):
    rotor, _, modes = blade_case
    i = _first(modes, "flap")
    s = spanwise_shapes(rotor, modes, i)
    assert isinstance(s, SpanShape) and s.n_blades == 1 and s.label == "1st flap"
    w = s.w[0]
    assert abs(w[0]) == 0.0 and abs(w[1]) == 0.0  # root and the rigid root piece's end
    assert np.all(np.diff(w.real[1:]) > 0)  # then monotonic, largest at the tip
    assert np.argmax(np.abs(w)) == w.size - 1
    assert np.max(np.abs(w.imag)) < 1e-6 * abs(w[-1])
    for other in (s.u, s.v):
        assert np.max(np.abs(other)) < 1e-6 * abs(w[-1])
    assert np.max(np.abs(s.alpha)) < 1e-6 * abs(w[-1]) / rotor.blade.length
    assert s.frequency_hz == pytest.approx(modes.frequencies_hz[i])


def test_kinematics_match_mujoco_blade(blade_case):
    rotor, model, modes = blade_case
    for i in range(4):
        err_disp, err_twist = _mujoco_check(rotor, model, None, modes, i)
        assert err_disp < 1e-3 and err_twist < 1e-3, (i, err_disp, err_twist)


def test_kinematics_match_mujoco_rotor_with_hub(rotor_case):
    rotor, model, eq, modes = rotor_case
    # hub-coupled modes: lag 1K (hub in-plane), flap 0K (hub heave), 1K hub mode
    picks = [_first(modes, "lag", 1), _first(modes, "flap", 0), _first(modes, "hub", 1)]
    for i in picks:
        err_disp, err_twist = _mujoco_check(rotor, model, eq, modes, i)
        # at 6 Hz the chain is stretched ~1e-3 by the centrifugal load, which
        # the undeformed-station kinematics leave out
        assert err_disp < 5e-3 and err_twist < 5e-3, (modes.labels[i], err_disp, err_twist)
    # every DOF at once: a random complex vector in the modes' coordinates
    rng = np.random.default_rng(7)
    rand = rng.normal(size=modes.shapes.shape) + 1j * rng.normal(size=modes.shapes.shape)
    err_disp, err_twist = _mujoco_check(rotor, model, eq,
                                        dataclasses.replace(modes, shapes=rand), 0)
    assert err_disp < 5e-3 and err_twist < 5e-3, (err_disp, err_twist)


def test_1k_phase_pattern(rotor_case):
    rotor, _, _, modes = rotor_case
    i = _first(modes, "flap", 1)
    lab = modes.labels[i]
    s = spanwise_shapes(rotor, modes, i)
    tip = s.w[:, -1]
    # travelling wave: equal amplitudes, a quarter period from blade to blade
    np.testing.assert_allclose(np.abs(tip), np.abs(tip[0]), rtol=1e-3)
    step = tip[1:] / tip[:-1]
    expect = -1j if lab.whirl == "progressive" else 1j
    assert lab.whirl in ("progressive", "regressive")
    np.testing.assert_allclose(step, expect, atol=2e-3)
    # opposite blades in antiphase, no collective part (the whole span)
    np.testing.assert_allclose(s.w[2:], -s.w[:2], atol=2e-3 * np.max(np.abs(s.w)))
    assert abs(np.sum(tip)) < 1e-3 * np.max(np.abs(tip))


def test_fe_modes_give_fe_shapes():
    rotor = princeton_rotor(n_bodies=4, shaft_offset=2.0)
    fe = fe_modes(rotor, 0.0, n_modes=8, n_elements=8)
    own = spanwise_shapes(rotor, fe, 3, hub=False)
    for c in ("u", "v", "w", "alpha"):
        np.testing.assert_array_equal(own.component(c), fe.fe_shapes[c][3])
    np.testing.assert_allclose(own.x, fe.node_x)
    assert not own.hub_included
    with_hub = spanwise_shapes(rotor, fe, 3)
    assert with_hub.hub_included
    hub = np.array([fe.shape(3)[f"hub/{d}"] for d in ("x", "y", "z", "rx", "ry", "rz")])
    # at the root only the hub's rigid motion is left
    assert np.allclose(with_hub.w[:, 0], span_operator(
        rotor, tuple(f"hub/{d}" for d in ("x", "y", "z", "rx", "ry", "rz")),
        x=np.zeros(1))[2, :, 0] @ hub)


def test_mbs_and_fe_first_flap_agree_normalised(blade_case):
    rotor, _, modes = blade_case
    fe = fe_modes(rotor, 0.0, n_modes=4, n_elements=16)
    mbs = spanwise_shapes(rotor, modes, _first(modes, "flap")).normalised()
    ref = spanwise_shapes(rotor, fe, _first(fe, "flap")).normalised()
    assert mbs.w[0, -1] == pytest.approx(1.0) and ref.w[0, -1] == pytest.approx(1.0)
    # the chain's w between stations is piecewise linear: compare at the stations
    np.testing.assert_allclose(mbs.w[0].real, np.interp(mbs.x, ref.x, ref.w[0].real),
                               atol=0.02)


def test_bad_inputs(blade_case, rotor_case):
    rotor, model, modes = blade_case
    with pytest.raises(ValueError, match="out of range"):
        spanwise_shapes(rotor, modes, len(modes))
    with pytest.raises(ValueError, match="blades"):
        spanwise_shapes(rotor_case[0], modes, 0)
    with pytest.raises(ValueError, match="shape"):
        mode_qpos(model, np.zeros(3), modes, 0)
    with pytest.raises(ValueError, match="no joint"):
        mode_qpos(rotor_case[1], None, modes, 0)


def test_default_scale_tip_is_tenth_of_length(blade_case):
    rotor, _, modes = blade_case
    i = _first(modes, "flap")
    scale = default_scale(rotor, modes, i)
    tip = spanwise_shapes(rotor, modes, i).w[0, -1]
    assert abs(scale * tip) == pytest.approx(0.1 * rotor.blade.length, rel=1e-9)


def test_plots_save_png(tmp_path, blade_case, rotor_case):
    from rotorsim.plotting.shapes import plot_mode_3d, plot_mode_shape, plot_shapes

    rotor, model, eq, modes = rotor_case
    i = _first(modes, "flap", 1)
    fig, panels = plot_shapes(spanwise_shapes(rotor, modes, i))
    assert len(panels) == 4 and "flap" in fig._suptitle.get_text()
    fig.savefig(tmp_path / "span.png")
    fig, ax = plot_mode_3d(rotor, model, eq, modes, i, phase=math.pi / 4)
    fig.savefig(tmp_path / "mode3d.png")
    b_rotor, b_model, b_modes = blade_case
    fig, _ = plot_mode_3d(b_rotor, b_model, None, b_modes, 0, scale=5.0)
    fig.savefig(tmp_path / "blade3d.png")
    fig, _ = plot_mode_shape(b_rotor, b_modes, 1)
    fig.savefig(tmp_path / "blade_span.png")
    for name in ("span", "mode3d", "blade3d", "blade_span"):
        assert (tmp_path / f"{name}.png").stat().st_size > 1000
    import matplotlib.pyplot as plt

    plt.close("all")
