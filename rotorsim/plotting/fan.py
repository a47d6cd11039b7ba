"""Fan (Campbell) diagram plots."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from rotorsim.common.eigsolve import GROWTH_THRESHOLD
from rotorsim.plotting.modes import FAMILY_COLOURS, axes, family_colour

__all__ = ["UNSTABLE_GROWTH", "ambiguous_stretches", "branch_style", "plot_fan", "plot_shares"]

UNSTABLE_GROWTH = GROWTH_THRESHOLD  # 1/s: what the analyses count as unstable

_PER_REV = {"color": "0.75", "lw": 0.8, "ls": "--"}
_UNSTABLE = {"color": "red", "lw": 3.0, "alpha": 0.45, "marker": "o", "ms": 3}
_AMBIGUOUS = {"ls": "none", "marker": "o", "ms": 6, "mfc": "none", "mec": "k", "mew": 0.8}
_GROWTH_MARKERS = ("o", "s", "^", "v", "D", "P", "X", "<", ">")
# Share curves whose largest value stays below this are left out (noise).
_MIN_SHARE = 1e-3


def branch_style(branch: Any) -> str:
    """Line style of a branch: dotted for progressive whirl, solid otherwise."""
    return ":" if branch.whirl == "progressive" else "-"


def ambiguous_stretches(ambiguous: np.ndarray, speeds_hz: np.ndarray,
                        gap_hz: float | None = None) -> list[np.ndarray]:
    """Index runs of ambiguous tracking steps, close ones merged.

    Refinement inserts speeds between grid points, so one unresolved
    crossing flags several nearby speeds; drawn one marker each they blot
    out the crossing. A stretch gets one marker instead.

    Parameters
    ----------
    ambiguous : numpy.ndarray
        bool per speed (``Branch.ambiguous``).
    speeds_hz : numpy.ndarray
        The diagram's speeds [Hz], ascending.
    gap_hz : float, optional
        Flagged speeds at most this far apart [Hz] belong to one stretch
        (default: the largest speed step of the diagram).

    Returns
    -------
    list of numpy.ndarray
        Speed indices of each stretch, in ascending order.
    """
    idx = np.flatnonzero(np.asarray(ambiguous, dtype=bool))
    if idx.size == 0:
        return []
    s = np.asarray(speeds_hz, dtype=float)
    if gap_hz is None:
        gap_hz = float(np.max(np.diff(s))) if s.size > 1 else 0.0
    cuts = np.flatnonzero(np.diff(s[idx]) > gap_hz + 1e-12) + 1
    return list(np.split(idx, cuts))


def _spread(y: np.ndarray, d: float, lo: float, hi: float) -> np.ndarray:
    """Label heights at least ``d`` apart, as close to ``y`` as fits in [lo, hi]."""
    order = np.argsort(y, kind="stable")
    out = np.clip(np.asarray(y, dtype=float)[order], lo, hi)
    for j in range(1, out.size):
        out[j] = max(out[j], out[j - 1] + d)
    if out.size and out[-1] > hi:
        out[-1] = hi
        for j in range(out.size - 2, -1, -1):
            out[j] = min(out[j], out[j + 1] - d)
    res = np.empty_like(out)
    res[order] = out
    return res


def _label_branches(ax: Any, s: np.ndarray, branches: Sequence[Any], top: float) -> None:
    """Branch names in the right margin, level with each line's end."""
    if not branches:
        return
    fig = ax.figure
    height_pt = ax.get_position().height * fig.get_figheight() * 72.0
    fontsize = 7.0
    d = 1.5 * fontsize / max(height_pt, 1.0) * top  # one text line in data units
    ends = np.array([float(b.frequency_hz[-1]) for b in branches])
    ys = _spread(np.minimum(ends, top), d, 0.5 * d, top)
    for i, (b, end, y) in enumerate(zip(branches, ends, ys, strict=True)):
        clipped = end > top
        ax.annotate(("\u2191 " if clipped else "") + b.name,
                    xy=(s[-1], min(end, top)), xycoords="data",
                    xytext=(1.015, y), textcoords=ax.get_yaxis_transform(),
                    fontsize=fontsize, va="center", ha="left",
                    color=family_colour(b.family), gid=f"branch-label {i}",
                    annotation_clip=False,
                    arrowprops={"arrowstyle": "-", "color": family_colour(b.family),
                                "lw": 0.5, "shrinkA": 0, "shrinkB": 0})


def _per_rev_lines(ax: Any, s: np.ndarray, n_rev: int, top: float) -> None:
    for k in range(1, n_rev + 1):
        ax.plot(s, k * s, zorder=0, gid="per-rev", **_PER_REV)
        # Name the line where it leaves the plot: at the right edge, or at the top.
        x, y = (s[-1], k * s[-1]) if k * s[-1] < top else (top / k, top)
        ax.annotate(f"{k}/rev", (x, y), xytext=(-2, -2), textcoords="offset points",
                    ha="right", va="top", fontsize=7, color="0.45")


def _frequency_legend(ax: Any, branches: Sequence[Any], *, unstable: bool,
                      ambiguous: bool) -> None:
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch

    families = list(dict.fromkeys(b.family for b in branches))
    ordered = [f for f in FAMILY_COLOURS if f in families] + \
        [f for f in families if f not in FAMILY_COLOURS]
    handles: list[Any] = [Patch(facecolor=family_colour(f), label=f) for f in ordered]
    styles = {branch_style(b) for b in branches}
    if "-" in styles:
        handles.append(Line2D([], [], color="k", ls="-", lw=1.2,
                              label="regressive, or no single whirl"))
    if ":" in styles:
        handles.append(Line2D([], [], color="k", ls=":", lw=1.2, label="progressive whirl"))
    handles.append(Line2D([], [], label="k/rev: k x rotor speed", **_PER_REV))
    if unstable:
        handles.append(Line2D([], [], label=f"unstable (growth > {UNSTABLE_GROWTH:g} 1/s)",
                              **_UNSTABLE))
    if ambiguous:
        handles.append(Line2D([], [], label="ambiguous tracking", **_AMBIGUOUS))
    ax.legend(handles=handles, fontsize="small", loc="upper left", framealpha=0.9)


def _growth_panel(ax: Any, s: np.ndarray, branches: Sequence[Any]) -> None:
    """Growth rates: branches that grow or decay named, the neutral rest in grey."""
    from matplotlib.lines import Line2D

    named = 0
    neutral = False
    for i, b in enumerate(branches):
        g = b.growth_rate_per_s
        if float(np.max(np.abs(g))) > UNSTABLE_GROWTH:
            # Markers spaced along the curve (refined speeds cluster), staggered
            # per branch: mirror-image growth curves stay told apart.
            ax.plot(s, g, color=family_colour(b.family), lw=1.0, ls=branch_style(b),
                    marker=_GROWTH_MARKERS[named % len(_GROWTH_MARKERS)], ms=3.5,
                    markevery=(0.03 * (named % 3), 0.1), label=b.name, gid=f"growth {i}")
            named += 1
        else:
            neutral = True
            ax.plot(s, g, color="0.7", lw=0.8, gid=f"growth {i}")
    handles, _ = ax.get_legend_handles_labels()
    if neutral:
        handles.append(Line2D([], [], color="0.7", lw=0.8,
                              label=f"others: |growth| <= {UNSTABLE_GROWTH:g} 1/s"))
    ax.legend(handles=handles, fontsize="x-small", loc="upper left", ncol=2, framealpha=0.9)


def plot_fan(fan: Any, ax: Any = None, *, per_rev: int | None = None,
             fmax: float | None = None) -> tuple[Any, Any]:
    """Frequency against rotor speed, with n/rev lines and unstable stretches.

    Two panels: frequencies (rotating frame) and growth rates. Colour gives
    a branch's family, line style its whirl; every branch is named at its
    end. Unstable stretches are overlaid in red, ambiguous tracking
    stretches get one small open circle each. The growth panel names the
    branches that grow or decay and draws the neutral ones in grey.

    Parameters
    ----------
    fan : FanDiagram
    ax : sequence of two matplotlib axes, optional
    per_rev : int, optional
        Draw the 1/rev ... per_rev/rev lines (default: blade count, at least 1).
    fmax : float, optional
        Upper frequency limit [Hz].

    Returns
    -------
    (figure, (frequency axes, growth axes))
    """
    if ax is None:
        fig, (ax_f, ax_g) = axes(None, nrows=2, sharex=True, figsize=(10, 8.5),
                                 gridspec_kw={"height_ratios": [3, 1.2]})
        # Room on the right for the branch names.
        fig.subplots_adjust(left=0.08, right=0.80, top=0.95, bottom=0.07, hspace=0.08)
    else:
        ax_f, ax_g = ax
        fig = ax_f.figure
    s = np.asarray(fan.speeds_hz, dtype=float)
    top = fmax or max(float(np.max(b.frequency_hz)) for b in fan.branches) * 1.05
    n_rev = per_rev or max(1, fan.n_blades)
    _per_rev_lines(ax_f, s, n_rev, top)
    any_unstable = any_ambiguous = False
    for i, b in enumerate(fan.branches):
        c = family_colour(b.family)
        f = b.frequency_hz
        ax_f.plot(s, f, color=c, lw=1.2, ls=branch_style(b), gid=f"branch {i}")
        unstable = b.growth_rate_per_s > UNSTABLE_GROWTH
        if unstable.any():
            any_unstable = True
            ax_f.plot(s, np.where(unstable, f, np.nan), gid="unstable", **_UNSTABLE)
        for run in ambiguous_stretches(b.ambiguous, s):
            any_ambiguous = True
            j = int(run[run.size // 2])
            ax_f.plot([s[j]], [f[j]], gid="ambiguous", clip_on=False, zorder=3, **_AMBIGUOUS)
    ax_f.set_ylim(0, top)
    ax_f.set_ylabel("frequency [Hz] (rotating frame)")
    ax_f.set_title(f"{fan.case}: fan diagram")
    _frequency_legend(ax_f, fan.branches, unstable=any_unstable, ambiguous=any_ambiguous)
    _label_branches(ax_f, s, fan.branches, top)
    ax_g.axhline(0, color="k", lw=0.6)
    _growth_panel(ax_g, s, fan.branches)
    ax_g.set_xlabel("rotor speed n [Hz]")
    ax_g.set_ylabel("growth rate [1/s]")
    ax_f.grid(alpha=0.3)
    ax_g.grid(alpha=0.3)
    return fig, (ax_f, ax_g)


def _kind_colour(kind: str) -> str:
    return family_colour("elongation" if kind == "axial" else kind)


def plot_shares(fan: Any, branch: int, ax: Any = None, *,
                resonances: Sequence[Any] = ()) -> tuple[Any, Any]:
    """Strain-energy shares of one branch against speed (the paper's Figs. 6-8).

    Every speed of the diagram is a point of the curves, refined ones
    included. Resonances found by :func:`rotorsim.analysis.fan.fan_resonances`
    are refined by extra solves *between* diagram speeds; those of this
    branch are drawn as stars at their refined speed and share, so the peak
    a report quotes is on the plot.

    Parameters
    ----------
    fan : FanDiagram
        The diagram.
    branch : int
        Index of the branch in ``fan.branches``.
    ax : matplotlib axes, optional
        A new figure if None.
    resonances : sequence of Resonance
        Resonances to mark; those whose ``branch`` is not this branch's
        name are ignored.

    Returns
    -------
    (figure, axes)
    """
    fig, ax = axes(ax, figsize=(8, 4))
    b = fan.branches[branch]
    mine = [r for r in resonances if r.branch == b.name]
    coupled = {r.coupled_kind for r in mine}
    hidden = []
    for kind, v in fan.shares(branch).items():
        if np.max(v) > _MIN_SHARE or kind in coupled:
            ax.plot(fan.speeds_hz, v, label=kind, color=_kind_colour(kind), marker=".",
                    ms=3, gid=f"share {kind}")
        else:
            hidden.append(kind)
    for r in mine:
        ax.plot([r.speed_hz], [r.share], ls="none", marker="*", ms=11, mec="k", mew=0.6,
                color=_kind_colour(r.coupled_kind), gid="resonance",
                label=f"{r.kind} with {r.partner}: {r.coupled_kind} share {r.share:.2f} "
                      f"at n = {r.speed_hz:.3f} Hz (refined)")
    ax.set_yscale("log")
    ax.set_ylim(1e-6, 1.5)
    ax.set_xlabel(f"rotor speed n [Hz] (points: the {len(fan.speeds_hz)} diagram speeds)")
    ax.set_ylabel("strain-energy share [-]")
    ax.set_title(f"{fan.case}: components of {b.name}")
    note = f"not shown (share <= {_MIN_SHARE:g}): {', '.join(hidden)}" if hidden else None
    ax.legend(fontsize="small", loc="best", title=note, title_fontsize="x-small")
    ax.grid(alpha=0.3, which="both")
    return fig, ax
