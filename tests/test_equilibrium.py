"""Spun-up equilibrium: Newton's answer equals a slow, damped spin-up's end state."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import mujoco
import numpy as np
import pytest

from rotorsim import EquilibriumError, build_model, equilibrium, load_case
from rotorsim.examples import princeton_blade

CASES = Path(__file__).parent / "cases"


def test_newton_converges_and_stretches_the_blade(blade_model):
    eq = equilibrium(blade_model, 6.0)
    assert eq.residual < 1e-8
    assert 1 <= eq.iterations <= 6
    axial = [i for i in range(blade_model.njnt) if blade_model.joint(i).name.endswith("/axial")]
    stretch = sum(eq.qpos[blade_model.jnt_qposadr[j]] for j in axial)
    # Tip stretch of a uniform bar: mu Omega^2 L^3 / (3 EA).
    mu, ea, omega, length = 27.96, 71.73e9 * 0.01, 2 * np.pi * 6.0, 8.0
    np.testing.assert_allclose(stretch, mu * omega**2 * length**3 / (3 * ea), rtol=2e-3, atol=0)


def test_zero_speed_is_the_reference_configuration(blade_model):
    eq = equilibrium(blade_model, 0.0)
    assert eq.iterations == 0
    np.testing.assert_array_equal(eq.qpos, blade_model.qpos0)


def test_spin_up_ends_in_the_newton_equilibrium():
    rotor = princeton_blade(n_bodies=4, dofs=("axial", "lag"))
    blade = dataclasses.replace(rotor.blade, damping_time=2e-2)
    model = build_model(dataclasses.replace(rotor, blade=blade))
    speed = 3.0
    eq = equilibrium(model, speed)
    data = mujoco.MjData(model)
    omega = 2 * np.pi * speed
    steps = int(round(8.0 / model.opt.timestep))
    ramp = int(round(2.0 / model.opt.timestep))
    for i in range(steps):
        data.ctrl[0] = omega * min(1.0, i / ramp)  # slow governor ramp
        mujoco.mj_step(model, data)
    np.testing.assert_allclose(data.qvel[0], omega, rtol=1e-6, atol=0)
    np.testing.assert_allclose(data.qpos[1:], eq.qpos[1:], rtol=1e-3, atol=1e-8)
    np.testing.assert_allclose(data.qvel[1:], 0.0, rtol=0, atol=1e-5)


def test_non_convergence_is_an_error(blade_model):
    with pytest.raises(EquilibriumError, match="did not converge"):
        equilibrium(blade_model, 6.0, max_iter=1, tol=1e-14)


def test_an_rk4_model_has_the_same_equilibrium(tmp_path):
    """A simulation's model runs RK4, which mjd_inverseFD refuses: ``rotorsim simulate
    --start equilibrium`` on an elastic hinged rotor stopped with a MuJoCo FatalError.
    The equilibrium does not depend on the integrator (regression test)."""
    from pathlib import Path

    from rotorsim.cases import load_case
    from rotorsim.sim.simulate import simulate

    # Newton's Jacobian (mjd_inverseFD) is needed on this one; 4 bodies keep it quick.
    case = str(Path(__file__).parent / "cases" / "elastic-failed-damper.toml")
    rotor = load_case(case, overrides=["blade.n_bodies=4"])
    model = build_model(rotor)
    ref = equilibrium(model, 4.0)
    model.opt.integrator = mujoco.mjtIntegrator.mjINT_RK4
    eq = equilibrium(model, 4.0)
    assert model.opt.integrator == mujoco.mjtIntegrator.mjINT_RK4  # the caller's is kept
    np.testing.assert_allclose(eq.qpos, ref.qpos, rtol=0, atol=1e-12)
    res = simulate(rotor, 4.0, 0.02, start="equilibrium", hold_s=0.0,
                   out=tmp_path / "run.mcap")
    assert res.status == "ok" and (tmp_path / "run.mcap").stat().st_size > 0




def test_free_hub_axes_with_a_mass_centre_offset():
    """A hub given stiffness 0 on z and its rotations (left free by the builder) and a
    blade whose mass centre is off its axis: the offset bends the blades at speed, the
    Newton step met the free DOFs' singular Jacobian and numpy's bare "Singular matrix"
    stopped the analysis (regression test). Reference: a balanced two-blade rotor puts
    no net force on the hub, so the free axes stay at 0 and the equilibrium exists;
    their double zeros are rigid modes, not 2.5e-9 Hz "oscillations"."""
    from rotorsim import mbs_modes

    rotor = load_case(CASES / "free-hub-offset-cg.toml")
    model = build_model(rotor)
    eq = equilibrium(model, 5.0)
    assert eq.residual < 1e-8
    names = [mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_JOINT, j) for j in range(model.njnt)]
    for axis in ("z", "rx", "ry", "rz"):
        assert eq.qpos[names.index(f"hub/{axis}")] == pytest.approx(0.0, abs=1e-12)
    lag = [n for n in names if n.endswith("/lag")]
    assert max(abs(eq.qpos[names.index(n)]) for n in lag) > 1e-6  # the offset bent them
    m = mbs_modes(rotor, 5.0, n_modes=8)
    assert np.all(m.frequencies_hz > 1.0), m.frequencies_hz
    assert m.aperiodic_eigenvalues.size == 4
    assert np.all(np.abs(m.aperiodic_eigenvalues) < 1e-6)




def test_newton_backtracks_where_the_full_step_overshoots():
    """One twisted blade with an offset mass centre on a hub free to tilt (a random
    description found by fuzzing): full Newton steps overshot and the equilibrium at
    2 Hz stopped after 25 iterations (regression test). Reference: the equilibrium's
    own definition, zero joint accelerations, checked on a fresh forward pass."""
    model = build_model(load_case(CASES / "one-blade-free-tilt.toml"))
    eq = equilibrium(model, 2.0)
    data = mujoco.MjData(model)
    data.qpos[:], data.qvel[:] = eq.qpos, eq.qvel
    data.ctrl[0] = 2 * np.pi * 2.0
    mujoco.mj_forward(model, data)
    drive = [mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_JOINT, j)
             for j in range(model.njnt)].index("drive")
    assert np.max(np.abs(np.delete(data.qacc, drive))) < 1e-8
    # Where it still fails, the error names the axes nothing holds.
    with pytest.raises(EquilibriumError, match=r"no spring on hub/z, hub/rx, hub/ry, hub/rz"):
        equilibrium(model, 5.0)
