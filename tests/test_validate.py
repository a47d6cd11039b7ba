"""``rotorsim validate``: the paper's tables, Table 6, convergence and the Fig. 5 resonances."""

from __future__ import annotations

import csv
from dataclasses import replace
from types import SimpleNamespace

import numpy as np
import pytest

from rotorsim import build_model, equilibrium, load_case
from rotorsim import validate as val
from rotorsim.cli import main
from rotorsim.common.labels import ModeLabel
from rotorsim.compare.resonance_fe import (
    MBS_FE_RESONANCE_HZ,
    blade_fan,
    locate_resonances,
    paper_resonances,
    solver,
)
from rotorsim.reference.tables import read_table
from rotorsim.validate.checks import _match


@pytest.fixture(scope="module")
def report() -> val.ValidationReport:
    """The CI subset, computed once (about 15 s)."""
    return val.run_validation(fast=True)


def _table(report: val.ValidationReport, name: str) -> val.TableCheck:
    return next(t for t in report.tables if t.name == name)


def test_fast_report_passes_and_runs_the_subset(report):
    assert report.passed, "\n".join(report.summary())
    assert [t.name for t in report.tables] == ["table7_blade_n0", "table8_rotor4_n0",
                                               "table9_blade_n6", "table10_rotor4_n6"]
    for t in report.tables:
        assert len(t.rows) == len(read_table(t.name))
        has_mbs = t.case == "princeton-blade"
        assert all((r.mbs_hz is not None) == has_mbs for r in t.rows)
        assert all(r.fe_hz is not None for r in t.rows)
    assert report.mbs_resonances is None
    assert report.convergence[0].bodies == (32, 64)


def test_fe_reproduces_every_printed_gyrblad_digit(report):
    for t in report.tables:
        # Within half a printed digit, tighter than the 1e-4 Hz tolerance.
        assert t.max_fe_error_hz <= 0.5e-4, t.name
        assert all(r.fe_ok is not False for r in t.rows)


def test_table8_garbled_torsion_rows_are_excepted(report):
    rows = {r.index: r for r in _table(report, "table8_rotor4_n0").rows}
    for i in (31, 32, 33, 34):
        assert rows[i].fe_ok is None and "garbled" in rows[i].note
    # 0K/2K torsion equals the clamped blade's (Table 7 row 8), computed ...
    np.testing.assert_allclose(rows[34].fe_hz, _table(report, "table7_blade_n0").rows[7].fe_hz,
                               rtol=1e-9, atol=0)
    # ... and printed: within half a digit of Table 7's GYRBLAD torsion.
    torsion = next(r for r in read_table("table7_blade_n0") if r.family == "torsion")
    np.testing.assert_allclose([rows[33].fe_hz, rows[34].fe_hz], torsion.gyrblad_hz,
                               rtol=0, atol=0.5e-4)
    assert rows[30].fe_ok is True


def test_mbs_against_simpack(report):
    t7 = _table(report, "table7_blade_n0")
    np.testing.assert_allclose([r.mbs_hz for r in t7.rows], [r.simpack_hz for r in t7.rows],
                               rtol=2e-4, atol=0.5e-4)
    t9 = _table(report, "table9_blade_n6")
    np.testing.assert_allclose([r.mbs_hz for r in t9.rows], [r.simpack_hz for r in t9.rows],
                               rtol=3e-3, atol=0)
    # Never further from GYRBLAD than SIMPACK is, plus the margin of `rotorsim validate`.
    assert t9.max_gyrblad_excess_pp <= val.GYRBLAD_MARGIN_PP


def test_table6_analytic_and_mujoco_stretched(report):
    t6 = report.table6
    assert len(t6.rows) == 8 and t6.passed
    assert t6.max_analytic_error_hz <= 0.5e-4
    spun = [r for r in t6.rows if r.speed_hz == 0.8]
    np.testing.assert_allclose([r.mujoco_hz for r in spun], [r.stretched_hz for r in spun],
                               rtol=0, atol=1e-5)


def test_table6_stretch_is_mujocos_spun_up_equilibrium(report):
    """The closed-form stretch of the slides is where MuJoCo's Newton solve puts them."""
    model = build_model(load_case("double-pendulum"))
    eq = equilibrium(model, 0.8)
    slides = [eq.qpos[model.joint(f"blade0/seg0{k}/axial").qposadr[0]] for k in (0, 1)]
    np.testing.assert_allclose(slides, report.table6.stretch_m[0.8], rtol=1e-5, atol=0)


def test_convergence_quarter_per_doubling_and_the_stretch_at_speed(report):
    rest, spun, stiff = report.convergence
    assert rest.checked and stiff.checked and not spun.checked
    for c in (rest, stiff):
        assert np.all((c.ratios > 3.5) & (c.ratios < 4.5)), c.label
    # At 6 Hz the 32-body lag 1 is +0.19 % off the continuum; the 64-body one
    # has crossed below it: MuJoCo's centrifugal stretch moves the chain's limit.
    i = spun.modes.index("lag 1")
    assert spun.error_pct[0, i] > 0 > spun.error_pct[1, i]


def _fe_resonances(report) -> dict[str, object]:
    return {r.paper.name: r.fe for r in report.resonances}


def test_fe_resonances_of_fig5(report):
    by = {r.paper.name: r for r in report.resonances}
    for r in report.resonances:  # each within what the paper's Fig. 5 allows
        lo, hi = r.paper.range_hz
        assert lo <= r.fe.speed_hz <= hi, (r.paper.name, r.fe.speed_hz, r.paper.paper)
    t5 = by["1st torsion x 5th flap"].fe
    assert t5.kind == "crossing" and 3.0 <= t5.speed_hz <= 3.05  # paper: 3.02 / 3.04 Hz
    assert by["1st torsion x 4th flap"].fe.kind == "crossing"
    lag = by["5th lag x 1st elongation"].fe
    assert lag.kind == "veering"
    assert lag.band_hz[0] < lag.speed_hz < lag.band_hz[1]
    assert all(r.fe_ok and r.mbs_ok is None for r in report.resonances)


def test_order_change_catches_a_crossing_between_grid_points(report):
    """On a 0.4 Hz grid the 5th flap's torsion share never peaks; the order change does.

    Compared with the report's crossing, located on the 0.25 Hz grid.
    """
    fine = _fe_resonances(report)["1st torsion x 5th flap"].speed_hz
    blade = load_case("princeton-blade")
    solve = solver(blade, "fe")
    fan = blade_fan(blade, [2.0, 2.4, 2.8, 3.2, 3.6], method="fe", solve=solve)
    found = paper_resonances(locate_resonances(fan, solve=solve))["1st torsion x 5th flap"]
    np.testing.assert_allclose(found.speed_hz, fine, rtol=0, atol=3e-3)
    grid = paper_resonances(locate_resonances(fan))["1st torsion x 5th flap"]
    np.testing.assert_allclose(grid.speed_hz, fine, rtol=0, atol=0.05)


@pytest.fixture(scope="module")
def mbs_veering():
    """The MBS chain's 5th lag x 1st elongation veering, located near 8.6 Hz."""
    blade = load_case("princeton-blade")
    solve = solver(blade, "mbs")
    fan = blade_fan(blade, [8.25, 8.5, 8.75, 9.0], method="mbs", solve=solve, workers=1)
    return paper_resonances(locate_resonances(fan, solve=solve))["5th lag x 1st elongation"]


def test_mbs_veering_near_the_fe_one(mbs_veering, report):
    assert mbs_veering.kind == "veering"
    # The 32-body chain's 5th lag is 0.2 % high: it meets the elongation
    # earlier than the FE (an independent method) does.
    fe = _fe_resonances(report)["5th lag x 1st elongation"].speed_hz
    assert fe - MBS_FE_RESONANCE_HZ <= mbs_veering.speed_hz < fe


def test_degenerate_pair_matched_by_family():
    rows = [r for r in read_table("table8_rotor4_n0") if r.index in (33, 34)]
    sh = dict.fromkeys(("axial", "torsion", "flap", "lag", "hub"), 0.0)
    labels = [ModeLabel("torsion", 1, 0, sh), ModeLabel("torsion", 2, 0, sh)]  # both "K0"
    modes = SimpleNamespace(labels=labels, frequencies_hz=np.array([43.17382, 43.17383]))
    got = {row.index: (f, note) for row, f, note in _match(rows, modes)}
    assert got[34] == (43.17382, "")
    assert got[33][0] == 43.17383 and "degenerate" in got[33][1]


def test_report_files_and_cli_exit_status(report, tmp_path, monkeypatch, capsys):
    paths = val.write_report(report, tmp_path / "rep")
    names = {p.name for p in paths}
    assert {"report.md", "table7_blade_n0.csv", "table7_blade_n0.png", "convergence.png",
            "fan_fe.png", "resonances.csv", "table6_double_pendulum.csv"} <= names
    assert all(p.stat().st_size > 0 for p in paths)
    with (tmp_path / "rep" / "table9_blade_n6.csv").open() as fh:
        rows = list(csv.DictReader(fh))
    assert len(rows) == 17
    # The file holds the report's values (to its printed digits), and they are the paper's.
    lag1 = _table(report, "table9_blade_n6").rows[0]
    np.testing.assert_allclose(float(rows[0]["our FE [Hz]"]), lag1.fe_hz, rtol=0, atol=1e-5)
    np.testing.assert_allclose(lag1.fe_hz, lag1.gyrblad_hz, rtol=0, atol=0.5e-4)
    text = (tmp_path / "rep" / "report.md").read_text()
    assert "Overall: **PASS**" in text and "| 31 | torsion 1 K1 |" in text

    monkeypatch.setattr(val, "run_validation", lambda **kw: report)
    assert main(["validate", "--fast", "--out", str(tmp_path / "cli")]) == 0
    out = capsys.readouterr()
    assert "PASS" in out.out and "validate: wrote" in out.err
    bad_row = replace(report.table6.rows[0], analytic_ok=False)
    bad = replace(report, table6=replace(report.table6, rows=(bad_row,)))
    monkeypatch.setattr(val, "run_validation", lambda **kw: bad)
    assert main(["validate", "--out", str(tmp_path / "bad"), "--quiet"]) == 1
    assert "FAIL" in (tmp_path / "bad" / "report.md").read_text()


# ------------------------------------------------------------------ regression
# These pin rotorsim's own numbers (those quoted in docs/validation.md) so that
# an unintended change shows; they are not evidence of correctness. The paper
# and the independent references for the same quantities are checked above.


@pytest.mark.regression
def test_regression_fe_values_of_the_garbled_table8_rows(report):
    rows = {r.index: r for r in _table(report, "table8_rotor4_n0").rows}
    for i, expected in ((31, 43.170443), (32, 43.170443), (33, 43.173823), (34, 43.173823)):
        np.testing.assert_allclose(rows[i].fe_hz, expected, rtol=0, atol=2e-6)


@pytest.mark.regression
def test_regression_mbs_blade_at_6hz(report):
    t9 = _table(report, "table9_blade_n6")
    assert t9.max_mbs_vs_simpack_pct < 0.1  # measured 0.098 % (5th lag)
    assert t9.max_gyrblad_excess_pp < 0.02  # measured +0.011 pp
    np.testing.assert_allclose(t9.rows[0].mbs_hz, 3.41961, rtol=0, atol=2e-5)  # lag 1


@pytest.mark.regression
def test_regression_table6_mujoco_and_stretch(report):
    t6 = report.table6
    spun = [r for r in t6.rows if r.speed_hz == 0.8]
    np.testing.assert_allclose([r.mujoco_hz for r in spun], [0.18674, 1.06890, 1.21977, 1.57620],
                               rtol=0, atol=1e-5)
    np.testing.assert_allclose(t6.stretch_m[0.8], (16.54, 10.61), rtol=0, atol=0.01)


@pytest.mark.regression
def test_regression_convergence_errors(report):
    rest, spun, _ = report.convergence
    np.testing.assert_allclose(spun.error_pct[:, spun.modes.index("lag 1")], [0.1907, -0.0086],
                               rtol=0, atol=2e-3)
    np.testing.assert_allclose(rest.error_pct[:, rest.modes.index("flap 1")], [0.0224, 0.0056],
                               rtol=0, atol=2e-4)


@pytest.mark.regression
def test_regression_resonance_speeds(report, mbs_veering):
    by = _fe_resonances(report)
    np.testing.assert_allclose(by["1st torsion x 5th flap"].speed_hz, 3.036, rtol=0, atol=3e-3)
    np.testing.assert_allclose(by["1st torsion x 4th flap"].speed_hz, 6.487, rtol=0, atol=3e-3)
    np.testing.assert_allclose(by["5th lag x 1st elongation"].speed_hz, 8.659, rtol=0,
                               atol=3e-3)
    np.testing.assert_allclose(mbs_veering.speed_hz, 8.550, rtol=0, atol=5e-3)


def test_fast_report_compares_ground_resonance(report):
    """The Hammond cases vs Coleman-Feingold and Deutsch (rotorsim/validate/ground.py)."""
    g = report.ground
    assert g is not None and g.passed, "\n".join(report.summary())
    cases = {r.case for r in g.rows}
    assert {"hammond-1974", "hammond-1974-undamped", "hammond-1974-failed-damper",
            "hammond-1974-isotropic-undamped"} <= cases
    assert {r.analysis for r in g.rows} == {"multiblade", "rotating", "floquet"}
    assert any(line.startswith("ground resonance") for line in report.summary())
    from rotorsim.validate.report import report_files

    assert "ground_resonance.csv" in report_files(report)


def test_fast_report_checks_the_real_rotors(report):
    """The issue's fixtures and the FEMBS columns (rotorsim/validate/real.py): each row
    against its independent reference (Wright et al.'s published frequencies, the FE
    continuum, the hinged blade's closed forms, the paper's FEMBS columns)."""
    from rotorsim.validate.real import WRIGHT_RAD_S
    from rotorsim.validate.report import report_files

    r = report.real
    assert r is not None and r.passed, "\n".join(report.summary())
    by = {(x.case, x.quantity, x.method): x for x in r.rows}
    assert [by["wright-beam", f"flap {k} [rad/s]", "fe"].reference for k in (1, 2, 3, 4)] == \
        list(WRIGHT_RAD_S)
    assert {x.case for x in r.rows} == {"wright-beam", "tapered-blade", "hinged-rigid",
                                        "table7 FEMBS", "table9 FEMBS"}
    # Every checked row is checked, with the tolerances.
    assert all(x.ok for x in r.rows)
    assert {x.rtol for x in r.rows if x.case == "hinged-rigid"} == {1e-4}
    assert {x.rtol for x in r.rows if x.case == "table9 FEMBS"} == {1e-3}
    # Table 7: 10 of 17 rows to the printed digit, said as such.
    digits = [x.note for x in r.rows if x.case == "table7 FEMBS"]
    assert len(digits) == 17 and digits.count("printed digit: yes") == 10
    assert "10/17 rows to the printed digit" in r.summary()
    assert "real_rotors.csv" in report_files(report)
