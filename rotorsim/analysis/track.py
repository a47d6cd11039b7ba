"""Fan (Campbell) diagrams: modes tracked across rotor speed.

Branches are followed from speed to speed by the correlation of the complex
mode shapes, the modal assurance criterion in the joints' strain-energy
metric W = diag(k):

    MAC(a, b) = |a^H W b|^2 / ((a^H W a) (b^H W b))

(k: each result's :attr:`~rotorsim.common.modes.Modes.weights`, the elastic
stiffness diagonal of whichever method made it). Modes without weights are
refused with a ``ValueError``, never tracked by an unweighted MAC.
Modes of one speed are assigned to the next by the Hungarian algorithm on
1 - MAC. Near-degenerate modes (the 1K pairs at n = 0, equal to 1e-6)
span a subspace in which any basis is as good: their MAC is replaced by the
projection of the candidate on the subspace, and swapping inside the
cluster is not ambiguous. An assignment is *ambiguous* when its MAC is
below ``mac_min`` or a rival candidate comes within ``margin`` of it; the
speed step is then halved there (up to ``max_refine`` times) and the
stretch re-tracked. What stays ambiguous is flagged on the branch, never
silently relabelled.

Every branch of a diagram has a name of its own (:func:`branch_names`): its
label, ``"lag 1 K1 regressive"``, where no other branch has the same, else
that label told apart by what differs.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from rotorsim.common.labels import ModeLabel, has_whirl
from rotorsim.common.modes import Modes

__all__ = ["Branch", "FanDiagram", "branch_names", "mac_matrix", "track", "track_by_levels"]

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
        frequency passes through zero), counting only the speeds where the
        mode has the branch's nodal diameter; None for K = 0 and K = N/2, and
        where neither whirl holds over more speeds than the other.
    frequency_hz, growth_rate_per_s : numpy.ndarray
        One value per speed of the diagram [Hz], [1/s].
    ambiguous : numpy.ndarray
        bool per speed: the step *into* this speed could not be resolved.
    indices : numpy.ndarray
        Index of the branch's mode in each speed's :class:`Modes`.
    whirls : tuple of (str or None)
        The whirl of the mode's label at each speed; None at n = 0, where the
        degenerate pairs have none.
    name : str
        Unique within the diagram (:func:`branch_names`); by default, and
        where no other branch shares it, :attr:`label_name`.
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
    name: str = ""

    def __post_init__(self) -> None:
        if not self.name:
            object.__setattr__(self, "name", self.label_name)

    @property
    def label_name(self) -> str:
        """The label as a name, e.g. ``"lag 1 K1 regressive"`` (may repeat in a diagram)."""
        stem = _label_stem(self)
        return f"{stem} {self.whirl}" if self.whirl else stem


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
    failed : tuple of FailedSpeed
        Speeds whose equilibrium or eigen-solution failed (left out of the
        diagram, listed in the JSON as ``failed_speeds``).
    """

    case: str
    speeds_hz: np.ndarray
    branches: tuple[Branch, ...]
    modes: tuple[Modes, ...] = field(repr=False)
    n_blades: int = 1
    failed: tuple[Any, ...] = ()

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
            "failed_speeds": [{"speed_hz": f.speed_hz, "error": f.error} for f in self.failed],
            "branches": [
                {
                    "name": b.name,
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
    """MAC between every mode of ``a`` (rows) and of ``b`` (columns).

    The metric is ``a``'s energy weights (:attr:`Modes.weights`); both must
    carry weights (see :func:`_weights`).
    """
    w = _weights(a)
    _weights(b)
    pa, pb = a.shapes, b.shapes
    cross = (pa.conj() * w) @ pb.T
    na = np.einsum("md,d,md->m", pa.conj(), w, pa).real
    nb = np.einsum("md,d,md->m", pb.conj(), w, pb).real
    return np.abs(cross) ** 2 / np.outer(na, nb)


def _weights(m: Modes) -> np.ndarray:
    """The MAC metric of ``m``: its energy weights per DOF.

    Never a silent unweighted MAC: in plain amplitudes a hub translation [m]
    and a joint angle [rad] do not compare, and the branches would follow
    whichever DOF happens to have the largest numbers.

    Raises
    ------
    ValueError
        When ``m.weights`` is None. A caller that wants the unweighted MAC
        says so by building its modes with ``weights=np.ones(n_dof)``.
    """
    if m.weights is None:
        raise ValueError(
            f"cannot track modes of method {m.method!r} at {m.speed_hz:g} Hz: they carry no "
            "energy weights (Modes.weights is None); give the Modes weights "
            "(weights=np.ones(n_dof) for an unweighted MAC)")
    return m.weights


def _clusters(m: Modes) -> list[list[int]]:
    lam = m.eigenvalues
    runs: list[list[int]] = []
    for i in range(len(lam)):
        # Whole complex eigenvalues: a coalesced pair sigma +- i w is not
        # degenerate (its modes grow and decay), a 1K pair at n = 0 is.
        if runs and abs(lam[i] - lam[runs[-1][-1]]) <= DEGENERATE_RTOL * max(abs(lam[i]), 1e-12):
            runs[-1].append(i)
        else:
            runs.append([i])
    # Modes of different nodal diameters do not mix (their shapes are pure in
    # K): a near-coincidence of a K1 and a K2 mode is two clusters, told apart
    # by their MAC, not one whose members the frequency order would assign.
    out: list[list[int]] = []
    for run in runs:
        ks = [m.labels[i].nodal_diameter for i in run] if len(m.labels) == len(lam) else []
        if len(run) < 2 or not ks or any(k is None for k in ks):
            out.append(run)
            continue
        out.extend([i for i, k in zip(run, ks, strict=True) if k == kk] for kk in dict.fromkeys(ks))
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
    rows, cols = _hungarian((1.0 - mac) + 0.1 * dist)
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


def _hungarian(cost: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Optimal assignment of rows to columns (scipy, which loads the sparse solvers, on use)."""
    from scipy.optimize import linear_sum_assignment

    return linear_sum_assignment(cost)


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
    rows, cols = _hungarian((1.0 - mac) + 0.1 * dist)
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
    n_modes: int | None = None,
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
        Modes at each speed (compute a few more than ``n_modes``).
    n_modes : int, optional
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
    if n_modes is None:
        n_modes = max(1, int(math.floor(len(pts[0][1]) * 0.8)))
    # Branch state: each branch's current shape and eigenvalue.
    first = pts[0][1]
    vec = first.shapes[:n_modes].copy()
    lam = first.eigenvalues[:n_modes].copy()
    columns = [np.arange(n_modes)]
    flags = [np.zeros(n_modes, dtype=bool)]
    depth = {0: 0}
    budget = len(pts)  # refinements allowed in all: at most doubles the work
    i = 0
    while i < len(pts) - 1:
        nxt = pts[i + 1][1]
        if i == 0:
            # Degenerate clusters of the first speed (1K pairs at rest) take
            # their basis from the next speed.
            target_m, amb_m = _assign(first, nxt, mac_min, margin)
            target, amb = target_m[:n_modes], amb_m[:n_modes]
            new = nxt.shapes[np.maximum(target, 0)].copy()
        else:
            target, amb, new = _assign_vectors(vec, lam, nxt, mac_min, margin)
        if (amb.any() and solve is not None and depth.get(i, 0) < max_refine
                and budget > 0):
            budget -= 1
            mid = 0.5 * (pts[i][0] + pts[i + 1][0])
            extra = solve([mid])[0]
            if not isinstance(extra, Modes):
                # The refined speed failed (its equilibrium, say): keep the
                # step as it is, flagged ambiguous below.
                depth[i] = max_refine
                continue
            pts.insert(i + 1, (mid, extra))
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
    n_blades = pts[0][1].n_blades
    branches = []
    for b in range(n_modes):
        labs = [pts[s][1].labels[idx[b, s]] for s in range(n_s)]
        lam = np.array([pts[s][1].eigenvalues[idx[b, s]] for s in range(n_s)])
        # At rest the degenerate pairs' travelling basis is arbitrary (see
        # rotorsim.common.labels.label_modes), whatever the Modes were labelled with.
        whirls = tuple(None if pts[s][0] == 0.0 else lab.whirl for s, lab in enumerate(labs))
        first = labs[0]
        branches.append(Branch(
            family=first.family, order=first.order, nodal_diameter=first.nodal_diameter,
            whirl=_held_whirl(first.nodal_diameter, n_blades,
                              _own_whirls(first.nodal_diameter, labs, whirls)),
            frequency_hz=lam.imag / (2 * math.pi), growth_rate_per_s=lam.real,
            ambiguous=amb_flags[b], indices=idx[b], whirls=whirls,
        ))
    speeds = np.array([p[0] for p in pts])
    modes = tuple(p[1] for p in pts)
    names = branch_names(branches, speeds, modes)
    return FanDiagram(
        case=case,
        speeds_hz=speeds,
        branches=tuple(dataclasses.replace(b, name=n) for b, n in zip(branches, names,
                                                                          strict=True)),
        modes=modes,
        n_blades=n_blades,
    )


def track_by_levels(
    case: str,
    speeds_hz: Sequence[float],
    results: Sequence[Modes],
    *,
    solve: Callable[[list[float]], list[Any]],
    n_modes: int | None = None,
    mac_min: float = 0.8,
    margin: float = 0.1,
    max_refine: int = 3,
) -> FanDiagram:
    """:func:`track`, with the refinement done level by level, each level in one batch.

    :func:`track` halves an ambiguous step and re-tracks at once, one extra
    speed at a time. Here every step that a tracking pass flags as ambiguous
    is halved together, ``solve(speeds)`` gets all the midpoints in one call
    (so that it can solve them in parallel), and the pass is repeated, at
    most ``max_refine`` times: the same depth per step and the same budget
    (at most as many extra speeds as given) as :func:`track`. A midpoint
    whose result is not a :class:`Modes` (it failed) leaves its step as it
    is, flagged. Nothing depends on how ``solve`` schedules the speeds.
    """
    pts = sorted(zip((float(s) for s in speeds_hz), results, strict=True), key=lambda p: p[0])
    if n_modes is None and pts:
        n_modes = max(1, int(math.floor(len(pts[0][1]) * 0.8)))
    budget = len(pts)
    dead: set[tuple[float, float]] = set()
    for _ in range(max_refine):
        diagram = track(case, [p[0] for p in pts], [p[1] for p in pts], n_modes=n_modes,
                        mac_min=mac_min, margin=margin)
        flagged = np.any([b.ambiguous for b in diagram.branches], axis=0)
        steps = [(pts[i - 1][0], pts[i][0]) for i in range(1, len(pts))
                 if flagged[i] and (pts[i - 1][0], pts[i][0]) not in dead][:budget]
        if not steps:
            return diagram
        budget -= len(steps)
        mids = [0.5 * (a + b) for a, b in steps]
        for step, mid, extra in zip(steps, mids, solve(mids), strict=True):
            if isinstance(extra, Modes):
                pts.append((mid, extra))
            else:
                dead.add(step)
        pts.sort(key=lambda p: p[0])
    return track(case, [p[0] for p in pts], [p[1] for p in pts], n_modes=n_modes,
                 mac_min=mac_min, margin=margin)


def _label_stem(b: Branch) -> str:
    k = "" if b.nodal_diameter is None else f" K{b.nodal_diameter}"
    return f"{b.family} {b.order}{k}"


def _own_whirls(k: int | None, labels: Sequence[ModeLabel], whirls: Sequence[str | None]
                ) -> list[str]:
    """The defined whirls of a branch at the speeds where its mode has nodal diameter ``k``.

    Where the tracked mode is labelled with another K (a hand-over, or a
    degenerate cluster of several K) its whirl is that K's, not the branch's.
    """
    return [w for lab, w in zip(labels, whirls, strict=True) if w and lab.nodal_diameter == k]


def _held_whirl(k: int | None, n_blades: int, own: Sequence[str]) -> str | None:
    """The whirl held over more speeds than the other; None for a tie or no whirl class."""
    if not has_whirl(k, n_blades):
        return None
    n_prog, n_regr = own.count("progressive"), own.count("regressive")
    if n_prog == n_regr:
        return None
    return "progressive" if n_prog > n_regr else "regressive"


def _repeats(names: Sequence[str]) -> list[list[int]]:
    """Indices of each name given more than once, by first occurrence."""
    where: dict[str, list[int]] = {}
    for i, n in enumerate(names):
        where.setdefault(n, []).append(i)
    return [g for g in where.values() if len(g) > 1]


def branch_names(branches: Sequence[Branch], speeds_hz: np.ndarray, modes: Sequence[Modes]
                 ) -> list[str]:
    """Names of a diagram's branches, unique within it.

    A branch keeps its :attr:`Branch.label_name` where no other branch has the
    same. Branches that share one are told apart, each step only among those
    that still share a name:

    1. a branch whose whirl turns once says so in place of its whirl:
       ``"hub 1 K1 progressive then regressive"`` (a hub whirl mode through
       Omega = its frequency, next to the mode that stays regressive);
    2. each gets its frequency at the first speed where most of them are
       apart (4 significant digits): ``"lag 1 K1 regressive (2.171 Hz at
       n=0.5 Hz)"``;
    3. those equal at every speed (exact degeneracy) are numbered in diagram
       order: ``"flap 1 K2 #1"``, ``"flap 1 K2 #2"``.

    Parameters
    ----------
    branches : sequence of Branch
        The branches, ``whirls`` and ``frequency_hz`` on ``speeds_hz``.
    speeds_hz : numpy.ndarray
        Rotor speeds [Hz] of the diagram.
    modes : sequence of Modes
        The modes at each speed (for the nodal diameter along each branch).

    Returns
    -------
    list of str
        One name per branch, in the order given.
    """
    names = [b.label_name for b in branches]
    for group in _repeats(names):
        for i in group:
            b = branches[i]
            labels = [modes[s].labels[int(j)] for s, j in enumerate(b.indices)]
            own = _own_whirls(b.nodal_diameter, labels, b.whirls)
            runs = [w for j, w in enumerate(own) if j == 0 or w != own[j - 1]]
            if len(runs) == 2 and has_whirl(b.nodal_diameter, modes[0].n_blades):
                names[i] = f"{_label_stem(b)} {runs[0]} then {runs[1]}"
    for group in _repeats(names):
        text = [[f"{f:.4g}" for f in branches[i].frequency_hz] for i in group]
        apart = [len({t[s] for t in text}) for s in range(len(speeds_hz))]
        s = int(np.argmax(apart))
        if apart[s] > 1:
            for t, i in zip(text, group, strict=True):
                names[i] += f" ({t[s]} Hz at n={float(speeds_hz[s]):g} Hz)"
    for group in _repeats(names):
        for rank, i in enumerate(group, start=1):
            names[i] += f" #{rank}"
    return names
