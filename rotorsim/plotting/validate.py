"""Figures of ``rotorsim validate``: errors per mode, convergence, the fan with its resonances.

Drawn from the results of :mod:`rotorsim.validate.results`; the Markdown and CSV
tables of the report are :mod:`rotorsim.validate.report`'s.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from rotorsim.plotting.modes import axes
from rotorsim.validate.results import EXCEPTED, FE_ATOL_HZ

__all__ = ["plot_convergence", "plot_resonances", "plot_table_errors", "save_plots"]


def plot_table_errors(table: Any) -> tuple[Any, Any]:
    """Errors per row of one checked table (:class:`rotorsim.validate.TableCheck`).

    Top: our FE minus GYRBLAD [1e-4 Hz] with the tolerance band; bottom: MBS
    against SIMPACK and GYRBLAD and the paper's SIMPACK against GYRBLAD [%].
    Excepted rows are drawn open.

    Returns
    -------
    (figure, (fe axes, mbs axes))
    """
    fig, (ax_fe, ax_mbs) = axes(None, nrows=2, sharex=True, figsize=(10, 6))
    idx = np.array([r.index for r in table.rows])
    skip = set(EXCEPTED.get(table.name, {}))

    def series(get: Any) -> np.ndarray:
        return np.array([np.nan if get(r) is None else get(r) for r in table.rows], dtype=float)

    fe = series(lambda r: None if r.fe_error_hz is None else r.fe_error_hz * 1e4)
    held = np.array([i not in skip for i in idx])
    ax_fe.plot(idx[held], fe[held], "o", color="tab:blue", label="our FE - GYRBLAD")
    if (~held).any():
        ax_fe.plot(idx[~held], fe[~held], "o", mfc="none", mec="grey",
                   label="excepted (garbled source)")
    for s in (-1, 1):
        ax_fe.axhline(s * FE_ATOL_HZ * 1e4, color="tab:red", lw=0.8, ls="--")
    ax_fe.set_ylabel("FE - GYRBLAD [1e-4 Hz]")
    ax_fe.set_title(f"{table.name}: {table.case}, n = {table.speed_hz:g} Hz")
    ax_fe.legend(fontsize="small")
    ax_mbs.plot(idx, series(lambda r: r.simpack_vs_gyrblad_pct), "s", mfc="none",
                color="0.4", label="paper SIMPACK vs GYRBLAD")
    ax_mbs.plot(idx, series(lambda r: r.mbs_vs_gyrblad_pct), "x", color="tab:orange",
                label="our MBS vs GYRBLAD")
    ax_mbs.plot(idx, series(lambda r: r.mbs_vs_simpack_pct), "o", color="tab:green", ms=4,
                label="our MBS vs SIMPACK")
    ax_mbs.axhline(0, color="k", lw=0.6)
    ax_mbs.set_xlabel("row of the paper's table")
    ax_mbs.set_ylabel("relative error [%]")
    ax_mbs.legend(fontsize="small")
    for ax in (ax_fe, ax_mbs):
        ax.grid(alpha=0.3)
    return fig, (ax_fe, ax_mbs)


def plot_convergence(cases: Any) -> tuple[Any, Any]:
    """|MBS error| against the continuum [%] over bodies per blade, one panel per case.

    Returns
    -------
    (figure, list of axes)
    """
    from matplotlib.ticker import NullLocator

    cases = list(cases)
    fig, axs = axes(None, ncols=len(cases), figsize=(4.5 * len(cases), 4), squeeze=False)
    axs = list(axs[0])
    for ax, c in zip(axs, cases, strict=True):
        n = np.array(c.bodies, dtype=float)
        err = np.abs(c.error_pct)
        for i, name in enumerate(c.modes):
            ax.loglog(n, err[:, i], "o-", lw=0.8, ms=3, label=name if i < 6 else None)
        top = np.nanmax(err[0])
        ax.loglog(n, top * (n / n[0]) ** -2, "k--", lw=1.2, label="1/N^2")
        ax.xaxis.set_minor_locator(NullLocator())
        ax.set_xticks(n, [str(int(v)) for v in n])
        ax.set_xlabel("bodies per blade N")
        ax.set_title(c.label, fontsize="medium")
        ax.grid(alpha=0.3, which="both")
    axs[0].set_ylabel("|MBS / continuum - 1| [%]")
    axs[0].legend(fontsize="x-small")
    return fig, axs


def plot_resonances(fan: Any, fe: Any, mbs: Any = None, *, fmax: float = 170.0
                    ) -> tuple[Any, Any]:
    """The FE fan diagram with the located resonances marked (FE: circles, MBS: crosses).

    Parameters
    ----------
    fan : FanDiagram
        FE fan of the single blade.
    fe, mbs : sequence of LocatedResonance
        Resonances located on the FE and (optionally) the MBS fan.
    fmax : float
        Upper frequency limit [Hz].

    Returns
    -------
    (figure, (frequency axes, growth axes))
    """
    from rotorsim.plotting.fan import plot_fan

    fig, (ax_f, ax_g) = plot_fan(fan, fmax=fmax)
    for r in fe:
        ax_f.plot(r.speed_hz, r.frequency_hz, "o", mfc="none", mec="k", ms=9)
        ax_f.annotate(f"{r.branch} x {r.partner}\n{r.speed_hz:.3f} Hz",
                      (r.speed_hz, r.frequency_hz), textcoords="offset points",
                      xytext=(4, -18), fontsize=6)
    for r in mbs or ():
        ax_f.plot(r.speed_hz, r.frequency_hz, "x", color="k", ms=7)
    ax_f.set_title(f"{fan.case}: fan diagram; resonances (o FE, x MBS)")
    return fig, (ax_f, ax_g)


def save_plots(report: Any, out: str | Path, *, dpi: int = 110) -> list[Path]:
    """Write the validation figures (one per table, convergence, fan) as PNG; returns paths."""
    import matplotlib.pyplot as plt

    out = Path(out)
    figs = [(f"{t.name}.png", plot_table_errors(t)[0]) for t in report.tables]
    figs.append(("convergence.png", plot_convergence(report.convergence)[0]))
    if report.fan is not None:
        figs.append(("fan_fe.png", plot_resonances(report.fan, report.fe_resonances,
                                                   report.mbs_resonances)[0]))
    paths = []
    for name, fig in figs:
        fig.savefig(out / name, dpi=dpi, bbox_inches="tight")
        plt.close(fig)
        paths.append(out / name)
    return paths
