"""Regression tests: eigen-solver robustness, sweeps that never hang, stability of damped rotors.

Each reproduces a failure a new user met (issue "Right answers or a clear
refusal") and checks the answer against an independent one: the dense
eigen-solution of the same matrix, or the inverse-dynamics linearisation.
"""

from __future__ import annotations

import json
import math
import time
from pathlib import Path

import numpy as np
import pytest
import scipy.linalg

import rotorsim
from rotorsim.analysis import sweep as sweep_mod
from rotorsim.analysis.equilibrium import EquilibriumError, equilibrium
from rotorsim.analysis.linearise import linearise
from rotorsim.analysis.modal import modes
from rotorsim.analysis.stability import stability
from rotorsim.build import build_model, to_xml
from rotorsim.cli import main
from rotorsim.common import eigsolve
from rotorsim.errors import SweepError

CASES = Path(__file__).parent / "cases"
BDAMP = CASES / "rotor3-bdamp.toml"


def _dense_lowest(lin, n: int) -> np.ndarray:
    lam = scipy.linalg.eigvals(lin.state_matrix())
    osc = lam[eigsolve.is_oscillatory(lam)]
    return np.sort(osc.imag)[:n]


# -- 1. The eigen-solver answers where ARPACK gave up -------------------------------------

@pytest.mark.parametrize(("speed", "n_modes"), [(0.0, 25), (0.1, 30)])
def test_soft_rotor_modes_where_arpack_failed(speed, n_modes):
    # Before: ArpackNoConvergence after 10361 iterations (identical blades at
    # rest: degenerate clusters split by the number of wanted modes).
    model = build_model(rotorsim.load_case("rotor4-soft"))
    lin = linearise(model, equilibrium(model, speed))
    m = modes(lin, n_modes)
    assert len(m) == n_modes
    ref = _dense_lowest(lin, n_modes)
    np.testing.assert_allclose(m.eigenvalues.imag, ref, rtol=1e-8, atol=1e-8)


def _matrix_with(eigs: np.ndarray, seed: int = 0) -> np.ndarray:
    """A real matrix with the given (conjugate-closed) eigenvalues, well conditioned."""
    rng = np.random.default_rng(seed)
    n = len(eigs)
    blocks = []
    i = 0
    while i < n:
        e = eigs[i]
        if abs(e.imag) > 0:
            blocks.append(np.array([[e.real, e.imag], [-e.imag, e.real]]))
            i += 2
        else:
            blocks.append(np.array([[e.real]]))
            i += 1
    d = scipy.linalg.block_diag(*blocks)
    q, _ = np.linalg.qr(rng.standard_normal((n, n)))
    return q @ d @ q.T


def _spectrum(n_pairs: int, extra_real: list[float]) -> np.ndarray:
    w = 2 * math.pi * np.linspace(1.0, 60.0, n_pairs)
    lam = []
    for x in w:
        lam += [-1e-3 * x + 1j * x, -1e-3 * x - 1j * x]
    return np.array(lam + [complex(r) for r in extra_real])


@pytest.mark.parametrize("extra", [[0.0, 0.0], [-1e-3, -2.0], [0.0, -3.1416e-2, 0.7317]])
def test_lowest_modes_with_zero_and_shift_eigenvalues(extra):
    # Rigid modes (lambda = 0) and eigenvalues sitting exactly on each shift
    # the solver tries: it must still answer, and give the lowest modes.
    lam = _spectrum(400, extra)
    a = _matrix_with(lam)
    sol = eigsolve.lowest_modes(a, a.shape[0], 12)
    osc = sol.eigenvalues[eigsolve.is_oscillatory(sol.eigenvalues)]
    got = np.sort(osc.imag)[:12]
    want = np.sort(lam[lam.imag > 0].imag)[:12]
    np.testing.assert_allclose(got, want, rtol=1e-8, atol=0)


def test_arpack_failure_falls_back_to_dense(monkeypatch):
    import scipy.sparse.linalg

    def no_convergence(*args, **kwargs):
        raise scipy.sparse.linalg.ArpackNoConvergence("ARPACK error -1: No convergence", [], [])

    monkeypatch.setattr(eigsolve.scipy.sparse.linalg, "eigs", no_convergence)
    lam = _spectrum(400, [])
    a = _matrix_with(lam, seed=1)
    sol = eigsolve.lowest_modes(a, a.shape[0], 30)
    assert sol.solver == "dense" and "dense" in sol.notes[-1]
    got = np.sort(sol.eigenvalues[sol.eigenvalues.imag > 0].imag)[:30]
    np.testing.assert_allclose(got, np.sort(lam[lam.imag > 0].imag)[:30], rtol=1e-8)


def test_crowding_real_eigenvalues_enlarge_the_subspace():
    # 200 real eigenvalues between -0.5 and -5 (overdamped, nearer 0 than any
    # oscillatory mode): Arnoldi's first k nearest are all real.
    lam = _spectrum(300, list(-np.linspace(0.5, 5.0, 200)))
    a = _matrix_with(lam, seed=2)
    sol = eigsolve.lowest_modes(a, a.shape[0], 10)
    osc = sol.eigenvalues[eigsolve.is_oscillatory(sol.eigenvalues)
                          & (np.abs(sol.eigenvalues) <= sol.complete_below)]
    np.testing.assert_allclose(np.sort(osc.imag)[:10],
                               np.sort(lam[lam.imag > 0].imag)[:10], rtol=1e-8)


# -- 1b. A worker failure never hangs a sweep ---------------------------------------------

class _Unpicklable(Exception):
    def __init__(self, a, b):  # two required arguments: unpickling fails
        super().__init__(f"{a} {b}")


def _raise_unpicklable(model, speeds, n_modes):
    raise _Unpicklable("boom", speeds[0])


def test_unpicklable_worker_exception_does_not_hang(monkeypatch):
    monkeypatch.setattr(sweep_mod, "_walk", _raise_unpicklable)
    xml = to_xml(rotorsim.load_case("princeton-blade").with_bodies(4))
    t0 = time.perf_counter()
    # The first task's speeds are named: 0 ... 0.1 (_CHUNK - 1) Hz.
    last = f"{0.1 * (sweep_mod._CHUNK - 1):g}".replace(".", r"\.")
    with pytest.raises(SweepError, match=rf"at 0-{last} Hz: _Unpicklable: boom"):
        sweep_mod.sweep(xml, np.round(np.arange(0, 2.0, 0.1), 6), workers=2)
    assert time.perf_counter() - t0 < 30


def test_fan_cli_worker_error_is_one_line(monkeypatch, capsys):
    monkeypatch.setattr(sweep_mod, "_walk", _raise_unpicklable)
    rc = main(["fan", "princeton-blade", "--bodies", "4", "--speeds", "0:2:0.1",
               "--workers", "2", "--quiet"])
    err = capsys.readouterr().err.strip().splitlines()
    assert rc == 2 and len(err) == 1 and "Hz" in err[0] and "boom" in err[0]


def test_failed_speed_is_flagged_and_the_sweep_goes_on(monkeypatch, tmp_path):
    real = sweep_mod.equilibrium

    def flaky(model, speed, **kw):
        if abs(speed - 0.6) < 1e-9:
            raise EquilibriumError(f"equilibrium at {speed} Hz did not converge (test)")
        return real(model, speed, **kw)

    monkeypatch.setattr(sweep_mod, "equilibrium", flaky)
    rotor = rotorsim.load_case("princeton-blade").with_bodies(4)
    speeds = np.round(np.arange(0.0, 1.21, 0.2), 6)
    res = sweep_mod.sweep(to_xml(rotor), speeds, n_modes=5, workers=1)
    bad = [r for r in res if isinstance(r, sweep_mod.FailedSpeed)]
    assert [b.speed_hz for b in bad] == [0.6] and "did not converge" in bad[0].error
    assert sum(1 for r in res if not isinstance(r, sweep_mod.FailedSpeed)) == len(speeds) - 1
    # Through the fan and its JSON.
    out = tmp_path / "fan.json"
    rc = main(["fan", "princeton-blade", "--bodies", "4", "--speeds", "0:1.2:0.2", "--modes",
               "5", "--workers", "1", "--quiet", "--json", str(out)])
    assert rc == 0
    data = json.loads(out.read_text())
    assert [f["speed_hz"] for f in data["failed_speeds"]] == [0.6]
    assert 0.6 not in data["speeds_hz"]


# -- 2. Stability of a damped rotor: the whole spectrum ------------------------------------

def _inverse_rightmost(model, speed: float) -> float:
    """Largest real part from the inverse-dynamics M, C, K (a second linearisation path)."""
    lin = linearise(model, equilibrium(model, speed), linearisation="inverse")
    return float(np.max(scipy.linalg.eigvals(lin.state_matrix()).real))


@pytest.fixture(scope="module")
def bdamp():
    rotor = rotorsim.load_toml(BDAMP)
    return rotor, build_model(rotor)


def test_damped_rotor_modes_are_oscillatory_first(bdamp):
    rotor, model = bdamp
    m = modes(linearise(model, equilibrium(model, 7.0)), 12)
    # Before: the 20 "lowest" were overdamped 0 Hz modes (zeta = 1).
    assert np.all(m.frequencies_hz > 0.1) and np.all(np.diff(m.frequencies_hz) >= 0)
    assert m.n_aperiodic > 50 and np.all(m.aperiodic_eigenvalues < -100)
    assert max(m.growth_rates_per_s) == pytest.approx(_inverse_rightmost(model, 7.0),
                                                      rel=1e-3, abs=1e-3)
    assert any("unstable" in w and "hub 1 K1" in w for w in m.warnings())


def test_damped_rotor_stability_onset(bdamp):
    rotor, model = bdamp
    res = stability(model, (3.0, 4.0), step_hz=0.25, tol_hz=1e-3)
    assert res.onset_hz is not None
    # Independent onset: bisect the rightmost eigenvalue of the inverse path.
    lo, hi = 3.0, 4.0
    assert _inverse_rightmost(model, lo) < 0 < _inverse_rightmost(model, hi)
    while hi - lo > 1e-3:
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if _inverse_rightmost(model, mid) < 1e-4 else (lo, mid)
    assert res.onset_hz == pytest.approx(0.5 * (lo + hi), rel=1e-2, abs=0)
    band = res.bands[0]
    # The regressing lag mode coalesced with the hub whirl (labelled by the
    # larger strain share: lag just above the onset, hub further up).
    assert band.end_hz is None and "1 K1 regressive" in band.mode
    assert band.peak_speed_hz == 4.0 and band.peak_growth_per_s == pytest.approx(
        _inverse_rightmost(model, 4.0), rel=1e-3)


def test_stability_survives_a_failing_equilibrium(tmp_path, capsys):
    # Hub damping [2e4, 2e4, 0, ...]: the equilibrium fails at 3.2289 Hz
    # (the critical speed); before, the whole stability run died there.
    text = BDAMP.read_text().replace("mass = 200.0", "mass = 200.0\ndamping = [2e4, 2e4, 0, 0, "
                                     "0, 0]").replace("damping_time = 0.001", "")
    case = tmp_path / "hubdamp.toml"
    case.write_text(text)
    rc = main(["stability", str(case), "--range", "3.2:3.3", "--step", "0.05", "--json"])
    cap = capsys.readouterr()
    assert rc == 0
    out = json.loads(cap.out)
    assert out["onset_hz"] == pytest.approx(3.229, abs=2e-3)
    assert all("Hz" in w for w in out["warnings"])


def test_damped_rotor_diverges_in_the_time_domain(tmp_path):
    # The time domain as the second method: inside the band the simulated
    # hub motion grows at the rightmost eigenvalue's rate. Flap + lag only:
    # the all-DOF case's blade damping (roots to -1e6 1/s) needs RK4 steps of
    # 3e-7 s; the reduced rotor keeps the hub-lag coalescence (its own onset
    # 3.28 Hz) and its own linear rate is the reference.
    from rotorsim.analysis.stability import least_stable
    from rotorsim.sim.replay import replay
    from rotorsim.sim.simulate import simulate

    rotor = rotorsim.load_toml(BDAMP).with_dofs(("flap", "lag"))
    model = build_model(rotor)
    rate = least_stable(linearise(model, equilibrium(model, 6.0))).real
    assert rate > 1.0
    path = tmp_path / "bdamp.mcap"
    res = simulate(rotor, 6.0, 4.0, spinup_s=1.0, hold_s=0.2, perturb="hub:1", out=path)
    assert res.status == "ok"
    fit = replay(path).fit
    # Measured: 3.158 1/s fitted against 3.137 1/s linear.
    assert fit.rate_per_s == pytest.approx(rate, rel=0.05)


# -- 5. Labels of rigid-body modes, printed noise ----------------------------------------

def test_free_hub_rigid_modes_are_hub_modes_with_shares():
    # Before: "elongation 1/2 K0" with empty shares (no spring strained).
    import dataclasses

    from rotorsim.spec import HubSpec

    inf = float("inf")
    rotor = dataclasses.replace(
        rotorsim.load_case("rotor4-soft").with_bodies(4).with_dofs(("flap", "lag")),
        hub=HubSpec(stiffness=(0.0, 0.0, inf, inf, inf, inf), mass=100.0))
    m = rotorsim.mbs_modes(build_model(rotor), 0.0, n_modes=6)
    # Two free translations: a double zero eigenvalue, each a Jordan pair.
    assert m.n_aperiodic == 4
    for g, lab in zip(m.aperiodic_eigenvalues, m.aperiodic_labels, strict=True):
        assert abs(g) < 1e-6
        assert lab.family == "hub" and lab.shares["hub"] == pytest.approx(1.0, abs=1e-6)
    assert "rigid" in m.table()
    assert np.all(m.frequencies_hz > 0.1)


def test_neutral_damping_prints_zero_not_signed_noise():
    # Before: "-4.77e-15" and the like on the soft rotor's neutral modes (the
    # general solver; the blade's Hermitian path gives exact zeros anyway).
    m = rotorsim.mbs_modes(build_model(rotorsim.load_case("rotor4-soft").with_bodies(8)),
                           5.0, n_modes=10)
    rows = m.table().splitlines()[2:12]
    neutral = np.abs(m.growth_rates_per_s) < eigsolve.NOISE_GROWTH
    assert neutral.sum() >= 6 and (~neutral).sum() == 2  # the coalesced 1K pair
    for row, quiet in zip(rows, neutral, strict=True):
        tokens = row.split()
        first_share = next(i for i, t in enumerate(tokens) if "=" in t)
        zeta, growth = tokens[first_share - 2:first_share]
        if quiet:
            assert zeta == "0.00e+00" and growth == "0.000e+00", row
        else:
            assert abs(float(growth)) > 1.0, row
