"""Plots of one speed's modes."""

from __future__ import annotations

from typing import Any

FAMILY_COLOURS = {"flap": "tab:blue", "lag": "tab:orange", "torsion": "tab:green",
                  "elongation": "tab:red", "hub": "tab:purple"}
OTHER_COLOUR = "grey"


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


def family_colour(family: str) -> str:
    """Colour of a mode family in every figure (grey for families without one)."""
    return FAMILY_COLOURS.get(family, OTHER_COLOUR)


def plot_modes(result: Any, ax: Any = None) -> tuple[Any, Any]:
    """Frequency of each mode as a bar, coloured by family.

    The legend lists the families present, each with its bars' colour.

    Parameters
    ----------
    result : Modes
        Modes of one speed (``frequencies_hz``, ``labels``, ``speed_hz``).
    ax : matplotlib axes, optional
        A new figure if None.

    Returns
    -------
    (figure, axes)
    """
    from matplotlib.patches import Patch
    from matplotlib.ticker import MaxNLocator

    fig, ax = axes(ax, figsize=(8, 4))
    f = result.frequencies_hz
    families = [lab.family for lab in result.labels]
    ax.bar(range(1, len(f) + 1), f, color=[family_colour(fam) for fam in families])
    ax.xaxis.set_major_locator(MaxNLocator(integer=True))
    ax.set_xlabel("mode")
    ax.set_ylabel("frequency [Hz] (rotating frame)")
    ax.set_title(f"modes at n = {result.speed_hz:g} Hz")
    # Proxy patches: an empty bar() has no patch to take a colour from, so
    # its legend entry fell back to the default blue for every family.
    present = [fam for fam in FAMILY_COLOURS if fam in families]
    present += sorted(set(families) - set(FAMILY_COLOURS))
    ax.legend(handles=[Patch(facecolor=family_colour(fam), label=fam) for fam in present],
              fontsize="small")
    return fig, ax
