"""Plots of one speed's modes."""

from __future__ import annotations

from typing import Any

FAMILY_COLOURS = {"flap": "tab:blue", "lag": "tab:orange", "torsion": "tab:green",
                  "elongation": "tab:red", "hub": "tab:purple"}


def axes(ax: Any = None, **fig_kw: Any) -> tuple[Any, Any]:
    """The given axes and its figure, or a new figure with one axes."""
    if ax is not None:
        return ax.figure, ax
    import matplotlib

    if matplotlib.get_backend().lower() not in ("agg", "pdf", "svg") and not _has_display():
        matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(**fig_kw)
    return fig, ax


def _has_display() -> bool:
    import os

    return bool(os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY"))


def plot_modes(result: Any, ax: Any = None) -> tuple[Any, Any]:
    """Frequency of each mode as a bar, coloured by family.

    Returns
    -------
    (figure, axes)
    """
    fig, ax = axes(ax, figsize=(8, 4))
    f = result.frequencies_hz
    colours = [FAMILY_COLOURS.get(lab.family, "grey") for lab in result.labels]
    ax.bar(range(1, len(f) + 1), f, color=colours)
    ax.set_xlabel("mode")
    ax.set_ylabel("frequency [Hz] (rotating frame)")
    ax.set_title(f"modes at n = {result.speed_hz:g} Hz")
    for fam, c in FAMILY_COLOURS.items():
        ax.bar([], [], color=c, label=fam)
    ax.legend(fontsize="small")
    return fig, ax
