"""``--set KEY=VALUE`` on every command that takes a CASE (issue "Real rotors", item 6)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from rotorsim.cases import load_case
from rotorsim.cli import main
from rotorsim.overrides import parse_setting
from rotorsim.spec import SpecError

CASES = Path(__file__).parent / "cases"


def test_values_in_toml_syntax():
    assert parse_setting("hub.mass=200") == (("hub", "mass"), 200)
    assert parse_setting("blade.dofs = [\"flap\", \"lag\"]") == (("blade", "dofs"), ["flap", "lag"])
    assert parse_setting("blade.scheme=uniform") == (("blade", "scheme"), "uniform")
    assert parse_setting('description="a b"') == (("description",), "a b")
    for bad in ("hub.mass", "=3", "hub..mass=1", "hub.mass=", "description=a b"):
        with pytest.raises(SpecError, match="--set"):
            parse_setting(bad)


def test_overrides_reach_the_spec_and_keep_the_rest():
    base = load_case("rotor4-soft")
    r = load_case("rotor4-soft", ["hub.mass=50", "blade.n_bodies=8", "blade.damping_time=1e-4"])
    assert r.hub.mass == 50 and r.blade.n_bodies == 8 and r.blade.damping_time == 1e-4
    assert r.blade.length == base.blade.length and r.n_blades == base.n_blades
    # A key the format defines but the file leaves out (hub damping defaults to 0).
    d = load_case(CASES / "rotor3-bdamp.toml", ["hub.damping=[2e4, 2e4, 0, 0, 0, 0]"])
    assert d.hub.damping[:2] == (2e4, 2e4)


@pytest.mark.parametrize(("setting", "needle"), [
    ("hub.nonsense=1", "no key 'nonsense' in hub"),
    ("blades.0.hinge.lag_damping=0", "blades.0.hinge: missing key 'offset'"),
    ("blades.4.blade.length=2", "no blade 4 (n_blades = 4"),
    ("blades.0.nope=2", "no key 'nope' in blades.0"),
    ("blade.length.x=1", "blade.length is a value, not a table"),
    ("blade.length=-1", "blade.length"),
    ("blade.dofs=[\"flap\", \"spin\"]", "spin"),
])
def test_bad_settings_are_one_line_errors(setting, needle, capsys):
    rc = main(["modes", "rotor4-soft", "--speed", "1", "--set", setting])
    err = capsys.readouterr().err.strip().splitlines()
    assert rc == 2 and len(err) == 1 and needle in err[0], err


def test_set_on_modes_json_and_build(capsys, tmp_path):
    rc = main(["modes", "princeton-blade", "--speed", "0", "--modes", "3", "--json",
               "--set", "blade.n_bodies=4", "--set", "blade.length=4.0"])
    out = json.loads(capsys.readouterr().out)
    assert rc == 0 and out["bodies"] == 4
    # The same as editing the file: the spec with those two fields replaced.
    import dataclasses

    import rotorsim

    base = load_case("princeton-blade")
    edited = dataclasses.replace(base, blade=dataclasses.replace(base.blade, n_bodies=4,
                                                                 length=4.0))
    ref = rotorsim.mbs_modes(edited, 0.0, n_modes=3)
    assert [m["frequency_hz"] for m in out["modes"]] == [float(f) for f in ref.frequencies_hz]
    xml = tmp_path / "r.xml"
    assert main(["build", "rotor4-soft", "--set", "blade.n_bodies=2", "-o", str(xml)]) == 0
    assert xml.read_text().count("seg01/flap") == 4


def test_set_adds_optional_keys_a_case_lacks():
    """Optional columns of [blade.sections] and [[blade.point_masses]] were refused
    ("no key 'cg_offset' in blade.sections") on a case that did not state them, and so
    were they per blade (regression test): they are keys of the format, not of the file.
    Reference: the same spec written into the TOML by hand."""
    import tomllib

    from rotorsim.spec_toml import rotor_from_dict

    path = CASES / "tapered-blade.toml"
    offset = [0.0, 0.002, 0.004, 0.006, 0.008]
    got = load_case(path, overrides=[f"blade.sections.cg_offset={offset}",
                                     "blades.0.sections.twist_deg=[0,1,2,3,4]"])
    with open(path, "rb") as f:
        data = tomllib.load(f)
    data["blade"]["sections"]["cg_offset"] = offset
    data["blades"] = {"0": {"sections": {"twist_deg": [0, 1, 2, 3, 4]}}}
    assert got == rotor_from_dict(data)
    wright = load_case(CASES / "wright-beam.toml",
                       overrides=["blade.point_masses=[{station=1.0, mass=2.0}]"])
    assert [(p.station, p.mass) for p in wright.blade.point_masses] == [(1.0, 2.0)]
    with pytest.raises(SpecError, match="no key 'cg_offsett' in blade.sections"):
        load_case(path, overrides=["blade.sections.cg_offsett=[0,0,0,0,0]"])
