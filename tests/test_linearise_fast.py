"""The ``analytic_vel`` linearisation against today's transition path.

Analytic velocity derivatives (qDeriv) and centred differences of the forces
in q only must give the same modes: frequencies within 1e-7 relative, neutral
growth rates at the noise floor, damped growth rates within it of the
transition path's (docs/linearisation.md, "A cheaper linearisation").
"""

from __future__ import annotations

from pathlib import Path

import mujoco
import numpy as np
import pytest

from rotorsim import build_model, equilibrium, linearise, load_toml, modes
from rotorsim.cases import load_case
from rotorsim.common.eigsolve import GROWTH_THRESHOLD, NOISE_GROWTH
from rotorsim.examples import princeton_blade

CASES = Path(__file__).parent / "cases"
N_MODES = 17
FREQ_TOL = 1e-7


def _pair(model: mujoco.MjModel, speed_hz: float):
    eq = equilibrium(model, speed_hz)
    return (linearise(model, eq, linearisation="transition"),
            linearise(model, eq, linearisation="analytic_vel"))


@pytest.fixture(scope="module")
def blade_model() -> mujoco.MjModel:
    return build_model(princeton_blade(n_bodies=32))


def _lowest_dense(lin, count: int) -> np.ndarray:
    """The ``count`` lowest oscillatory eigenvalues [1/s] of the whole spectrum."""
    lam = np.linalg.eigvals(lin.state_matrix())
    lam = lam[lam.imag > 1e-4 * np.abs(lam)]
    return lam[np.argsort(lam.imag)][:count]


@pytest.mark.parametrize("speed", [0.0, 6.0])
def test_blade_frequencies_and_neutral_growth(blade_model, speed):
    old, new = _pair(blade_model, speed)
    assert new.linearisation == "analytic_vel" and new.dof_names == old.dof_names
    m_old, m_new = modes(old, N_MODES), modes(new, N_MODES)
    f_old, f_new = m_old.frequencies_hz, m_new.frequencies_hz
    assert len(f_new) == len(f_old) == N_MODES
    np.testing.assert_allclose(f_new, f_old, rtol=FREQ_TOL, atol=0)
    assert np.all(np.abs(m_new.growth_rates_per_s) < NOISE_GROWTH)
    # The general solver shows the raw noise (measured 1e-11 1/s, both paths).
    lam = _lowest_dense(new, N_MODES)
    assert np.max(np.abs(lam.real)) < 1e-9
    np.testing.assert_allclose(lam.imag, _lowest_dense(old, N_MODES).imag, rtol=FREQ_TOL)


def test_blade_jacobians_agree(blade_model):
    old, new = _pair(blade_model, 6.0)
    a_old, a_new = old.state_matrix(), new.state_matrix()
    n = new.n_dof
    dq, dv = (slice(n, None), slice(None, n)), (slice(n, None), slice(n, None))
    # Position block: the same centred differences of the same forces.
    assert np.abs(a_new[dq] - a_old[dq]).max() < 1e-9 * np.abs(a_old[dq]).max()
    # Velocity block: analytic against the transition path's differences.
    assert np.abs(a_new[dv] - a_old[dv]).max() < 1e-6 * np.abs(a_old[dv]).max()
    np.testing.assert_array_equal(new.accel_jacobian(), a_new[dq])
    # K and C (drive prescribed) give the same system to the drive's coupling.
    minv_k = np.linalg.solve(new.mass, new.stiffness)
    assert np.abs(minv_k + a_new[dq]).max() < 1e-8 * np.abs(minv_k).max()


def test_soft_rotor_unstable_and_neutral():
    old, new = _pair(build_model(load_case("rotor4-soft")), 5.0)
    m_old, m_new = modes(old, N_MODES), modes(new, N_MODES)
    np.testing.assert_allclose(m_new.frequencies_hz, m_old.frequencies_hz, rtol=FREQ_TOL, atol=0)
    g_old, g_new = m_old.growth_rates_per_s, m_new.growth_rates_per_s
    neutral = np.abs(g_old) < NOISE_GROWTH
    assert neutral.sum() >= N_MODES - 2
    assert np.all(np.abs(g_new[neutral]) < NOISE_GROWTH)
    # The coalesced pair (growth +-2.06 1/s at one frequency) may come in
    # either order, so the unstable ones are compared as a set.
    unstable = g_old > GROWTH_THRESHOLD
    assert unstable.any()  # ground resonance, 2.06 1/s
    np.testing.assert_allclose(np.sort(g_new[g_new > GROWTH_THRESHOLD]), np.sort(g_old[unstable]),
                               rtol=0, atol=NOISE_GROWTH)


@pytest.mark.parametrize(("case", "speed"), [("rotor3-bdamp.toml", 3.0),
                                             ("hinged-rigid.toml", 4.0)])
def test_damped_cases_growth_rates(case, speed):
    old, new = _pair(build_model(load_toml(CASES / case)), speed)
    m_old, m_new = modes(old, 10), modes(new, 10)
    np.testing.assert_allclose(m_new.frequencies_hz, m_old.frequencies_hz, rtol=FREQ_TOL, atol=0)
    np.testing.assert_allclose(m_new.growth_rates_per_s, m_old.growth_rates_per_s,
                               rtol=1e-9, atol=NOISE_GROWTH)
    # The whole spectrum's rightmost eigenvalue (what stability scans).
    r_old = np.max(np.linalg.eigvals(old.state_matrix()).real)
    r_new = np.max(np.linalg.eigvals(new.state_matrix()).real)
    assert abs(r_new - r_old) < NOISE_GROWTH


def test_forward_differences_and_bad_input(blade_model):
    eq = equilibrium(blade_model, 6.0)
    ref = modes(linearise(blade_model, eq, linearisation="analytic_vel"), N_MODES)
    fwd = modes(linearise(blade_model, eq, linearisation="analytic_vel", centered=False), N_MODES)
    np.testing.assert_allclose(fwd.frequencies_hz, ref.frequencies_hz, rtol=1e-5)
    with pytest.raises(ValueError, match="linearisation must be"):
        linearise(blade_model, eq, linearisation="analytic")
    with pytest.raises(ValueError, match="transition path"):
        modes(linearise(blade_model, eq, linearisation="analytic_vel"), 3, eigen_method="log")


def test_model_state_restored(blade_model):
    eq = equilibrium(blade_model, 6.0)
    opt = (blade_model.opt.integrator, blade_model.opt.timestep, blade_model.opt.disableflags)
    data = mujoco.MjData(blade_model)
    a = linearise(blade_model, eq, linearisation="analytic_vel", data=data)
    assert (blade_model.opt.integrator, blade_model.opt.timestep,
            blade_model.opt.disableflags) == opt
    np.testing.assert_array_equal(data.qpos, eq.qpos)
    np.testing.assert_array_equal(data.qvel, eq.qvel)
    assert data.time == 0.0
    b = linearise(blade_model, eq, linearisation="analytic_vel")
    np.testing.assert_array_equal(a.state_matrix(), b.state_matrix())


def test_cli_modes_takes_the_cheaper_linearisation(capsys):
    """``modes --linearisation analytic_vel`` gives today's frequencies (reference: transition)."""
    import json

    from rotorsim.cli import main

    out = {}
    for method in ("transition", "analytic_vel"):
        assert main(["modes", "princeton-blade", "--speed", "6", "--modes", "8", "--json",
                     "--linearisation", method]) == 0
        out[method] = [m["frequency_hz"] for m in json.loads(capsys.readouterr().out)["modes"]]
    np.testing.assert_allclose(out["analytic_vel"], out["transition"], rtol=1e-7, atol=0)


def test_inverse_path_keeps_actuator_forces_whatever_centered():
    # Regression: the inverse path passed ``centered`` as mjd_inverseFD's
    # flg_actuation, so centered=False dropped the forces of actuators (here
    # a lag damper as a velocity servo on one blade's hinge) from C.
    from rotorsim.build import to_xml

    xml = to_xml(load_toml(CASES / "hinged-rigid.toml"))
    kv = 800.0  # [N m s/rad]
    xml = xml.replace("</actuator>",
                      f'<velocity name="damper" joint="blade0/hinge/lag" kv="{kv}"/></actuator>')
    model = mujoco.MjModel.from_xml_string(xml)
    eq = equilibrium(model, 4.0)
    ref = linearise(model, eq, linearisation="analytic_vel")
    j = ref.dof_names.index("blade0/hinge/lag")
    for centered in (True, False):
        inv = linearise(model, eq, linearisation="inverse", centered=centered)
        # The damper's kv is in C on every path (FD step 1e-6: atol 1e-3 of kv).
        assert inv.damping[j, j] == pytest.approx(ref.damping[j, j], rel=0, abs=1e-3 * kv)
        assert ref.damping[j, j] >= kv
