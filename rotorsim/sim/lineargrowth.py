"""Linear growth rate of exactly the model a simulation integrates, at its speed.

:func:`linear_growth` linearises the compiled model about its spun-up
equilibrium at the target speed (:func:`rotorsim.analysis.equilibrium.equilibrium`,
:func:`rotorsim.analysis.linearise.linearise`) and takes the rightmost
eigenvalue of the whole spectrum (:func:`rotorsim.analysis.stability.least_stable`);
a rotor on a fixed-frame support is periodic in MuJoCo's coordinates and
gets the analysis :mod:`rotorsim.analysis.periodic` measures for it
(rotating, multiblade or Floquet). :func:`rotorsim.sim.simulate` writes it
into the log's metadata (``linear_*`` keys, ``docs/log-format.md``) so that
a replayed growth rate can be compared with the linear one of the same
model. When the analysis fails (e.g. the equilibrium does not converge)
there is no number: the status says ``failed`` and the note why.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import mujoco

from rotorsim.errors import AnalysisError

__all__ = ["LINEAR_STATUSES", "LinearGrowth", "linear_growth"]

#: ``ok``: computed; ``failed``: the analysis could not be sure (no number);
#: ``skipped``: not asked for; ``absent``: a log written before these keys existed.
LINEAR_STATUSES: tuple[str, ...] = ("ok", "failed", "skipped", "absent")


@dataclass(frozen=True)
class LinearGrowth:
    """The least stable linear mode of a simulated model at its target speed.

    Attributes
    ----------
    status : str
        One of :data:`LINEAR_STATUSES`.
    rate_per_s : float or None
        Largest growth rate Re(lambda) [1/s] (None unless ``status`` is ``ok``).
    frequency_hz : float or None
        Its frequency Im(lambda) / 2 pi [Hz] in the analysis's frame (the
        rotating frame without a support; Floquet: the principal value).
    analysis : str
        ``rotating``, ``multiblade`` or ``floquet`` ("" when not computed).
    speed_hz : float
        Speed of the analysis [Hz].
    note : str
        Why there is no number, or what the number is; one line.
    """

    status: str
    rate_per_s: float | None
    frequency_hz: float | None
    analysis: str
    speed_hz: float
    note: str

    @property
    def ok(self) -> bool:
        """Whether there is a number."""
        return self.status == "ok" and self.rate_per_s is not None

    def metadata(self) -> dict[str, str]:
        """The log's ``linear_*`` metadata keys (all text).

        ``linear_growth_per_s`` holds the number (``repr``), or, without one,
        ``"<status>: <note>"`` -- never a number the analysis is unsure of.
        """
        value = repr(self.rate_per_s) if self.ok else f"{self.status}: {self.note}"
        return {"linear_growth_per_s": value, "linear_growth_status": self.status,
                "linear_frequency_hz": "" if self.frequency_hz is None
                else repr(self.frequency_hz),
                "linear_analysis": self.analysis, "linear_speed_hz": repr(self.speed_hz),
                "linear_note": self.note}

    @classmethod
    def from_metadata(cls, run: dict[str, str]) -> LinearGrowth:
        """Read the ``linear_*`` keys of a log's ``run`` metadata (``absent`` if none)."""
        speed = _float(run.get("linear_speed_hz", run.get("speed_hz", "nan")))
        if "linear_growth_status" not in run:
            return cls("absent", None, None, "", speed,
                       "the log has no linear growth rate (written before it was recorded)")
        status = run["linear_growth_status"]
        rate = _float(run.get("linear_growth_per_s", "")) if status == "ok" else None
        freq = _float(run.get("linear_frequency_hz", "")) if status == "ok" else None
        if status == "ok" and rate is None:
            status = "failed"
        return cls(status, rate, freq, run.get("linear_analysis", ""), speed,
                   run.get("linear_note", ""))

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready fields (``linear_*``), no NaN."""
        return {"linear_growth_rate_per_s": self.rate_per_s if self.ok else None,
                "linear_growth_status": self.status,
                "linear_frequency_hz": self.frequency_hz if self.ok else None,
                "linear_analysis": self.analysis or None,
                "linear_growth_note": self.note or None}


def _float(text: str) -> float | None:
    try:
        v = float(text)
    except (TypeError, ValueError):
        return None
    return v if math.isfinite(v) else None


def skipped(speed_hz: float) -> LinearGrowth:
    """The record of a run that did not ask for the linear growth rate."""
    return LinearGrowth("skipped", None, None, "", float(speed_hz),
                        "not computed (simulate(..., linear=False))")


def linear_growth(model: mujoco.MjModel, speed_hz: float) -> LinearGrowth:
    """Rightmost eigenvalue of ``model`` linearised at ``speed_hz``, or why there is none.

    Parameters
    ----------
    model : mujoco.MjModel
        The compiled model, exactly as simulated (its step and integrator do
        not enter: this is the continuous system).
    speed_hz : float
        Rotor speed n [Hz].

    Returns
    -------
    LinearGrowth
        ``ok`` with the rate [1/s] and frequency [Hz]; ``failed`` with a note
        when the equilibrium or the eigen-solution failed or gave a
        non-finite value.
    """
    from rotorsim.analysis import periodic
    from rotorsim.analysis.equilibrium import equilibrium
    from rotorsim.analysis.linearise import linearise
    from rotorsim.analysis.stability import least_stable
    from rotorsim.blas import one_blas_thread

    speed = float(speed_hz)
    try:
        with one_blas_thread():
            if periodic.has_support(model):
                ps = periodic.setup(model, speed)
                choice = periodic.choose_analysis(ps)
                analysis = choice.analysis
                lam = periodic.periodic_growth(ps, analysis)
                note = f"{analysis} analysis: {choice.reason}"
            else:
                analysis = "rotating"
                lam = least_stable(linearise(model, equilibrium(model, speed)))
                note = "rightmost eigenvalue of the linearisation in the rotating frame"
    except (AnalysisError, ValueError, mujoco.FatalError, ArithmeticError) as exc:
        text = " ".join(str(exc).split())
        return LinearGrowth("failed", None, None, "", speed,
                            f"linear analysis at {speed:g} Hz failed: {text}")
    if not (math.isfinite(lam.real) and math.isfinite(lam.imag)):
        return LinearGrowth("failed", None, None, analysis, speed,
                            f"linear analysis at {speed:g} Hz gave a non-finite eigenvalue")
    return LinearGrowth("ok", float(lam.real), abs(float(lam.imag)) / (2.0 * math.pi),
                        analysis, speed, note)
