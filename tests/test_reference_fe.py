"""Tests of the GYRBLAD-equivalent rotating-beam FE (rotorsim.reference.beam_fe).

:func:`fe_modes` returns the shared :class:`rotorsim.common.modes.Modes`: a
blade's own vectors are its columns of ``shapes`` (after the six hub DOFs).

The published GYRBLAD columns are printed to 4 decimals, so a faithful model
lands within 0.5e-4 Hz of every printed value; the assertions use
atol = 0.5e-4 + 2e-6 Hz (rtol = 0) and the brief's 1e-4 Hz.
"""

from __future__ import annotations

import csv
import dataclasses
import math
from pathlib import Path

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from rotorsim.build.physics import rigid_inertia
from rotorsim.common.modes import Modes
from rotorsim.reference.beam_fe import (
    converged_blade_frequencies,
    dominant_kinds,
    fe_assemble,
    fe_modes,
    richardson,
)
from rotorsim.reference.fe_assembly import section_terms
from rotorsim.spec import BeamSection, BladeSpec, HubSpec, RotorSpec

DATA = Path(__file__).resolve().parents[1] / "rotorsim" / "reference" / "data"
PRINT_ATOL = 0.5e-4 + 2e-6  # Hz: half a unit of the printed 4th decimal + solver noise
BRIEF_ATOL = 1e-4  # Hz
STIFF_HUB = (20.0, 20.0, 30.0, 40.0, 40.0, 50.0)


def _section() -> BeamSection:
    return BeamSection.rectangle(chord=0.20, thickness=0.05, youngs_modulus=71.73e9,
                                 shear_modulus=26.90e9, density=2796.0,
                                 torsion_coefficient=0.843)


BLADE = RotorSpec(blade=BladeSpec(section=_section(), length=8.0), name="princeton-blade")
ROTOR4 = RotorSpec(blade=BladeSpec(section=_section(), length=8.0), n_blades=4,
                   hub=HubSpec(frequencies=STIFF_HUB), name="rotor4-stiff")


def _table(name: str) -> list[dict[str, str]]:
    lines = (DATA / f"{name}.csv").read_text().splitlines()
    return list(csv.DictReader(line for line in lines if not line.startswith("#")))


def _gyrblad(name: str) -> np.ndarray:
    return np.array([float(r["gyrblad_hz"]) for r in _table(name)])


@pytest.fixture(scope="module")
def rotor_n0() -> Modes:
    return fe_modes(ROTOR4, 0.0, n_modes=38)


@pytest.fixture(scope="module")
def rotor_n6() -> Modes:
    return fe_modes(ROTOR4, 6.0, n_modes=38)


def _n_hub(modes: Modes) -> int:
    return sum(n.startswith("hub/") for n in modes.dof_names)


def _blade_vectors(modes: Modes) -> np.ndarray:
    """(n_modes, n_blades, n_blade_dofs): each blade's own DOFs of every mode."""
    return modes.shapes[:, _n_hub(modes):].reshape(len(modes), modes.n_blades, -1)


def _blade_weights(modes: Modes) -> np.ndarray:
    """(n_blade_dofs,): one blade's part of the energy weights (the same for all)."""
    return modes.weights[_n_hub(modes):].reshape(modes.n_blades, -1)[0]


def _hub_vectors(modes: Modes) -> np.ndarray | None:
    """(n_modes, 6) hub DOFs of the modes, None without a hub."""
    return modes.shapes[:, :_n_hub(modes)] if _n_hub(modes) else None


def _nodal_diameter(modes: Modes, i: int) -> int:
    """Dominant nodal diameter of mode i from the blade-to-blade DFT."""
    spec = np.fft.fft(_blade_vectors(modes)[i], axis=0)
    energy = np.sum(_blade_weights(modes) * np.abs(spec) ** 2, axis=1)
    k = int(np.argmax(energy))
    n = spec.shape[0]
    return min(k, n - k)


# ----------------------------------------------------------------- the tables


@pytest.mark.parametrize(("table", "speed"), [("table7_blade_n0", 0.0),
                                              ("table9_blade_n6", 6.0)])
def test_single_blade_matches_gyrblad(table: str, speed: float) -> None:
    expected = _gyrblad(table)
    modes = fe_modes(BLADE, speed, n_modes=expected.size)
    err = np.abs(modes.frequencies_hz - expected)
    assert err.max() <= PRINT_ATOL, f"max error {err.max():.2e} Hz"
    assert err.max() <= BRIEF_ATOL
    # the energy kinds follow the paper's families
    families = [r["family"].replace("elongation", "axial") for r in _table(table)]
    assert dominant_kinds(modes) == families


def test_rotor_n0_matches_gyrblad(rotor_n0: Modes) -> None:
    expected = _gyrblad("table8_rotor4_n0")
    err = np.abs(rotor_n0.frequencies_hz - expected)
    good = np.ones(expected.size, bool)
    good[30:34] = False  # rows 31-34 are garbled in the source
    assert err[good].max() <= PRINT_ATOL, f"max error {err[good].max():.2e} Hz"
    nds = [int(r["nodal_diameters"]) for r in _table("table8_rotor4_n0")]
    for i in np.flatnonzero(good):
        if _table("table8_rotor4_n0")[i]["family"] != "hub-lag (3p)":
            assert _nodal_diameter(rotor_n0, i) == nds[i], f"row {i + 1}"


def test_rotor_n0_garbled_torsion_rows(rotor_n0: Modes) -> None:
    """Rows 31-34: the FE gives an ND1 pair at 43.17044 Hz and ND0/ND2 at 43.17382 Hz.

    ND0 and ND2 torsion exert no hub reaction, so they equal the clamped
    blade's first torsion (Table 7: 43.1738); the printed 43.1725 is garbled.
    """
    f = rotor_n0.frequencies_hz[30:34]
    # Two degenerate pairs; ND0/ND2 at Table 7's printed torsion (row 8).
    np.testing.assert_allclose(f[1], f[0], rtol=1e-9, atol=0)
    np.testing.assert_allclose(f[3], f[2], rtol=1e-9, atol=0)
    torsion = float(_table("table7_blade_n0")[7]["gyrblad_hz"])
    np.testing.assert_allclose(f[2:], torsion, rtol=0, atol=PRINT_ATOL)
    # nodal diameters of the two degenerate pairs (blade-to-blade DFT energy)
    spec = np.fft.fft(_blade_vectors(rotor_n0)[30:34], axis=1)
    energy = np.sum(_blade_weights(rotor_n0) * np.abs(spec) ** 2, axis=2)  # (4 modes, k)
    nd1 = energy[:2].sum(axis=0) / energy[:2].sum()
    nd02 = energy[2:].sum(axis=0) / energy[2:].sum()
    assert nd1[1] + nd1[3] > 1 - 1e-9
    assert nd02[0] + nd02[2] > 1 - 1e-9 and min(nd02[0], nd02[2]) > 0.1
    clamped = fe_modes(BLADE, 0.0, n_modes=8).frequencies_hz[7]
    np.testing.assert_allclose(f[2:], clamped, rtol=1e-10, atol=0)


@pytest.mark.regression
def test_rotor_n0_garbled_torsion_rows_values(rotor_n0: Modes) -> None:
    """Regression: the FE's own values of rows 31-34 (the table's are garbled)."""
    np.testing.assert_allclose(rotor_n0.frequencies_hz[30:34],
                               [43.170443, 43.170443, 43.173823, 43.173823], rtol=0, atol=2e-6)


def test_rotor_n6_matches_gyrblad(rotor_n6: Modes) -> None:
    expected = _gyrblad("table10_rotor4_n6")
    err = np.abs(rotor_n6.frequencies_hz - expected)
    assert err.max() <= PRINT_ATOL, f"max error {err.max():.2e} Hz"
    # undamped gyroscopic system: neutral eigenvalues
    np.testing.assert_allclose(rotor_n6.growth_rates_per_s, 0.0, atol=1e-8)
    # hub-lag (3p) modes carry most of their energy in the hub springs
    for i in (20, 21):
        assert rotor_n6.shares["hub"][i] > 0.5


# ------------------------------------------------------- axial force, meshes


def test_exact_axial_force_rule() -> None:
    mid0 = fe_modes(BLADE, 0.0, n_modes=17).frequencies_hz
    ex0 = fe_modes(BLADE, 0.0, axial_force="exact", n_modes=17).frequencies_hz
    np.testing.assert_allclose(ex0, mid0, rtol=1e-11, atol=0)
    mid = fe_modes(BLADE, 6.0, n_modes=17)
    ex = fe_modes(BLADE, 6.0, axial_force="exact", n_modes=17)
    rel = (ex.frequencies_hz - mid.frequencies_hz) / mid.frequencies_hz
    assert np.all(rel <= 1e-10)  # never higher
    flap = np.array(dominant_kinds(mid)) == "flap"
    assert 0.0007 < -rel[flap].min() < 0.0009  # "up to 0.08 % lower flap"
    torsion_axial = np.isin(dominant_kinds(mid), ["torsion", "axial"])
    assert np.abs(rel[torsion_axial]).max() < 1e-6


def test_mesh_convergence_n6() -> None:
    study = richardson(BLADE, 6.0, n_modes=17)
    f64, f128, f256 = study.frequencies_hz
    d1, d2 = np.abs(f64 - f128), np.abs(f128 - f256)
    # differences shrink by 4 (h^2) to 16 (h^4) per halving; 1e-6 Hz round-off floor
    assert np.all(d2 <= 0.3 * d1 + 1e-6)
    kinds = np.array(study.kinds)
    p = study.observed_order
    np.testing.assert_allclose(p[kinds == "flap"], 4.0, atol=0.05)
    np.testing.assert_allclose(p[np.isin(kinds, ["torsion", "axial"])], 2.0, atol=0.01)
    # the continuum estimate sits below the 256-element result, within its error
    f_inf = study.converged_hz
    assert np.all(f_inf <= f256 + 1e-6)
    assert np.all(f256 - f_inf <= 2.0 * d2 + 1e-6)
    np.testing.assert_allclose(converged_blade_frequencies(BLADE, 6.0), f_inf,
                               rtol=1e-9, atol=0)  # Arnoldi start vectors differ
    # both axial-force rules converge to the same continuum
    mid = fe_modes(BLADE, 6.0, n_elements=256, n_modes=17).frequencies_hz
    np.testing.assert_allclose(mid, f256, rtol=2e-5, atol=0)


# ------------------------------------------- kinematics: exact kinetic energy


def _rot(x: np.ndarray) -> np.ndarray:
    return Rotation.from_rotvec(x).as_matrix()


def _skew(a: np.ndarray) -> np.ndarray:
    return np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])


def _angvel(x: np.ndarray, xd: np.ndarray) -> np.ndarray:
    """Spatial angular velocity of Rot(x(t)) (exact dexp)."""
    t = np.linalg.norm(x)
    if t < 1e-3:
        c1, c2 = 0.5 - t**2 / 24, 1 / 6 - t**2 / 120
    else:
        c1, c2 = (1 - math.cos(t)) / t**2, (t - math.sin(t)) / t**3
    s = _skew(x)
    return (np.eye(3) + c1 * s + c2 * s @ s) @ xd


def _kinetic(q: np.ndarray, qd: np.ndarray, *, mass: float, inertia: np.ndarray, psi: float,
             r: float, h: float, omega: float) -> float:
    """Exact kinetic energy of a rigid section, DOFs [d, phi, delta, theta]."""
    d, phi, delta, theta = q.reshape(4, 3)
    dd, phid, deltad, thetad = qd.reshape(4, 3)
    rz = Rotation.from_rotvec([0, 0, psi]).as_matrix()
    rp = _rot(phi)
    local = np.array([0, 0, h]) + rz @ (np.array([r, 0, 0]) + delta)
    c = d + rp @ local
    w_phi = _angvel(phi, phid)
    cd = dd + np.cross(w_phi, rp @ local) + rp @ rz @ deltad
    q_rot = rp @ rz @ _rot(theta)
    w = np.array([0, 0, omega]) + w_phi + rp @ rz @ _angvel(theta, thetad)
    v = cd + np.cross([0, 0, omega], c)
    return 0.5 * mass * v @ v + 0.5 * w @ q_rot @ inertia @ q_rot.T @ w


@pytest.mark.parametrize(("psi", "r", "h"), [(0.0, 3.0, 0.0), (2.1, 5.0, 2.0)])
def test_section_terms_match_exact_kinetic_energy(psi: float, r: float, h: float) -> None:
    """M, G and the centrifugal K equal the second-order expansion of exact T."""
    mass, omega = 27.96, 2 * math.pi * 6.0
    inertia = np.diag([3.0, 0.5, 2.5])  # polar = flap + lag, as a section
    kw = dict(mass=mass, inertia=inertia, psi=psi, r=r, h=h, omega=omega)
    n, eps = 12, 1e-4
    eye, zero = np.eye(n), np.zeros(n)

    def t(q: np.ndarray, qd: np.ndarray) -> float:
        return _kinetic(q, qd, **kw)

    m_fd = np.zeros((n, n))
    n_fd = np.zeros((n, n))
    k_fd = np.zeros((n, n))
    for i in range(n):
        for j in range(n):
            m_fd[i, j] = (t(zero, eye[i] + eye[j]) - t(zero, eye[i]) - t(zero, eye[j])
                          + t(zero, zero))
            # T1 (linear in qd): (T(q, e_i) - T(q, -e_i)) / 2, differentiated in q_j
            n_fd[i, j] = (t(eps * eye[j], eye[i]) - t(eps * eye[j], -eye[i])
                          - t(-eps * eye[j], eye[i]) + t(-eps * eye[j], -eye[i])) / (4 * eps)
            k_fd[i, j] = -(t(eps * (eye[i] + eye[j]), zero) - t(eps * (eye[i] - eye[j]), zero)
                           - t(eps * (eye[j] - eye[i]), zero)
                           + t(-eps * (eye[i] + eye[j]), zero)) / (4 * eps**2)
    m, g, k = section_terms(mass, inertia, psi, np.array(r), h, omega)
    # observed agreement: 2e-13 (M), 4e-9 (G), 2e-8 (K) of the largest entry
    np.testing.assert_allclose(m, m_fd, rtol=0, atol=1e-11 * np.abs(m).max())
    np.testing.assert_allclose(g, n_fd - n_fd.T, rtol=0, atol=1e-7 * np.abs(g).max())
    np.testing.assert_allclose(k, k_fd, rtol=0, atol=1e-6 * np.abs(k).max())


def test_rigid_rotor_mass_and_hub_frequencies() -> None:
    """Rigid-blade hub motions carry the builder's rigid inertia; at n = 0 and h = 0 the
    rigid rotor on the springs has exactly the frequencies c_i."""
    for offset in (0.0, 2.0):
        rotor = RotorSpec(blade=BladeSpec(section=_section(), length=8.0), n_blades=6,
                          hub=HubSpec(frequencies=STIFF_HUB, shaft_offset=offset))
        asm = fe_assemble(rotor, 0.0, n_elements=4)
        mass, inertia = rigid_inertia(rotor)
        m_hub = asm.mass.toarray()[:6, :6]
        np.testing.assert_allclose(np.diag(m_hub), (mass, mass, mass, *inertia),
                                   rtol=1e-12, atol=0)
        if offset == 0.0:
            k_hub = asm.stiffness.toarray()[:6, :6]
            lam = np.linalg.eigvals(np.linalg.solve(m_hub, k_hub))
            np.testing.assert_allclose(np.sort(np.sqrt(lam.real)) / (2 * math.pi),
                                       sorted(STIFF_HUB), rtol=1e-12, atol=0)
        else:  # the offset couples x with ry and y with rx through m h
            np.testing.assert_allclose(m_hub[0, 4], mass * offset, rtol=1e-12)
            np.testing.assert_allclose(m_hub[1, 3], -mass * offset, rtol=1e-12)


# ---------------------------------------------------------------- API, misc


def test_result_layout_and_shares(rotor_n6: Modes) -> None:
    m = rotor_n6
    nm, nb, nbd = 38, 4, 6 * 32
    assert m.eigenvalues.shape == (nm,) and m.eigenvalues.dtype == complex
    np.testing.assert_allclose(m.frequencies_hz, m.eigenvalues.imag / (2 * math.pi))
    assert np.all(np.diff(m.frequencies_hz) >= 0)
    assert m.method == "fe-32" and m.n_blades == nb and len(m.labels) == nm
    assert m.dof_names[:6] == tuple(f"hub/{d}" for d in ("x", "y", "z", "rx", "ry", "rz"))
    assert m.dof_names[6] == "blade0/node01/u" and m.dof_names[-1] == "blade3/node32/wp"
    assert m.shapes.shape == (nm, 6 + nb * nbd) and m.weights.shape == (6 + nb * nbd,)
    assert _blade_vectors(m).shape == (nm, nb, nbd)
    assert _blade_weights(m).shape == (nbd,) and np.all(_blade_weights(m) > 0)
    np.testing.assert_array_equal(m.weights[6:].reshape(nb, nbd), np.tile(_blade_weights(m),
                                                                           (nb, 1)))
    hub = _hub_vectors(m)
    assert hub is not None and hub.shape == (nm, 6)
    assert m.node_x.shape == (33,) and m.node_x[0] == 0.0 and m.node_x[-1] == 8.0
    for key in ("u", "v", "w", "alpha"):
        assert m.fe_shapes[key].shape == (nm, nb, 33)
        np.testing.assert_array_equal(m.fe_shapes[key][:, :, 0], 0)
    total = sum(m.shares[k] for k in ("axial", "torsion", "flap", "lag", "hub"))
    np.testing.assert_allclose(total, 1.0, rtol=1e-12)
    assert all(np.all(v >= -1e-12) for v in m.shares.values())
    with pytest.raises(dataclasses.FrozenInstanceError):
        m.speed_hz = 1.0  # type: ignore[misc]
    for arr in (m.eigenvalues, m.shapes, m.weights, m.node_x, m.fe_shapes["w"]):
        with pytest.raises(ValueError):
            arr[0] = 0.0
    blade = fe_modes(BLADE, 0.0, n_modes=3)
    assert _hub_vectors(blade) is None and blade.shares["hub"].max() == 0.0
    assert fe_modes(BLADE, 0.0, n_modes=3, axial_force="exact").method == "fe-32-exact"
    # the flap ND0 mode: all blades move alike
    bv = _blade_vectors(m)[4]
    np.testing.assert_allclose(bv, np.broadcast_to(bv[0], bv.shape), atol=1e-8)


def test_damping_and_root_offset() -> None:
    sec = _section()
    beta = 1e-4
    damped = RotorSpec(blade=BladeSpec(section=sec, length=8.0, damping_time=beta))
    # at rest beta*K is classical damping: lambda = -zeta w0 +- i w0 sqrt(1 - zeta^2),
    # zeta = beta w0 / 2 with w0 the undamped frequency
    w0 = 2 * math.pi * fe_modes(BLADE, 0.0, n_modes=5).frequencies_hz
    modes = fe_modes(damped, 0.0, n_modes=5)
    np.testing.assert_allclose(modes.damping_ratios, 0.5 * beta * w0, rtol=1e-8)
    np.testing.assert_allclose(np.abs(modes.eigenvalues), w0, rtol=1e-8)
    # spinning, the centrifugal stiffness is undamped: 0 < zeta < beta w / 2
    spun = fe_modes(damped, 6.0, n_modes=5)
    assert np.all(spun.growth_rates_per_s < 0)
    assert np.all(spun.damping_ratios < 0.5 * beta * 2 * math.pi * spun.frequencies_hz)
    # a root offset stiffens the rotating blade and is measured from the spin axis
    offset = RotorSpec(blade=BladeSpec(section=sec, length=8.0, root_offset=1.0))
    moff = fe_modes(offset, 6.0, n_modes=3)
    assert moff.node_x[0] == 1.0 and moff.node_x[-1] == 9.0
    assert moff.frequencies_hz[1] > fe_modes(BLADE, 6.0, n_modes=3).frequencies_hz[1]
    same = fe_modes(offset, 0.0, n_modes=3).frequencies_hz
    np.testing.assert_allclose(same, fe_modes(BLADE, 0.0, n_modes=3).frequencies_hz,
                               rtol=1e-10)


@pytest.mark.parametrize(("kwargs", "name"), [
    (dict(speed_hz=-1.0), "speed_hz"),
    (dict(speed_hz=float("nan")), "speed_hz"),
    (dict(n_elements=0), "n_elements"),
    (dict(n_elements=2.5), "n_elements"),
    (dict(axial_force="trapezoid"), "axial_force"),
    (dict(n_modes=0), "n_modes"),
])
def test_bad_arguments(kwargs: dict, name: str) -> None:
    args = dict(speed_hz=0.0) | kwargs
    speed = args.pop("speed_hz")
    with pytest.raises(ValueError, match=name):
        fe_modes(BLADE, speed, **args)


def test_span_shapes_follow_the_symmetry_adapted_shapes():
    # Regression: inside degenerate clusters (the 1K pairs of the stiff rotor at
    # rest) `fe_shapes` stayed in the solver's raw basis while `shapes` and the
    # labels were re-based onto pure nodal diameters (8.6e-5 apart here, more
    # on finer meshes), so span-wise plots of those modes mixed two modes.
    m = fe_modes(ROTOR4, 0.0, n_modes=24, n_elements=8)
    cols = {name: i for i, name in enumerate(m.dof_names)}
    for comp in ("u", "v", "w", "alpha"):
        for k in range(ROTOR4.n_blades):
            idx = [cols[f"blade{k}/node{j:02d}/{comp}"] for j in range(1, 9)]
            np.testing.assert_allclose(m.fe_shapes[comp][:, k, 1:], m.shapes[:, idx],
                                       rtol=0, atol=1e-12)
            np.testing.assert_array_equal(m.fe_shapes[comp][:, k, 0], 0)


def test_arnoldi_converges_where_the_minimal_basis_stalled() -> None:
    """Regression: with ARPACK's minimal basis (2 nev + 1 vectors) the tapered blade
    at 96 elements (torsion, flap, lag; parked; 7 modes, nev = 22) took 19 345
    operator products, about 17 s; with 3 nev + 1 it takes 68. The frequencies are
    the converged FE's (tests/test_fe_real.py, rtol 1e-8 there) either way."""
    from rotorsim.spec_toml import rotor_from_dict
    from tests.data.pybmodes import make_reference
    from tests.helpers import counted_fe_products

    rotor = rotor_from_dict(make_reference.case_data("tapered-blade-no-tip-mass"))
    with counted_fe_products() as products:
        modes = fe_modes(rotor.with_dofs(("torsion", "flap", "lag")), 0.0, n_elements=96,
                         n_modes=7, axial_force="exact")
    assert 0 < products[0] < 1000
    assert modes.frequencies_hz[0] == pytest.approx(1.01584, rel=2e-5)
