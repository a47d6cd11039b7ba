"""The seed paper's tables (clean CSV transcriptions shipped as package data).

Tables 7-10 (frequencies of the blade and the 4-blade rotor) by
:func:`read_table`, Table 6 (the double pendulum) by :func:`read_table6`.
"""

from __future__ import annotations

import csv
from dataclasses import dataclass
from importlib import resources

__all__ = ["TABLES", "Table6Row", "TableRow", "family_of", "match_modes", "read_table",
           "read_table6"]

#: Table name -> (case, rotor speed [Hz]).
TABLES: dict[str, tuple[str, float]] = {
    "table7_blade_n0": ("princeton-blade", 0.0),
    "table9_blade_n6": ("princeton-blade", 6.0),
    "table8_rotor4_n0": ("rotor4-stiff", 0.0),
    "table10_rotor4_n6": ("rotor4-stiff", 6.0),
}


@dataclass(frozen=True)
class TableRow:
    """One row of a frequency table; frequencies in Hz, rotating frame."""

    index: int
    family: str
    order: int
    nodal_diameter: int | None
    gyrblad_hz: float
    simpack_hz: float
    fembs_hz: float


def family_of(paper_family: str) -> str:
    """rotorsim's family name for the paper's (``"hub-lag (3p)"`` -> ``"hub"``)."""
    return "hub" if paper_family.startswith("hub") else paper_family


def read_table(name: str) -> list[TableRow]:
    """Rows of one of the paper's frequency tables (Tables 7-10)."""
    if name not in TABLES:
        raise ValueError(f"unknown table {name!r} (choose from {', '.join(TABLES)})")
    text = resources.files("rotorsim.reference").joinpath(f"data/{name}.csv").read_text()
    rows = csv.DictReader(line for line in text.splitlines() if not line.startswith("#"))
    out = []
    for r in rows:
        nd = r.get("nodal_diameters")
        out.append(TableRow(
            index=int(r["index"]), family=family_of(r["family"]), order=int(r["order"]),
            nodal_diameter=None if nd in (None, "") else int(nd),
            gyrblad_hz=float(r["gyrblad_hz"]), simpack_hz=float(r["simpack_hz"]),
            fembs_hz=float(r["fembs_hz"]),
        ))
    return out


def match_modes(rows: list[TableRow], labels: list, frequencies_hz: list[float]
                ) -> list[tuple[TableRow, float | None]]:
    """Pair each table row with a computed mode of the same label.

    Rows and modes are grouped by (family, order, nodal diameter) and paired
    in ascending frequency within each group; a row with no computed mode of
    its label gets ``None``. ``labels`` are :class:`rotorsim.ModeLabel`.
    """
    groups: dict[tuple, list[float]] = {}
    for lab, f in zip(labels, frequencies_hz, strict=True):
        groups.setdefault((lab.family, lab.order, lab.nodal_diameter), []).append(float(f))
    for v in groups.values():
        v.sort()
    taken: dict[tuple, int] = {}
    out: list[tuple[TableRow, float | None]] = []
    for row in sorted(rows, key=lambda r: r.gyrblad_hz):
        key = (row.family, row.order, row.nodal_diameter)
        i = taken.get(key, 0)
        cand = groups.get(key, [])
        out.append((row, cand[i] if i < len(cand) else None))
        taken[key] = i + 1
    return sorted(out, key=lambda p: p[0].index)


@dataclass(frozen=True)
class Table6Row:
    """One published frequency of Table 6 [Hz] (rotating frame)."""

    speed_hz: float
    index: int
    analytical_hz: float
    gyrblad_hz: float
    simpack_hz: float


def read_table6() -> list[Table6Row]:
    """The eight rows of Table 6 (package data ``table6_double_pendulum.csv``)."""
    text = (resources.files("rotorsim.reference")
            .joinpath("data/table6_double_pendulum.csv").read_text())
    rows = csv.DictReader(line for line in text.splitlines() if not line.startswith("#"))
    return [Table6Row(float(r["speed_hz"]), int(r["index"]), float(r["analytical_hz"]),
                      float(r["gyrblad_hz"]), float(r["simpack_hz"])) for r in rows]
