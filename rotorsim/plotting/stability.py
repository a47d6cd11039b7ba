"""Stability plots."""

from __future__ import annotations

from typing import Any

from rotorsim.plotting.modes import axes


def plot_stability(result: Any, ax: Any = None) -> tuple[Any, Any]:
    """Largest growth rate against rotor speed, band edges marked."""
    fig, ax = axes(ax, figsize=(8, 4))
    ax.plot(result.scan_hz, result.scan_growth, "o-", ms=3)
    ax.axhline(0, color="k", lw=0.6)
    for x, name in ((result.onset_hz, "onset"), (result.band_end_hz, "band end")):
        if x is not None:
            ax.axvline(x, color="red", ls="--", lw=0.8)
            ax.annotate(f"{name} {x:.3f} Hz", (x, 0), rotation=90, fontsize=8, va="bottom")
    ax.set_xlabel("rotor speed n [Hz]")
    ax.set_ylabel("largest growth rate [1/s]")
    ax.set_title(f"{result.case}: stability")
    ax.grid(alpha=0.3)
    return fig, ax
