"""Cyclic symmetry (rotorsim.analysis.cyclic): the reduced linearisation and the per-K
eigen-solution against the full ones (second method: every DOF differenced, one
eigenproblem), and the fallbacks where a rotor has no symmetry."""

from __future__ import annotations

import dataclasses
import importlib
import json
import math
from pathlib import Path
from types import SimpleNamespace

import mujoco
import numpy as np
import pytest

from rotorsim import build_model, equilibrium, linearise, load_case, load_toml, modes
from rotorsim.analysis.companion import full_velocity_rows
from rotorsim.analysis.cyclic import cyclic_layout, model_asymmetry
from rotorsim.analysis.equilibrium import drive_dof, state_data
from rotorsim.analysis.stability import least_stable

CASES = Path(__file__).parent / "cases"
# Measured: the reconstructed Jacobians differ from the fully differenced ones
# by 2e-11 (relative to their largest entry), frequencies by 1e-10.
JAC_RTOL = 1e-8
FREQ_RTOL = 1e-8
GROWTH_ATOL = 1e-6  # [1/s], the neutral modes' noise floor (NOISE_GROWTH)


def _pair(model: mujoco.MjModel, speed_hz: float):
    eq = equilibrium(model, speed_hz)
    return (linearise(model, eq, cyclic=False), linearise(model, eq))


def _rel(a: np.ndarray, b: np.ndarray) -> float:
    return float(np.abs(a - b).max() / np.abs(b).max())


@pytest.fixture(scope="module")
def soft8():
    return build_model(load_case("rotor4-soft").with_bodies(8))


def _velocity_reference(model: mujoco.MjModel, eq) -> tuple[np.ndarray, np.ndarray]:
    """C and da/dv of the full model by centred velocity differences, exact for G's
    quadratic velocity terms but for round-off (a second method to MuJoCo's qDeriv)."""
    data = state_data(model, eq)
    keep = np.array([i for i in range(model.nv) if i != drive_dof(model)])
    rows = full_velocity_rows(model, data, SimpleNamespace(qpos=eq.qpos, qvel=eq.qvel), keep,
                              eq.omega)
    mujoco.mj_forward(model, data)
    sol = np.zeros_like(rows)
    mujoco.mj_solveM(model, data, sol, np.ascontiguousarray(rows))
    return -rows[:, keep].T, sol.T[keep]


def test_reconstructed_jacobians_match_full_linearisation(soft8):
    full, cyc = _pair(soft8, 5.0)
    assert full.cyclic is None and cyc.cyclic is not None and cyc.cyclic_note == ""
    assert cyc.differenced.startswith("blade 0 on its one-blade companion")
    assert _rel(cyc.accel_q, full.accel_q) < JAC_RTOL
    assert _rel(cyc.accel_v, full.accel_v) < JAC_RTOL
    assert _rel(cyc.stiffness, full.stiffness) < JAC_RTOL
    assert _rel(cyc.damping, full.damping) < JAC_RTOL
    # And the velocity side against a second method, exact centred velocity
    # differences on the full model (measured 5e-14 on C, 2e-12 on da/dv,
    # for both paths).
    damping, accel_v = _velocity_reference(soft8, equilibrium(soft8, 5.0))
    assert _rel(cyc.damping, damping) < JAC_RTOL
    assert _rel(cyc.accel_v, accel_v) < JAC_RTOL
    assert _rel(full.accel_v, accel_v) < JAC_RTOL


def test_companion_checked_against_full_model(soft8, monkeypatch):
    """A companion that is not the model's blade 0 is caught by the root and tip check."""
    lin_mod = importlib.import_module("rotorsim.analysis.linearise")

    eq = equilibrium(soft8, 5.0)
    real = lin_mod.blade0_columns

    def wrong(*args, **kwargs):
        q, v = real(*args, **kwargs)
        return 1.001 * q, v

    monkeypatch.setattr(lin_mod, "blade0_columns", wrong)
    lin = linearise(soft8, eq)
    assert lin.cyclic is None and "companion" in lin.cyclic_note
    ref = linearise(soft8, eq, cyclic=False)
    assert _rel(lin.stiffness, ref.stiffness) == 0.0


def test_model_without_source_uses_full_model_rows(monkeypatch):
    """A model whose MJCF text is unknown has no companion: blade 0 differenced on the model."""
    from rotorsim.build import to_xml

    monkeypatch.setattr(importlib.import_module("rotorsim.build.sources"), "_SOURCES", {})
    monkeypatch.setattr(importlib.import_module("rotorsim.analysis.companion"), "_BUILT", {})
    model = mujoco.MjModel.from_xml_string(to_xml(load_case("rotor4-soft").with_bodies(4)))
    lin = linearise(model, equilibrium(model, 4.0))
    assert lin.cyclic is not None
    assert lin.differenced == "blade 0, hub and support differenced on the full model"


@pytest.mark.parametrize("speed", [0.0, 4.0, 5.0])
def test_per_nodal_diameter_modes_match_one_eigenproblem(soft8, speed):
    full, cyc = _pair(soft8, speed)
    m_full, m_cyc = modes(full, 24), modes(cyc, 24)
    assert any(n.startswith("cyclic symmetry") for n in m_cyc.solver_notes)
    np.testing.assert_allclose(m_cyc.frequencies_hz, m_full.frequencies_hz, rtol=FREQ_RTOL,
                               atol=0.0)
    # A coalesced pair (ground resonance: +-g at one frequency) may come in
    # either order; the sorted growth rates must agree.
    np.testing.assert_allclose(np.sort(m_cyc.growth_rates_per_s),
                               np.sort(m_full.growth_rates_per_s), rtol=0.0, atol=GROWTH_ATOL)
    key = [(lab.family, lab.order, lab.nodal_diameter) for lab in m_full.labels]
    assert sorted(key, key=str) == sorted(
        [(lab.family, lab.order, lab.nodal_diameter) for lab in m_cyc.labels], key=str)
    lam_full, lam_cyc = least_stable(full), least_stable(cyc)
    if lam_full.real > GROWTH_ATOL:  # unstable: the same mode
        assert abs(lam_cyc - lam_full) < 1e-6 * abs(lam_full)
    else:  # neutral: which mode is rightmost is noise, its growth is not
        assert abs(lam_cyc.real) < GROWTH_ATOL


def test_ground_resonance_growth_at_5hz_per_block(soft8):
    # The unstable 1K pair is in the complex K = 1 block, with the hub.
    _, cyc = _pair(soft8, 5.0)
    lam = least_stable(cyc)
    assert lam.real > 1.0  # 8 bodies: the onset is 4.6 Hz, so 5 Hz is well inside the band


def test_three_blades_odd_count(tmp_path):
    model = build_model(load_toml(CASES / "rotor3-bdamp.toml"))
    full, cyc = _pair(model, 3.0)
    assert cyc.cyclic is not None
    np.testing.assert_allclose(modes(cyc, 10).frequencies_hz, modes(full, 10).frequencies_hz,
                               rtol=FREQ_RTOL, atol=0.0)


def test_blade_frames_evenly_spaced_to_round_off():
    # Regression: MJCF's 6 digits put blade 1 of a 3-blade rotor 4e-7 rad off
    # 120 deg; the equilibrium's hub then moved 1.4e-6 m off-centre and the
    # cyclic and full paths differed by 3e-4 on near-degenerate modes.
    for case, n in (("rotor3-bdamp.toml", 3), ("rotor6-offset", 6)):
        rotor = load_toml(CASES / case) if case.endswith(".toml") else load_case(case)
        model = build_model(rotor)
        for k in range(n):
            q = model.body_quat[mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY,
                                                  f"blade{k}/root")]
            # The frame's turn is in the root body's quaternion (attached frame).
            psi = 2.0 * math.atan2(q[3], q[0])
            diff = (psi - 2.0 * math.pi * k / n + math.pi) % (2.0 * math.pi) - math.pi
            assert abs(diff) < 1e-14, (case, k, diff)


def test_dissimilar_blades_fall_back_to_full_path(soft8):
    rotor = load_case("rotor4-soft").with_bodies(8)
    odd = dataclasses.replace(rotor, blade_overrides=((1, _with_tip_mass(rotor.blade)),))
    model = build_model(odd)
    assert "blade 1" in model_asymmetry(model)
    eq = equilibrium(model, 3.0)
    lin = linearise(model, eq)
    assert lin.cyclic is None and "blade 1" in lin.cyclic_note
    full = linearise(model, eq, cyclic=False)
    np.testing.assert_array_equal(lin.accel_q, full.accel_q)
    with pytest.raises(ValueError, match="no cyclic symmetry"):
        linearise(model, eq, cyclic=True)
    assert not any(n.startswith("cyclic symmetry") for n in modes(lin, 6).solver_notes)


def _with_tip_mass(blade):
    from rotorsim.sections import PointMass

    return dataclasses.replace(blade, point_masses=(PointMass(station=1.0, mass=5.0),))


def test_anisotropic_hub_has_no_symmetry():
    rotor = load_case("rotor4-soft").with_bodies(4)
    f = list(rotor.hub.frequencies)
    f[1] *= 1.1  # y spring stiffer than x
    model = build_model(dataclasses.replace(rotor, hub=dataclasses.replace(
        rotor.hub, frequencies=tuple(f))))
    assert "hub/x and hub/y differ" in model_asymmetry(model)
    lin = linearise(model, equilibrium(model, 3.0))
    assert lin.cyclic is None and "not isotropic" in lin.cyclic_note


def test_layout_needs_partners():
    cyc, why = cyclic_layout(("hub/x", "blade0/seg00/flap", "blade1/seg00/flap"))
    assert cyc is None and "hub/y" in why
    cyc, why = cyclic_layout(("blade0/seg00/flap",))
    assert cyc is None and "two blades" in why


def test_blocks_are_an_orthonormal_basis_that_p_leaves_alone(soft8):
    lin = linearise(soft8, equilibrium(soft8, 2.0))
    cyc = lin.cyclic
    p = cyc.operator().toarray()
    theta = 2.0 * math.pi / cyc.n_blades
    total = 0
    for k, basis in cyc.blocks():
        b = basis.toarray()
        total += b.shape[1] * (2 if np.iscomplexobj(b) else 1)  # K and N - K
        np.testing.assert_allclose(b.conj().T @ b, np.eye(b.shape[1]), rtol=0, atol=1e-14)
        if 0 < k < cyc.n_blades / 2:
            # Complex block: P multiplies it by exp(-i K theta).
            np.testing.assert_allclose(p @ b, np.exp(-1j * k * theta) * b, rtol=0, atol=1e-14)
        else:
            # Real block: P keeps its span (K = 0: identity; K = N/2: -1 on the blades).
            proj = b @ b.T
            np.testing.assert_allclose(proj @ (p @ b), p @ b, rtol=0, atol=1e-14)
    assert total == lin.n_dof


def test_cli_no_cyclic_gives_the_full_path_and_the_same_modes(capsys):
    from rotorsim.cli import main

    out = []
    for extra in ([], ["--no-cyclic"]):
        assert main(["modes", "rotor4-soft", "--speed", "5", "--modes", "6", "--bodies", "4",
                     "--json", *extra]) == 0
        out.append(json.loads(capsys.readouterr().out))
    with_sym, without = out
    assert any(n.startswith("cyclic symmetry") for n in with_sym["solver_notes"])
    assert not any(n.startswith("cyclic symmetry") for n in without["solver_notes"])
    np.testing.assert_allclose([m["frequency_hz"] for m in with_sym["modes"]],
                               [m["frequency_hz"] for m in without["modes"]],
                               rtol=FREQ_RTOL, atol=0.0)


def test_gyroscopic_shift_closed_form():
    """A whirling mass in the rotating frame above its frequency: K < 0, held by Coriolis.

    m z'' + 2 i Omega m z' + (k - m Omega^2) z = 0 (z = x + i y) has
    lambda = i (-Omega +- sqrt(k/m)) exactly: the fixed frame's +-omega_0,
    seen turning at Omega.
    """
    from rotorsim.common.eigsolve import gyroscopic

    m, k, omega = 2.0, 50.0, 9.0  # omega_0 = 5 rad/s < Omega
    mass = np.array([[m + 0j]])
    state = np.array([[0, 1], [-(k - m * omega**2) / m, -2j * omega]], dtype=complex)
    assert gyroscopic(mass, state, 1, 1) is None  # K < 0 and no shift offered
    # K_s = k - m (Omega + s)^2: definite for s near -Omega only.
    assert gyroscopic(mass, state, 1, 1, shifts=(0.1, omega)) is None
    sol = gyroscopic(mass, state, 1, 1, shifts=(0.1, -omega))
    assert sol is not None and "K indefinite" in sol.notes[0]
    # Both roots lie below 0; one per side of 0 is asked for (k = n = 1): the
    # nearest, -Omega + omega_0, and completeness claimed only inside it.
    np.testing.assert_allclose(sol.eigenvalues.imag, [-omega + math.sqrt(k / m)],
                               rtol=1e-12, atol=0)
    assert np.all(sol.eigenvalues.real == 0.0)
    assert sol.complete_below <= omega + math.sqrt(k / m)


@pytest.mark.parametrize("speed", [3.0, 4.0])
def test_indefinite_k1_block_solved_as_shifted_hermitian(soft8, speed):
    """Above the soft hub's frequency the K = 1 block's K is indefinite; a frame shift
    makes it definite (proof of neutral stability) and the Hermitian solver agrees with
    the dense solution of the whole system."""
    full, cyc = _pair(soft8, speed)
    m_cyc, m_full = modes(cyc, 24), modes(full, 24)
    assert any("K=1: K indefinite" in n for n in m_cyc.solver_notes)
    np.testing.assert_allclose(m_cyc.frequencies_hz, m_full.frequencies_hz, rtol=FREQ_RTOL,
                               atol=0.0)
    assert np.all(m_cyc.growth_rates_per_s == 0.0)
    np.testing.assert_allclose(m_full.growth_rates_per_s, 0.0, rtol=0.0, atol=GROWTH_ATOL)


def test_unstable_k1_block_keeps_the_dense_solver(soft8):
    """In the ground-resonance band no shift is definite: the dense solver, and growth."""
    lin = linearise(soft8, equilibrium(soft8, 5.0))
    m = modes(lin, 24)
    assert not any("indefinite" in n for n in m.solver_notes)
    assert "K=1: dense" in m.solver_notes[0]
    assert np.max(m.growth_rates_per_s) > 0.5


def test_blocks_asked_for_their_share_and_again_until_complete(soft8, monkeypatch):
    """Each nodal diameter is asked for ceil(n / N) modes; a union short of n modes
    inside its complete bound asks every block again for twice as many."""
    modal = importlib.import_module("rotorsim.analysis.modal")
    from rotorsim.common.eigsolve import EigenSolution

    real_gyro = modal.gyroscopic
    asked = []

    def stingy(mass, state, n, n_want, shifts=()):
        """The real solver without its margin: the n_want lowest |omega|, bound just past them."""
        asked.append(n_want)
        sol = real_gyro(mass, state, n, n_want, shifts=shifts)
        if sol is None:
            return None
        order = np.argsort(np.abs(sol.eigenvalues))
        keep, rest = order[:n_want], order[n_want:]
        bound = float(np.abs(sol.eigenvalues[rest]).min()) * (1 - 1e-12) if rest.size else \
            sol.complete_below
        return EigenSolution(sol.eigenvalues[keep], sol.vectors[:, keep], sol.solver,
                             min(bound, sol.complete_below), sol.notes)

    full, cyc = _pair(soft8, 3.0)
    monkeypatch.setattr(modal, "gyroscopic", stingy)
    got = modes(cyc, 24)
    assert asked[0] == 6 and max(asked) > 6  # 24 / 4 first, then more
    monkeypatch.undo()
    np.testing.assert_allclose(got.frequencies_hz, modes(full, 24).frequencies_hz,
                               rtol=FREQ_RTOL, atol=0.0)


def test_circulant_projection_equals_the_full_projection(soft8):
    """The per-K blocks of da/dq and da/dv from blade 0's columns only (their blade
    columns are made by P) equal B^H X B over the whole matrix (second method)."""
    cyclic_mod = importlib.import_module("rotorsim.analysis.cyclic")
    lin = linearise(soft8, equilibrium(soft8, 4.0))
    ranges = cyclic_mod._blade_ranges(lin.cyclic.index)
    assert ranges is not None  # MuJoCo numbers each blade's DOFs in one run
    for k, basis in lin.cyclic.blocks():
        for x in (lin.accel_q, lin.accel_v):
            full = cyclic_mod._project(basis, x)
            fast = cyclic_mod._project_circulant(lin.cyclic, k, ranges, basis, x)
            assert np.abs(fast - full).max() <= 1e-14 * np.abs(full).max()
