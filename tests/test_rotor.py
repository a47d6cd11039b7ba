"""Isolated rotors on elastic hubs: Tables 8 and 10, the 6-blade rotor, ground resonance."""

from __future__ import annotations

import json

import numpy as np
import pytest

from rotorsim import build_model, load_case, mbs_modes
from rotorsim.analysis.fan import fan
from rotorsim.analysis.stability import stability
from rotorsim.cli import main
from rotorsim.reference.tables import match_modes, read_table


@pytest.mark.parametrize(("table", "speed"), [("table8_rotor4_n0", 0.0),
                                              ("table10_rotor4_n6", 6.0)])
def test_rotor4_stiff_tables(rotor4_model, table, speed):
    res = mbs_modes(rotor4_model, speed, n_modes=40)
    rows = read_table(table)
    pairs = match_modes(rows, list(res.labels), list(res.frequencies_hz))
    missing = [(r.index, r.family, r.order, r.nodal_diameter) for r, f in pairs if f is None]
    assert not missing, missing
    for row, f in pairs:
        ours = abs(f / row.gyrblad_hz - 1) * 100
        simpack = abs(row.simpack_hz / row.gyrblad_hz - 1) * 100
        # Table 8 rows 31-34 are garbled in the source (torsion digits).
        if table.startswith("table8") and 31 <= row.index <= 34:
            np.testing.assert_allclose(f, row.simpack_hz, rtol=2e-4, atol=0)
            continue
        assert ours <= simpack + 0.05, (row, f, ours, simpack)


def test_rotor6_offset_modes_at_2hz():
    res = mbs_modes(build_model(load_case("rotor6-offset")), 2.0, n_modes=24)
    by = {(lab.family, lab.order, lab.nodal_diameter, lab.whirl): res.frequencies_hz[i]
          for i, lab in enumerate(res.labels)}
    # The paper's Figs. 15-18: 2nd 1K regressive flap 6.47 Hz, 1st 1K regressive lag 2.69 Hz.
    np.testing.assert_allclose(by[("flap", 2, 1, "regressive")], 6.47, rtol=3e-3, atol=0)
    np.testing.assert_allclose(by[("lag", 1, 1, "regressive")], 2.69, rtol=3e-3, atol=0)


@pytest.fixture(scope="module")
def soft_fan():
    # 8 bodies per blade: the same fan as 32 (band onset within 0.11 Hz), 30x cheaper.
    rotor = load_case("rotor4-soft").with_bodies(8)
    return fan(rotor, np.round(np.arange(0.0, 5.51, 0.1), 6), n_modes=12)


def test_soft_hub_fan_coalesces_and_one_goes_unstable(soft_fan):
    unstable = [b for b in soft_fan.branches if b.growth_rate_per_s.max() > 1e-2]
    assert len(unstable) == 1
    b = unstable[0]
    assert b.nodal_diameter == 1 and b.whirl == "regressive"
    # Its partner: the other branch of the pair, whose frequency it meets and
    # whose growth rate mirrors it beyond the coalescence.
    s = soft_fan.speeds_hz
    last = s >= 5.0
    partner = min((p for p in soft_fan.branches if p is not b),
                  key=lambda p: np.max(np.abs(p.frequency_hz[last] - b.frequency_hz[last])))
    np.testing.assert_allclose(partner.frequency_hz[last], b.frequency_hz[last], rtol=1e-6, atol=0)
    np.testing.assert_allclose(partner.growth_rate_per_s[last], -b.growth_rate_per_s[last],
                               rtol=1e-4, atol=1e-6)
    # Both are 1K regressive in the coalescence (the paper: "both in regressive
    # regime now"), carrying lag and hub in-plane motion.
    for br in (b, partner):
        labs = [soft_fan.modes[j].labels[int(i)] for j, i in enumerate(br.indices) if last[j]]
        assert all(lab.nodal_diameter == 1 and lab.whirl == "regressive" for lab in labs)
        assert all(lab.shares["lag"] > 0.2 and lab.shares["hub"] > 0.2 for lab in labs)
    # Before the onset the two are apart and neutral.
    early = (s >= 0.5) & (s <= 4.0)  # at rest both are the degenerate hub pair
    assert np.all(np.abs(b.frequency_hz[early] - partner.frequency_hz[early]) > 0.2)
    assert np.max(np.abs(b.growth_rate_per_s[early])) < 1e-4


@pytest.fixture(scope="module")
def soft_model():
    return build_model(load_case("rotor4-soft"))


@pytest.fixture(scope="module")
def soft_onset(soft_model):
    # Bisection to 4e-3 Hz is enough for the 0.02 Hz asserted: each speed costs a
    # dense solve of the whole 1036-state spectrum (about 2 s).
    return stability(soft_model, (4.0, 5.0), step_hz=0.25, tol_hz=4e-3, case="rotor4-soft")


def test_soft_hub_onset_matches_the_paper(soft_onset):
    # The paper (Fig. 19): coalescence "at around 4.5 Hz", read off a figure;
    # 0.1 Hz is the resolution of that reading, not of the model.
    assert soft_onset.onset_hz == pytest.approx(4.5, rel=0, abs=0.1)


@pytest.mark.regression
def test_soft_hub_stability_band_32_bodies(soft_model, soft_onset):
    # Regression: pins rotorsim's own onset and band end (the README's 4.48 and
    # 6.73 Hz); the paper gives no band end, its onset is checked above.
    assert soft_onset.onset_hz == pytest.approx(4.48, rel=0, abs=0.02)
    end = stability(soft_model, (6.5, 7.0), step_hz=0.25, tol_hz=4e-3, case="rotor4-soft")
    assert end.onset_hz is None or end.onset_hz == pytest.approx(6.5, rel=0, abs=1e-9)
    assert end.band_end_hz == pytest.approx(6.73, rel=0, abs=0.02)


def test_fan_cli_json_and_plot(tmp_path, capsys):
    out, png = tmp_path / "fan.json", tmp_path / "fan.png"
    rc = main(["fan", "rotor4-soft", "--bodies", "4", "--dofs", "flap,lag", "--speeds",
               "4.0:5.5:0.5", "--modes", "6", "--json", str(out), "--plot", str(png), "--quiet"])
    assert rc == 0
    data = json.loads(out.read_text())
    assert data["case"] == "rotor4-soft"
    n = len(data["speeds_hz"])
    assert n >= 4 and data["speeds_hz"] == sorted(data["speeds_hz"])
    for b in data["branches"]:
        assert set(b) >= {"family", "order", "nodal_diameter", "whirl", "frequency_hz",
                          "growth_rate_per_s", "ambiguous"}
        assert len(b["frequency_hz"]) == len(b["growth_rate_per_s"]) == len(b["ambiguous"]) == n
    assert png.stat().st_size > 10_000


def test_stability_cli_json(capsys):
    rc = main(["stability", "rotor4-soft", "--bodies", "4", "--dofs", "flap,lag",
               "--range", "4:6", "--step", "0.5", "--json"])
    assert rc == 0
    out = json.loads(capsys.readouterr().out)
    # The published keys stay; `bands` lists every band (the first is the one above).
    assert set(out) >= {"case", "onset_hz", "band_end_hz", "peak_growth_rate_per_s",
                        "peak_speed_hz", "bands"}
    assert 4.0 < out["onset_hz"] < 6.0 and out["peak_growth_rate_per_s"] > 0
    first = out["bands"][0]
    assert set(first) >= {"onset_hz", "end_hz", "peak_growth_per_s", "peak_speed_hz", "mode"}
    assert first["onset_hz"] == out["onset_hz"] and first["end_hz"] == out["band_end_hz"]
    assert "K1" in first["mode"]


def test_single_blade_gyroscopic_resonances():
    from rotorsim.analysis.fan import fan_resonances

    rotor = load_case("princeton-blade")
    diagram = fan(rotor, np.round(np.arange(0.0, 10.01, 0.25), 6), n_modes=17)
    res = fan_resonances(rotor, diagram)
    by = {frozenset((r.branch, r.partner)): r for r in res}
    t5 = by[frozenset(("flap 5", "torsion 1"))]
    t4 = by[frozenset(("flap 4", "torsion 1"))]
    le = by[frozenset(("lag 5", "elongation 1"))]
    # The paper's Fig. 5: torsion meets the 5th flap near 3 Hz (mode plots at
    # 3.02/3.04 Hz), the 4th flap further up; the 5th lag veers with the
    # elongation near 8.6-9.2 Hz (mode plots at 8.64/9.15 Hz).
    assert t5.kind == "crossing" and t5.speed_hz == pytest.approx(3.0, rel=0, abs=0.05)
    assert t4.kind == "crossing" and 6.0 < t4.speed_hz < 7.0
    assert le.kind == "veering" and le.speed_hz == pytest.approx(8.6, rel=0, abs=0.1)
    # At a resonance the coupled component is no longer small.
    assert t5.share > 0.3 and t4.share > 0.3


def test_fan_refined_by_levels_on_workers_equals_one_at_a_time():
    # Two workers track by levels (each level's extra speeds solved together
    # on the sweep's pool), one worker one extra speed at a time
    # (analysis.track.track): the same refinement speeds and the same
    # branches, to the bit (the extra speeds are solved cold either way).
    import numpy as np

    from rotorsim import load_case
    from rotorsim.analysis.fan import fan

    rotor = load_case("rotor4-soft").with_bodies(4).with_dofs(("flap", "lag"))
    speeds = np.round(np.arange(0, 6.01, 0.25), 10)
    par, one = (fan(rotor, speeds, n_modes=12, workers=w) for w in (2, 1))
    assert len(par.speeds_hz) > len(speeds)  # the tracker did refine
    np.testing.assert_array_equal(par.speeds_hz, one.speeds_hz)
    assert [b.name for b in par.branches] == [b.name for b in one.branches]
    for a, b in zip(par.branches, one.branches, strict=True):
        np.testing.assert_array_equal(a.frequency_hz, b.frequency_hz)
        np.testing.assert_array_equal(a.growth_rate_per_s, b.growth_rate_per_s)
        np.testing.assert_array_equal(a.ambiguous, b.ambiguous)
