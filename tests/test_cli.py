"""CLI: tables, JSON, and one-line errors with non-zero exit."""

from __future__ import annotations

import contextlib
import io
import json

import pytest

from rotorsim.cli import main
from rotorsim.reference.tables import read_table
from rotorsim.validate import MBS_SPIN_RTOL


def test_modes_json(capsys):
    assert main(["modes", "princeton-blade", "--speed", "0", "--bodies", "8", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["case"] == "princeton-blade" and out["bodies"] == 8 and out["speed_hz"] == 0
    m = out["modes"]
    assert len(m) == 20
    assert [x["frequency_hz"] for x in m] == sorted(x["frequency_hz"] for x in m)
    first = m[0]
    assert set(first) == {"frequency_hz", "growth_rate_per_s", "damping_ratio", "family",
                          "order", "nodal_diameter", "whirl", "axis", "shares"}
    assert first["axis"] is None  # a support mode's axis; a blade has none
    assert first["family"] == "flap" and first["order"] == 1 and first["nodal_diameter"] is None
    # 8 bodies: the chain's error grows as 1/N^2, 16x the 32-body 0.03 %.
    assert first["frequency_hz"] == pytest.approx(read_table("table7_blade_n0")[0].gyrblad_hz,
                                                  rel=6e-3, abs=0)


@pytest.fixture(scope="module")
def blade_table_n6() -> str:
    """What ``rotorsim modes princeton-blade --speed 6 --modes 4`` prints (32 bodies)."""
    buf = io.StringIO()
    with contextlib.redirect_stdout(buf):
        assert main(["modes", "princeton-blade", "--speed", "6", "--modes", "4"]) == 0
    return buf.getvalue()


def test_modes_table(blade_table_n6):
    lines = blade_table_n6.strip().splitlines()
    assert len(lines) == 2 + 1 + 4
    # Each printed row against the paper's Table 9 (SIMPACK, 32 bodies), with
    # the tolerance of `rotorsim validate`.
    simpack = {(r.family, r.order): r.simpack_hz for r in read_table("table9_blade_n6")}
    for line in lines[3:]:
        _, family, order, freq = line.split()[:4]
        assert float(freq) == pytest.approx(simpack[(family, int(order))], rel=MBS_SPIN_RTOL,
                                            abs=0), line


@pytest.mark.regression
def test_modes_table_digits(blade_table_n6):
    # Regression: rotorsim's own printed lag 1 frequency to the last digit
    # (SIMPACK: 3.4219 Hz, GYRBLAD 3.4146 Hz); the paper is checked above.
    assert "lag            1       3.4196" in blade_table_n6


def test_build_writes_loadable_file(tmp_path, capsys):
    import mujoco

    path = tmp_path / "blade.xml"
    assert main(["build", "princeton-blade", "-o", str(path), "--bodies", "4"]) == 0
    model = mujoco.MjModel.from_xml_path(str(path))
    assert model.nv == 1 + 4 * 4
    assert not list(tmp_path.glob("*.tmp"))


@pytest.mark.parametrize(
    ("argv", "needle"),
    [
        (["modes", "nope", "--speed", "1"], "unknown case 'nope'"),
        (["modes", "princeton-blade", "--speed", "nan"], "--speed must be finite"),
        (["modes", "princeton-blade", "--speed", "1", "--bodies", "0"],
         "--bodies must be at least 1"),
        (["modes", "princeton-blade", "--speed", "-2"], "--speed must be non-negative"),
        (["modes", "princeton-blade", "--speed", "1", "--dofs", "flap,pitch"], "'pitch'"),
    ],
)
def test_bad_input_one_line_error(argv, needle, capsys):
    assert _run(argv) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert needle in err[-1]


def test_bad_toml_file(tmp_path, capsys):
    bad = tmp_path / "neg.toml"
    bad.write_text('name = "x"\n[blade]\nlength = -1.0\n[blade.section]\nea = 1.0\n')
    assert main(["modes", str(bad), "--speed", "1"]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "neg.toml" in err and "blade" in err


def _run(argv):
    """Exit status of the CLI, whether it returns or argparse exits."""
    try:
        return main(argv)
    except SystemExit as exc:
        return exc.code


@pytest.mark.parametrize("argv, needle", [
    (["modes", "princeton-blade", "--speed", "1", "--bodies", "0"], "--bodies must be at least 1"),
    (["modes", "princeton-blade"], "required: --speed"),
    (["modes", "hammond-1974-failed-damper", "--speed", "4", "--samples", "4"],
     "--samples must be at least 8, got '4'"),
    (["modes", "princeton-blade", "--speed", "-1"], "--speed must be non-negative"),
    (["nonsense"], "invalid choice: 'nonsense'")])
def test_bad_arguments_are_one_line(argv, needle, capsys):
    """argparse printed its usage over several lines before the error (regression test)."""
    assert main(argv) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("rotorsim: error: ") and needle in err[0], err


def test_help_still_prints_the_usage(capsys):
    assert main(["modes", "--help"]) == 0
    assert "usage: rotorsim modes" in capsys.readouterr().out
