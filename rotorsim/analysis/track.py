"""Fan (Campbell) diagrams: modes tracked across rotor speed.

Branches are followed from speed to speed by the correlation of the complex
mode shapes, the modal assurance criterion in the joints' strain-energy
metric W = diag(k):

    MAC(a, b) = |a^H W b|^2 / ((a^H W a) (b^H W b))

Modes of one speed are assigned to the next by the Hungarian algorithm on
1 - MAC. Near-degenerate modes (the 1K pairs at n = 0, equal to 1e-6)
span a subspace in which any basis is as good: their MAC is replaced by the
projection of the candidate on the subspace, and swapping inside the
cluster is not ambiguous. An assignment is *ambiguous* when its MAC is
below ``mac_min`` or a rival candidate comes within ``margin`` of it; the
speed step is then halved there (up to ``max_refine`` times) and the
stretch re-tracked. What stays ambiguous is flagged on the branch, never
silently relabelled.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import scipy.optimize

from rotorsim.analysis.modal import Modes

__all__ = ["Branch", "FanDiagram", "mac_matrix", "track"]

DEGENERATE_RTOL = 1e-6


@dataclass(frozen=True)
class Branch:
    """One tracked mode across speed.

    Attributes
    ----------
    family, order, nodal_diameter
        The label at the branch's first speed.
    whirl : str or None
        The whirl held over most of the branch's speeds (a hub whirl mode
        changes from progressive to regressive where its rotating-frame
        frequency passes through zero); ``whirls`` has it per speed.
    frequency_hz, growth_rate_per_s : numpy.ndarray
        One value per speed of the diagram [Hz], [1/s].
    ambiguous : numpy.ndarray
        bool per speed: the step *into* this speed could not be resolved.
    indices : numpy.ndarray
        Index of the branch's mode in each speed's :class:`Modes`.
    """

    family: str
    order: int
    nodal_diameter: int | None
    whirl: str | None
    frequency_hz: np.ndarray
    growth_rate_per_s: np.ndarray
    ambiguous: np.ndarray
    indices: np.ndarray
    whirls: tuple[str | None, ...] = ()

    @property
    def name(self) -> str:
        """Short label, e.g. ``"lag 1 K1 regressive"``."""
        k = "" if self.nodal_diameter is None else f" K{self.nodal_diameter}"
        w = f" {self.whirl}" if self.whirl else ""
        return f"{self.family} {self.order}{k}{w}"


@dataclass(frozen=True)
class FanDiagram:
    """Tracked modes over rotor speed.

    Attributes
    ----------
    case : str
        Case name.
    speeds_hz : numpy.ndarray
        Rotor speeds [Hz], ascending (including refined ones).
    branches : tuple of Branch
    modes : tuple of Modes
        The modes at each speed (for shares and shapes along branches).
    n_blades : int
    """

    case: str
    speeds_hz: np.ndarray
    branches: tuple[Branch, ...]
    modes: tuple[Modes, ...] = field(repr=False)
    n_blades: int = 1

    def shares(self, branch: int) -> dict[str, np.ndarray]:
        """Strain-energy shares per DOF kind along one branch."""
        b = self.branches[branch]
        kinds = self.modes[0].labels[0].shares.keys()
        return {k: np.array([self.modes[s].labels[int(i)].shares[k]
                             for s, i in enumerate(b.indices)]) for k in kinds}

    def to_dict(self) -> dict[str, Any]:
        """The JSON layout of ``rotorsim fan --json``."""
        return {
            "case": self.case,
            "speeds_hz": [float(s) for s in self.speeds_hz],
            "branches": [
                {
                    "family": b.family,
                    "order": b.order,
                    "nodal_diameter": b.nodal_diameter,
                    "whirl": b.whirl,
                    "frequency_hz": [float(f) for f in b.frequency_hz],
                    "growth_rate_per_s": [float(g) for g in b.growth_rate_per_s],
                    "ambiguous": [bool(a) for a in b.ambiguous],
                    "whirls": list(b.whirls),
                }
                for b in self.branches
            ],
        }

    def plot(self, ax: Any = None, **kwargs: Any) -> Any:
        """Frequencies and growth rates against speed (:func:`rotorsim.plotting.fan.plot_fan`)."""
        from rotorsim.plotting.fan import plot_fan

        return plot_fan(self, ax=ax, **kwargs)


def mac_matrix(a: Modes, b: Modes) -> np.ndarray:
    """MAC between every mode of ``a`` (rows) and of ``b`` (columns)."""
    w = _weights(a)
    pa, pb = a.shapes, b.shapes
    cross = (pa.conj() * w) @ pb.T
    na = np.einsum("md,d,md->m", pa.conj(), w, pa).real
    nb = np.einsum("md,d,md->m", pb.conj(), w, pb).real
    return np.abs(cross) ** 2 / np.outer(na, nb)


def _weights(m: Modes) -> np.ndarray:
    w = m.extra.get("weights")
    return np.ones(m.shapes.shape[1]) if w is None else w


def _clusters(m: Modes) -> list[list[int]]:
    lam = m.eigenvalues
    out: list[list[int]] = []
    for i in range(len(lam)):
        # Whole complex eigenvalues: a coalesced pair sigma +- i w is not
        # degenerate (its modes grow and decay), a 1K pair at n = 0 is.
        if out and abs(lam[i] - lam[out[-1][-1]]) <= DEGENERATE_RTOL * max(abs(lam[i]), 1e-12):
            out[-1].append(i)
        else:
            out.append([i])
    return out


def _subspace_mac(a: Modes, b: Modes, mac: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """MAC with degenerate clusters of ``a`` replaced by subspace projections."""
    w = _weights(a)
    out = mac.copy()
    same = np.zeros_like(mac, dtype=bool)
    for cl in _clusters(a):
        if len(cl) < 2:
            continue
        basis = a.shapes[cl]  # (c, d)
        gram = (basis.conj() * w) @ basis.T
        proj = (basis.conj() * w) @ b.shapes.T  # (c, m)
        nb = np.einsum("md,d,md->m", b.shapes.conj(), w, b.shapes).real
        sub = np.einsum("cm,cm->m", proj.conj(), np.linalg.solve(gram, proj)).real / nb
        out[cl, :] = sub[None, :]
        same[np.ix_(cl, cl)] = True
    return out, same


def _assign(a: Modes, b: Modes, mac_min: float, margin: float) -> tuple[np.ndarray, np.ndarray]:
    """Map modes of ``a`` to modes of ``b``; ambiguity flag per mode of ``a``."""
    mac, _ = _subspace_mac(a, b, mac_matrix(a, b))
    fa, fb = np.abs(a.eigenvalues), np.abs(b.eigenvalues)
    # Frequency closeness breaks ties between equally correlated modes.
    dist = np.abs(fa[:, None] - fb[None, :]) / (np.maximum(fa[:, None], fb[None, :]) + 1e-9)
    rows, cols = scipy.optimize.linear_sum_assignment((1.0 - mac) + 0.1 * dist)
    target = np.full(len(fa), -1)
    target[rows] = cols
    ambiguous = np.zeros(len(fa), dtype=bool)
    clusters_b = {i: tuple(c) for c in _clusters(b) for i in c}
    for cl in _clusters(a):
        # Inside a degenerate cluster any basis is as good: its own images
        # are no rivals of each other.
        image = {int(target[r]) for r in cl if target[r] >= 0}
        for r in cl:
            c = int(target[r])
            if c < 0:
                ambiguous[r] = True
                continue
            exclude = image | set(clusters_b[c])
            rivals = [mac[r, j] for j in range(len(fb)) if j not in exclude]
            rival = max(rivals) if rivals else 0.0
            ambiguous[r] = mac[r, c] < mac_min or rival > mac[r, c] - margin
    return target, ambiguous


def _project(basis: np.ndarray, w: np.ndarray, v: np.ndarray) -> np.ndarray:
    """W-orthogonal projection of the rows of ``v`` on the span of the rows of ``basis``."""
    gram = (basis.conj() * w) @ basis.T
    coef = np.linalg.solve(gram, (basis.conj() * w) @ v.T)  # (c, r)
    return (basis.T @ coef).T


def _assign_vectors(vec: np.ndarray, lam: np.ndarray, b: Modes, mac_min: float,
                    margin: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Map branch vectors to modes of ``b``: targets, ambiguity, the branches' new vectors.

    A branch entering a degenerate cluster of ``b`` continues with the
    projection of its own vector on the cluster's span: any basis of that
    span is an eigenbasis, and this one keeps each branch's identity (an
    accidental near-degeneracy of a 1K and a 2K lag mode, 8e-7 apart, would
    otherwise hand the branches over at random).
    """
    w = _weights(b)
    pb = b.shapes
    cross = (vec.conj() * w) @ pb.T
    nv = np.einsum("rd,d,rd->r", vec.conj(), w, vec).real
    nb = np.einsum("md,d,md->m", pb.conj(), w, pb).real
    mac = np.abs(cross) ** 2 / np.outer(nv, nb)
    clusters = _clusters(b)
    of = {i: tuple(c) for c in clusters for i in c}
    for cl in clusters:
        if len(cl) > 1:
            proj = _project(pb[cl], w, vec)
            sub = np.einsum("rd,d,rd->r", proj.conj(), w, proj).real / nv
            mac[:, cl] = sub[:, None]
    fa, fb = np.abs(lam), np.abs(b.eigenvalues)
    dist = np.abs(fa[:, None] - fb[None, :]) / (np.maximum(fa[:, None], fb[None, :]) + 1e-9)
    rows, cols = scipy.optimize.linear_sum_assignment((1.0 - mac) + 0.1 * dist)
    target = np.full(len(vec), -1)
    target[rows] = cols
    ambiguous = np.zeros(len(vec), dtype=bool)
    new = vec.copy()
    for r in range(len(vec)):
        c = int(target[r])
        if c < 0:
            ambiguous[r] = True
            continue
        cl = of[c]
        new[r] = _project(pb[list(cl)], w, vec[r:r + 1])[0] if len(cl) > 1 else pb[c]
        rivals = [mac[r, j] for j in range(len(fb)) if j not in cl]
        rival = max(rivals) if rivals else 0.0
        ambiguous[r] = mac[r, c] < mac_min or rival > mac[r, c] - margin
    return target, ambiguous, new


def track(
    case: str,
    speeds_hz: Sequence[float],
    results: Sequence[Modes],
    *,
    n_branches: int | None = None,
    solve: Callable[[list[float]], list[Modes]] | None = None,
    mac_min: float = 0.8,
    margin: float = 0.1,
    max_refine: int = 3,
) -> FanDiagram:
    """Track modes across speed into branches.

    Parameters
    ----------
    case : str
        Case name for the result.
    speeds_hz : sequence of float
        Ascending rotor speeds [Hz].
    results : sequence of Modes
        Modes at each speed (compute a few more than ``n_branches``).
    n_branches : int, optional
        Branches to follow, the lowest at the first speed (default: all
        modes of the first speed, minus a margin of 20 %).
    solve : callable, optional
        ``solve(speeds) -> list[Modes]`` for refinement; without it no
        refinement happens.
    mac_min, margin : float
        Ambiguity thresholds, see the module docstring.
    max_refine : int
        Times a step may be halved.
    """
    pts = sorted(zip((float(s) for s in speeds_hz), results, strict=True), key=lambda p: p[0])
    if not pts:
        raise ValueError("track needs at least one speed")
    if n_branches is None:
        n_branches = max(1, int(math.floor(len(pts[0][1]) * 0.8)))
    # Branch state: each branch's current shape and eigenvalue.
    first = pts[0][1]
    vec = first.shapes[:n_branches].copy()
    lam = first.eigenvalues[:n_branches].copy()
    columns = [np.arange(n_branches)]
    flags = [np.zeros(n_branches, dtype=bool)]
    depth = {0: 0}
    budget = len(pts)  # refinements allowed in all: at most doubles the work
    i = 0
    while i < len(pts) - 1:
        nxt = pts[i + 1][1]
        if i == 0:
            # Degenerate clusters of the first speed (1K pairs at rest) take
            # their basis from the next speed.
            target_m, amb_m = _assign(first, nxt, mac_min, margin)
            target, amb = target_m[:n_branches], amb_m[:n_branches]
            new = nxt.shapes[np.maximum(target, 0)].copy()
        else:
            target, amb, new = _assign_vectors(vec, lam, nxt, mac_min, margin)
        if (amb.any() and solve is not None and depth.get(i, 0) < max_refine
                and budget > 0):
            budget -= 1
            mid = 0.5 * (pts[i][0] + pts[i + 1][0])
            pts.insert(i + 1, (mid, solve([mid])[0]))
            d = depth.get(i, 0) + 1
            depth = {(j + 1 if j > i else j): v for j, v in depth.items()}
            depth[i], depth[i + 1] = d, d
            continue
        lost = target < 0
        target = np.where(lost, columns[-1], target)
        columns.append(target)
        flags.append(amb | lost)
        vec = np.where(lost[:, None], vec, new)
        lam = nxt.eigenvalues[target]
        i += 1

    n_s = len(pts)
    idx = np.array(columns).T
    amb_flags = np.array(flags).T
    branches = []
    for b in range(n_branches):
        labs = [pts[s][1].labels[idx[b, s]] for s in range(n_s)]
        lam = np.array([pts[s][1].eigenvalues[idx[b, s]] for s in range(n_s)])
        whirls = tuple(lab.whirl for lab in labs)
        defined = [w for w in whirls if w]
        whirl = max(("regressive", "progressive"), key=defined.count) if defined else None
        first = labs[0]
        branches.append(Branch(
            family=first.family, order=first.order, nodal_diameter=first.nodal_diameter,
            whirl=whirl, frequency_hz=lam.imag / (2 * math.pi), growth_rate_per_s=lam.real,
            ambiguous=amb_flags[b], indices=idx[b], whirls=whirls,
        ))
    return FanDiagram(
        case=case,
        speeds_hz=np.array([p[0] for p in pts]),
        branches=tuple(branches),
        modes=tuple(p[1] for p in pts),
        n_blades=pts[0][1].n_blades,
    )
