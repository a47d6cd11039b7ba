"""Builder: every generated MJCF loads in stock MuJoCo and steps without warnings."""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path

import mujoco
import numpy as np
import pytest

from rotorsim import build_model, load_case, to_xml
from rotorsim.build import blade_layout, omega_max_estimate, sim_timestep
from rotorsim.build.__main__ import write_all
from rotorsim.build.names import parse_dof
from rotorsim.build.physics import hub_stiffness, rigid_inertia
from rotorsim.cases import case_names
from rotorsim.examples import princeton_blade, princeton_rotor

MJCF = Path(__file__).resolve().parent.parent / "mjcf"


@pytest.mark.parametrize("case", case_names())
def test_committed_mjcf_is_fresh(case):
    """Regenerate with: python -m rotorsim.build"""
    path = MJCF / f"{case}.xml"
    assert path.exists(), f"{path} missing: run python -m rotorsim.build"
    assert path.read_text() == to_xml(load_case(case)), f"{path} is stale: python -m rotorsim.build"


@pytest.mark.parametrize("case", case_names())
def test_mjcf_loads_and_steps_without_warning(case):
    model = mujoco.MjModel.from_xml_path(str(MJCF / f"{case}.xml"))
    data = mujoco.MjData(model)
    data.ctrl[0] = 2 * np.pi * 1.0  # governor towards 1 Hz
    mujoco.mj_step(model, data, nstep=200)
    assert all(w.number == 0 for w in data.warning), [w.number for w in data.warning]
    assert np.all(np.isfinite(data.qpos))


def test_xml_is_deterministic(tmp_path):
    # Two independent writes of every case: same bytes.
    a, b = write_all(tmp_path / "a"), write_all(tmp_path / "b")
    assert [p.read_bytes() for p in a] == [p.read_bytes() for p in b]


def test_naming_scheme_and_dofs():
    model = build_model(princeton_rotor(n_blades=3, n_bodies=4))
    names = [model.joint(i).name for i in range(model.njnt)]
    assert names[0] == "drive"
    assert names[1:7] == ["hub/x", "hub/y", "hub/z", "hub/rx", "hub/ry", "hub/rz"]
    assert "blade2/seg03/lag" in names
    kinds = [parse_dof(n).kind for n in names[7:]]
    assert kinds.count("flap") == 12 and kinds.count("axial") == 12
    assert model.nv == 1 + 6 + 3 * 4 * 4


def test_mass_and_inertia_match_the_beam():
    rotor = princeton_rotor(n_blades=4, n_bodies=8)
    model = build_model(rotor)
    blade_mass = rotor.blade.mass
    # All blade mass is in the chain (root piece + segments); hub node ~0.
    np.testing.assert_allclose(model.body_subtreemass[1] - 1.0, 4 * blade_mass, rtol=1e-6, atol=0)
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    full = np.zeros((model.nv, model.nv))
    mujoco.mj_fullM(model, data, full)
    mass, inertia = rigid_inertia(rotor)
    # Generalised masses of the hub DOFs are the rigid rotor's (NOTES).
    np.testing.assert_allclose(np.diag(full)[1:4], mass, rtol=1e-6, atol=0)
    np.testing.assert_allclose(np.diag(full)[4:7], inertia, rtol=1e-5, atol=0)


def test_hub_stiffness_convention():
    """Hub frequencies c_i become k_i = (2 pi c_i)^2 m_i with the rigid rotor's m_i."""
    rotor = princeton_rotor()
    mass, (ixx, iyy, izz) = rigid_inertia(rotor)
    assert mass == pytest.approx(4 * 27.96 * 8.0, rel=1e-12, abs=0)
    # Four blades: I_zz = 4 mu L^3/3 + section terms, I_xx = I_yy = I_zz / 2 + ...
    assert izz == pytest.approx(4 * (27.96 * 8.0**3 / 3 + 8.0 * 0.0932), rel=1e-9, abs=0)
    k = hub_stiffness(rotor)
    assert k[0] == pytest.approx((2 * math.pi * 20.0) ** 2 * mass, rel=1e-12, abs=0)
    assert k[5] == pytest.approx((2 * math.pi * 50.0) ** 2 * izz, rel=1e-12, abs=0)
    assert hub_stiffness(dataclasses.replace(rotor, hub=None)) == (math.inf,) * 6


def test_hencky_layout():
    root, bodies = blade_layout(princeton_blade(n_bodies=4).blade)
    assert root == pytest.approx(1.0, rel=1e-12, abs=0)
    assert [x for x, _ in bodies] == pytest.approx([1.0, 3.0, 5.0, 7.0], rel=1e-12, abs=0)
    assert bodies[-1][1] == pytest.approx(1.0, rel=1e-12, abs=0)


def test_timestep_rule_bounds_the_highest_mode():
    rotor = princeton_blade(n_bodies=8)
    model = build_model(rotor)
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    full = np.zeros((model.nv, model.nv))
    mujoco.mj_fullM(model, data, full)
    k = np.diag(model.jnt_stiffness[model.dof_jntid])
    import scipy.linalg

    w_max = np.sqrt(scipy.linalg.eigh(k[1:, 1:], full[1:, 1:], eigvals_only=True)[-1])
    assert omega_max_estimate(rotor) >= w_max
    assert sim_timestep(rotor) * w_max < 2.0  # symplectic Euler stability limit
