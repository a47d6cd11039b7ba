"""Floquet analysis of stiff periodic systems: elastic blades at a low rotor speed.

Found on an elastic three-blade rotor with one failed lag damper on an anisotropic
landing gear (docs/linearisation.md, "Stiff periodic systems"): the Magnus series of
a step diverges once the step is long against the fastest mode (h rho(A) >> 1), so
``magnus6`` returned wrong growth rates at 5 Hz and overflowed at 0.5 Hz, which the
stability scan let through as a traceback; modes damped beyond the resolution of
the monodromy matrix made the refinement check report "not converged" and were
listed with noise for frequencies, and a multiplier that underflowed to 0 failed the
analysis. The references are DOP853 on the matrix ODE (tight tolerance) and the same
analysis with enough steps for ``magnus6`` to converge (h rho < 1).
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
import scipy.linalg

from rotorsim.analysis import periodic
from rotorsim.analysis.stability import stability
from rotorsim.build import build_model
from rotorsim.cases import load_case
from rotorsim.common import floquet as fq
from tests.helpers import mathieu_system

CASE = Path(__file__).parent / "cases" / "elastic-two-blade-support.toml"
T = 2.0 * math.pi


_mathieu = mathieu_system(0.6, 0.8, 0.05)


def _stiff(t):
    """A slow Mathieu oscillator coupled periodically to two fast ones (400 rad/s at
    zeta = 0.2, and 300 rad/s undamped); period 2 pi."""
    t = np.asarray(t, dtype=float)
    out = np.zeros(t.shape + (6, 6))
    for i in range(3):
        out[..., i, 3 + i] = 1.0
    out[..., 3, 0] = -(0.6 + 0.3 * np.cos(t))
    out[..., 3, 3] = -0.05
    out[..., 4, 1] = -400.0 ** 2
    out[..., 4, 4] = -2 * 0.2 * 400.0
    out[..., 5, 2] = -300.0 ** 2
    cp = 2.0 * np.cos(t)
    out[..., 3, 1] = out[..., 4, 0] = 50.0 * cp
    out[..., 3, 2] = out[..., 5, 0] = 40.0 * cp
    return out


def _resolved_gap(res: fq.FloquetResult, ref: fq.FloquetResult) -> float:
    """Largest growth-rate difference [1/s] over the resolved exponents, nearest multipliers."""
    mine = list(ref.multipliers[fq.resolved(ref.multipliers)])
    worst = 0.0
    for mu in res.multipliers[fq.resolved(res.multipliers)]:
        j = int(np.argmin([abs(mu - x) for x in mine]))
        worst = max(worst, abs(math.log(abs(mine.pop(j))) - math.log(abs(mu))) / T)
    return worst


def test_cf4_is_fourth_order_and_exact_for_a_constant_system():
    ref = fq.monodromy(_mathieu, T, method="dop853", rtol=1e-13, n_steps=8)[-1]
    err = [np.max(np.abs(fq.monodromy(_mathieu, T, method="cf4", n_steps=k,
                                      vectorized=True)[-1] - ref)) for k in (16, 32)]
    assert err[0] / err[1] > 12  # 2^4 = 16
    a = np.array([[0.0, 1.0], [-(2 * math.pi * 3.2) ** 2, -0.3]])
    phi = fq.monodromy(lambda t: np.broadcast_to(a, np.shape(t) + (2, 2)), 1.0,
                       method="cf4", n_steps=8, vectorized=True)[-1]
    assert np.max(np.abs(phi - scipy.linalg.expm(a))) < 1e-12


def test_cf4_holds_where_the_magnus_series_diverges():
    # 64 steps over 2 pi: h rho(A) = 39.
    samples = _stiff(T * np.arange(24) / 24)
    assert fq.stiffness_index(samples, T, 64) == pytest.approx(400.0 * T / 64, rel=1e-3)
    ref = fq.floquet(_stiff, T, method="dop853", rtol=1e-11, n_steps=64, vectorized=True)
    cf4 = fq.floquet(_stiff, T, method="cf4", n_steps=64, vectorized=True, check=False)
    mag = fq.floquet(_stiff, T, method="magnus6", n_steps=64, vectorized=True, check=False)
    assert _resolved_gap(cf4, ref) < 1e-7  # measured 8.3e-9
    assert _resolved_gap(mag, ref) > 0.1  # measured 1.01: why magnus6 is not used here
    # The refinement check of cf4 says it is converged to 1e-5 at 64 steps.
    assert fq.floquet(_stiff, T, method="cf4", n_steps=64, vectorized=True
                      ).change_per_s < 2e-5  # measured 1.0e-5


def test_unresolved_and_underflowed_multipliers():
    """A decoupled mode at -500 1/s: its multiplier e^(-500 T) underflows to exactly 0."""
    def system(t):
        out = np.zeros(np.shape(t) + (3, 3))
        out[..., :2, :2] = _mathieu(t)
        out[..., 2, 2] = -500.0
        return out

    res = fq.floquet(system, T, vectorized=True)  # raised ArithmeticError before
    alone = fq.floquet(_mathieu, T, vectorized=True)
    assert res.change_per_s < 1e-10  # the 0 multiplier is not judged: measured 4e-14
    assert any("underflowed to 0" in n for n in res.notes)
    assert not any("not converged" in n for n in res.notes)
    slow = np.sort_complex(res.eigenvalues[fq.resolved(res.multipliers)])
    assert np.max(np.abs(slow - np.sort_complex(alone.eigenvalues))) < 1e-10


@pytest.fixture(scope="module")
def model():
    return build_model(load_case(str(CASE)))


def test_stiff_rotor_takes_cf4_and_matches_converged_magnus6(model):
    """1 Hz: h rho(A) = 23 at the default 96 steps; magnus6 with 3072 steps has 0.7."""
    ps = periodic.setup(model, 1.0)
    res = periodic.periodic_modes(model, 1.0, ps=ps)
    assert res.analysis == "floquet" and res.floquet["method"] == "cf4"
    ref = periodic.periodic_modes(model, 1.0, ps=ps, n_steps=3072, check=False)
    assert ref.floquet["method"] == "magnus6"
    n = 6  # the lag, support and lag-hinge modes, below the sampling limit
    assert np.max(np.abs(res.eigenvalues[:n].real - ref.eigenvalues[:n].real)) < 1e-5
    assert np.max(np.abs(res.frequency_fixed_hz[:n] - ref.frequency_fixed_hz[:n])) < 1e-6
    assert any("not resolved and not listed" in w for w in res.warnings)


def test_stiff_rotor_says_when_frequencies_may_be_aliases(model):
    ps = periodic.setup(model, 0.5)
    res = periodic.periodic_modes(model, 0.5, ps=ps, n_modes=10)
    # 192 samples per revolution resolve 48 Hz; the elastic flap mode at 75.8 Hz
    # folds to 20.2 Hz without energy in the top harmonics.
    assert any("may be their aliases" in w and "--samples 95" in w for w in res.warnings)
    fine = periodic.periodic_modes(model, 0.5, ps=ps, n_modes=10, n_samples=95)
    assert not any("may be their aliases" in w for w in fine.warnings)
    assert np.any(np.abs(fine.frequency_fixed_hz - 75.7891) < 1e-3)


def test_stability_scan_of_a_stiff_rotor_runs(model):
    st = stability(model, (0.4, 0.6), step_hz=0.2)  # magnus6 overflowed at these speeds
    assert st.analysis == "floquet" and not st.failed and not st.bands
    # The elastic flap modes are undamped: growth 0 to round-off (measured 1e-13).
    assert np.all(np.isfinite(st.scan_growth)) and np.all(st.scan_growth < 1e-9)


def test_a_failing_floquet_integration_is_a_failed_speed_not_a_traceback(model, monkeypatch):
    def broken(*args, **kwargs):
        raise ArithmeticError("the transition matrix over the period is not finite")

    monkeypatch.setattr(periodic, "monodromy", broken)
    st = stability(model, (0.4, 0.6), step_hz=0.2)
    assert len(st.failed) == 2 and "not finite" in st.failed[0][1]
    assert any("analysis failed at" in w for w in st.warnings)
