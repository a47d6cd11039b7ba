"""The FE on real rotors: section tables, twist, cg offset, point masses, hinges, options.

Every test names its independent reference and its tolerance:

- exact kinetic energy of a rigid body (finite differences) for the
  kinematics of twisted, offset sections on hinges and a hub;
- the GYRBLAD path (validated on Tables 7-10) for the general assembly;
- transfer matrices of the exact ODEs (matrix exponentials, brentq roots)
  for point masses, coupled flap-torsion and Timoshenko beams;
- Wright et al. (1982) for the rotating uniform beam;
- the closed forms of a rigid hinged blade;
- the paper's FEMBS columns (Tables 7 and 9, package data).
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest
import scipy.linalg as sla
from scipy.optimize import brentq
from scipy.spatial.transform import Rotation

from rotorsim.cases import load_case
from rotorsim.compare.methods import reference_modes
from rotorsim.reference.beam_fe import (
    converged_blade_frequencies,
    fe_assemble,
    fe_modes,
    richardson,
)
from rotorsim.reference.fe_options import FEMBS_OPTIONS
from rotorsim.reference.fe_rotor import body_forms
from rotorsim.reference.tables import read_table
from rotorsim.spec import (
    BladeSpec,
    HingeSpec,
    HubSpec,
    PointMass,
    RotorSpec,
    SectionTable,
)

CASES = "tests/cases"
PRINCETON = load_case("princeton-blade")
TAPERED = load_case(f"{CASES}/tapered-blade.toml")
WRIGHT = load_case(f"{CASES}/wright-beam.toml")
HINGED = load_case(f"{CASES}/hinged-rigid.toml")


def _table(section, **extra) -> SectionTable:
    """A two-station table of a uniform section, with optional extra columns."""
    two = {k: (v, v) for k, v in extra.items()}
    return SectionTable(
        station=(0.0, 1.0), mass_per_length=(section.mass_per_length,) * 2,
        ea=(section.ea,) * 2, ei_flap=(section.ei_flap,) * 2, ei_lag=(section.ei_lag,) * 2,
        gj=(section.gj,) * 2, rot_inertia_flap=(section.rot_inertia_flap,) * 2,
        rot_inertia_lag=(section.rot_inertia_lag,) * 2, **two)


def _blade(section, length=8.0, **extra) -> BladeSpec:
    return BladeSpec(section=None, sections=_table(section, **extra), length=length)


def _family(modes, family):
    return np.array([f for lab, f in zip(modes.labels, modes.frequencies_hz, strict=True)
                     if lab.family == family])


# ------------------------------------------------ kinematics: exact kinetic energy


def _rot(v):
    return Rotation.from_rotvec(v).as_matrix()


def _pose(q, *, c_off, r, e, psi, h):
    """Exact mass centre and orientation: hub (d, phi), hinges f, l, p, section (delta, theta)."""
    d, phi, (f, lag, p), delta, theta = q[:3], q[3:6], q[6:9], q[9:12], q[12:15]
    rz = _rot([0.0, 0.0, psi])
    rh = _rot([0.0, -f, 0.0]) @ _rot([0.0, 0.0, lag]) @ _rot([p, 0.0, 0.0])
    y = np.array([r - e, 0.0, 0.0]) + delta + _rot(theta) @ c_off
    c = d + _rot(phi) @ (np.array([0.0, 0.0, h]) + rz @ (np.array([e, 0.0, 0.0]) + rh @ y))
    return c, _rot(phi) @ rz @ rh @ _rot(theta)


def _kinetic(q, qd, *, mass, inertia, omega, **kw):
    t = 1e-6  # velocities by central differences along qd (exact to ~1e-12)
    (cp, qp), (cm, qm), (c, rot) = (_pose(q + t * qd, **kw), _pose(q - t * qd, **kw),
                                    _pose(q, **kw))
    w = ((qp - qm) / (2 * t)) @ rot.T
    v = (cp - cm) / (2 * t) + np.cross([0.0, 0.0, omega], c)
    wt = np.array([0.0, 0.0, omega]) + np.array([w[2, 1], w[0, 2], w[1, 0]])
    return 0.5 * mass * v @ v + 0.5 * wt @ (rot @ inertia @ rot.T) @ wt


def test_body_forms_match_exact_kinetic_energy():
    """Twisted inertia, offset mass centre, three chained hinges, hub at psi, h != 0.

    Reference: second differences of the exact T (scipy rotations). Observed
    agreement 1.5e-9 (M), 6e-7 (G), 1.2e-8 (K) of the largest entry.
    """
    rx = _rot([0.3, 0.0, 0.0])
    inertia = rx @ np.diag([2.6, 0.4, 2.2]) @ rx.T
    kw = dict(c_off=rx @ np.array([0.0, 0.15, 0.0]), r=3.0, e=0.5, psi=2.1, h=1.2)
    mass, omega, n, eps = 7.0, 2 * math.pi * 3.0, 15, 1e-4
    eye, zero = np.eye(n), np.zeros(n)

    def t(q, qd):
        return _kinetic(q, qd, mass=mass, inertia=inertia, omega=omega, **kw)

    m_fd, n_fd, k_fd = np.zeros((n, n)), np.zeros((n, n)), np.zeros((n, n))
    for i in range(n):
        for j in range(n):
            m_fd[i, j] = (t(zero, eye[i] + eye[j]) - t(zero, eye[i]) - t(zero, eye[j])
                          + t(zero, zero))
            n_fd[i, j] = (t(eps * eye[j], eye[i]) - t(eps * eye[j], -eye[i])
                          - t(-eps * eye[j], eye[i]) + t(-eps * eye[j], -eye[i])) / (4 * eps)
            k_fd[i, j] = -(t(eps * (eye[i] + eye[j]), zero) - t(eps * (eye[i] - eye[j]), zero)
                           - t(eps * (eye[j] - eye[i]), zero)
                           + t(-eps * (eye[i] + eye[j]), zero)) / (4 * eps**2)
    m, g, k = body_forms(mass, inertia, kw["c_off"], kw["r"], kw["e"], kw["psi"], kw["h"],
                         omega)
    np.testing.assert_allclose(m, m_fd, rtol=0, atol=1e-7 * np.abs(m).max())
    np.testing.assert_allclose(g, n_fd - n_fd.T, rtol=0, atol=1e-5 * np.abs(g).max())
    np.testing.assert_allclose(k, k_fd, rtol=0, atol=1e-6 * np.abs(k).max())


# ------------------------------------------- general assembly vs the GYRBLAD path


@pytest.mark.parametrize(("case", "speed"), [("princeton-blade", 6.0), ("rotor4-stiff", 0.0),
                                             ("rotor6-offset", 6.0)])
def test_general_assembly_reproduces_gyrblad_path(case, speed):
    """Reference: the GYRBLAD path (Tables 7-10 to the printed digit). rtol 1e-9
    (observed 3e-11)."""
    rotor = load_case(case)
    a = fe_modes(rotor, speed, n_modes=20)
    b = fe_modes(rotor, speed, n_modes=20, general=True)
    np.testing.assert_allclose(b.eigenvalues, a.eigenvalues, rtol=1e-9, atol=0)
    assert [lab.family for lab in b.labels] == [lab.family for lab in a.labels]
    if rotor.n_blades < 6:
        # (six blades: the 2K and 3K lag modes load no hub and are exactly
        # degenerate; the cyclic re-basing of that cluster is not unique)
        assert ([lab.nodal_diameter for lab in b.labels]
                == [lab.nodal_diameter for lab in a.labels])


@pytest.mark.parametrize(("speed", "extra"), [
    (0.0, {}), (6.0, {}), (6.0, dict(root_offset=1.0, damping_time=1e-4))])
def test_two_station_table_equals_uniform_section(speed, extra):
    """A SectionTable equal to the princeton section: the uniform FE to rtol 1e-9
    (observed 1e-10), with a root offset and blade damping too."""
    uniform = dataclasses.replace(PRINCETON, blade=dataclasses.replace(PRINCETON.blade, **extra))
    tab = dataclasses.replace(PRINCETON, blade=dataclasses.replace(
        _blade(PRINCETON.blade.section), **extra))
    a = fe_modes(uniform, speed, n_modes=17)
    b = fe_modes(tab, speed, n_modes=17)
    np.testing.assert_allclose(b.eigenvalues, a.eigenvalues, rtol=1e-9, atol=0)
    assert b.dof_names == a.dof_names
    np.testing.assert_allclose(b.node_x, a.node_x, rtol=0, atol=1e-12)
    for key in ("u", "v", "w", "alpha"):
        assert b.fe_shapes[key].shape == a.fe_shapes[key].shape


# ------------------------------------------------------- exact ODE references


def _plane_det(omega, *, ei, mu, length, kga=None, rho_i=0.0, masses=()):
    """Clamped-free beam in one plane: det of the free-end conditions at omega [rad/s].

    State (w, psi, M, Q): w' = psi + Q/kGA, psi' = M/EI, M' = -Q - rho I w^2 psi,
    Q' = -mu w^2 w; a point mass m at x makes Q jump by -m w^2 w.
    """
    a = np.zeros((4, 4))
    a[0, 1], a[0, 3] = 1.0, 0.0 if kga is None else 1.0 / kga
    a[1, 2], a[2, 3], a[2, 1], a[3, 0] = 1.0 / ei, -1.0, -rho_i * omega**2, -mu * omega**2
    phi, x = np.eye(4), 0.0
    for xp, m in sorted(masses):
        phi = sla.expm(a * (xp - x)) @ phi
        jump = np.eye(4)
        jump[3, 0] = -m * omega**2
        phi, x = jump @ phi, xp
    phi = sla.expm(a * (length - x)) @ phi
    return float(np.linalg.det(phi[2:4, 2:4]))


def _roots(det, guesses, **kw):
    """Roots [Hz] of det(omega) bracketed around FE guesses [Hz]."""
    out = []
    for f in guesses:
        w = 2 * math.pi * f
        out.append(brentq(lambda x: det(x, **kw), 0.99 * w, 1.01 * w, xtol=1e-14) / (2 * math.pi))
    return np.array(out)


def test_point_masses_match_transfer_matrix():
    """Tip mass and an interior mass off the nodes (exact placement), n = 0.

    Reference: transfer matrix of the Euler-Bernoulli flap ODE with the
    masses' shear jumps. rtol 1e-6 at 64 elements (observed 6e-7; the interior mass at
    station 0.3 is not on a node).
    """
    sec = PRINCETON.blade.section
    masses = (PointMass(station=1.0, mass=40.0), PointMass(station=0.3, mass=25.0))
    blade = dataclasses.replace(PRINCETON.blade, point_masses=masses)
    rotor = dataclasses.replace(PRINCETON, blade=blade)
    fe = _family(fe_modes(rotor, 0.0, n_modes=12, n_elements=64, rotary_inertia=False),
                 "flap")[:4]
    exact = _roots(_plane_det, fe, ei=sec.ei_flap, mu=sec.mass_per_length, length=8.0,
                   masses=[(8.0 * p.station, p.mass) for p in masses])
    np.testing.assert_allclose(fe, exact, rtol=1e-6, atol=0)


def _flap_torsion_det(omega, *, ei, gj, mu, i_cg, e, length):
    """Clamped-free uniform beam, flap w coupled with torsion alpha by a chordwise cg offset e."""
    a = np.zeros((6, 6))
    a[0, 1] = a[1, 2] = a[2, 3] = a[4, 5] = 1.0
    a[3, 0], a[3, 4] = mu * omega**2 / ei, mu * omega**2 * e / ei
    a[5, 0], a[5, 4] = -omega**2 * mu * e / gj, -omega**2 * (i_cg + mu * e * e) / gj
    phi = sla.expm(a * length)
    return float(np.linalg.det(phi[np.ix_([2, 3, 5], [2, 3, 5])]))


def test_cg_offset_flap_torsion_matches_transfer_matrix():
    """Chordwise cg offset couples flap and torsion (Euler-Bernoulli, no bending rotary inertia).

    Reference: transfer matrix of the coupled ODEs. rtol 5e-6 at 128
    elements (observed 3.3e-6; the linear torsion elements converge as h^2).
    """
    sec = PRINCETON.blade.section
    e = 0.05
    rotor = RotorSpec(blade=_blade(sec, cg_offset=e), name="offset")
    modes = fe_modes(rotor, 0.0, n_modes=10, n_elements=128, rotary_inertia=False)
    fe = np.array([f for lab, f in zip(modes.labels, modes.frequencies_hz, strict=True)
                   if lab.family in ("flap", "torsion")])[:5]
    exact = _roots(_flap_torsion_det, fe, ei=sec.ei_flap, gj=sec.gj, mu=sec.mass_per_length,
                   i_cg=sec.rot_inertia_polar, e=e, length=8.0)
    np.testing.assert_allclose(fe, exact, rtol=5e-6, atol=0)
    # the offset does couple them: the uncoupled blade differs by more than 1e-3
    plain = fe_modes(PRINCETON, 0.0, n_modes=10, n_elements=128, rotary_inertia=False)
    assert np.abs(fe[:3] / _family(plain, "flap")[:3] - 1).max() > 1e-3


@pytest.mark.parametrize(("rotary", "mass_shape"), [(False, "element"), (True, "element"),
                                                   (False, "hermite")])
def test_timoshenko_matches_transfer_matrix(rotary, mass_shape):
    """Lag plane of the princeton blade (strong shear), kappa = 5/6, n = 0.

    Reference: transfer matrix of the Timoshenko ODEs (with or without the
    rotary inertia). The shear-exact element converges as h^2 (observed
    order 2.0 ... 2.1 from 64 to 128 elements; 1.6e-5 at 128 on lag 5).
    """
    sec = PRINCETON.blade.section
    errors = []
    for ne in (64, 128):
        modes = fe_modes(PRINCETON, 0.0, n_modes=17, n_elements=ne, shear="timoshenko",
                         rotary_inertia=rotary, mass_shape=mass_shape)
        fe = _family(modes, "lag")[:5]
        if not errors:
            exact = _roots(_plane_det, fe, ei=sec.ei_lag, mu=sec.mass_per_length,
                           length=8.0, kga=5 / 6 * sec.ga,
                           rho_i=sec.rot_inertia_lag if rotary else 0.0)
        errors.append(fe / exact - 1)
    np.testing.assert_allclose(errors[1], 0.0, atol=2e-5)
    order = np.log2(errors[0] / errors[1])
    assert np.all((order > 1.9) & (order < 2.3)), order
    euler = _family(fe_modes(PRINCETON, 0.0, n_modes=17, rotary_inertia=rotary), "lag")[:5]
    assert np.all(exact < euler)


def test_uniform_twist_is_a_change_of_axes_at_rest():
    """Constant twist (30 deg) and cg offset: at n = 0 the same spectrum as untwisted.

    Reference: the untwisted FE (a rotation of the section axes about x is a
    coordinate change). rtol 1e-9; Timoshenko and rotary inertia on.
    """
    sec = PRINCETON.blade.section
    kw = dict(n_modes=14, n_elements=16, shear="timoshenko")
    flat = fe_modes(RotorSpec(blade=_blade(sec, cg_offset=0.02, ga=sec.ga)), 0.0, **kw)
    twisted = fe_modes(RotorSpec(blade=_blade(sec, cg_offset=0.02, ga=sec.ga, twist_deg=30.0)),
                       0.0, **kw)
    np.testing.assert_allclose(twisted.frequencies_hz, flat.frequencies_hz, rtol=1e-9)


@pytest.mark.parametrize("twist", [0.0, 30.0])
def test_propeller_moment_of_a_twisted_section(twist):
    """Torsion at speed: omega^2 = omega_0^2 + Omega^2 (rho I_lag - rho I_flap) cos(2 theta) / I_p.

    Bending made 1e6 times stiffer (no coupling). Reference: the closed form
    (the propeller stiffness of a uniform section is proportional to the
    torsional mass, so it shifts omega^2 exactly). rtol 1e-7.
    """
    sec = PRINCETON.blade.section
    stiff = dataclasses.replace(sec, ei_flap=sec.ei_flap * 1e6, ei_lag=sec.ei_lag * 1e6)
    rotor = RotorSpec(blade=_blade(stiff, twist_deg=twist))
    at_rest = _family(fe_modes(rotor, 0.0, n_modes=6, n_elements=8), "torsion")[:2]
    spun = _family(fe_modes(rotor, 6.0, n_modes=6, n_elements=8), "torsion")[:2]
    shift = ((2 * math.pi * 6.0) ** 2 * (sec.rot_inertia_lag - sec.rot_inertia_flap)
             * math.cos(math.radians(2 * twist)) / sec.rot_inertia_polar)
    np.testing.assert_allclose((2 * math.pi * spun) ** 2, (2 * math.pi * at_rest) ** 2 + shift,
                               rtol=1e-7)
    off = _family(fe_modes(rotor, 6.0, n_modes=6, n_elements=8, propeller_moment=False),
                  "torsion")[:2]
    np.testing.assert_allclose(off, at_rest, rtol=1e-9)


# ------------------------------------------------------------------ the fixtures


def test_wright_beam_flap_frequencies():
    """Wright et al. (1982), lambda = 12: 13.1702, 37.6031, 79.6145, 140.534 rad/s.

    The file's rotary inertia (1e-4 kg m) is left out (rotary_inertia=False;
    with it the four are 3.2e-4 ... 7.2e-3 lower): Wright's beam has none.
    Exact N_x, 64 elements: rtol 1e-4 (observed <= 3.7e-6, the printed digits).
    """
    modes = fe_modes(WRIGHT, 12.0 / (2 * math.pi), n_modes=12, n_elements=64,
                     axial_force="exact", rotary_inertia=False)
    flap = 2 * math.pi * _family(modes, "flap")[:4]
    np.testing.assert_allclose(flap, [13.1702, 37.6031, 79.6145, 140.534], rtol=1e-4)
    np.testing.assert_allclose(flap, [13.1702, 37.6031, 79.6145, 140.534], rtol=5e-6)


@pytest.mark.parametrize("speed", [1.0, 2.5, 5.0, 10.0])
def test_hinged_rigid_blade_closed_forms(speed):
    """w_lag^2 = e S W^2 / I, w_flap^2 = (1 + e S / I) W^2, zeta = c / (2 I w_lag): rtol 1e-4
    (observed 1e-15)."""
    rg, hinge = HINGED.blade.rigid, HINGED.blade.hinge
    big_w = 2 * math.pi * speed
    w_lag = math.sqrt(hinge.offset * rg.first_moment / rg.inertia) * big_w
    w_flap = math.sqrt(1 + hinge.offset * rg.first_moment / rg.inertia) * big_w
    zeta = hinge.lag_damping / (2 * rg.inertia * w_lag)
    modes = fe_modes(HINGED, speed, n_modes=4)
    assert [lab.family for lab in modes.labels] == ["lag", "flap"]
    assert modes.dof_names == ("blade0/hinge/flap", "blade0/hinge/lag")
    lag, flap = modes.eigenvalues
    np.testing.assert_allclose([abs(lag), abs(flap)], [w_lag, w_flap], rtol=1e-4)
    np.testing.assert_allclose(-lag.real / abs(lag), zeta, rtol=1e-4)
    assert flap.real == pytest.approx(0.0, abs=1e-9)


def test_stiff_hinged_blade_tends_to_rigid_closed_forms():
    """The tapered blade on flap and lag hinges at 0.5 m, bending and extension 1e6 times
    stiffer: the rigid blade's closed forms with S and I of its mass outboard of the hinge
    (trapezoid rule on 2e5 intervals). rtol 1e-6 (observed 3e-9).

    With the real E*A the lag mode is 1.1e-3 lower at 5 Hz: its Coriolis
    coupling with elongation, which the rigid blade lacks.
    """
    t = TAPERED.blade.sections
    stiff = dataclasses.replace(t, ei_flap=tuple(1e6 * v for v in t.ei_flap),
                                ei_lag=tuple(1e6 * v for v in t.ei_lag),
                                ea=tuple(1e6 * v for v in t.ea))
    e = 0.5
    blade = dataclasses.replace(TAPERED.blade, sections=stiff,
                                hinge=HingeSpec(offset=e, dofs=("flap", "lag")))
    rotor = dataclasses.replace(TAPERED, blade=blade)
    r = np.linspace(e, 8.0, 200001)
    mu = np.interp(r / 8.0, t.station, t.mass_per_length)
    s_mom = np.trapezoid(mu * (r - e), r) + 3.0 * (8.0 - e)
    inertia = np.trapezoid(mu * (r - e) ** 2, r) + 3.0 * (8.0 - e) ** 2
    speed = 5.0
    modes = fe_modes(rotor, speed, n_modes=3, n_elements=16, rotary_inertia=False,
                     axial_force="exact")
    big_w = 2 * math.pi * speed
    np.testing.assert_allclose(2 * math.pi * _family(modes, "lag")[0],
                               math.sqrt(e * s_mom / inertia) * big_w, rtol=1e-6)
    np.testing.assert_allclose(2 * math.pi * _family(modes, "flap")[0],
                               math.sqrt(1 + e * s_mom / inertia) * big_w, rtol=1e-6)


#: Converged (64/128/256 elements, exact N_x, Romberg) first 10 frequencies [Hz] of
#: tests/cases/tapered-blade.toml at 0, 4 and 8 Hz (GYRBLAD options).
TAPERED_CONVERGED = {
    0.0: [0.96982734, 4.0779115, 4.84830181, 10.1570773, 19.2904573, 20.37367009,
          31.5552297, 46.86172516, 50.68863481, 55.79944301],
    4.0: [4.38490687, 5.29507256, 9.9280023, 17.39518194, 21.96093699, 27.4226911,
          40.25715472, 52.479526, 55.93156803, 55.96904341],
    8.0: [6.21674282, 8.37749796, 18.30641841, 26.14258533, 29.73416028, 43.13388545,
          56.32632665, 57.50656898, 58.76248439, 76.77240196],
}


@pytest.mark.parametrize("speed", [0.0, 4.0, 8.0])
def test_tapered_blade_converges(speed):
    """Mesh convergence of the tapered blade (tables at quarters, 3 kg tip mass).

    Orders: 4 for flap, 2 for torsion and elongation, 2 ... 4 for lag at
    speed (as the uniform blade). The converged values are pinned to rtol
    1e-8 (regression of the reference the MuJoCo chain is compared with).
    """
    ex = richardson(TAPERED, speed, 10)
    kinds = np.array(ex.kinds)
    p = ex.observed_order
    flap = (kinds == "flap") & np.isfinite(p)
    assert flap.any()
    np.testing.assert_allclose(p[flap], 4.0, atol=0.06)
    torsion = (kinds == "torsion") & np.isfinite(p)
    np.testing.assert_allclose(p[torsion], 2.0, atol=0.02)
    lag = (kinds == "lag") & np.isfinite(p)
    assert np.all((p[lag] > 1.8) & (p[lag] < 4.2))
    f64, f128, f256 = ex.frequencies_hz
    assert np.all(np.abs(f128 - f256) <= 0.3 * np.abs(f64 - f128) + 1e-7 * f256)
    np.testing.assert_allclose(ex.converged_hz, TAPERED_CONVERGED[speed], rtol=1e-8)
    np.testing.assert_allclose(converged_blade_frequencies(TAPERED, speed, 10),
                               ex.converged_hz, rtol=1e-9)
    # the default 32-element model carries the midpoint rule's error (0.08 %
    # on the uniform blade at 6 Hz, here up to 0.13 % at 8 Hz)
    f32 = fe_modes(TAPERED, speed, n_modes=10).frequencies_hz
    np.testing.assert_allclose(f32, ex.converged_hz, rtol=1.5e-3)


@pytest.mark.parametrize("case", ["tapered-blade", "wright-beam", "hinged-rigid"])
def test_method_fe_runs_on_the_fixtures(case):
    rotor = load_case(f"{CASES}/{case}.toml")
    modes = reference_modes(rotor, 4.0, method="fe", n_modes=6)
    assert modes.method == "fe-32" and len(modes) >= 2
    assert np.all(np.diff(modes.frequencies_hz) >= 0)


# ------------------------------------------------------------------- rotors


def test_differing_blades_without_hub_are_independent():
    """No hub: the blades do not interact, so a rotor of two different blades has the union
    of their spectra (reference: each blade alone). rtol 1e-9."""
    other = dataclasses.replace(TAPERED.blade, point_masses=(PointMass(station=0.6, mass=8.0),))
    rotor = RotorSpec(blade=TAPERED.blade, n_blades=2, blade_overrides=((1, other),))
    both = fe_modes(rotor, 4.0, n_modes=16, n_elements=16).frequencies_hz
    alone = np.sort(np.concatenate([
        fe_modes(TAPERED, 4.0, n_modes=8, n_elements=16).frequencies_hz,
        fe_modes(dataclasses.replace(TAPERED, blade=other), 4.0, n_modes=8,
                 n_elements=16).frequencies_hz]))
    np.testing.assert_allclose(both, alone[:16], rtol=1e-9)


def test_hubbed_rotor_of_real_blades():
    """Tapered blades on a compliant hub, one blade mistuned; hinged rigid blades on a hub."""
    hub = HubSpec(stiffness=(2e7, 2e7, 3e7, 5e6, 5e6, 8e6))
    rotor = RotorSpec(blade=TAPERED.blade, n_blades=4, hub=hub)
    asm = fe_assemble(rotor, 0.0, n_elements=8)
    # hub block: the rigid rotor's mass (blade tables + tip masses)
    np.testing.assert_allclose(asm.mass.toarray()[0, 0], 4 * TAPERED.blade.mass, rtol=1e-12)
    tuned = fe_modes(rotor, 4.0, n_modes=12, n_elements=16)
    assert {lab.nodal_diameter for lab in tuned.labels} == {0, 1, 2}
    heavy = dataclasses.replace(TAPERED.blade, point_masses=(PointMass(station=1.0, mass=4.0),))
    mistuned = fe_modes(dataclasses.replace(rotor, blade_overrides=((2, heavy),)), 4.0,
                        n_modes=12, n_elements=16)
    assert all(lab.nodal_diameter is None for lab in mistuned.labels)
    assert not np.allclose(mistuned.frequencies_hz, tuned.frequencies_hz, rtol=1e-4)
    rigid = RotorSpec(blade=HINGED.blade, n_blades=3, hub=HubSpec(stiffness=(1e6,) * 6))
    modes = fe_modes(rigid, 4.0, n_modes=8)
    assert modes.dof_names[6:] == tuple(f"blade{k}/hinge/{d}" for k in range(3)
                                        for d in ("flap", "lag"))
    assert {"lag", "flap"} <= {lab.family for lab in modes.labels}
    assert modes.fe_shapes["w"].shape == (len(modes), 3, 33)


@pytest.mark.parametrize("case", ["tapered-blade", "hinged-rigid"])
def test_hub_block_is_the_builders_rigid_inertia(case):
    """At n = 0 the hub block of M is the rigid rotor about the hub node.

    Reference: ``rotorsim.build.physics.rigid_inertia`` (the builder's hub
    convention, an independent integration of tables, point masses and
    rigid blades). rtol 1e-9; and with hub frequencies at h = 0 the rigid
    rotor on its springs has exactly the frequencies c_i.
    """
    from rotorsim.build.physics import rigid_inertia

    blade = load_case(f"{CASES}/{case}.toml").blade
    freqs = (20.0, 20.0, 30.0, 40.0, 40.0, 50.0)
    rotor = RotorSpec(blade=blade, n_blades=4, hub=HubSpec(frequencies=freqs))
    asm = fe_assemble(rotor, 0.0, n_elements=8)
    mass, inertia = rigid_inertia(rotor)
    m_hub = asm.mass.toarray()[:6, :6]
    np.testing.assert_allclose(np.diag(m_hub), (mass, mass, mass, *inertia), rtol=1e-9)
    lam = np.linalg.eigvals(np.linalg.solve(m_hub, asm.stiffness.toarray()[:6, :6]))
    np.testing.assert_allclose(np.sort(np.sqrt(lam.real)) / (2 * math.pi), sorted(freqs),
                               rtol=1e-9)


# ------------------------------------------------------------------ FEMBS columns


def _fembs(table, speed, **kw):
    rows = read_table(table)
    modes = fe_modes(PRINCETON, speed, n_modes=len(rows), **(FEMBS_OPTIONS | kw))
    assert [lab.family for lab in modes.labels] == [r.family for r in rows]
    return modes.frequencies_hz, np.array([r.fembs_hz for r in rows]), rows


def test_table7_fembs_column():
    """Table 7 FEMBS (n = 0): NASTRAN-like Timoshenko beam at 32 elements.

    Bending and elongation within 4.2e-6 relative plus the printed digit
    (lag and elongation to the printed digit, 5e-5 Hz); both torsion modes
    3.2e-5 above ours, as if G J were 6.5e-5 larger (docs/fe-reference.md).
    """
    f, ref, rows = _fembs("table7_blade_n0", 0.0)
    rel = f / ref - 1
    torsion = np.array([r.family == "torsion" for r in rows])
    bending = ~torsion
    np.testing.assert_allclose(f[bending], ref[bending], rtol=4.5e-6, atol=5e-5)
    np.testing.assert_allclose(rel[torsion], -3.15e-5, atol=0.1e-5)
    lag_axial = np.array([r.family in ("lag", "elongation") for r in rows])
    np.testing.assert_allclose(f[lag_axial], ref[lag_axial], rtol=0, atol=5e-5)


@pytest.mark.parametrize("rule", ["midpoint", "average"])
def test_table9_fembs_column(rule):
    """Table 9 FEMBS (n = 6 Hz): the same beam, trapeze on, no propeller moment.

    Every mode within 7e-4 relative (torsion 1 at +6.9e-4); without torsion
    within 4e-4 (lag 1 +2.6e-4 and lag 2 -3.3e-4 with the midpoint rule,
    lag 2 -3.8e-4 with the element mean).
    """
    f, ref, rows = _fembs("table9_blade_n6", 6.0, axial_force=rule)
    rel = f / ref - 1
    assert np.abs(rel).max() < 7e-4
    torsion = np.array([r.family == "torsion" for r in rows])
    assert np.abs(rel[~torsion]).max() < 4e-4
    # the two options that matter: with the propeller moment or without the
    # trapeze term the first torsion is more than 1e-3 off
    for kw in (dict(propeller_moment=True, trapeze=False),):
        g, _, _ = _fembs("table9_blade_n6", 6.0, axial_force=rule, **kw)
        assert abs(g[6] / ref[6] - 1) > 1e-3


# ------------------------------------------------------------------- refusals


@pytest.mark.parametrize(("kwargs", "match"), [
    (dict(shear="shear"), "shear"),
    (dict(kappa=0.0), "kappa"),
    (dict(mass_shape="lumped"), "mass_shape"),
    (dict(trapeze=1), "trapeze"),
    (dict(axial_force="trapezoid"), "axial_force"),
])
def test_bad_options(kwargs, match):
    with pytest.raises(ValueError, match=match):
        fe_modes(TAPERED, 1.0, n_modes=2, n_elements=4, **kwargs)


def test_timoshenko_needs_shear_stiffness():
    with pytest.raises(ValueError, match="G\\*A"):
        fe_modes(TAPERED, 1.0, shear="timoshenko", n_modes=2, n_elements=4)
    with pytest.raises(ValueError, match="axial_force"):
        richardson(TAPERED, 1.0, 3, axial_force="midpoint")


@pytest.mark.parametrize(("case", "speed_hz"), [("princeton-blade", 6.0), ("tapered-blade", 4.0)])
def test_fe_takes_blade_dofs_like_the_chain(case, speed_hz):
    """blade.dofs = flap, lag: the chain has no axial or torsion joints (rigid in both);
    the FE now strikes u and alpha to match (before, it kept every field, and its lag 1
    carried the elongation coupling the chain lacked: 2.9e-3 and 6.3e-4 off)."""
    from rotorsim import build_model, mbs_modes

    rotor = load_case(case)
    full = dataclasses.replace(rotor, blade=dataclasses.replace(rotor.blade, n_bodies=64))
    cut = dataclasses.replace(full, blade=dataclasses.replace(full.blade, dofs=("flap", "lag")))
    fe_full, fe_cut = (fe_modes(r, speed_hz, n_modes=6) for r in (full, cut))
    mbs = mbs_modes(build_model(cut), speed_hz, n_modes=6)

    def lag1(m):
        return next(f for f, lab in zip(m.frequencies_hz, m.labels, strict=True)
                    if (lab.family, lab.order) == ("lag", 1))

    # A second method: the 64-body chain, within its discretisation (measured 2.2e-4, 1.1e-4).
    assert lag1(fe_cut) == pytest.approx(lag1(mbs), rel=3e-4, abs=0)
    # The cut is real: without it the FE's lag 1 sits 2.7e-3 and 7.4e-4 lower.
    assert lag1(fe_full) < lag1(fe_cut) * (1 - 5e-4)
    assert all(lab.shares.get("axial", 0.0) == 0.0 and lab.shares.get("torsion", 0.0) == 0.0
               for lab in fe_cut.labels)


def test_fe_refuses_a_rotor_on_a_fixed_frame_support(capsys):
    """The FE has no support: it answered for the rotor on a rigid shaft, under the
    supported rotor's name and without a word (regression test)."""
    from rotorsim.cli import main

    rotor = load_case("hammond-1974")
    with pytest.raises(ValueError, match=r"fixed-frame support \(\[support\]\).*--method mbs"):
        fe_modes(rotor, 3.0)
    assert main(["modes", "hammond-1974", "--speed", "3", "--method", "fe"]) == 2
    err = capsys.readouterr().err.strip()
    assert err.count("\n") == 0 and "does not model" in err
    # Without the support it is the rotor on a rigid shaft, and that is solved.
    assert fe_modes(dataclasses.replace(rotor, support=None), 3.0).eigenvalues.size > 0


def test_twisted_blade_bending_in_one_plane_is_refused(capsys):
    """A twisted blade with blade.dofs = ["flap"]: the chain bends about the twisted
    principal flap axis, the FE struck the rotor plane's v instead and answered for
    another blade (flap 1 1.164 against the chain's 1.039 Hz on a fuzzed table;
    regression test). Refused, one line naming the keys."""
    from rotorsim.cli import main

    twisted = ["blade.sections.twist_deg=[0, 5, 10, 15, 20]", "blade.dofs=['flap']"]
    rotor = load_case(f"{CASES}/tapered-blade.toml", overrides=twisted)
    with pytest.raises(ValueError, match=r"blade 0 is twisted and bends in flap only"):
        fe_modes(rotor, 0.0, n_modes=4)
    assert main(["modes", f"{CASES}/tapered-blade.toml", "--speed", "0", "--method", "fe",
                 *(a for s in twisted for a in ("--set", s))]) == 2
    assert len(capsys.readouterr().err.strip().splitlines()) == 1
    # Untwisted, or with both bending kinds, the FE takes it.
    fe_modes(load_case(f"{CASES}/tapered-blade.toml", overrides=["blade.dofs=['flap']"]), 0.0,
             n_modes=4)
    fe_modes(load_case(f"{CASES}/tapered-blade.toml", overrides=[
        twisted[0], "blade.dofs=['flap', 'lag']"]), 0.0, n_modes=4)
