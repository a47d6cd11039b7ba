"""Mode-shape figures: span-wise diagrams (like the paper's GYRBLAD ones) and 3-D snapshots."""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from rotorsim.analysis.shapes import (
    COMPONENTS,
    SpanShape,
    blade_points,
    default_scale,
    mode_qpos,
    spanwise_shapes,
)
from rotorsim.plotting.modes import axes

__all__ = ["plot_mode_3d", "plot_mode_shape", "plot_shapes", "shape_title"]

_YLABELS = {"u": "u (axial) [m]", "v": "v (lag) [m]", "w": "w (flap) [m]",
            "alpha": "alpha (torsion) [rad]"}


def _blade_colour(k: int) -> str:
    return f"C{k % 10}"


def shape_title(shape: SpanShape) -> str:
    """Title of a mode: number, label, frequency [Hz] and, if any, damping ratio."""
    title = f"mode {shape.mode + 1}: {shape.label}, {shape.frequency_hz:.4g} Hz"
    if abs(shape.damping_ratio) > 1e-6:
        title += f", zeta = {shape.damping_ratio:.3g}"
    return title + f" (n = {shape.speed_hz:g} Hz, {shape.method})"


def plot_shapes(shape: SpanShape, ax: Any = None) -> tuple[Any, Any]:
    """Span-wise diagram of one mode: u, v, w, alpha against span.

    Real parts solid, imaginary parts dashed, one colour per blade.

    Parameters
    ----------
    shape : SpanShape
        From :func:`rotorsim.analysis.shapes.spanwise_shapes`.
    ax : sequence of 4 matplotlib axes, optional
        Axes for u, v, w, alpha (in that order); a new 2 x 2 figure if None.

    Returns
    -------
    (figure, numpy.ndarray of axes)
        The figure and the four axes (flat, order u, v, w, alpha).
    """
    own = ax is None
    if own:
        fig, grid = axes(None, nrows=2, ncols=2, figsize=(10, 7.5), sharex=True)
        panels = np.asarray(grid).ravel()
    else:
        panels = np.asarray(ax, dtype=object).ravel()
        if panels.size != 4:
            raise ValueError(f"plot_shapes needs 4 axes, got {panels.size}")
        fig = panels[0].figure
    handles = []
    for a, name in zip(panels, COMPONENTS, strict=True):
        vals = shape.component(name)
        for k in range(shape.n_blades):
            colour = _blade_colour(k)
            (line,) = a.plot(shape.x, vals[k].real, "-", color=colour, marker=".",
                             markersize=3, label=f"blade {k}")
            a.plot(shape.x, vals[k].imag, "--", color=colour)
            if name == "u":
                handles.append(line)
        a.axhline(0.0, color="0.7", linewidth=0.6)
        a.set_ylabel(_YLABELS[name])
        a.grid(True, linewidth=0.3)
    for a in panels[2:]:
        a.set_xlabel("span x from root [m]")
    from matplotlib.lines import Line2D

    handles += [Line2D([], [], color="k", linestyle="-", label="real part"),
                Line2D([], [], color="k", linestyle="--", label="imaginary part")]
    hub = "with hub motion" if shape.hub_included else "relative to blade root"
    fig.suptitle(f"{shape_title(shape)}\n{hub}", fontsize="medium")
    fig.legend(handles=handles, loc="lower center", ncol=min(len(handles), 8),
               fontsize="small", frameon=False)
    if own:
        fig.tight_layout(rect=(0.0, 0.05, 1.0, 1.0))
    return fig, panels


def plot_mode_shape(rotor: Any, modes: Any, i: int, ax: Any = None, *,
                    hub: bool = True) -> tuple[Any, Any]:
    """:func:`plot_shapes` of mode ``i``: the ``Modes.plot_shape`` convenience.

    Parameters
    ----------
    rotor : RotorSpec
        The rotor the modes belong to.
    modes : Modes
        MBS or FE modes.
    i : int
        Mode index (0 = lowest).
    ax : sequence of 4 matplotlib axes, optional
        See :func:`plot_shapes`.
    hub : bool
        Include the hub's rigid motion.

    Returns
    -------
    (figure, numpy.ndarray of axes)
    """
    return plot_shapes(spanwise_shapes(rotor, modes, i, hub=hub), ax=ax)


def _draw_rotor(ax: Any, geo: dict[str, np.ndarray], chord: float, *, grey: bool) -> None:
    pts, chords, hub = geo["points"], geo["chord"], geo["hub"]
    style: dict[str, Any] = {"color": "0.75", "linewidth": 1.0} if grey else {"linewidth": 1.8}
    ax.plot(*hub.T, color="0.6" if grey else "0.3", linewidth=2.0)
    for k in range(pts.shape[0]):
        colour = style.get("color", _blade_colour(k))
        p = pts[k]
        ax.plot([hub[1, 0], p[0, 0]], [hub[1, 1], p[0, 1]], [hub[1, 2], p[0, 2]],
                color=colour, linewidth=1.0)
        kw = {k_: v for k_, v in style.items() if k_ != "color"}
        ax.plot(p[:, 0], p[:, 1], p[:, 2], color=colour, marker="o" if not grey else None,
                markersize=2.5, label=None if grey else f"blade {k}", **kw)
        # chord ticks at the root and each body origin show the torsion
        c0 = p[:-1] - 0.5 * chord * chords[k]
        c1 = p[:-1] + 0.5 * chord * chords[k]
        for a, b in zip(c0, c1, strict=True):
            ax.plot([a[0], b[0]], [a[1], b[1]], [a[2], b[2]], color=colour, linewidth=0.8)


def plot_mode_3d(rotor: Any, model: Any, eq_qpos: Any, modes: Any, i: int,
                 phase: float = 0.0, scale: float | None = None,
                 ax: Any = None) -> tuple[Any, Any]:
    """3-D snapshot of MBS mode ``i``: the deformed rotor over the undeformed one in grey.

    The deformed geometry is exact MuJoCo kinematics (``mj_kinematics``) at
    ``qpos = eq + scale * Re(shape * exp(i phase))``; lines join each
    blade's root, segment body origins (joint stations) and tip, with chord
    ticks (body y axes, drawn at least 6 % of the radius long) at the root
    and each body to show torsion.

    Parameters
    ----------
    rotor : RotorSpec
        The rotor ``model`` was built from.
    model : mujoco.MjModel
        The model of the modes.
    eq_qpos : numpy.ndarray or Equilibrium or None
        Equilibrium joint positions [m, rad]; None for ``model.qpos0``.
    modes : Modes
        MBS modes (joint coordinates of ``model``).
    i : int
        Mode index (0 = lowest).
    phase : float
        Phase of the snapshot [rad].
    scale : float, optional
        Amplitude factor [-]; default :func:`~rotorsim.analysis.shapes.default_scale`
        (largest displacement 10 % of the blade length).
    ax : matplotlib 3-D axes, optional
        Axes with ``projection="3d"``; a new figure if None.

    Returns
    -------
    (figure, axes)
    """
    if scale is None:
        scale = default_scale(rotor, modes, i)
    base = mode_qpos(model, eq_qpos, modes, i, scale=0.0)
    q = mode_qpos(model, eq_qpos, modes, i, scale=scale, phase=phase)
    fig, ax = axes(ax, figsize=(8, 7), subplot_kw={"projection": "3d"})
    radius = rotor.blade.root_offset + rotor.blade.length
    # chord ticks drawn at least 6 % of the radius long, so torsion shows
    chord = max(rotor.blade.section.chord, 0.06 * radius)
    geo0 = blade_points(model, rotor, base)
    geo = blade_points(model, rotor, q)
    _draw_rotor(ax, geo0, chord, grey=True)
    _draw_rotor(ax, geo, chord, grey=False)
    everything = np.vstack([geo["points"].reshape(-1, 3), geo0["points"].reshape(-1, 3),
                            geo["hub"], geo0["hub"]])
    lo = everything.min(axis=0) - 0.05 * radius
    hi = everything.max(axis=0) + 0.05 * radius
    mid_z = 0.5 * (lo[2] + hi[2])
    lo[2], hi[2] = min(lo[2], mid_z - 0.1 * radius), max(hi[2], mid_z + 0.1 * radius)
    ax.set_xlim(lo[0], hi[0])
    ax.set_ylim(lo[1], hi[1])
    ax.set_zlim(lo[2], hi[2])
    ax.set_box_aspect(tuple(np.maximum(hi - lo, 1e-3 * radius)))  # equal scales
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_zlabel("z [m]")
    shape = spanwise_shapes(rotor, modes, i)
    deg = math.degrees(phase)
    ax.set_title(f"{shape_title(shape)}\nscale {scale:.3g}, phase {deg:.0f} deg",
                 fontsize="medium")
    ax.legend(fontsize="small", loc="upper left")
    return fig, ax
