"""Time histories of a simulated or replayed run: hub motion and blade lag."""

from __future__ import annotations

from typing import Any

import numpy as np

from rotorsim.plotting.modes import axes as _new_axes

__all__ = ["plot_time"]


def _two_axes(ax: Any) -> tuple[Any, list[Any]]:
    if ax is None:
        fig, _ = _new_axes(None, figsize=(9, 6))
        fig.clear()
        pair = list(fig.subplots(2, 1, sharex=True))
        return fig, pair
    if isinstance(ax, (list, tuple, np.ndarray)):
        pair = list(np.ravel(ax))
        return pair[0].figure, pair
    return ax.figure, [ax]


def _fitted(result: Any) -> tuple[np.ndarray, str, str, float]:
    """The top panel's magnitude [m], legend, axis label and floor: what the fit is of.

    The hub's in-plane displacement; for a replay fitted on a blade
    (``fit_signal`` ``"blade{K}/tip_lag"``, no hub motion) the magnitude the
    fit took (:attr:`rotorsim.sim.replay.ReplayResult.fit_amplitude`). The
    floor (a fraction of the largest value) keeps the magnitude's zeros,
    where the lag swings through, from stretching the log scale.
    """
    signal = getattr(result, "fit_signal", "hub") or ""
    if signal.endswith("/tip_lag"):
        k = signal.split("/")[0].removeprefix("blade")
        return (result.fit_amplitude, f"blade {k} |tip lag - before|",
                f"blade {k} tip lag [mm]", 1e-3)
    return (np.hypot(result.hub[:, 0], result.hub[:, 1]), "hub |(x, y)|",
            "hub displacement [mm]", 1e-6)


def plot_time(result: Any, ax: Any = None) -> tuple[Any, Any]:
    """Hub displacement (log scale, with the fitted envelope) and blade tip lag vs time.

    A rotor whose hub does not move shows the fitted blade's lag magnitude on top.

    Parameters
    ----------
    result : ReplayResult or SimResult
        Anything with ``time`` [s], ``hub`` (n, 3) [m], ``tip`` (n, blades, 3)
        [m] and ``perturb_time_s`` [s]; a ``fit`` (:class:`GrowthFit`) is drawn
        when present.
    ax : matplotlib axes, or a pair of them, optional
        Where to draw: a pair gets hub motion and blade lag, a single axes
        only the hub motion; default a new figure with two rows.

    Returns
    -------
    (figure, list of axes)
    """
    fig, axs = _two_axes(ax)
    t = np.asarray(result.time)
    r, label, ylabel, floor = _fitted(result)
    a = axs[0]
    pos = r > 0
    a.semilogy(t[pos], 1e3 * r[pos], lw=0.8, color="tab:blue", label=label)
    a.axvline(result.perturb_time_s, color="grey", ls=":", lw=1, label="perturbation")
    fit = getattr(result, "fit", None)
    if fit is not None and np.isfinite(fit.rate_per_s):
        t0, t1 = fit.window_s
        a.axvspan(t0, t1, color="tab:orange", alpha=0.08)
        tt = np.linspace(result.perturb_time_s, t1, 200)
        a.semilogy(tt, 1e3 * fit.envelope(tt), "--", color="tab:orange", lw=1.2,
                   label=f"envelope, growth {fit.rate_per_s:.4g} 1/s")
        a.plot(fit.peak_times, 1e3 * fit.peak_amplitudes, "o", ms=3, color="tab:orange")
    after = r[(t >= result.perturb_time_s) & pos]
    if after.size:  # before the perturbation r is round-off (~1e-15 m): keep it off-scale
        a.set_ylim(bottom=1e3 * 0.3 * max(after.min(), floor * after.max()))
    a.set_ylabel(ylabel)
    a.set_title(f"{getattr(getattr(result, 'rotor', None), 'name', getattr(result, 'case', ''))}"
                f" at n = {result.speed_hz:g} Hz ({getattr(result, 'status', '')})")
    a.legend(fontsize="small", loc="lower right")
    a.grid(True, which="both", alpha=0.3)
    if len(axs) > 1:
        b = axs[1]
        lag = np.asarray(result.tip)[:, :, 1]
        for k in range(lag.shape[1]):
            b.plot(t, 1e3 * lag[:, k], lw=0.8, label=f"blade {k}")
        b.axvline(result.perturb_time_s, color="grey", ls=":", lw=1)
        b.set_ylabel("tip lag deflection [mm]")
        b.legend(fontsize="small", ncol=min(lag.shape[1], 6), loc="upper left")
        b.grid(True, alpha=0.3)
    axs[-1].set_xlabel("time [s]")
    return fig, axs
