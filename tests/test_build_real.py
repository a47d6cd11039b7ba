"""Builder on every blade the description allows: tables, twist, offsets, point masses,
hinges, rigid blades, blades that differ (``docs/discretisation.md``).

Each test names its independent reference: a closed form, a published table,
the rotating-beam FE, scipy quadrature, or MuJoCo's own composite inertia.
"""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path

import mujoco
import numpy as np
import pytest
import scipy.linalg
import tomllib
from scipy import integrate

from rotorsim import load_case, mbs_modes, to_xml
from rotorsim.build import (
    HINGE_OMEGA_FLOOR,
    build_model,
    omega_max_estimate,
    plan_blade,
    rigid_inertia,
    sim_timestep,
)
from rotorsim.build.discretise import compliance, table_span, uniform_section, uniform_span
from rotorsim.cli import main
from rotorsim.sections import HingeSpec, PointMass, SectionTable
from rotorsim.spec import BeamSection, BladeSpec, HubSpec, RotorSpec, SpecError

CASES = Path(__file__).resolve().parent / "cases"
# Hammond's rigid blade of tests/cases/hinged-rigid.toml.
E_HINGE, S_BLADE, I_BLADE, C_LAG = 0.3048, 289.1, 1084.7, 300.0


def _steps_cleanly(model: mujoco.MjModel, n: int = 200) -> None:
    """Load-and-step check of tests/test_build.py: no MuJoCo warning, finite state."""
    data = mujoco.MjData(model)
    data.ctrl[0] = 2 * np.pi * 1.0
    mujoco.mj_step(model, data, nstep=n)
    assert all(w.number == 0 for w in data.warning), [w.number for w in data.warning]
    assert np.all(np.isfinite(data.qpos))


def _with_table(rotor: RotorSpec, table: SectionTable, **blade: object) -> RotorSpec:
    return dataclasses.replace(rotor, blade=dataclasses.replace(
        rotor.blade, section=None, sections=table, **blade))


def _family_freqs(modes, family: str) -> np.ndarray:
    """|lambda| [rad/s] of the modes labelled ``family``, ascending."""
    return np.sort([abs(lam) for lam, lab in zip(modes.eigenvalues, modes.labels, strict=True)
                    if lab.family == family])


def _tapered() -> RotorSpec:
    return load_case(CASES / "tapered-blade.toml")


# -- section tables -------------------------------------------------------------------------

def test_two_station_table_is_the_princeton_blade():
    """Reference: the built-in princeton-blade ([blade.section], the paper's blade)."""
    ref = load_case("princeton-blade")
    tab = _with_table(ref, SectionTable.uniform(ref.blade.section))
    assert to_xml(tab) == to_xml(ref)
    for speed in (0.0, 6.0):
        a, b = mbs_modes(ref, speed, n_modes=12), mbs_modes(tab, speed, n_modes=12)
        np.testing.assert_allclose(b.frequencies_hz, a.frequencies_hz, rtol=1e-9, atol=0)


def test_table_integration_reduces_to_the_closed_forms():
    """Reference: the uniform box closed forms (mu l, l^3/12 terms, EI/d)."""
    sec = load_case("princeton-blade").blade.section
    table = SectionTable.uniform(sec)
    closed = uniform_span(uniform_section(load_case("princeton-blade").blade), 0.25)
    # The integration path on the same section, over a span between stations.
    got = table_span(table, 8.0, 2.0, 2.25)
    assert got.mass == pytest.approx(closed.mass, rel=1e-13, abs=0)
    np.testing.assert_allclose(got.com, closed.com, rtol=1e-13, atol=1e-15)
    np.testing.assert_allclose(got.inertia, closed.inertia, rtol=1e-12, atol=1e-16)
    k = 1.0 / compliance(table, "ei_flap", 8.0, 2.0, 2.25)
    assert k == pytest.approx(sec.ei_flap / 0.25, rel=1e-13, abs=0)


def test_compliance_integral_is_exact_for_linear_stiffness():
    """Reference: scipy quadrature of ds / EI(s) over a span crossing two stations."""
    t = _tapered().blade.sections
    def ei(x: float) -> float:
        return float(np.interp(x / 8.0, t.station, t.ei_flap))
    ref = sum(integrate.quad(lambda x: 1.0 / ei(x), a, b, epsabs=0, epsrel=1e-13)[0]
              for a, b in ((1.5, 2.0), (2.0, 4.0), (4.0, 4.5)))
    assert compliance(t, "ei_flap", 8.0, 1.5, 4.5) == pytest.approx(ref, rel=1e-11, abs=0)


def test_tapered_body_masses_sum_to_the_table_integral():
    """Reference: trapezoid of mu over the stations times L plus the 3 kg tip mass,
    and the exact first moment of the piecewise-linear mu."""
    rotor = _tapered()
    t, length = rotor.blade.sections, rotor.blade.length
    mass = float(np.trapezoid(t.mass_per_length, t.station)) * length + 3.0
    x, mu = np.asarray(t.station) * length, np.asarray(t.mass_per_length)
    a, b = x[:-1], x[1:]
    first = float(np.sum((b - a) * (mu[:-1] * (2 * a + b) + mu[1:] * (a + 2 * b)) / 6.0))
    first += 3.0 * length
    plan = plan_blade(rotor.blade)
    assert sum(p.inertial.mass for p in plan.bodies) == pytest.approx(mass, rel=1e-12, abs=0)
    moment = sum(p.inertial.mass * (p.start + p.inertial.com[0]) for p in plan.bodies)
    assert moment == pytest.approx(first, rel=1e-12, abs=0)
    model = build_model(rotor)
    # MJCF keeps 6 digits per body mass.
    assert model.body_subtreemass[1] - 1.0 == pytest.approx(mass, rel=1e-6, abs=0)
    tip = plan.bodies[-1]
    half = table_span(t, length, tip.start, length).mass
    assert tip.inertial.mass == pytest.approx(half + 3.0, rel=1e-12, abs=0)
    _steps_cleanly(model)


def test_point_masses_go_to_the_body_holding_their_station():
    """Reference: the stated rule (joint station -> outboard body, station 1 -> tip)."""
    base = load_case("princeton-blade").with_bodies(4)  # joints at 1, 3, 5, 7 m
    pms = (PointMass(0.375, 2.0), PointMass(1.0, 1.5), PointMass(0.0, 0.5, (0.1, 0.2, 0.3)))
    blade = dataclasses.replace(base.blade, point_masses=pms)
    plan = plan_blade(blade)
    plain = {p.name: p.inertial for p in plan_blade(base.blade).bodies}
    added = {p.name: p.inertial.mass - plain[p.name].mass for p in plan.bodies}
    assert added == pytest.approx({"root": 0.5, "seg00": 0.0, "seg01": 2.0, "seg02": 0.0,
                                   "seg03": 1.5}, rel=1e-12, abs=1e-12)
    seg01 = plan.body("seg01").inertial
    # Parallel axes: 2 kg at the body's origin (x = 3 m) shifts its centre inboard.
    m0 = plain["seg01"].mass
    assert seg01.com[0] == pytest.approx(m0 * 1.0 / (m0 + 2.0), rel=1e-12, abs=0)
    root = plan.body("root").inertial.inertia
    # On the axis: the pitch inertia adds without a parallel-axis term.
    assert root[0, 0] == pytest.approx(plain["root"].inertia[0, 0] + 0.1, rel=1e-12, abs=0)
    _steps_cleanly(build_model(dataclasses.replace(base, blade=blade)))


# -- twist and mass-centre offset -----------------------------------------------------------

def _twisted_tapered(n_bodies: int = 16) -> RotorSpec:
    rotor = _tapered().with_bodies(n_bodies)
    table = dataclasses.replace(rotor.blade.sections, twist_deg=(0.0, -3.0, -6.0, -9.0, -12.0),
                                cg_offset=(0.02,) * 5)
    return _with_table(rotor, table)


def test_twist_turns_the_joint_axes_and_the_mass_centres():
    """Reference: the stated convention (nose-up +theta about +x, flap about -y')."""
    rotor = _twisted_tapered()
    model = build_model(rotor)
    d = rotor.blade.length / rotor.blade.n_bodies
    for i in (0, 5, 15):
        theta = math.radians(-12.0 * (i + 0.5) * d / rotor.blade.length)
        flap = model.joint(f"blade0/seg{i:02d}/flap").axis
        lag = model.joint(f"blade0/seg{i:02d}/lag").axis
        np.testing.assert_allclose(flap, [0, -math.cos(theta), -math.sin(theta)], atol=2e-6)
        np.testing.assert_allclose(lag, [0, -math.sin(theta), math.cos(theta)], atol=2e-6)
        np.testing.assert_allclose(model.joint(f"blade0/seg{i:02d}/torsion").axis, [1, 0, 0])
    body = model.body("blade0/seg05")
    centre = math.radians(-12.0 * (5.5 * d + d / 2) / rotor.blade.length)
    # Mass centre at e along the twisted chord (0, cos, sin): to 1e-3 of e (twist over a span).
    np.testing.assert_allclose(body.ipos[1:], [0.02 * math.cos(centre), 0.02 * math.sin(centre)],
                               rtol=0, atol=2e-5)
    _steps_cleanly(model)


def test_constant_twist_leaves_the_nonrotating_frequencies():
    """Reference: rotational invariance, the untwisted princeton blade at 0 Hz (the
    principal axes turn together, so the non-rotating beam's frequencies cannot change)."""
    ref = load_case("princeton-blade").with_bodies(16)
    table = dataclasses.replace(SectionTable.uniform(ref.blade.section), twist_deg=(30.0, 30.0))
    got = mbs_modes(_with_table(ref, table), 0.0, n_modes=10).frequencies_hz
    want = mbs_modes(ref, 0.0, n_modes=10).frequencies_hz
    # MJCF stores axes and quaternions to 6 digits: measured 6e-7.
    np.testing.assert_allclose(got, want, rtol=1e-5, atol=0)


# -- hinges and rigid blades ----------------------------------------------------------------

@pytest.fixture(scope="module")
def hinged_rigid() -> RotorSpec:
    return load_case(CASES / "hinged-rigid.toml")


def test_rigid_blade_model(hinged_rigid):
    """Reference: the description's m, S, I (mass at S/m, I - S^2/m about the centre)."""
    model = build_model(hinged_rigid)
    body = model.body("blade0/seg00")
    # MJCF keeps 6 significant digits: up to 5e-6 relative.
    assert body.mass[0] == pytest.approx(94.9, rel=5e-6, abs=0)
    assert body.ipos[0] == pytest.approx(S_BLADE / 94.9, rel=5e-6, abs=0)
    np.testing.assert_allclose(body.inertia, [1e-9 * I_BLADE, I_BLADE - S_BLADE**2 / 94.9,
                                              I_BLADE - S_BLADE**2 / 94.9], rtol=1e-5)
    names = [model.joint(i).name for i in range(model.njnt)]
    assert names == ["drive", "blade0/hinge/flap", "blade0/hinge/lag"]
    assert model.joint("blade0/hinge/lag").damping[0] == pytest.approx(C_LAG, rel=1e-12)
    _steps_cleanly(model)


@pytest.mark.parametrize("speed", [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0, 10.0])
def test_hinged_rigid_blade_matches_the_closed_forms(hinged_rigid, speed):
    """Reference: rigid blade on offset hinges, w_lag^2 = e S W^2 / I,
    w_flap^2 = (1 + e S / I) W^2, zeta_lag = c / (2 I w_lag) (0 Hz: both 0, skipped)."""
    omega = 2 * math.pi * speed
    w_lag = math.sqrt(E_HINGE * S_BLADE / I_BLADE) * omega
    w_flap = math.sqrt(1 + E_HINGE * S_BLADE / I_BLADE) * omega
    modes = mbs_modes(hinged_rigid, speed, n_modes=2)
    lag = [lam for lam, lab in zip(modes.eigenvalues, modes.labels, strict=True)
           if lab.family == "lag"]
    assert len(lag) == 1
    assert abs(lag[0]) == pytest.approx(w_lag, rel=1e-4, abs=0)
    assert -lag[0].real / abs(lag[0]) == pytest.approx(C_LAG / (2 * I_BLADE * w_lag), rel=1e-4,
                                                       abs=0)
    assert _family_freqs(modes, "flap") == pytest.approx([w_flap], rel=1e-4, abs=0)


def test_hinged_simulation_step_resolves_10_hz(hinged_rigid):
    """Reference: the closed forms above; semi-implicit Euler at the MJCF's step
    (the hinge floor, 0.5 ms) at 10 Hz. Measured: lag 3e-5, flap 4e-5 relative."""
    model = build_model(hinged_rigid)
    assert model.opt.timestep == pytest.approx(0.5 / HINGE_OMEGA_FLOOR, rel=1e-6)
    omega = 2 * math.pi * 10.0
    w_lag = math.sqrt(E_HINGE * S_BLADE / I_BLADE) * omega
    zeta = C_LAG / (2 * I_BLADE * w_lag)
    w_flap = math.sqrt(1 + E_HINGE * S_BLADE / I_BLADE) * omega
    data = mujoco.MjData(model)
    lag, flap = (model.joint(f"blade0/hinge/{d}").qposadr[0] for d in ("lag", "flap"))
    data.qvel[0] = data.ctrl[0] = omega
    data.qpos[lag] = data.qpos[flap] = 1e-4  # small: the flap-lag Coriolis coupling is quadratic
    n = int(6 * 2 * math.pi / w_lag / model.opt.timestep)
    q = np.empty((n, 2))
    for i in range(n):
        q[i] = data.qpos[lag], data.qpos[flap]
        mujoco.mj_step(model, data)
    t = np.arange(n) * model.opt.timestep

    def crossing_rate(y: np.ndarray) -> float:
        i = np.where(np.sign(y[:-1]) != np.sign(y[1:]))[0]
        tz = t[i] - y[i] * (t[i + 1] - t[i]) / (y[i + 1] - y[i])
        return math.pi / float(np.mean(np.diff(tz)))

    assert crossing_rate(q[:, 0]) == pytest.approx(w_lag * math.sqrt(1 - zeta**2), rel=2e-4)
    assert crossing_rate(q[:, 1]) == pytest.approx(w_flap, rel=2e-4)


def test_hinged_step_follows_the_rotor_speed_above_10_hz(hinged_rigid):
    """The hinge floor keeps 200 steps per revolution at the run's speed above
    10 Hz (before, the step stayed 0.5 ms: 100 steps per revolution at 20 Hz) and
    is unchanged up to 10 Hz; the MJCF keeps the speed-free step."""
    from rotorsim.sim import simulate

    floor = 0.5 / HINGE_OMEGA_FLOOR
    res = simulate(hinged_rigid, 20.0, 0.05, spinup_s=0.02, hold_s=0.01, perturb="none",
                   linear=False)
    assert res.dt == pytest.approx(1.0 / 4000.0, rel=1e-12)
    assert simulate(hinged_rigid, 8.0, 0.05, spinup_s=0.02, hold_s=0.01, perturb="none",
                    linear=False).dt == pytest.approx(floor, rel=1e-12)
    for speed in (0.0, 4.0, 10.0):
        assert sim_timestep(hinged_rigid, speed_hz=speed) == pytest.approx(floor, rel=1e-15)
    for speed in (20.0, 35.0):
        assert sim_timestep(hinged_rigid, speed_hz=speed) == pytest.approx(
            1.0 / (200 * speed), rel=1e-15)
        assert omega_max_estimate(hinged_rigid, speed_hz=speed) == pytest.approx(
            100.0 * speed, rel=1e-15)
    assert build_model(hinged_rigid).opt.timestep == pytest.approx(floor, rel=1e-6)


def test_spin_up_divergence_of_a_free_lag_hinge_says_what_to_try(hinged_rigid):
    """hinged-rigid (free lag hinge with damper) cannot follow a spin-up from rest:
    the run stops, and its reason names the spin-up and --start equilibrium; started
    at speed the same run is sound."""
    from rotorsim.sim import simulate

    res = simulate(hinged_rigid, 5.0, 2.0, spinup_s=1.5, hold_s=0.1, perturb="none",
                   linear=False)
    assert res.status == "diverged"
    assert "hinge/lag" in res.reason and "during the spin-up from rest" in res.reason
    assert "--start equilibrium" in res.reason
    ok = simulate(hinged_rigid, 5.0, 0.5, hold_s=0.1, perturb="lag:0:0.01", linear=False,
                  start="equilibrium")
    assert ok.status == "ok", ok.reason


def _hinged_tapered(scheme: str) -> RotorSpec:
    """Tapered blade, very stiff in bending, root 0.2 m, flap and lag hinges at 0.6 m."""
    t = _tapered().blade.sections
    stiff = dataclasses.replace(t, ei_flap=tuple(v * 1e4 for v in t.ei_flap),
                                ei_lag=tuple(v * 1e3 for v in t.ei_lag))
    blade = BladeSpec(section=None, sections=stiff, length=8.0, n_bodies=8, dofs=("flap", "lag"),
                      scheme=scheme, root_offset=0.2, point_masses=(PointMass(1.0, 3.0),),
                      hinge=HingeSpec(offset=0.6, dofs=("flap", "lag")))
    return RotorSpec(blade=blade, name=f"hinged-tapered-{scheme}")


@pytest.mark.parametrize("scheme", ["hencky", "uniform"])
def test_stiff_hinged_chain_tends_to_the_rigid_closed_forms(scheme):
    """Reference: the rigid blade on offset hinges with S, I from scipy quadrature of the
    table outboard of the hinge: w_flap^2 = W^2 (C - A + e S) / B, w_lag^2 = W^2 e S / C
    (A, B, C the pitch, flap, lag inertias about the hinge). Measured 2e-6 at 2 and 6 Hz."""
    rotor = _hinged_tapered(scheme)
    model = build_model(rotor)
    joints = {model.joint(i).name: model.body(model.jnt_bodyid[i]).name
              for i in range(model.njnt)}
    carrier = "blade0/root" if scheme == "hencky" else "blade0/seg00"
    assert joints["blade0/hinge/flap"] == joints["blade0/hinge/lag"] == carrier
    assert model.body("blade0/inboard").jntnum[0] == 0
    assert ("blade0/seg00/flap" in joints) == (scheme == "hencky")
    _steps_cleanly(model)
    t, length, xh = rotor.blade.sections, 8.0, 0.4

    def q(f) -> float:
        edges = [xh, 2.0, 4.0, 6.0, 8.0]
        return sum(integrate.quad(f, a, b, epsabs=0, epsrel=1e-13)[0]
                   for a, b in zip(edges[:-1], edges[1:], strict=True))

    def col(name: str):
        return lambda x: np.interp(x / length, t.station, getattr(t, name))

    mu, rif, ril = col("mass_per_length"), col("rot_inertia_flap"), col("rot_inertia_lag")
    s_h = q(lambda x: mu(x) * (x - xh)) + 3.0 * (length - xh)
    i_r = q(lambda x: mu(x) * (x - xh) ** 2) + 3.0 * (length - xh) ** 2
    a, b, c = q(lambda x: rif(x) + ril(x)), i_r + q(rif), i_r + q(ril)
    for speed in (2.0, 6.0):
        omega = 2 * math.pi * speed
        modes = mbs_modes(model, speed, n_modes=2)
        assert _family_freqs(modes, "flap")[0] == pytest.approx(
            omega * math.sqrt((c - a + 0.6 * s_h) / b), rel=2e-5, abs=0)
        assert _family_freqs(modes, "lag")[0] == pytest.approx(
            omega * math.sqrt(0.6 * s_h / c), rel=2e-5, abs=0)


def test_rigid_blade_inertia_floor_and_refusal():
    """Reference: MuJoCo's triangle inequality for principal inertias (A + B >= C)."""
    rotor = load_case(CASES / "hinged-rigid.toml")
    rb = rotor.blade.rigid
    bad = dataclasses.replace(rotor, blade=dataclasses.replace(
        rotor.blade, rigid=dataclasses.replace(rb, pitch_inertia=3.0 * rb.inertia_about_cg)))
    with pytest.raises(SpecError, match="pitch_inertia"):
        build_model(bad)


# -- published and FE references ------------------------------------------------------------

WRIGHT = np.array([13.1702, 37.6031, 79.6145, 140.534])  # rad/s, Wright et al. 1982, lambda 12


def test_wright_beam_matches_the_published_flap_frequencies():
    """Reference: Wright, Smith, Thresher, Wang (1982), uniform rotating cantilever,
    EI = m = L = 1, lambda = 12 (Euler-Bernoulli: no rotary inertia). The fixture's
    rotary inertia 1e-4 is set to 1e-9 here: it lowers mode 4 by 0.7 % (FE, below).
    Measured at 64 bodies: +0.021, +0.040, +0.061, +0.079 %."""
    rotor = load_case(CASES / "wright-beam.toml", overrides=[
        "blade.sections.rot_inertia_flap=[1e-9, 1e-9]",
        "blade.sections.rot_inertia_lag=[1e-9, 1e-9]", 'blade.dofs=["axial", "flap"]'])
    modes = mbs_modes(rotor, 12.0 / (2 * math.pi), n_modes=6)
    np.testing.assert_allclose(_family_freqs(modes, "flap")[:4], WRIGHT, rtol=3e-3, atol=0)


def test_wright_beam_with_rotary_inertia_matches_the_fe():
    """Reference: rotorsim's rotating-beam FE (64 elements) on the same section as a
    [blade.section]. Measured MBS - FE: +0.019 ... +0.07 %; both sit 0.03 ... 0.7 % below
    the published values, the rotary inertia's shift."""
    from rotorsim.reference.beam_fe import fe_modes

    rotor = load_case(CASES / "wright-beam.toml")
    speed = 12.0 / (2 * math.pi)
    mbs = _family_freqs(mbs_modes(rotor, speed, n_modes=12), "flap")[:4]
    sec = BeamSection(ea=1e6, ei_flap=1.0, ei_lag=1.0, gj=1.0, mass_per_length=1.0,
                      rot_inertia_flap=1e-4, rot_inertia_lag=1e-4)
    uniform = dataclasses.replace(rotor, blade=dataclasses.replace(rotor.blade, section=sec,
                                                                   sections=None))
    fe = _family_freqs(fe_modes(uniform, speed, n_elements=64, n_modes=12), "flap")[:4]
    np.testing.assert_allclose(mbs, fe, rtol=1.5e-3, atol=0)


# -- rotors: blades that differ, rigid-rotor inertia, time step -----------------------------

def _fullm_hub_diag(model: mujoco.MjModel) -> np.ndarray:
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    full = np.zeros((model.nv, model.nv))
    mujoco.mj_fullM(model, data, full)
    return np.diag(full)[1:7]


def test_blades_that_differ_are_built_each_at_its_azimuth():
    """Reference: the nominal rotor4-soft (blades 1-3 unchanged) and E ratio 80/71.73."""
    nominal = build_model(load_case("rotor4-soft").with_bodies(4))
    rotor = load_case("rotor4-soft", overrides=["blades.0.section.youngs_modulus=80e9",
                                                "blades.0.section.density=3000"]).with_bodies(4)
    assert not rotor.identical_blades
    model = build_model(rotor)
    for dof in ("axial", "flap", "lag"):
        k = [model.joint(f"blade{b}/seg01/{dof}").stiffness[0] for b in range(4)]
        k0 = nominal.joint(f"blade1/seg01/{dof}").stiffness[0]
        assert k[1:] == pytest.approx([k0] * 3, rel=1e-12)
        assert k[0] == pytest.approx(k0 * 80.0 / 71.73, rel=1e-5)
    assert model.body("blade0/seg01").mass[0] == pytest.approx(
        nominal.body("blade0/seg01").mass[0] * 3000 / 2796, rel=1e-5)
    # The hub springs come from the rigid rotor of these four blades (MuJoCo's mass matrix).
    mass, inertia = rigid_inertia(rotor)
    np.testing.assert_allclose(_fullm_hub_diag(model), [mass] * 3 + list(inertia), rtol=1e-5)
    _steps_cleanly(model)


def test_rigid_inertia_of_a_general_rotor_is_the_models():
    """Reference: MuJoCo's composite inertia (mj_fullM) of the built bodies, for three
    twisted, offset, tip-massed tapered blades (one on hinges with an inboard part) on a
    hub 1 m below the rotor plane."""
    twisted = _twisted_tapered(8).blade
    hinged = dataclasses.replace(twisted, root_offset=0.3,
                                 hinge=HingeSpec(offset=0.5, dofs=("flap", "lag", "pitch"),
                                                 pitch_stiffness=1e5))
    rigid = load_case(CASES / "hinged-rigid.toml").blade
    hub = HubSpec(frequencies=(2.0, 2.0, 3.0, 4.0, 4.0, 5.0), shaft_offset=1.0)
    rotor = RotorSpec(blade=twisted, n_blades=3, hub=hub, name="mixed",
                      blade_overrides=((1, hinged), (2, rigid)))
    model = build_model(rotor)
    mass, inertia = rigid_inertia(rotor)
    np.testing.assert_allclose(_fullm_hub_diag(model), [mass] * 3 + list(inertia), rtol=1e-5)
    _steps_cleanly(model)


def test_timestep_estimate_bounds_a_stiff_hinge():
    """Reference: the largest generalised eigenvalue of (K, M) of the compiled model at
    rest, for a hinged chain with a stiff flap spring (the hinge dominates omega_max)."""
    rotor = _hinged_tapered("hencky")
    blade = dataclasses.replace(rotor.blade, hinge=HingeSpec(
        offset=0.6, dofs=("flap", "lag"), flap_stiffness=1e12, lag_stiffness=1e3))
    rotor = dataclasses.replace(rotor, blade=blade)
    model = build_model(rotor)
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    full = np.zeros((model.nv, model.nv))
    mujoco.mj_fullM(model, data, full)
    k = np.diag(model.jnt_stiffness[model.dof_jntid])
    w_max = math.sqrt(scipy.linalg.eigh(k[1:, 1:], full[1:, 1:], eigvals_only=True)[-1])
    assert omega_max_estimate(rotor) >= w_max > HINGE_OMEGA_FLOOR
    assert sim_timestep(rotor) * w_max < 2.0  # symplectic Euler stability limit
    _steps_cleanly(model)


def test_uniform_blades_keep_their_timestep():
    """Reference: the original rule, 0.5 / (2 sqrt(EA/d / (mu d))) for the axial joints."""
    rotor = load_case("princeton-blade")
    s, d = rotor.blade.section, rotor.blade.length / rotor.blade.n_bodies
    omega = 2.0 * math.sqrt((s.ea / d) / (s.mass_per_length * d))
    assert sim_timestep(rotor) == pytest.approx(0.5 / omega, rel=1e-15, abs=0)
    assert omega_max_estimate(load_case(CASES / "hinged-rigid.toml")) == HINGE_OMEGA_FLOOR


def test_rigid_blade_pitch_hinge_needs_its_inertia(capsys):
    """A pitch hinge on a rigid blade without pitch_inertia turned only the builder's
    inertia floor: a 34 kHz "torsion" with a 5e4 N m/rad spring (regression test).
    Reference: the closed form sqrt(k / I_p) at rest, rtol 1e-7."""
    pitch = ["blade.hinge.dofs=['flap','lag','pitch']", "blade.hinge.pitch_stiffness=5e4"]
    with pytest.raises(SpecError, match=r"blade.rigid.pitch_inertia must be positive"):
        load_case(CASES / "hinged-rigid.toml", overrides=pitch)
    assert main(["modes", str(CASES / "hinged-rigid.toml"), "--speed", "4",
                 *(a for s in pitch for a in ("--set", s))]) == 2
    assert len(capsys.readouterr().err.strip().splitlines()) == 1
    rotor = load_case(CASES / "hinged-rigid.toml",
                      overrides=[*pitch, "blade.rigid.pitch_inertia=2"])
    (f,) = mbs_modes(rotor, 0.0, n_modes=3).frequencies_hz
    assert f == pytest.approx(math.sqrt(5e4 / 2.0) / (2 * math.pi), rel=1e-7, abs=0)


ZERO_ROTARY = ["blade.sections.rot_inertia_flap=[0,0,0,0,0]",
               "blade.sections.rot_inertia_lag=[0,0,0,0,0]"]


def test_table_without_rotary_inertia_builds_in_bending():
    """A BModes/ElastoDyn-style table (rot_inertia_* = 0) left every chain body without
    inertia about the blade axis, and MuJoCo refused the model ("mass and inertia of
    moving bodies must be larger than mjMINVAL"; regression test). Reference: the same
    chain with the rotary inertia 1e-9 of the table's, which the floor must equal
    (rtol 1e-9 on the bending frequencies)."""
    bending = ["blade.dofs=['flap','lag']"]
    zero = load_case(CASES / "tapered-blade.toml", overrides=[*ZERO_ROTARY, *bending])
    tiny = load_case(CASES / "tapered-blade.toml", overrides=[
        *bending, *(f"blade.sections.{c}=[{', '.join(repr(1e-9 * v) for v in vals)}]"
                    for c, vals in (("rot_inertia_flap", _column("rot_inertia_flap")),
                                    ("rot_inertia_lag", _column("rot_inertia_lag"))))])
    for speed in (0.0, 4.0):
        a = mbs_modes(zero.with_bodies(16), speed, n_modes=8).frequencies_hz
        b = mbs_modes(tiny.with_bodies(16), speed, n_modes=8).frequencies_hz
        np.testing.assert_allclose(a, b, rtol=1e-9, atol=0)
    _steps_cleanly(build_model(zero.with_bodies(16)))


def test_torsion_without_rotary_inertia_is_refused(capsys):
    """With torsion joints the same table's joints turn nothing (a massless DOF)."""
    with pytest.raises(SpecError, match=r"blade.dofs has torsion but body 'seg00' has no inertia"):
        build_model(load_case(CASES / "tapered-blade.toml", overrides=ZERO_ROTARY))
    assert main(["modes", str(CASES / "tapered-blade.toml"), "--speed", "0",
                 *(a for s in ZERO_ROTARY for a in ("--set", s))]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "rot_inertia_flap + rot_inertia_lag" in err[0], err
    # A mass centre off the axis gives the joints m e^2 to turn: accepted.
    build_model(load_case(CASES / "tapered-blade.toml", overrides=[
        *ZERO_ROTARY, "blade.sections.cg_offset=[0.01,0.01,0.01,0.01,0.01]"]).with_bodies(8))


def _column(name):
    with open(CASES / "tapered-blade.toml", "rb") as f:
        return tomllib.load(f)["blade"]["sections"][name]
