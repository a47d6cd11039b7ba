"""Section table of the built-in case ``iea15mw-blade`` from the HAWC2 files beside it.

``python tests/data/iea15mw/make_case.py`` prints the ``[blade]`` and
``[blade.sections]`` tables of ``rotorsim/cases/iea15mw-blade.toml`` (the case file
adds its header comments by hand); ``tests/test_public_blade_iea.py`` checks that the
committed case equals this conversion. Sources and conventions: ``README.md`` in
this directory and ``docs/public-blade.md``.

Conversion (HAWC2 st columns, set 1 of ``IEA_15MW_RWT_Blade_st_noFPM.dat``; HAWC2
section frame: x_c2 toward the leading edge, y_c2 = z_c2 x x_c2, z_c2 along the
span, so HAWC2 (x, y, z) are rotorsim's (y, z, x) and an angle positive about z_c2
is rotorsim's nose-up twist):

- ``station`` = arc length r / r_tip, at the st stations and at the c2_def sections
  (their arc lengths scaled to r_tip), so that the piecewise-linear properties and
  the piecewise-linear c2_def twist are both represented exactly;
- ``mass_per_length`` = m; ``ea`` = E A; ``ei_flap`` = E I_x; ``ei_lag`` = E I_y;
  ``gj`` = G K (set 1, the torsion the NoFPM_notorsion model removes);
- ``rot_inertia_flap`` = m ri_x^2, ``rot_inertia_lag`` = m ri_y^2 (radii of gyration
  about the elastic centre, for rotation about x_e and y_e);
- ``twist_deg`` = c2_def twist + structural pitch, both positive about z_c2.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
ST_FILE = HERE / "IEA_15MW_RWT_Blade_st_noFPM.dat"
BODY_FILE = HERE / "blade1_main_body.htc"
#: Hub body length of the HAWC2 model [m] (hub1 c2_def: 0 .. 3 m): the blade root radius.
HUB_LENGTH = 3.0
N_BODIES = 48


def read_st(path: Path = ST_FILE, set_no: int = 1) -> np.ndarray:
    """Rows of one set of a HAWC2 st file (19 columns, SI units)."""
    lines = path.read_text().splitlines()
    head = next(k for k, line in enumerate(lines) if line.split()[:1] == [f"${set_no}"])
    n = int(lines[head].split()[1])
    return np.array([[float(v) for v in lines[head + 1 + j].split()] for j in range(n)])


def read_c2_def(path: Path = BODY_FILE) -> np.ndarray:
    """``sec`` rows of the main body's c2_def: x, y, z [m], twist [deg]."""
    rows = [line.split(";")[0].split()[2:6] for line in path.read_text().splitlines()
            if line.split()[:1] == ["sec"]]
    return np.array(rows, dtype=float)


def sections() -> tuple[float, dict[str, np.ndarray]]:
    """Blade length [m] and the section columns of the case."""
    st = read_st()
    c2 = read_c2_def()
    r = st[:, 0]
    length = float(r[-1])
    arc = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(c2[:, :3], axis=0),
                                                          axis=1))])
    r_c2 = arc * (length / arc[-1])
    x = np.union1d(r, r_c2)

    def col(k: int) -> np.ndarray:
        return np.interp(x, r, st[:, k])

    m, ri_x, ri_y = col(1), col(4), col(5)
    e, g, i_x, i_y, k_t, area, pitch = col(8), col(9), col(10), col(11), col(12), col(15), col(16)
    return length, {
        "station": x / length,
        "mass_per_length": m,
        "ea": e * area,
        "ei_flap": e * i_x,
        "ei_lag": e * i_y,
        "gj": g * k_t,
        "rot_inertia_flap": m * ri_x**2,
        "rot_inertia_lag": m * ri_y**2,
        "twist_deg": np.interp(x, r_c2, c2[:, 3]) + pitch,
    }


def toml_tables() -> str:
    """The ``[blade]`` and ``[blade.sections]`` tables of the case."""
    length, cols = sections()
    out = [
        "[blade]",
        f"length = {length!r}      # m, arc length of the c2 line (st file r at the tip)",
        f"n_bodies = {N_BODIES}",
        'dofs = ["axial", "flap", "lag"]   # the NoFPM_notorsion model: torsion rigid',
        'scheme = "hencky"',
        f"root_offset = {HUB_LENGTH!r}   # m, the HAWC2 hub body's length",
        "",
        "[blade.sections]",
    ]
    for key, values in cols.items():
        out.append(f"{key} = [")
        cells = [f"{v:.12g}" for v in values]
        out.extend("    " + ", ".join(cells[i:i + 4]) + "," for i in range(0, len(cells), 4))
        out.append("]")
    return "\n".join(out) + "\n"


if __name__ == "__main__":
    print(toml_tables(), end="")
