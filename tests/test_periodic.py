"""Rotors on a fixed-frame support: the analysis that fits, in both frames, against the references.

The MuJoCo models of the Hammond (1974) cases (``rotorsim/cases/hammond-1974*.toml``)
against the independent Coleman-Feingold model and Deutsch's boundary
(``rotorsim/reference/coleman_feingold.py``, ``deutsch.py``; docs/ground-resonance.md),
and the three analyses of ``rotorsim/analysis/periodic.py`` against each other
(docs/linearisation.md, "Rotors on a fixed-frame support").
"""

from __future__ import annotations

import json
import math
from dataclasses import replace

import numpy as np
import pytest

from rotorsim.analysis import periodic
from rotorsim.analysis.linearise import linearise
from rotorsim.analysis.stability import stability
from rotorsim.build import build_model
from rotorsim.cases import load_case
from rotorsim.cli import main
from rotorsim.common.search import bisect_change, golden_max
from rotorsim.errors import AnalysisError
from rotorsim.reference import coleman_feingold as cf
from rotorsim.reference import deutsch

#: The isotropic case with dampers in both frames (as docs/ground-resonance.md, section 5).
DAMPED_ISO = ["blade.hinge.lag_damping=1500", "blade.hinge.lag_stiffness=20000",
              "support.x.damping=20000", "support.y.damping=20000"]


@pytest.fixture(scope="module")
def models() -> dict[str, object]:
    names = ("hammond-1974", "hammond-1974-undamped", "hammond-1974-failed-damper",
             "hammond-1974-isotropic-undamped")
    out = {n: build_model(load_case(n)) for n in names}
    out["damped-iso"] = build_model(load_case("hammond-1974-isotropic-undamped",
                                              overrides=DAMPED_ISO))
    return out


def _replace(base: cf.GroundResonanceParams) -> cf.GroundResonanceParams:
    """The reference of ``DAMPED_ISO``."""
    return replace(base, c_support=(20000.0, 20000.0), c_lag=1500.0, k_lag=20000.0)


def _fixed(res: periodic.PeriodicModes) -> np.ndarray:
    """Fixed-frame eigenvalues [1/s] of a result: growth + i 2 pi f_fixed, real ones added."""
    lam = res.eigenvalues.real + 2j * math.pi * res.frequency_fixed_hz
    return np.concatenate([lam, res.aperiodic_eigenvalues + 0j])


def _match(a: np.ndarray, b: np.ndarray) -> tuple[float, float]:
    """Largest relative frequency and absolute growth differences [-, 1/s], nearest pairs."""
    b = list(b)
    worst_f = worst_g = 0.0
    for lam in a:
        j = int(np.argmin([abs(lam - x) for x in b]))
        other = b.pop(j)
        worst_f = max(worst_f, abs(lam.imag - other.imag) / max(abs(lam.imag), 1e-12))
        worst_g = max(worst_g, abs(lam.real - other.real))
    return worst_f, worst_g


# ----------------------------------------------------------- the choice


@pytest.mark.parametrize("case, analysis", [
    ("hammond-1974", "multiblade"), ("hammond-1974-undamped", "multiblade"),
    ("hammond-1974-failed-damper", "floquet"), ("hammond-1974-isotropic-undamped", "rotating"),
    ("damped-iso", "rotating")])
def test_the_analysis_is_measured_and_reported(models, case, analysis):
    choice = periodic.choose_analysis(periodic.setup(models[case], 4.0))
    assert choice.analysis == analysis, choice.reason
    assert "azimuths" in choice.reason or "periodic in every frame" in choice.reason


def test_two_blades_on_an_anisotropic_support_need_floquet():
    model = build_model(load_case("hammond-1974", overrides=["n_blades=2"]))
    choice = periodic.choose_analysis(periodic.setup(model, 4.0))
    assert choice.analysis == "floquet" and "2 blade(s)" in choice.reason


def test_multiblade_matrices_at_five_azimuths_agree_within_fd_noise(models):
    """Hammond's anisotropic rotor at 3.7 Hz: spread vs the FD noise of the linearisation."""
    model = models["hammond-1974"]
    ps = periodic.setup(model, 3.7)
    choice = periodic.choose_analysis(ps, n_azimuths=5)
    assert len(choice.azimuths) == 5
    # FD noise: the same linearisation with eps 1e-6 and 3e-6 (measured 5e-10 relative).
    a1 = ps.frames.to_frame(ps.lin.state_matrix(), "fixed", 0.0, ps.omega)
    a3 = ps.frames.to_frame(linearise(model, ps.eq, eps=3e-6).state_matrix(), "fixed", 0.0,
                            ps.omega)
    noise = float(np.max(np.abs(a1 - a3)) / np.max(np.abs(a1)))
    assert choice.spreads["fixed"] <= max(10.0 * noise, 1e-9)  # measured 5.4e-10
    assert choice.spreads["rotating"] > 0.1  # anisotropic: periodic in the rotating frame
    # The mean against the closed-form multiblade matrices of Coleman-Feingold: the
    # MJCF's 6-digit springs (1.24048e+06 for 1240481.8) leave 1.5e-6.
    ref = cf.multiblade_state_matrix(cf.hammond_1974("hammond-1974"), 3.7)
    assert np.max(np.abs(a1 - ref)) / np.max(np.abs(ref)) < 5e-6


# ------------------------------------------------- three analyses agree


@pytest.mark.parametrize("speed", [1.0, 2.7, 4.0])
def test_rotating_multiblade_floquet_agree_on_isotropic_rotor(models, speed):
    """rtol 1e-4 in fixed-frame frequency, atol 1e-4 1/s in growth (the issue's); measured 1e-9."""
    model = models["damped-iso"]
    ps = periodic.setup(model, speed)
    choice = periodic.choose_analysis(ps)
    res = {a: periodic.periodic_modes(model, speed, analysis=a, ps=ps, choice=choice)
           for a in periodic.ANALYSES}
    for r in res.values():
        assert not [w for w in r.warnings if "not converged" in w], r.warnings
    base = _fixed(res["rotating"])
    for a in ("multiblade", "floquet"):
        df, dg = _match(_fixed(res[a]), base)
        assert df < 1e-4 and dg < 1e-4, (a, df, dg)
        assert df < 1e-7 and dg < 1e-7, (a, df, dg)  # tighter: what is measured
    # Growth rates and fixed-frame frequencies against Coleman-Feingold (multiblade,
    # closed form): the MJCF's rounding allows 1e-5.
    ref = cf.multiblade_modes(_replace(cf.hammond_1974("hammond-1974-isotropic-undamped")),
                              speed).eigenvalues
    mine = _fixed(res["multiblade"])
    osc = mine[np.abs(mine.imag) > 1e-6]
    df, dg = _match(osc, ref[np.abs(ref.imag) > 1e-6])
    assert df < 1e-5 and dg < 1e-4, (df, dg)


def test_rotating_frame_frequencies_are_fixed_ones_shifted_by_k_omega(models):
    res = periodic.periodic_modes(models["damped-iso"], 2.7)
    om = 2.7
    for f_fix, f_rot, lab in zip(res.frequency_fixed_hz, res.frequency_rotating_hz, res.labels,
                                 strict=True):
        k = lab.nodal_diameter
        if k in (0, 2):  # collective, differential: the same in both frames
            assert f_fix == pytest.approx(f_rot, rel=1e-9)
        elif k == 1:
            assert min(abs(f_fix - f_rot - om), abs(f_fix + f_rot - om),
                       abs(f_rot - f_fix - om)) < 1e-9


# --------------------------------------------------- stability, bands


def _edges(st) -> list[float]:
    return [v for b in st.bands for v in (b.onset_hz, b.end_hz)]


def test_undamped_has_two_bands_at_coleman_feingold_edges(models):
    st = stability(models["hammond-1974-undamped"], (0.1, 10.0), tol_hz=1e-3)
    assert st.analysis == "multiblade" and len(st.bands) == 2
    ref = cf.unstable_bands(cf.hammond_1974("hammond-1974-undamped"), (0.1, 10.0))
    assert len(ref.intervals) == 2
    assert np.allclose(_edges(st), ref.edges_hz, rtol=5e-3, atol=0)  # the 0.5 %
    assert np.allclose(_edges(st), ref.edges_hz, rtol=5e-4, atol=0)  # measured 1e-4
    d = st.to_dict()
    assert d["analysis"] == "multiblade" and set(d["bands"][0]) >= {
        "onset_hz", "end_hz", "peak_growth_per_s", "peak_speed_hz", "mode", "frequency_hz",
        "open_start", "frequency_fixed_hz"}
    # Peaks (docs/ground-resonance.md): 0.95938 1/s at 2.67457 Hz, 1.88513 at 4.22135.
    assert [b.peak_growth_per_s for b in st.bands] == pytest.approx([0.95938, 1.88513],
                                                                     rel=1e-4)


def test_damped_has_no_band(models):
    st = stability(models["hammond-1974"], (0.1, 10.0))
    assert st.bands == () and st.analysis == "multiblade"
    assert np.nanmax(st.scan_growth) < 0.0  # near 0 Hz the springless collective lag -> 0
    # Reference (docs/ground-resonance.md): largest growth -0.224 1/s at 0.5 Hz on 0.5-10 Hz.
    at = int(np.argmin(np.abs(st.scan_hz - 0.5)))
    assert st.scan_growth[at] == pytest.approx(-0.224, abs=1e-3)
    assert np.nanmax(st.scan_growth[at:]) == st.scan_growth[at]


def test_isotropic_band_matches_coleman_feingold(models):
    st = stability(models["hammond-1974-isotropic-undamped"], (1.0, 6.0), tol_hz=1e-3)
    assert st.analysis == "rotating" and len(st.bands) == 1
    ref = (2.1417625, 3.2865378)  # reference/coleman_feingold.unstable_bands, and coleman.py
    assert np.allclose(_edges(st), ref, rtol=5e-3, atol=0)
    assert np.allclose(_edges(st), ref, rtol=5e-4, atol=0)
    assert st.bands[0].peak_growth_per_s == pytest.approx(1.20366, rel=1e-4)


def test_failed_damper_has_one_band_found_by_floquet(models):
    """Reference: Floquet on Coleman-Feingold, 3.5061871-5.1179222 Hz, 0.325815 1/s at 4.24307."""
    st = stability(models["hammond-1974-failed-damper"], (3.0, 6.0), step_hz=0.25, tol_hz=2e-3)
    assert st.analysis == "floquet" and len(st.bands) == 1
    assert np.allclose(_edges(st), (3.5061871, 5.1179222), rtol=5e-3, atol=0)
    band = st.bands[0]
    assert band.peak_growth_per_s == pytest.approx(0.325815, rel=1e-3)
    assert band.peak_speed_hz == pytest.approx(4.24307, abs=5e-3)
    assert band.frequency_fixed_hz == pytest.approx(2.9658, abs=1e-3)  # reference: 2.9658 Hz
    assert not [w for w in st.warnings if "not converged" in w]


def test_floquet_converges_in_samples_and_steps(models):
    """Failed damper at the peak: M = 8 ... 48 samples agree to the FD noise (measured 7e-10).

    Magnus steps 32, 64, 128, 256 per revolution: 0.3258128919, ...98478, ...98580,
    ...98582 1/s (sixth order: the change falls ~64x per doubling).
    """
    ps = periodic.setup(models["hammond-1974-failed-damper"], 4.24307)
    g = {m: periodic.periodic_growth(ps, "floquet", n_samples=m).real for m in (8, 12, 24, 48)}
    assert max(abs(v - g[48]) for v in g.values()) < 5e-9
    assert g[48] == pytest.approx(0.325815, rel=1e-4)  # reference (Coleman-Feingold, Floquet)
    s = [periodic.periodic_growth(ps, "floquet", n_samples=24, n_steps=n).real
         for n in (32, 64, 128)]
    assert abs(s[1] - s[0]) > 16 * abs(s[2] - s[1])
    res = periodic.periodic_modes(models["hammond-1974-failed-damper"], 4.24307, ps=ps)
    assert res.floquet["samples_change_per_s"] < 1e-6 and res.floquet["change_per_s"] < 1e-7
    assert res.frame == "fixed"


def test_floquet_refuses_a_period_it_cannot_resolve(models):
    ps = periodic.setup(models["hammond-1974-failed-damper"], 4.0)
    with pytest.raises(ValueError, match="at least 8 azimuth samples"):
        periodic.periodic_growth(ps, "floquet", n_samples=4)
    with pytest.raises(ValueError, match="speed > 0"):
        periodic.periodic_modes(models["hammond-1974-failed-damper"], 0.0, analysis="floquet")


def test_a_forced_time_invariant_analysis_of_a_periodic_rotor_warns(models):
    res = periodic.periodic_modes(models["hammond-1974-failed-damper"], 4.2,
                                  analysis="multiblade")
    assert any("periodic" in w and "use floquet" in w for w in res.warnings)


def test_unbalanced_rotor_is_refused():
    model = build_model(load_case("hammond-1974", overrides=["blades.0.rigid.mass=96"]))
    with pytest.raises(AnalysisError, match="periodic steady state is not implemented"):
        periodic.setup(model, 4.0)
    with pytest.raises(AnalysisError, match="periodic steady state is not implemented"):
        stability(model, (3.0, 3.2), step_hz=0.1)  # refused as a whole: no number reported


# ------------------------------------------------------------- Deutsch


@pytest.mark.parametrize("c_lag", [1000.0, 2000.0, 4000.0])
def test_deutsch_boundary_reproduced_by_mujoco(c_lag):
    """Support damping at the stability boundary, isotropic rotor: within 1 % of the exact one."""
    params = cf.hammond_1974("hammond-1974-isotropic-undamped")
    exact, worst = deutsch.support_damping_boundary(params, c_lag, (1.0, 6.0))

    def max_growth(c_s: float) -> float:
        model = build_model(load_case("hammond-1974-isotropic-undamped", overrides=[
            f"blade.hinge.lag_damping={c_lag}", f"support.x.damping={c_s}",
            f"support.y.damping={c_s}"]))

        def g(n: float) -> float:
            return periodic.periodic_growth(periodic.setup(model, n), "rotating").real

        return golden_max(g, worst - 0.3, worst + 0.3, 2e-3)[1]

    lo, hi, ok = bisect_change(lambda c: max_growth(c) > 0.0, 0.9 * exact, 1.1 * exact,
                               2e-3 * exact)
    assert ok
    assert 0.5 * (lo + hi) == pytest.approx(exact, rel=1e-2)
    # Deutsch's closed form is an estimate (docs/ground-resonance.md: 1.076, 1.0004, 1.040).
    closed = deutsch.deutsch_support_damping(params, c_lag)
    assert 0.5 * (lo + hi) == pytest.approx(closed, rel=0.1)


# ----------------------------------------------------------------- CLI


def test_cli_stability_prints_the_analysis_and_band(capsys):
    assert main(["stability", "hammond-1974-failed-damper", "--range", "3:6", "--step", "0.25",
                 "--quiet"]) == 0
    out = capsys.readouterr().out
    assert "analysis: floquet" in out and "band 1: onset 3.50" in out and "fixed frame" in out


def test_cli_modes_shows_both_frames(capsys):
    assert main(["modes", "hammond-1974", "--speed", "4"]) == 0
    out = capsys.readouterr().out
    assert "analysis: multiblade" in out and "fixed [Hz]" in out and "rot. [Hz]" in out
    assert main(["modes", "hammond-1974", "--speed", "4", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["analysis"] == "multiblade" and data["modes"][0]["frequency_fixed_hz"] > 0


def test_cli_unresolvable_period_is_one_line(capsys):
    assert main(["stability", "hammond-1974-failed-damper", "--range", "3:4", "--samples", "4",
                 "--quiet"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "--samples must be at least 8, got '4'" in err[0]


def test_rotor_without_support_still_rotating():
    model = build_model(load_case("rotor4-soft").with_bodies(4))
    st = stability(model, (4.0, 6.0), step_hz=0.5)
    assert st.analysis == "rotating" and "no fixed-frame support" in st.analysis_reason
    assert st.bands and st.bands[0].frequency_fixed_hz is None
    with pytest.raises(ValueError, match="support"):
        stability(model, (4.0, 5.0), analysis="floquet")


def test_coleman_fan_and_mbs_modes_of_a_supported_rotor():
    from rotorsim.analysis.fan import fan
    from rotorsim.analysis.solve import mbs_modes

    rotor = load_case("hammond-1974")
    diagram = fan(rotor, [2.0, 2.5, 3.0, 3.5, 4.0], n_modes=4)
    assert {m.frame for m in diagram.modes} == {"fixed"} and len(diagram.branches) == 4
    m = mbs_modes(build_model(rotor), 4.0, frame="fixed")
    assert m.frame == "fixed" and m.solver_notes[0].startswith("multiblade analysis")
    # The regressing lag at Omega - nu (docs/ground-resonance.md): 2.8687 Hz at 4 Hz.
    assert np.min(np.abs(m.frequencies_hz - 2.8687)) < 1e-3
    with pytest.raises(ValueError, match="support"):
        mbs_modes(build_model(load_case("hinged-rigid")), 4.0, frame="fixed")
