"""Ground resonance references: multiblade transform, Floquet analysis, Coleman-Feingold, Deutsch.

Independent routes to the same numbers (docs/ground-resonance.md):

- the closed-form multiblade equations of Coleman and Feingold against the
  numerical multiblade transform of the individual-blade equations;
- Floquet analysis (sixth-order Magnus, DOP853, Hill's method, individual-
  blade and multiblade coordinates) against the constant-coefficient
  eigenvalues, against scipy's Mathieu characteristic values and against
  Liouville's formula;
- the rotating-frame model of ``reference/coleman.py`` (its own matrices and
  its whirl quartic) against the fixed-frame multiblade model;
- the exact damping boundary from the whirl quartic against eigenvalue
  bisection, and Deutsch's closed form against both.
"""

from __future__ import annotations

import json
import math
from dataclasses import replace

import numpy as np
import pytest
import scipy.special

from rotorsim.common.floquet import floquet, fourier_interpolant, hill, monodromy
from rotorsim.common.multiblade import (
    BladeLayout,
    azimuth_spread,
    blade_transform,
    coordinate_names,
    dof_transform,
    inverse_blade_transform,
    inverse_state_transform,
    state_transform,
    to_multiblade_second_order,
    to_multiblade_state,
)
from rotorsim.common.search import bisect_change, golden_max
from rotorsim.reference import coleman_feingold as cf
from rotorsim.reference import deutsch
from rotorsim.reference.coleman import coalescence_band_discriminant, whirl_eigenvalues
from tests.helpers import mathieu_system


def _match(a: np.ndarray, b: np.ndarray) -> tuple[float, float]:
    """Largest relative frequency and absolute growth differences [-, 1/s] of two sets."""
    a, b = np.asarray(a), list(np.asarray(b))
    assert len(a) == len(b)
    worst_f = worst_g = 0.0
    for lam in a:
        j = int(np.argmin([abs(lam - x) for x in b]))
        other = b.pop(j)
        worst_f = max(worst_f, abs(lam.imag - other.imag) / max(abs(lam.imag), 1e-300))
        worst_g = max(worst_g, abs(lam.real - other.real))
    return worst_f, worst_g


# ------------------------------------------------------------------ multiblade


@pytest.mark.parametrize("n", [2, 3, 4, 5, 6, 7])
def test_transform_inverse_and_derivatives(n):
    assert len(coordinate_names(n)) == n
    for psi in (0.0, 0.7, -2.3):
        t = blade_transform(n, psi)
        assert np.allclose(inverse_blade_transform(n, psi) @ t, np.eye(n), atol=1e-13)
        h = 1e-5
        d1 = (blade_transform(n, psi + h) - blade_transform(n, psi - h)) / (2 * h)
        d2 = (blade_transform(n, psi + h) - 2 * t + blade_transform(n, psi - h)) / h**2
        assert np.allclose(blade_transform(n, psi, 1), d1, atol=1e-8)
        assert np.allclose(blade_transform(n, psi, 2), d2, atol=1e-4)
    # A stack of azimuths is the stack of the single ones.
    psis = np.array([0.1, 1.2, 2.9])
    assert np.allclose(blade_transform(n, psis), np.array([blade_transform(n, p) for p in psis]))


def test_coordinate_names_and_layout():
    assert coordinate_names(4) == ("0", "1c", "1s", "d")
    assert coordinate_names(5) == ("0", "1c", "1s", "2c", "2s")
    # Interleaved blade DOFs (lag, flap per blade) after three fixed DOFs.
    layout = BladeLayout(n_dof=13, blade_dofs=tuple((3 + 2 * k, 4 + 2 * k) for k in range(5)))
    assert layout.fixed_dofs == (0, 1, 2)
    names = ("x", "y", "z") + tuple(f"{d}/{k}" for k in range(5) for d in ("lag", "flap"))
    assert layout.names(names, ("lag", "flap"))[3:7] == ("lag/0", "flap/0", "lag/1c", "flap/1c")
    for psi in (0.0, 1.1):
        q = state_transform(layout, psi, 7.0)
        assert np.allclose(inverse_state_transform(layout, psi, 7.0) @ q, np.eye(26), atol=1e-12)
    p = dof_transform(layout, 0.3)
    assert np.array_equal(p[:3, :3], np.eye(3)) and not p[3:, :3].any()
    for bad in ({"n_dof": 4, "blade_dofs": ((0,), (1,), (1,))},
                {"n_dof": 4, "blade_dofs": ((0,), (1,), (4,))},
                {"n_dof": 4, "blade_dofs": ((0,),)}):
        with pytest.raises(ValueError):
            BladeLayout(**bad)


def test_multiblade_matrices_at_five_azimuths_agree_with_the_closed_form():
    """The issue's acceptance: five azimuths agree (to round-off) and equal the closed form."""
    p = cf.hammond_1974()  # anisotropic, damped
    n = 3.7
    om = 2 * math.pi * n
    a_of_t = cf.individual_blade_system(p, n)
    times = np.array([0.0, 0.013, 0.05, 0.11, 0.2])
    spread = azimuth_spread([(om * t, a_of_t(t)) for t in times], p.layout, om)
    closed = cf.multiblade_state_matrix(p, n)
    assert spread.relative < 1e-13
    assert np.max(np.abs(spread.mean - closed)) < 1e-12 * np.max(np.abs(closed))
    # The second-order route gives the same state matrix.
    m, c, k = cf.individual_blade_matrices(p, n, 0.05)
    mm, cm, km = to_multiblade_second_order(m, c, k, p.layout, om * 0.05, om)
    a2 = np.block([[np.zeros((6, 6)), np.eye(6)],
                   [-np.linalg.solve(mm, km), -np.linalg.solve(mm, cm)]])
    assert np.allclose(a2, closed, rtol=0, atol=1e-10 * np.max(np.abs(closed)))
    # Dissimilar blades: periodic in multiblade coordinates too.
    bad = cf.hammond_1974("hammond-1974-failed-damper")
    a_bad = cf.individual_blade_system(bad, n)
    assert azimuth_spread([(om * t, a_bad(t)) for t in times], bad.layout, om).relative > 1e-3


# --------------------------------------------------------------------- Floquet




def test_constant_system_exponents_are_its_eigenvalues_with_resolved_frequency():
    # 3.2 cycles per period: the principal logarithm folds it, the dominant harmonic does not.
    a = np.array([[0.0, 1.0], [-(2 * math.pi * 3.2) ** 2, -0.3]])
    res = floquet(lambda t: a, 1.0)
    assert res.sure and res.change_per_s < 1e-12
    assert _match(res.eigenvalues, np.linalg.eigvals(a)) < (1e-12, 1e-12)
    assert set(np.abs(res.harmonics)) == {3}
    assert json.loads(json.dumps(res.to_dict()))["modes"][0]["harmonic"] in (-3, 3)
    assert res.to_modes(1.0).frequencies_hz == pytest.approx([3.2 * math.sqrt(1 - (0.15 / (
        2 * math.pi * 3.2)) ** 2)], rel=1e-12)


def test_magnus_is_sixth_order_and_agrees_with_dop853_and_hill():
    sys_ = mathieu_system(0.6, 0.8, 0.05)
    ref = monodromy(sys_, 2 * math.pi, method="dop853", rtol=1e-13, n_steps=8)[-1]
    err = [np.max(np.abs(monodromy(sys_, 2 * math.pi, n_steps=k, vectorized=True)[-1] - ref))
           for k in (16, 32)]
    assert err[0] / err[1] > 50  # 2^6 = 64
    mag = floquet(sys_, 2 * math.pi, vectorized=True)
    dop = floquet(sys_, 2 * math.pi, method="dop853", vectorized=True, n_steps=32)
    hil = hill(sys_, 2 * math.pi, n_harmonics=12, vectorized=True)
    for other in (dop, hil):
        f, g = _match(mag.eigenvalues, other.eigenvalues)
        assert f < 1e-9 and g < 1e-10
    # Liouville: the exponents sum to the mean trace of A, here -c.
    assert mag.eigenvalues.sum().real == pytest.approx(-0.05, abs=1e-12)


@pytest.mark.parametrize("q", [0.2, 1.0])
def test_mathieu_stability_chart_against_scipy(q):
    """Tongue edges of x'' + (delta + eps cos t) x = 0, eps = q/2: delta = a_m(q)/4, b_m(q)/4.

    With t = 2 z this is Mathieu's y'' + (a - 2 q cos 2z) y = 0 for a = 4 delta and
    q = -2 eps; the set of transition curves is even in q.
    """
    eps = q / 2

    def growth(delta: float) -> float:
        return floquet(mathieu_system(delta, eps), 2 * math.pi, vectorized=True,
                       check=False).max_growth_rate

    for m in (1, 2):
        edges = sorted([scipy.special.mathieu_b(m, q) / 4, scipy.special.mathieu_a(m, q) / 4])
        inside, width = 0.5 * (edges[0] + edges[1]), edges[1] - edges[0]
        assert growth(inside) > 1e-3
        for edge, out in ((edges[0], -1), (edges[1], 1)):
            lo, hi = sorted([inside, edge + out * 0.02 * width])
            # Bisection on "unstable": the growth rises as sqrt(distance), so the edge is sharp.
            unstable_lo = growth(lo) > 1e-9
            for _ in range(40):
                mid = 0.5 * (lo + hi)
                if (growth(mid) > 1e-9) == unstable_lo:
                    lo = mid
                else:
                    hi = mid
            assert 0.5 * (lo + hi) == pytest.approx(edge, abs=1e-10)  # measured 3e-13
    # On a tongue edge the multipliers meet at -1 (m = 1): the result says it is not sure.
    edge = scipy.special.mathieu_a(1, q) / 4
    res = floquet(mathieu_system(edge, eps), 2 * math.pi, vectorized=True)
    assert not res.sure and any("-1" in note for note in res.notes)


def test_floquet_says_when_not_converged_and_rejects_bad_input():
    res = floquet(mathieu_system(0.6, 3.0, 0.1), 2 * math.pi, vectorized=True, n_steps=4)
    assert not res.sure and any("not converged" in note for note in res.notes)
    for bad in (0.0, -1.0, math.inf, math.nan):
        with pytest.raises(ValueError, match="period"):
            floquet(mathieu_system(0.6, 0.3), bad)
    with pytest.raises(ValueError, match="method"):
        floquet(mathieu_system(0.6, 0.3), 1.0, method="euler")


def test_fourier_interpolant_of_samples():
    sys_ = mathieu_system(0.6, 0.8, 0.05)
    samples = sys_(2 * math.pi * np.arange(16) / 16)
    interp = fourier_interpolant(samples, 2 * math.pi)
    t = np.linspace(0, 7, 11)
    assert np.allclose(interp(t), sys_(t), atol=1e-13)  # one harmonic: exact
    res = floquet(interp, 2 * math.pi, vectorized=True)
    assert _match(res.eigenvalues, floquet(sys_, 2 * math.pi, vectorized=True).eigenvalues) \
        < (1e-11, 1e-12)


# ----------------------------------------------------------- Coleman-Feingold


def test_hammond_parameter_sets():
    p = cf.hammond_1974()
    assert (p.n_blades, p.blade_mass, p.first_moment, p.lag_inertia, p.hinge_offset) == (
        4, 94.9, 289.1, 1084.7, 0.3048)
    assert p.k_lags == (0.0,) * 4 and p.c_lags == (4067.5,) * 4
    assert p.support_mass == (8026.6, 3283.6) and p.total_mass == pytest.approx(
        (8026.6 + 379.6, 3283.6 + 379.6))
    assert p.k_support == (1240481.8, 1240481.8) and p.c_support == (51078.7, 25539.3)
    assert cf.hammond_1974("hammond-1974-undamped").c_lags == (0.0,) * 4
    assert cf.hammond_1974("hammond-1974-failed-damper").c_lags == (0.0, 4067.5, 4067.5, 4067.5)
    iso = cf.hammond_1974("hammond-1974-isotropic-undamped")
    assert iso.isotropic and iso.support_mass == (8026.6, 8026.6) and iso.c_support == (0, 0)
    with pytest.raises(ValueError, match="unknown Hammond case"):
        cf.hammond_1974("hammond-1975")


@pytest.mark.parametrize("bad", [{"c_lag": -1.0}, {"c_support": (1.0, -2.0)},
                                 {"k_support": (0.0, 1.0)}, {"c_lag": (1.0, 2.0)},
                                 {"n_blades": 1}, {"lag_inertia": 10.0}])
def test_bad_parameters_get_one_line_errors(bad):
    with pytest.raises(ValueError) as info:
        replace(cf.HAMMOND_1974, **bad)
    assert "\n" not in str(info.value)


def test_hammond_undamped_has_two_bands():
    """Measured edges [Hz] (docs/ground-resonance.md); Floquet confirms each edge."""
    p = cf.hammond_1974("hammond-1974-undamped")
    band = cf.unstable_bands(p, (0.1, 10.0))
    assert len(band.intervals) == 2
    assert band.edges_hz == pytest.approx((2.248166, 3.062996, 3.343809, 5.099224), abs=2e-6)
    for edge, grows_above in zip(band.edges_hz, (True, False, True, False), strict=True):
        below = cf.floquet_analysis(p, edge - 1e-4, check=False).max_growth_rate
        above = cf.floquet_analysis(p, edge + 1e-4, check=False).max_growth_rate
        assert (above > 1e-6, below > 1e-6) == (grows_above, not grows_above)


def test_hammond_damped_has_no_band():
    assert cf.unstable_bands(cf.hammond_1974(), (0.1, 10.0)).intervals == ()


def test_hammond_failed_damper_has_one_band_found_by_floquet():
    p = cf.hammond_1974("hammond-1974-failed-damper")
    with pytest.raises(ValueError, match="identical"):
        cf.multiblade_matrices(p, 4.0)
    band = cf.unstable_bands(p, (0.1, 10.0), n_scan=40, tol_hz=1e-6)
    assert band.edges_hz == pytest.approx((3.506187, 5.117922), abs=5e-6)
    speed, growth = cf.peak_growth(p, band.intervals[0], tol_hz=1e-5)
    assert speed == pytest.approx(4.2431, abs=1e-3) and growth == pytest.approx(0.325815, abs=1e-6)
    # Four integrations agree; the unstable mode is the regressing lag on the y support
    # mode, at 2.966 Hz in the fixed frame (harmonic +-1 of the blade-frame solution).
    ind = cf.floquet_analysis(p, speed)
    assert ind.sure and ind.change_per_s < 1e-9
    om = 2 * math.pi * speed
    a_ind = cf.individual_blade_system(p, speed)

    def a_mb(t):
        return to_multiblade_state(a_ind(t), p.layout, om * np.asarray(t), om)

    others = (cf.floquet_analysis(p, speed, coordinates="multiblade"),
              cf.floquet_analysis(p, speed, method="dop853", n_steps=32),
              hill(a_mb, 1 / speed, n_harmonics=6, vectorized=True,
                   weights=cf.multiblade_weights(p)))
    for other in others:
        f, g = _match(ind.eigenvalues, other.eigenvalues)
        assert f < 1e-8 and g < 1e-8
    worst = int(np.argmax(ind.eigenvalues.real))
    assert abs(ind.frequencies_hz[worst]) == pytest.approx(2.9658, abs=1e-4)
    # Smearing the failed damper over the four blades (the constant-coefficient
    # approximation) misses the instability.
    smeared = replace(p, c_lag=float(np.mean(p.c_lags)))
    assert cf.max_growth_rate(smeared, speed) < -0.02


def _isotropic_damped() -> cf.GroundResonanceParams:
    iso = cf.hammond_1974("hammond-1974-isotropic-undamped")
    return replace(iso, c_support=(20000.0, 20000.0), c_lag=1500.0, k_lag=2.0e4)


@pytest.mark.parametrize("speed_hz", [1.0, 2.7, 4.0])
def test_isotropic_rotating_multiblade_and_floquet_agree(speed_hz):
    """The issue's acceptance: 1e-4 relative in frequency, 1e-4 1/s in growth (measured 1e-12)."""
    p = _isotropic_damped()
    mb = np.linalg.eigvals(cf.multiblade_state_matrix(p, speed_hz))
    rot = cf.rotating_frame_eigenvalues(p, speed_hz)
    flo = cf.floquet_analysis(p, speed_hz)
    # Constant in multiblade coordinates: each mode is one pure harmonic there.
    assert flo.change_per_s < 1e-9 and np.all(flo.harmonic_shares > 1 - 1e-12)
    for other in (rot, flo.eigenvalues):
        f, g = _match(mb, other)
        assert f < 1e-10 and g < 1e-10
    # coleman.py's whirl quartic (fixed frame): the cyclic eigenvalues and their conjugates.
    whirl = whirl_eigenvalues(p.to_coleman(), speed_hz, frame="fixed").eigenvalues
    cyclic = [lam for lam in mb if min(abs(lam - w) for w in np.r_[whirl, whirl.conj()]) < 1e-6]
    assert len(cyclic) == 8


def test_isotropic_band_edges_match_coleman_discriminant():
    """Coleman-Feingold's band against coleman.py's quartic discriminant (issue: 0.5 %)."""
    p = cf.hammond_1974("hammond-1974-isotropic-undamped")
    ours = cf.unstable_bands(p, (0.1, 10.0)).edges_hz
    ref = coalescence_band_discriminant(p.to_coleman(), (0.1, 10.0)).edges_hz
    assert ours == pytest.approx(ref, rel=1e-7)
    assert ours == pytest.approx((2.141763, 3.286538), abs=2e-6)


# ---------------------------------------------------------------------- Deutsch


def test_exact_damping_boundary_is_the_multiblade_stability_boundary():
    """In the (c_zeta, c_s) plane: the quartic's boundary against eigenvalue bisection."""
    p0 = cf.hammond_1974("hammond-1974-isotropic-undamped")

    def growth(c_lag: float, c_s: float, speeds: np.ndarray) -> float:
        p = replace(p0, c_lag=c_lag, c_support=(c_s, c_s))
        return max(cf.max_growth_rate(p, float(n)) for n in speeds)

    for c_lag in (1000.0, 4000.0):
        c_s, worst = deutsch.support_damping_boundary(p0, c_lag, (1.0, 6.0))
        # Just above: stable on a fine grid and at the worst speed; just below: not there.
        assert growth(c_lag, c_s * (1 + 1e-6), np.r_[np.linspace(1.0, 6.0, 101), worst]) < 0
        assert growth(c_lag, c_s * (1 - 1e-6), np.array([worst])) > 0


def test_deutsch_closed_form_is_the_boundary_for_light_damping():
    """Weak coupling (airframe 10x heavier and stiffer): c_s c_zeta = const within 1.5 %."""
    p0 = cf.hammond_1974("hammond-1974-isotropic-undamped")
    p0 = replace(p0, support_mass=(80266.0, 80266.0), k_support=(12404818.0, 12404818.0))
    prod = deutsch.deutsch_product(p0)
    ratios = [deutsch.support_damping_boundary(p0, c, (1.0, 6.0))[0] * c / prod
              for c in (250.0, 500.0, 1000.0, 2000.0)]
    assert ratios == pytest.approx([1.0] * 4, abs=0.015)
    assert deutsch.deutsch_stable(replace(p0, c_lag=1000.0, c_support=(70000.0, 70000.0)))
    assert not deutsch.deutsch_stable(replace(p0, c_lag=1000.0, c_support=(60000.0, 60000.0)))
    with pytest.raises(ValueError, match="isotropic"):
        deutsch.deutsch_product(cf.hammond_1974())


def test_deutsch_per_axis_on_hammond():
    """Anisotropic support: the y axis needs c_y c_zeta > N S^2 w_y^3 / (4 nu) (measured 3.6 %)."""
    p = cf.hammond_1974()
    assert deutsch.deutsch_stable(p)
    need = deutsch.deutsch_support_damping(p, p.c_lags[0], axis=1)
    speeds = np.linspace(3.5, 5.0, 31)

    def unstable(log_cy: float) -> bool:
        q = replace(p, c_support=(p.c_support[0], 10**log_cy))
        f = lambda n: cf.max_growth_rate(q, n)  # noqa: E731
        i = int(np.argmax([f(float(n)) for n in speeds]))
        return golden_max(f, float(speeds[max(i - 1, 0)]), float(speeds[min(i + 1, 30)]),
                          1e-5)[1] > 0

    lo, hi, _ = bisect_change(unstable, 4.0, 4.5, 1e-4)
    assert 10 ** (0.5 * (lo + hi)) == pytest.approx(need, rel=0.05)
    assert not deutsch.deutsch_stable(replace(p, c_support=(p.c_support[0], 0.9 * need)))
