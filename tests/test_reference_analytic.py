"""Closed-form references against rotorsim's MuJoCo models (issue #5).

Double pendulum (paper Section 3, Table 6), articulated rigid blade with
hinge offset, Coleman's ground-resonance rotor. Every comparison states its
rtol and atol.
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

import rotorsim
from rotorsim.analysis.equilibrium import Equilibrium, drive_dof
from rotorsim.build import fingerprint
from rotorsim.reference.articulated import (
    ArticulatedBladeParams,
    analytic_modes,
    articulated_modes,
    coupled_pair_frequencies_hz,
    flap_frequency_hz,
    lag_frequency_hz,
)
from rotorsim.reference.coleman import (
    ColemanParams,
    coalescence_band,
    coalescence_band_discriminant,
    coleman_matrices,
    rotating_damping_boundary_hz,
    stability_boundaries,
    unstable_intervals,
    whirl_eigenvalues,
)
from rotorsim.reference.double_pendulum import (
    DoublePendulumParams,
    double_pendulum_frequencies,
    double_pendulum_matrices,
    equilibrium_stretch,
)
from rotorsim.reference.fit import fit_table6
from rotorsim.reference.tables import read_table6


def _mujoco_frequencies(rotor: rotorsim.RotorSpec, speed_hz: float, n: int) -> np.ndarray:
    model = rotorsim.build_model(rotor)
    return np.sort(rotorsim.mbs_modes(model, speed_hz, n_modes=n).frequencies_hz)


# ------------------------------------------------------------ double pendulum


def _pendulum_sets() -> dict[str, DoublePendulumParams]:
    paper = DoublePendulumParams.paper()
    return {
        "stiff": replace(paper, k_axial=4000.0, k_torsion=300.0, k_flap=200.0, k_lag=100.0),
        "mixed": replace(paper, k_axial=500.0, k_torsion=20.0, k_flap=80.0, k_lag=30.0),
        "offset": replace(paper, k_axial=2000.0, k_torsion=50.0, k_flap=400.0, k_lag=250.0,
                          root_offset=1.5),
    }


def test_double_pendulum_matrices_structure_and_legible_entries():
    p = DoublePendulumParams.paper(mass=2.0)
    mats = double_pendulum_matrices(p, 0.0)
    m, ln, b, h = 2.0, 4.0, 4.0, 2.0
    for name in ("mass", "stiffness", "centrifugal", "geometric"):
        a = getattr(mats, name)
        np.testing.assert_allclose(a, a.T, rtol=0, atol=1e-12)
    np.testing.assert_allclose(mats.gyroscopic, -mats.gyroscopic.T, rtol=0, atol=1e-12)
    # Entries of Tables 1 and 4 that are legible in the source (m = total mass).
    np.testing.assert_allclose(mats.mass[:2, :2], [[m, m / 2], [m / 2, m / 2]], rtol=1e-12)
    np.testing.assert_allclose(mats.mass[4:6, 4:6],
                               m * (h**2 + b**2) / 12 * np.array([[1, 0.5], [0.5, 0.5]]),
                               rtol=1e-12)
    np.testing.assert_allclose(mats.centrifugal[4:6, 4:6],
                               m * (h**2 - b**2) / 12 * np.array([[1, 0.5], [0.5, 0.5]]),
                               rtol=1e-12)
    np.testing.assert_allclose(mats.centrifugal[6:8, 6:8],
                               m * (h**2 - ln**2) / 12 * np.array([[1, 0.5], [0.5, 0.5]]),
                               rtol=1e-12)
    # (m/2)(l_k/2)((l_g + l_k)/2) and (m/2)(l_k/2)^2 of K_f's lag block.
    assert mats.centrifugal[2, 3] == pytest.approx(m / 2 * ln / 2 * (2 * ln + ln) / 2,
                                                   rel=1e-12, abs=0)
    assert mats.centrifugal[3, 3] == pytest.approx(m / 2 * (ln / 2) ** 2, rel=1e-12, abs=0)
    # Lag of the whole pendulum about the spin axis: no net centrifugal stiffness.
    assert mats.geometric[2, 2] - mats.centrifugal[2, 2] == pytest.approx(0.0, abs=1e-12)


def test_table6_reproduced_by_unstretched_linearisation():
    p = DoublePendulumParams.paper()  # c1 = c4 = c5 = c6 = 1 Hz
    rows = read_table6()
    for speed in (0.0, 0.8):
        pub = np.sort([r.analytical_hz for r in rows if r.speed_hz == speed])
        f = double_pendulum_frequencies(p, speed, prestretch=False).frequencies_hz[:4]
        # Printed to 4 decimals: agreement within half a unit of the last digit.
        np.testing.assert_allclose(f, pub, rtol=0, atol=5.0e-5)
    # The stretched linearisation does not give the 0.8 Hz column.
    f = double_pendulum_frequencies(p, 0.8, prestretch=True).frequencies_hz[:4]
    pub = np.sort([r.analytical_hz for r in rows if r.speed_hz == 0.8])
    assert np.max(np.abs(f - pub)) > 0.05


def test_table6_fit_is_unique_up_to_mass():
    fit = fit_table6(prestretch=False)
    np.testing.assert_allclose(fit.frequencies_hz, 1.0, rtol=0, atol=1e-4)
    assert fit.max_residual_hz < 5.0e-5
    assert fit.minima[1][1] > 20 * fit.max_residual_hz  # next minimum: 1.3e-3 Hz
    stretched = fit_table6(prestretch=True)
    assert stretched.max_residual_hz > 0.04  # 0.053 Hz: no fit
    # The mass cancels: any m gives the same frequencies.
    f1 = double_pendulum_frequencies(DoublePendulumParams.paper(mass=1.0), 0.8).frequencies_hz
    f2 = double_pendulum_frequencies(DoublePendulumParams.paper(mass=7e4), 0.8).frequencies_hz
    np.testing.assert_allclose(f1, f2, rtol=1e-12, atol=0)


@pytest.mark.parametrize("name", ["stiff", "mixed", "offset"])
@pytest.mark.parametrize("speed", [0.0, 0.8, 2.0])
def test_double_pendulum_matches_mujoco(name, speed):
    p = _pendulum_sets()[name]
    f_an = double_pendulum_frequencies(p, speed).frequencies_hz
    f_mj = _mujoco_frequencies(p.to_rotor(), speed, 8)
    np.testing.assert_allclose(f_mj, f_an, rtol=1e-5, atol=0)


@pytest.mark.parametrize("speed", [0.0, 0.8])
def test_table6_case_matches_mujoco_stretched(speed):
    rotor = rotorsim.load_case("double-pendulum")
    assert DoublePendulumParams.from_rotor(rotor) == DoublePendulumParams.paper()
    f_an = analytic_modes(rotor, speed).frequencies_hz
    np.testing.assert_allclose(_mujoco_frequencies(rotor, speed, 8), f_an, rtol=1e-5, atol=0)


def test_preloaded_axial_springs_give_table6_in_mujoco():
    """Spring references that cancel the centrifugal load = the paper's linearisation."""
    p = DoublePendulumParams.paper()
    speed = 0.8
    model = rotorsim.build_model(p.to_rotor())
    w2 = (2 * math.pi * speed) ** 2
    mb, ln = p.body_mass, p.body_length
    loads = {"blade0/seg00/axial": w2 * mb * (ln / 2 + 1.5 * ln),
             "blade0/seg01/axial": w2 * mb * 1.5 * ln}
    for joint, load in loads.items():
        model.qpos_spring[model.jnt_qposadr[model.joint(joint).id]] = -load / p.k_axial
    f_mj = np.sort(rotorsim.mbs_modes(model, speed, n_modes=8).frequencies_hz)
    f_an = double_pendulum_frequencies(p, speed, prestretch=False).frequencies_hz
    np.testing.assert_allclose(f_mj, f_an, rtol=1e-5, atol=0)
    pub = np.sort([r.analytical_hz for r in read_table6() if r.speed_hz == speed])
    np.testing.assert_allclose(f_mj[:4], pub, rtol=0, atol=5.0e-5)


def _reorder_joints(xml: str, order: tuple[str, ...]) -> str:
    """The builder's MJCF with the four joints of every body in another order."""
    lines, out, i = xml.splitlines(), [], 0
    while i < len(lines):
        if '/axial"' in lines[i]:
            block = {k: ln for ln in lines[i:i + 4] for k in order if f'/{k}"' in ln}
            out += [block[k] for k in order]
            i += 4
        else:
            out.append(lines[i])
            i += 1
    return "\n".join(out)


def test_hinge_order_does_not_matter_but_slide_first_does():
    import mujoco

    p = DoublePendulumParams.paper()
    xml = rotorsim.to_xml(p.to_rotor())
    ref = double_pendulum_frequencies(p, 0.8).frequencies_hz
    for order in (("axial", "lag", "flap", "torsion"), ("axial", "flap", "lag", "torsion")):
        model = mujoco.MjModel.from_xml_string(_reorder_joints(xml, order))
        names = [model.joint(j).name.rsplit("/", 1)[1] for j in range(1, 5)]
        assert names == list(order)
        f = np.sort(rotorsim.mbs_modes(model, 0.8, n_modes=8).frequencies_hz)
        np.testing.assert_allclose(f, ref, rtol=1e-5, atol=0)
    # The slide after the hinges: the hinges no longer turn about the stretched point.
    model = mujoco.MjModel.from_xml_string(
        _reorder_joints(xml, ("torsion", "flap", "lag", "axial")))
    f = np.sort(rotorsim.mbs_modes(model, 0.8, n_modes=8).frequencies_hz)
    assert np.max(np.abs(f / ref - 1)) > 0.1


def test_stretch_balances_centrifugal_load():
    p = _pendulum_sets()["offset"]
    u1, u2 = equilibrium_stretch(p, 2.0)
    w2 = (2 * math.pi * 2.0) ** 2
    mb, ln, e = p.body_mass, p.body_length, p.root_offset
    a1, a2 = e + u1 + ln / 2, e + u1 + ln + u2 + ln / 2
    assert p.k_axial * u1 == pytest.approx(w2 * mb * (a1 + a2), rel=1e-12, abs=0)
    assert p.k_axial * u2 == pytest.approx(w2 * mb * a2, rel=1e-12, abs=0)


# ------------------------------------------------------------ articulated blade


def _blade(e: float, dofs: tuple[str, ...]) -> ArticulatedBladeParams:
    # A thick section (h = 1 m on L = 4 m) so the rotary-inertia terms are
    # ~1 % of the frequencies, far above the 1e-4 tolerance.
    mu, b, h = 30.0, 1.5, 1.0
    return ArticulatedBladeParams(length=4.0, mass_per_length=mu,
                                  rot_inertia_flap=mu * h * h / 12,
                                  rot_inertia_lag=mu * b * b / 12, hinge_offset=e,
                                  k_flap=4000.0, k_lag=9000.0, k_torsion=3000.0,
                                  k_axial=5.0e6, dofs=dofs, chord=b, thickness=h)


SPEEDS = (0.0, 1.0, 2.5, 4.0, 6.0, 8.0, 10.0)


@pytest.mark.parametrize("e", [0.3, 1.2])
@pytest.mark.parametrize("dof", ["flap", "lag"])
def test_articulated_blade_matches_mujoco(e, dof):
    p = _blade(e, (dof,))
    model = rotorsim.build_model(p.to_rotor())
    closed = flap_frequency_hz if dof == "flap" else lag_frequency_hz
    for speed in SPEEDS:
        f_mj = rotorsim.mbs_modes(model, speed, n_modes=1).frequencies_hz[0]
        assert f_mj == pytest.approx(closed(p, speed), rel=1e-4, abs=0), speed
        assert articulated_modes(p, speed).frequencies_hz[0] == pytest.approx(
            closed(p, speed), rel=1e-12, abs=0)


def test_rotary_inertia_terms_are_needed():
    """Without rho*I_f the classic formula misses MuJoCo's box by far more than 1e-4."""
    p = _blade(0.3, ("flap",))
    bare = replace(p, rot_inertia_flap=0.0)
    m, s, ln = p.mass, p.first_moment, p.length
    classic = math.sqrt(p.k_flap / (m * ln**2 / 3) + (2 * math.pi * 6.0) ** 2
                        * (1 + 0.3 * s / (m * ln**2 / 3))) / (2 * math.pi)
    assert flap_frequency_hz(bare, 6.0) == pytest.approx(classic, rel=1e-12, abs=0)
    assert abs(flap_frequency_hz(p, 6.0) / classic - 1) > 1e-2  # 1.5 %


def test_articulated_blade_all_dofs_matches_mujoco():
    p = _blade(0.5, ("axial", "torsion", "flap", "lag"))
    for speed in (0.0, 3.0, 8.0):
        f_an = articulated_modes(p, speed).frequencies_hz
        np.testing.assert_allclose(_mujoco_frequencies(p.to_rotor(), speed, 4), f_an,
                                   rtol=1e-4, atol=0)
        # Each coupled pair is a quadratic in omega^2 (undamped).
        om, s = 2 * math.pi * speed, p.first_moment
        w2 = om * om
        u_s = w2 * p.mass * (0.5 + p.length / 2) / (p.k_axial - w2 * p.mass)
        pair = coupled_pair_frequencies_hz(p.mass, p.k_axial - w2 * p.mass, p.lag_inertia,
                                           p.k_lag + w2 * s * (0.5 + u_s), 2 * om * s)
        for f in pair:
            assert np.min(np.abs(f_an - f)) == pytest.approx(0.0, abs=1e-9 * f)


def test_analytic_modes_dispatch():
    rotor = _blade(0.3, ("flap", "lag")).to_rotor(n_blades=3)
    f = analytic_modes(rotor, 5.0).frequencies_hz
    assert len(f) == 6 and np.all(np.diff(f) >= 0)
    with pytest.raises(NotImplementedError):
        analytic_modes(rotorsim.load_case("princeton-blade"), 0.0)


# ------------------------------------------------------------ Coleman


def _coleman(n_blades: int) -> ColemanParams:
    """Soft-in-plane rotors (rotating lag frequency ~0.3-0.45/rev at the band)."""
    if n_blades == 4:
        mt = 500.0 + 4 * 50.0
        return ColemanParams(n_blades=4, blade_length=5.0, mass_per_length=10.0,
                             rot_inertia_lag=0.01, hinge_offset=0.3, k_lag=2000.0,
                             hub_mass=500.0, k_hub=((2 * math.pi * 2.0) ** 2 * mt,) * 2,
                             c_lag=100.0, c_hub=(200.0, 200.0))
    mt = 900.0 + 3 * 4.0 * 12.0
    return ColemanParams(n_blades=3, blade_length=4.0, mass_per_length=12.0,
                         rot_inertia_lag=0.02, hinge_offset=0.25, k_lag=900.0,
                         hub_mass=900.0, k_hub=((2 * math.pi * 1.5) ** 2 * mt,) * 2,
                         c_lag=60.0, c_hub=(400.0, 400.0))


def _mujoco_max_growth(model, speed_hz: float) -> float:
    """Largest MuJoCo growth rate [1/s], linearised about the nominal (balanced) state.

    By symmetry the nominal state is the balanced rotor's equilibrium. With 3
    blades the MJCF's 6-digit azimuths unbalance the rotor slightly, and
    within ~1e-5 of the critical speed (det K_r = 0) ``rotorsim.equilibrium``
    diverges (the unbalance response is resonant there), which a bisection
    can hit; ``test_coleman_modes_match_mujoco`` runs the full pipeline.
    """
    qvel = np.zeros(model.nv)
    qvel[drive_dof(model)] = 2 * math.pi * speed_hz
    eq = Equilibrium(speed_hz=speed_hz, qpos=np.zeros(model.nq), qvel=qvel,
                     residual=math.nan, iterations=0, fingerprint=fingerprint(model))
    return float(np.max(rotorsim.modes(rotorsim.linearise(model, eq), n_modes=8)
                        .growth_rates_per_s))


@pytest.mark.parametrize("n_blades", [3, 4])
def test_coleman_modes_match_mujoco(n_blades):
    p = _coleman(n_blades)
    model = rotorsim.build_model(p.to_rotor())
    assert ColemanParams.from_rotor(p.to_rotor()) == p
    for speed in (0.0, 1.0, 2.6, 4.5):
        mj = rotorsim.mbs_modes(model, speed, n_modes=n_blades + 2)
        an = analytic_modes(p.to_rotor(), speed)
        np.testing.assert_allclose(mj.frequencies_hz, an.frequencies_hz, rtol=1e-5, atol=1e-6)
        np.testing.assert_allclose(np.sort(mj.growth_rates_per_s),
                                   np.sort(an.growth_rates_per_s), rtol=0, atol=1e-4)


@pytest.mark.parametrize("n_blades", [3, 4])
def test_coleman_band_edges_match_mujoco(n_blades):
    p = _coleman(n_blades)
    band = coalescence_band(p, (0.0, 8.0))
    assert len(band.intervals) == 1
    disc = coalescence_band_discriminant(p, (0.0, 8.0))
    np.testing.assert_allclose(disc.edges_hz, band.edges_hz, rtol=1e-7, atol=0)

    def mujoco_growth(model):
        return lambda n: _mujoco_max_growth(model, n)

    lo, hi = band.intervals[0]
    undamped = rotorsim.build_model(p.undamped().to_rotor())
    mj_band = unstable_intervals(mujoco_growth(undamped), (0.5 * lo, 0.5 * (lo + hi)),
                                 n_scan=4, threshold=1e-4, tol_hz=1e-5)
    mj_band_hi = unstable_intervals(mujoco_growth(undamped), (0.5 * (lo + hi), 1.2 * hi),
                                    n_scan=4, threshold=1e-4, tol_hz=1e-5)
    assert mj_band.intervals[0][0] == pytest.approx(lo, rel=5e-3, abs=0)
    assert mj_band_hi.intervals[0][1] == pytest.approx(hi, rel=5e-3, abs=0)
    # Damped, dampers rotating (rotorsim): unstable from det K_r = 0 upwards.
    n_d = rotating_damping_boundary_hz(p)
    assert n_d < lo
    damped = stability_boundaries(p, (0.0, 8.0))
    assert damped.intervals[0][0] == pytest.approx(n_d, rel=1e-4, abs=0)
    assert damped.intervals[-1][1] == 8.0  # still unstable at the end of the range
    mj_damped = unstable_intervals(mujoco_growth(rotorsim.build_model(p.to_rotor())),
                                   (0.5 * n_d, 1.5 * n_d), n_scan=4, threshold=1e-5, tol_hz=1e-5)
    assert mj_damped.intervals[0][0] == pytest.approx(n_d, rel=5e-3, abs=0)


@pytest.mark.parametrize("frame", ["rotating", "fixed"])
def test_coleman_real_cyclic_form_equals_complex_whirl_form(frame):
    p = replace(_coleman(4), hub_damping_frame=frame)
    for speed in (1.0, 3.0, 5.0):
        mats = coleman_matrices(p, speed)
        n = 4
        a = np.block([[np.zeros((n, n)), np.eye(n)],
                      [-np.linalg.solve(mats.mass, mats.stiffness),
                       -np.linalg.solve(mats.mass, mats.gyroscopic + mats.damping)]])
        real_form = np.sort_complex(np.linalg.eigvals(a))
        s = whirl_eigenvalues(p, speed, frame="rotating").eigenvalues
        np.testing.assert_allclose(np.sort_complex(np.concatenate([s, s.conj()])), real_form,
                                   rtol=0, atol=1e-10)
        sigma = whirl_eigenvalues(p, speed, frame="fixed").eigenvalues
        np.testing.assert_allclose(np.sort_complex(sigma),
                                   np.sort_complex(s + 2j * math.pi * speed), rtol=0, atol=1e-10)
    # Inside the band (3 Hz) the regressing lag and the forward hub mode share a
    # fixed-frame frequency near Omega - nu_zeta ~ 1.85 Hz.
    f = whirl_eigenvalues(p.undamped(), 3.0).frequencies_hz
    assert np.sum(np.abs(f - 1.849) < 0.01) == 2


def test_coleman_rotating_and_fixed_hub_damping_differ():
    p = _coleman(4)
    und = coalescence_band(p, (0.0, 8.0)).intervals[0]
    fixed = stability_boundaries(replace(p, hub_damping_frame="fixed"), (0.0, 8.0))
    # Fixed (landing-gear) damping: a finite band inside the undamped one.
    assert len(fixed.intervals) == 1
    f_lo, f_hi = fixed.intervals[0]
    assert und[0] - 0.1 < f_lo and f_hi < und[1] + 0.3 and f_hi < 8.0
    # Isotropic springs: rotating = fixed; only the damper differs (circulatory term).
    k_rot = coleman_matrices(p, 3.0).stiffness
    k_fix = coleman_matrices(replace(p, hub_damping_frame="fixed"), 3.0).stiffness
    diff = k_fix - k_rot
    om = 2 * math.pi * 3.0
    np.testing.assert_allclose(diff[:2, :2], p.c_hub[0] * om * np.array([[0, -1], [1, 0]]),
                               rtol=1e-12, atol=0)
    assert np.count_nonzero(diff[2:, :]) == 0
