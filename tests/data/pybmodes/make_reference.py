"""Run pyBModes on the section tables of the built-in public blades.

pyBModes (SMI-Lab-Inha/pyBModes, Apache-2.0) is a Python port of NREL's BModes, a
rotating-beam finite-element code written independently of rotorsim. This script
writes a BModes deck for each table and speed, runs pyBModes on it at two mesh
refinements, and records the frequencies in ``frequencies.json`` (next to this file).
``tests/test_public_blade_pybmodes.py`` compares rotorsim's FE and chain with them.

It reads the case files with ``tomllib`` and imports nothing from rotorsim, so the
decks depend only on the published tables as the cases carry them.

Run (pyBModes is not a dependency of rotorsim)::

    python -m venv /tmp/pyb && /tmp/pyb/bin/pip install numpy scipy
    /tmp/pyb/bin/pip install --no-deps "git+https://github.com/SMI-Lab-Inha/pyBModes@977b3d84ffe88bf3775c539094a97d40b80b5dcf"
    /tmp/pyb/bin/python tests/data/pybmodes/make_reference.py

Modelling choices of the decks (see README.md here):

- element boundaries at every table station, each station interval cut into
  ``k`` and ``2 k`` equal elements (:func:`levels`: 128 elements or more).
  BModes evaluates the properties at each element's midpoint, so with
  boundaries at the stations the refinement converges smoothly (second order)
  to the linearly interpolated table, the rotorsim reading;
  ``frequencies.json`` holds both levels (``coarse``, ``fine``) and their
  Richardson extrapolation f_fine + (f_fine - f_coarse) / 3;
- no precone, no pitch, no offsets (the cases have none); a point mass at the
  tip becomes BModes' tip mass (the only point mass BModes takes). pyBModes
  leaves the tip mass out of the centrifugal tension, so a case with one is
  run parked only (``tapered-blade``) and rotating without it
  (``tapered-blade-no-tip-mass``);
- unsprung flap and lag hinges at the blade root become BModes' pinned-free
  root (``hub_conn`` 4: slopes free, displacements and twist held);
- ``tw_iner`` = ``str_tw`` = the case's ``twist_deg``;
- every deck has the full BModes dof set (axial, torsion, flap, lag) with the
  table's own G J, also for a case that leaves torsion out: without offsets,
  torsion does not couple with bending, and making it rigid (G J x 10^6 was
  tried) ill-conditions pyBModes' eigenproblem (repeat runs then differed by
  3e-5);
- BModes has no bending rotary inertia: ``flp_iner`` and ``edge_iner`` enter
  only the torsional inertia (their sum) and the propeller moment.
"""

from __future__ import annotations

import json
import subprocess
import sys
import warnings
from pathlib import Path

import numpy as np
import tomllib

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[2]
#: mass_per_length of tests/cases/tapered-blade.toml [kg/m].
TAPERED_MASS = (50.327999999999996, 38.532375, 28.309499999999996, 19.659375,
                12.581999999999999)
#: Case name -> (case file relative to the repository, rotor speeds [rpm], changes
#: to its ``[blade]`` table: a key set to a value, or removed where None).
CASES: dict[str, tuple[str, tuple[float, ...], dict]] = {
    "nrel5mw-blade": ("rotorsim/cases/nrel5mw-blade.toml", (0.0, 12.1), {}),
    "iea15mw-blade": ("rotorsim/cases/iea15mw-blade.toml", (0.0, 7.56), {}),
    # the fixture (tip mass 3 kg), parked: pyBModes leaves the tip mass
    # out of the centrifugal tension, so at speed it is compared without it
    "tapered-blade": ("tests/cases/tapered-blade.toml", (0.0,), {}),
    "tapered-blade-no-tip-mass": ("tests/cases/tapered-blade.toml", (0.0, 240.0, 480.0),
                                  {"point_masses": None}),
    # the same on unsprung flap and lag hinges at 0.5 m from the spin axis (BModes'
    # pinned-free root, hub_conn 4); parked it has zero-frequency modes
    "tapered-blade-hinged": ("tests/cases/tapered-blade.toml", (240.0, 480.0),
                             {"point_masses": None, "root_offset": 0.5,
                              "hinge": {"offset": 0.5, "dofs": ["flap", "lag"]}}),
    # the same cantilevered, its mass centre 20 mm ahead of the elastic axis
    # (flap-torsion coupling); the inertias are 3.0e-4 m and 7.5e-3 m [kg m] (the
    # root's radii of gyration all along: see sec_props on the two readings).
    # Parked only: at speed the offset's second-order terms differ between the
    # codes (docs/public-blade.md)
    "tapered-blade-cg": ("tests/cases/tapered-blade.toml", (0.0,),
                         {"point_masses": None, "sections": {
                             "cg_offset": [0.02] * 5,
                             "rot_inertia_flap": [3.0e-4 * m for m in TAPERED_MASS],
                             "rot_inertia_lag": [7.5e-3 * m for m in TAPERED_MASS]}}),
}
#: Each station interval is cut into k and 2 k elements, k = 4 x 2^j the smallest
#: with at least MIN_ELEMENTS elements in all.
MIN_ELEMENTS = 128
N_MODES = 12
PYBMODES_COMMIT = "977b3d84ffe88bf3775c539094a97d40b80b5dcf"

BMI = """\
==========================   Main Input File   ==========================
{title}

--------- General parameters ----------------------------------------------------------------------
false     Echo        Echo input file contents to *.echo file if true.
1         beam_type   1: blade, 2: tower (-)
{rpm!r}      rot_rpm:    rotor speed (rpm)
1.0       rpm_mult:   rotor speed multiplicative factor (-)
{radius!r}      radius:     blade tip radius along blade axis (m)
{hub!r}       hub_rad:    hub radius along blade axis (m)
0.0       precone:    built-in precone angle (deg)
0.        bl_thp:     blade pitch setting (deg)
{hub_conn}         hub_conn:   1=cantilever 2=free-free 3=ax+tor 4=pinned-free
20        modepr:     number of modes to be printed (-)
t         TabDelim    (true: tab-delimited output tables)
f         mid_node_tw  (false: no mid-node twist outputs)

--------- Blade-tip or tower-top mass properties --------------------------------------------------
{tip_mass!r}        tip_mass    blade-tip mass (kg)
0.        cm_loc      tip-mass c.m. transverse offset (m)
0.        cm_axial    tip-mass c.m. axial offset (m)
0.        ixx_tip     tip-mass lag inertia, tip x-axis (kg-m^2)
0.        iyy_tip     tip-mass flap inertia, tip y-axis (kg-m^2)
0.        izz_tip     tip-mass torsion inertia, tip z-axis (kg-m^2)
0.        ixy_tip     cross product of inertia about x and y axes (kg-m^2)
0.        izx_tip     cross product about z and x axes (kg-m^2)
0.        iyz_tip     cross product of inertia about y and z axes (kg-m^2)

--------- Distributed-property identifiers --------------------------------------------------------
1         id_mat:     material_type [1: isotropic]
'{sec_file}' sec_props_file   name of beam section properties file (-)

Property scaling factors..............................
1.0       sec_mass_mult:   mass density multiplier (-)
1.0       flp_iner_mult:   flap / fore-aft inertia multiplier (-)
1.0       lag_iner_mult:   lag / side-side inertia multiplier (-)
1.0       flp_stff_mult:   flap / fore-aft bending stiffness multiplier (-)
1.0       edge_stff_mult:  edge / side-side bending stiffness multiplier (-)
1.0       tor_stff_mult:   torsion stiffness multiplier (-)
1.0       axial_stff_mult: axial stiffness multiplier (-)
1.0       cg_offst_mult:   cg offset multiplier (-)
1.0       sc_offst_mult:   shear center multiplier (-)
1.0       tc_offst_mult:   tension center multiplier (-)

--------- Finite element discretization --------------------------------------------------
{nselt}        nselt:     number of beam elements (-)
Distance of element boundary nodes from blade root (norm. by blade length), el_loc()
{el_loc}

END of Main Input File Data *****************************************************************
"""


def case_data(name: str) -> dict:
    """The whole case of :data:`CASES`, read as TOML, with its ``[blade]`` changes."""
    path, _, changes = CASES[name]
    with open(ROOT / path, "rb") as f:
        data = tomllib.load(f)
    for key, value in changes.items():
        if value is None:
            data["blade"].pop(key, None)
        elif key == "sections":
            data["blade"]["sections"].update(value)
        else:
            data["blade"][key] = value
    data["name"] = name
    return data


def read_case(name: str) -> dict:
    """The ``[blade]`` table of a case of :data:`CASES`."""
    return case_data(name)["blade"]


def hub_conn(blade: dict) -> int:
    """BModes' root condition: 1 (cantilever) or 4 (unsprung flap and lag hinges
    at the blade root)."""
    hinge = blade.get("hinge")
    if hinge is None:
        return 1
    if (sorted(hinge.get("dofs", [])) != ["flap", "lag"]
            or hinge.get("offset") != blade["root_offset"]
            or any(hinge.get(k, 0.0) for k in hinge if k not in ("offset", "dofs"))):
        raise ValueError(f"BModes takes unsprung flap and lag hinges at the root only, "
                         f"got {hinge}")
    return 4


def tip_mass(blade: dict) -> float:
    """The blade's point mass at the tip [kg] (BModes takes a tip mass only)."""
    masses = blade.get("point_masses", [])
    for p in masses:
        if p["station"] != 1.0 or any(k not in ("station", "mass") for k in p):
            raise ValueError(f"BModes takes a tip mass without inertia only, got {p}")
    return float(sum(p["mass"] for p in masses))


def sec_props(name: str, blade: dict) -> str:
    """BModes section-properties file of the case's table.

    pyBModes' torsional mass is ``flp_iner + edge_iner`` alone, with no m e^2
    term for a mass centre offset e from the elastic axis, so its inertias are
    taken about the elastic axis: rotorsim's, about the mass centre, plus
    m e^2 (given to ``edge_iner``; only the sum enters). pyBModes also
    interpolates inertia / mass between stations where rotorsim interpolates
    the inertia; a table whose inertia / mass is the same at every station
    reads the same in both.
    """
    s = blade["sections"]
    st = s["station"]
    twist = s.get("twist_deg", [0.0] * len(st))
    cg = s.get("cg_offset", [0.0] * len(st))
    rows = []
    for i, x in enumerate(st):
        mu = float(s["mass_per_length"][i])
        rows.append(" ".join(f"{v!r}" for v in (
            float(x), float(twist[i]), float(twist[i]), mu,
            float(s["rot_inertia_flap"][i]), float(s["rot_inertia_lag"][i]) + mu * cg[i] ** 2,
            float(s["ei_flap"][i]), float(s["ei_lag"][i]), float(s["gj"][i]),
            float(s["ea"][i]), float(cg[i]), 0.0, 0.0)))
    return (f"{name}: section properties of {CASES[name][0]} "
            f"(changed by make_reference.py: {sorted(CASES[name][2]) or 'none'})\n"
            f"{len(st)}   n_secs:     number of stations at which properties are specified (-)\n\n"
            "sec_loc str_tw tw_iner mass_den flp_iner edge_iner flp_stff edge_stff "
            "tor_stff axial_stff cg_offst sc_offst tc_offst\n"
            "(-) (deg) (deg) (kg/m) (kg-m) (kg-m) (Nm^2) (Nm^2) (Nm^2) (N) (m) (m) (m)\n"
            + "\n".join(rows) + "\n")


def element_boundaries(stations: list[float], k: int) -> np.ndarray:
    """Every station interval cut into k equal elements."""
    st = np.asarray(stations, dtype=float)
    return np.unique(np.concatenate(
        [np.linspace(a, b, k + 1) for a, b in zip(st[:-1], st[1:], strict=True)]))


def bmi(name: str, blade: dict, rpm: float, k: int) -> str:
    """BModes main input file of the case at ``rpm`` with refinement ``k``."""
    el = element_boundaries(blade["sections"]["station"], k)
    return BMI.format(
        title=f"{name} at {rpm} rpm, {len(el) - 1} elements (written by make_reference.py)",
        rpm=float(rpm), radius=float(blade["root_offset"] + blade["length"]),
        hub=float(blade["root_offset"]), sec_file=f"{name}_sec_props.dat",
        tip_mass=tip_mass(blade), hub_conn=hub_conn(blade), nselt=len(el) - 1,
        el_loc=" ".join(repr(float(x)) for x in el))


def published_deck_convergence(n_elements: tuple[int, ...] = (20, 40, 80, 160, 320)) -> dict:
    """pyBModes' own NREL 5-MW blade deck (12.1 rpm) on uniform meshes of n elements.

    The deck as distributed has 20 uniform elements; only ``nselt`` and
    ``el_loc`` are changed here.
    """
    import re

    import pybmodes
    from pybmodes.models import RotatingBlade

    src = (Path(pybmodes.__file__).parent / "_examples" / "sample_inputs"
           / "reference_turbines" / "01_nrel5mw_land")
    text = (src / "01_nrel5mw_land_blade.bmi").read_text()
    out = {}
    for n in n_elements:
        locs = " ".join(repr(i / n) for i in range(n + 1))
        t = re.sub(r"^20(\s+nselt)", rf"{n}\1", text, flags=re.M)
        t = re.sub(r"^0\.0000 0\.0500 .*$", locs, t, flags=re.M)
        path = src / f"_rotorsim_n{n}.bmi"
        path.write_text(t)
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                res = RotatingBlade(str(path)).run(n_modes=6)
        finally:
            path.unlink()
        out[str(n)] = [round(float(f), 9) for f in res.frequencies[:6]]
    return out


def levels(stations: list[float]) -> tuple[int, int]:
    """The two refinements k, 2 k of a table with these stations."""
    k = 4
    while k * (len(stations) - 1) < MIN_ELEMENTS:
        k *= 2
    return k, 2 * k


def main() -> None:
    import scipy.sparse.linalg
    from pybmodes.models import RotatingBlade

    # pyBModes solves these meshes (over 500 dofs) with ARPACK shift-invert
    # (scipy eigsh, random start vector): repeat runs differed by up to 1.5e-5
    # (IEA blade, 296 elements, 7.56 rpm). A fixed start vector makes the run
    # reproducible; the scatter is the precision of these numbers. (Its dense
    # path, forced for comparison, returned wrong frequencies on these meshes.)
    eigsh = scipy.sparse.linalg.eigsh

    def eigsh_fixed_start(a, *args, **kwargs):  # noqa: ANN001, ANN002, ANN003, ANN202
        kwargs.setdefault("v0", np.ones(a.shape[0]))
        return eigsh(a, *args, **kwargs)

    scipy.sparse.linalg.eigsh = eigsh_fixed_start

    decks = HERE / "decks"
    decks.mkdir(exist_ok=True)
    out: dict = {
        "source": "pyBModes (github.com/SMI-Lab-Inha/pyBModes), RotatingBlade.run, "
                  "decks written by tests/data/pybmodes/make_reference.py",
        "pybmodes_commit": PYBMODES_COMMIT,
        "cases": {},
    }
    for name, (_, speeds, _) in CASES.items():
        blade = read_case(name)
        (decks / f"{name}_sec_props.dat").write_text(sec_props(name, blade))
        per_speed = {}
        lv = levels(blade["sections"]["station"])
        for rpm in speeds:
            runs = {}
            for k in lv:
                path = decks / f"{name}_{rpm:g}rpm_k{k}.bmi"
                path.write_text(bmi(name, blade, rpm, k))
                with warnings.catch_warnings():
                    warnings.simplefilter("ignore")
                    res = RotatingBlade(str(path)).run(n_modes=N_MODES)
                runs[k] = np.asarray(res.frequencies[:N_MODES], dtype=float)
            lo, hi = runs[lv[0]], runs[lv[1]]
            per_speed[f"{rpm:g}"] = {
                "rpm": rpm,
                "levels": list(lv),
                "n_elements": {str(k): len(element_boundaries(
                    blade["sections"]["station"], k)) - 1 for k in lv},
                "coarse": [round(float(f), 9) for f in lo],
                "fine": [round(float(f), 9) for f in hi],
                "extrapolated": [round(float(f), 9) for f in hi + (hi - lo) / 3.0],
            }
        out["cases"][name] = per_speed
    out["nrel5mw_published_deck_uniform_mesh"] = {
        "deck": "pybmodes/_examples/sample_inputs/reference_turbines/01_nrel5mw_land/"
                "01_nrel5mw_land_blade.bmi (12.1 rpm, 20 uniform elements as distributed)",
        "frequencies_by_n_elements": published_deck_convergence(),
    }
    (HERE / "frequencies.json").write_text(json.dumps(out, indent=1) + "\n")
    try:
        rev = subprocess.run(["git", "-C", str(ROOT), "rev-parse", "--short", "HEAD"],
                             capture_output=True, text=True, check=False).stdout.strip()
    except OSError:
        rev = "?"
    print(f"wrote {HERE / 'frequencies.json'} from the cases at rotorsim {rev}", file=sys.stderr)


if __name__ == "__main__":
    main()
