"""Fan (Campbell) diagram plots."""

from __future__ import annotations

from typing import Any

import numpy as np

from rotorsim.plotting.modes import FAMILY_COLOURS, axes

UNSTABLE_GROWTH = 1e-4  # 1/s, above the FD noise of neutral modes


def plot_fan(fan: Any, ax: Any = None, *, per_rev: int | None = None,
             fmax: float | None = None) -> tuple[Any, Any]:
    """Frequency against rotor speed, with n/rev lines and unstable stretches.

    Two panels: frequencies (rotating frame) and growth rates. Ambiguous
    tracking steps are drawn as open circles.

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
        fig, (ax_f, ax_g) = axes(None, nrows=2, sharex=True, figsize=(9, 8),
                                 gridspec_kw={"height_ratios": [3, 1]})
    else:
        ax_f, ax_g = ax
        fig = ax_f.figure
    s = fan.speeds_hz
    top = fmax or max(float(np.max(b.frequency_hz)) for b in fan.branches) * 1.05
    n_rev = per_rev or max(1, fan.n_blades)
    for k in range(1, n_rev + 1):
        ax_f.plot(s, k * s, color="0.75", lw=0.8, ls="--", zorder=0)
        if k * s[-1] < top:
            ax_f.annotate(f"{k}/rev", (s[-1], k * s[-1]), fontsize=7, color="0.5")
    seen: set[str] = set()
    for b in fan.branches:
        c = FAMILY_COLOURS.get(b.family, "grey")
        lab = b.family if b.family not in seen else None
        seen.add(b.family)
        ls = ":" if b.whirl == "progressive" else "-"
        ax_f.plot(s, b.frequency_hz, color=c, lw=1.2, ls=ls, label=lab)
        unstable = b.growth_rate_per_s > UNSTABLE_GROWTH
        if unstable.any():
            ax_f.plot(s[unstable], b.frequency_hz[unstable], "o", color="red", ms=3)
        if b.ambiguous.any():
            ax_f.plot(s[b.ambiguous], b.frequency_hz[b.ambiguous], "o", mfc="none",
                      mec="k", ms=5)
        ax_g.plot(s, b.growth_rate_per_s, color=c, lw=1.0, ls=ls)
    ax_f.set_ylim(0, top)
    ax_f.set_ylabel("frequency [Hz] (rotating frame)")
    ax_f.set_title(f"{fan.case}: fan diagram (red: unstable, open: ambiguous tracking)")
    ax_f.legend(fontsize="small", loc="upper left")
    ax_g.axhline(0, color="k", lw=0.6)
    ax_g.set_xlabel("rotor speed n [Hz]")
    ax_g.set_ylabel("growth rate [1/s]")
    ax_f.grid(alpha=0.3)
    ax_g.grid(alpha=0.3)
    return fig, (ax_f, ax_g)


def plot_shares(fan: Any, branch: int, ax: Any = None) -> tuple[Any, Any]:
    """Strain-energy shares of one branch against speed (the paper's Figs. 6-8)."""
    fig, ax = axes(ax, figsize=(8, 4))
    shares = fan.shares(branch)
    for kind, v in shares.items():
        if np.max(v) > 1e-3:
            ax.plot(fan.speeds_hz, v, label=kind,
                    color=FAMILY_COLOURS.get("elongation" if kind == "axial" else kind, "grey"))
    ax.set_yscale("log")
    ax.set_ylim(1e-6, 1.5)
    ax.set_xlabel("rotor speed n [Hz]")
    ax.set_ylabel("strain-energy share [-]")
    ax.set_title(f"{fan.case}: components of {fan.branches[branch].name}")
    ax.legend(fontsize="small")
    ax.grid(alpha=0.3, which="both")
    return fig, ax
