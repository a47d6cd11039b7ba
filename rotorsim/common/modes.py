"""The one modal result of every method (MBS, FE, analytic): :class:`Modes`.

The MuJoCo chain (:func:`rotorsim.analysis.modal.modes`), the rotating-beam
FE (:func:`rotorsim.reference.beam_fe.fe_modes`) and the closed-form models
(:mod:`rotorsim.reference.analytic`, :mod:`rotorsim.reference.double_pendulum`
...) all return this class, so their tables, JSON and tracking are the same.

Immutability and equality
-------------------------
A :class:`Modes` is frozen, and every array it holds is a read-only copy of
what it was built from (``__post_init__`` copies, then clears the write
flag; unpickling and :func:`dataclasses.replace` go through the same). Its
``==`` compares every field but :attr:`Modes.timing` (a measurement, not part
of a result's identity): arrays by :func:`numpy.array_equal` (NaN equal to
NaN), so comparing two results never raises. It is not hashable (it holds
arrays).
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import Any

import numpy as np

from rotorsim.common.eigsolve import GROWTH_THRESHOLD, NOISE_GROWTH
from rotorsim.common.labels import KINDS, ModeLabel

__all__ = [
    "EigenvalueViews",
    "Modes",
    "Timing",
    "aperiodic_kind",
    "describe_label",
]

#: Array fields of :class:`Modes`, frozen on construction.
_ARRAYS = ("eigenvalues", "shapes", "aperiodic_eigenvalues", "aperiodic_shapes", "weights",
           "node_x")


class EigenvalueViews:
    """Frequencies, growth rates and damping of an ``eigenvalues`` array."""

    eigenvalues: np.ndarray

    @property
    def frequencies_hz(self) -> np.ndarray:
        """Damped frequencies Im(lambda)/(2 pi) [Hz], in the result's ``frame``."""
        return self.eigenvalues.imag / (2.0 * math.pi)

    @property
    def growth_rates_per_s(self) -> np.ndarray:
        """Re(lambda) [1/s]; positive = unstable."""
        return self.eigenvalues.real + 0.0

    @property
    def damping_ratios(self) -> np.ndarray:
        """-Re(lambda)/|lambda| [-]."""
        mag = np.abs(self.eigenvalues)
        # + 0.0 turns the -0.0 of neutral modes into 0.0 for printing.
        return np.where(mag > 0, -self.eigenvalues.real / np.where(mag > 0, mag, 1), 0.0) + 0.0

    def __len__(self) -> int:
        return len(self.eigenvalues)


@dataclass(frozen=True)
class Timing:
    """Wall time [s] of the phases that produced one :class:`Modes` (benchmarks).

    Attributes
    ----------
    equilibrium, linearise, eigen : float
        Seconds spent in each phase.
    """

    equilibrium: float = 0.0
    linearise: float = 0.0
    eigen: float = 0.0


def _frozen(a: Any, dtype: Any = None) -> np.ndarray:
    """A read-only copy of ``a``."""
    out = np.array(a, dtype=dtype, copy=True)
    out.setflags(write=False)
    return out


def _same(a: Any, b: Any) -> bool:
    """Field equality that never raises on arrays (NaN equals NaN)."""
    if isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
        if a is None or b is None:
            return a is b
        a, b = np.asarray(a), np.asarray(b)
        if a.shape != b.shape:
            return False
        try:
            return bool(np.array_equal(a, b, equal_nan=True))
        except TypeError:  # dtypes without NaN (str, object)
            return bool(np.array_equal(a, b))
    if isinstance(a, Mapping) and isinstance(b, Mapping):
        return a.keys() == b.keys() and all(_same(a[k], b[k]) for k in a)
    return bool(a == b)


@dataclass(frozen=True, eq=False)
class Modes(EigenvalueViews):
    """Eigenmodes at one rotor speed, ascending in frequency (any method).

    Attributes
    ----------
    speed_hz : float
        Rotor speed [Hz].
    method : str
        What produced the modes: the MBS linearisation path (``transition``,
        ``inverse``, ``...-log``), ``fe-<elements>`` (``fe-<elements>-exact``
        for the exact axial-force rule), ``analytic-<model>``.
    eigenvalues : numpy.ndarray
        Complex continuous eigenvalues lambda [1/s], one per mode (Im >= 0).
    dof_names : tuple of str
        DOF names, the columns of ``shapes`` (for an eigenvalue-only result,
        the DOFs of the model it solved).
    shapes : numpy.ndarray
        Complex (m, n) mode shapes by DOF [m or rad], or (m, 0) for a
        method that gives eigenvalues only. Normalisation is the method's:
        MBS rows have the largest-energy component real and positive and
        the largest component of the mode's own family 1; FE rows unit
        modal mass, the largest component real positive; analytic rows are
        as the dense eigen-solver returns them. Degenerate clusters of a
        rotor are re-based onto pure nodal diameters (MBS, FE).
    labels : tuple of ModeLabel
        Family, order, nodal diameter and energy shares of each mode; empty
        for eigenvalue-only results.
    n_blades : int
        Blade count of the rotor.
    fingerprint : str
        Fingerprint of the MuJoCo model ("" for the references).
    frame : str
        ``"rotating"`` (default) or ``"fixed"``: the frame of the frequencies.
    dt : float
        Step [s] of the differentiated Euler step (0 when none).
    aperiodic_eigenvalues : numpy.ndarray
        Real eigenvalues [1/s] found (rigid-body modes near 0, overdamped
        modes < 0, divergence > 0), rightmost first, at most as many as the
        oscillatory modes asked for; listed apart so that they never crowd
        the oscillatory modes out of the table (MBS only).
    aperiodic_shapes : numpy.ndarray
        Their mode shapes, rows as ``aperiodic_eigenvalues``.
    aperiodic_labels : tuple of ModeLabel
        Their labels (shares from the kinetic energy for rigid-body modes).
    n_aperiodic : int
        Real eigenvalues found in all (may exceed those kept).
    solver : str
        Eigen-solver that gave the answer (``dense``, ``hermitian``, ``arnoldi``).
    solver_notes : tuple of str
        What failed on the way to it (retries, the dense fallback).
    weights : numpy.ndarray or None
        (n,) energy weight of each DOF (diagonal of the elastic stiffness:
        joint springs, FE stiffness diagonal, hub springs; a hinge without a
        spring gets its effective stiffness, spring plus centrifugal): the metric of the
        MAC by which :mod:`rotorsim.analysis.track` follows modes. None where
        the method has none; tracking such modes raises.
    node_x : numpy.ndarray or None
        FE only: (n_nodes,) radial node positions [m] from the spin axis.
    fe_shapes : mapping of str to numpy.ndarray, or None
        FE only: span-wise ``u``, ``v``, ``w`` [m], ``alpha`` [rad] of each
        mode, complex (m, n_blades, n_nodes), relative to each blade's root
        frame (the root value is 0).
    timing : Timing or None
        Wall time of the phases that produced the modes (sweeps; benchmarks).
        Not part of equality.
    """

    speed_hz: float
    method: str
    eigenvalues: np.ndarray
    dof_names: tuple[str, ...] = ()
    shapes: np.ndarray = field(default_factory=lambda: np.zeros((0, 0), complex))
    labels: tuple[ModeLabel, ...] = ()
    n_blades: int = 1
    fingerprint: str = ""
    frame: str = "rotating"
    dt: float = 0.0
    aperiodic_eigenvalues: np.ndarray = field(default_factory=lambda: np.zeros(0))
    aperiodic_shapes: np.ndarray = field(default_factory=lambda: np.zeros((0, 0), complex))
    aperiodic_labels: tuple[ModeLabel, ...] = ()
    n_aperiodic: int = 0
    solver: str = ""
    solver_notes: tuple[str, ...] = ()
    weights: np.ndarray | None = None
    node_x: np.ndarray | None = None
    fe_shapes: Mapping[str, np.ndarray] | None = None
    timing: Timing | None = field(default=None, repr=False)

    __hash__ = None  # type: ignore[assignment]  # holds arrays: equal, never hashed

    def __post_init__(self) -> None:
        m = len(self.eigenvalues)
        put = object.__setattr__
        put(self, "eigenvalues", _frozen(self.eigenvalues, complex))
        shapes = np.asarray(self.shapes)
        if shapes.size == 0 and shapes.shape[-1:] in ((0,), ()):
            shapes = np.zeros((m, 0), complex)
        if shapes.ndim != 2 or shapes.shape[0] != m:
            raise ValueError(f"shapes must have {m} rows (one per eigenvalue), "
                             f"got shape {shapes.shape}")
        put(self, "shapes", _frozen(shapes))
        if self.labels and len(self.labels) != m:
            raise ValueError(f"{len(self.labels)} labels for {m} eigenvalues")
        put(self, "dof_names", tuple(self.dof_names))
        put(self, "labels", tuple(self.labels))
        put(self, "aperiodic_labels", tuple(self.aperiodic_labels))
        put(self, "solver_notes", tuple(self.solver_notes))
        put(self, "aperiodic_eigenvalues", _frozen(self.aperiodic_eigenvalues))
        put(self, "aperiodic_shapes", _frozen(self.aperiodic_shapes))
        if self.weights is not None:
            w = _frozen(self.weights, float)
            if w.shape != (shapes.shape[1],):
                raise ValueError(f"weights must have one entry per DOF ({shapes.shape[1]}), "
                                 f"got shape {w.shape}")
            put(self, "weights", w)
        if self.node_x is not None:
            put(self, "node_x", _frozen(self.node_x, float))
        if self.fe_shapes is not None:
            put(self, "fe_shapes", MappingProxyType(
                {str(k): _frozen(v, complex) for k, v in self.fe_shapes.items()}))

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, Modes):
            return NotImplemented
        return all(_same(getattr(self, f.name), getattr(other, f.name))
                   for f in dataclasses.fields(self) if f.name != "timing")

    # Pickling (sweep workers) and copying: plain dicts in the state, frozen again after.
    def __getstate__(self) -> dict[str, Any]:
        state = dict(self.__dict__)
        if state.get("fe_shapes") is not None:
            state["fe_shapes"] = dict(state["fe_shapes"])
        return state

    def __setstate__(self, state: dict[str, Any]) -> None:
        for k, v in state.items():
            object.__setattr__(self, k, v)
        self.__post_init__()

    @property
    def shares(self) -> dict[str, np.ndarray]:
        """Strain-energy share [-] per DOF kind (:data:`KINDS`), one value per mode.

        Empty for eigenvalue-only results (no labels).
        """
        if not self.labels:
            return {}
        return {k: np.array([lab.shares.get(k, 0.0) for lab in self.labels]) for k in KINDS}

    def shape(self, i: int) -> dict[str, complex]:
        """Mode ``i`` as {DOF name: complex amplitude}."""
        return dict(zip(self.dof_names, self.shapes[i].tolist(), strict=True))

    def _label(self, i: int) -> ModeLabel | None:
        return self.labels[i] if self.labels else None

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready summary (no shapes).

        ``modes`` are the oscillatory modes by frequency; ``aperiodic`` the
        real eigenvalues kept apart (rightmost first), ``n_aperiodic`` how
        many were found, ``unstable`` the warnings of :meth:`warnings`.
        """
        out = [dict(_row(self._label(i)), frequency_hz=float(self.frequencies_hz[i]),
                    growth_rate_per_s=float(self.growth_rates_per_s[i]),
                    damping_ratio=float(self.damping_ratios[i]))
               for i in range(len(self))]
        aper = [dict(_row(lab), growth_rate_per_s=float(g), kind=aperiodic_kind(g))
                for g, lab in zip(self.aperiodic_eigenvalues, self.aperiodic_labels,
                                  strict=True)]
        return {"speed_hz": self.speed_hz, "method": self.method, "modes": out,
                "aperiodic": aper, "n_aperiodic": self.n_aperiodic, "solver": self.solver,
                "solver_notes": list(self.solver_notes), "unstable": self.warnings()}

    def warnings(self) -> list[str]:
        """One line per unstable mode found (growth rate above the threshold)."""
        out = []
        for i in range(len(self)):
            g = float(self.growth_rates_per_s[i])
            if g > GROWTH_THRESHOLD:
                out.append(f"unstable at n = {self.speed_hz:g} Hz: "
                           f"{describe_label(self._label(i))} at "
                           f"{self.frequencies_hz[i]:.4f} Hz grows at {g:+.4g} 1/s (flutter)")
        for g, lab in zip(self.aperiodic_eigenvalues, self.aperiodic_labels, strict=True):
            if g > GROWTH_THRESHOLD:
                out.append(f"unstable at n = {self.speed_hz:g} Hz: {describe_label(lab)} diverges "
                           f"at {g:+.4g} 1/s (real eigenvalue: divergence, no oscillation)")
        return out

    def table(self) -> str:
        """Readable fixed-width table: oscillatory modes, then the real ones apart.

        Growth rates and damping ratios of neutral modes below the
        finite-difference noise floor (:data:`NOISE_GROWTH`) print as 0.
        """
        rotor = self.n_blades > 1
        cols = f"{'#':>3}  {'family':<10} {'order':>5} " + (f"{'K':>3} {'whirl':<5} "
                                                             if rotor else "")
        head = cols + (f"{'freq [Hz]':>12} {'damp. ratio':>11} {'growth [1/s]':>13}  "
                       "strain-energy shares")
        lines = [head, "-" * len(head)]
        noise = np.abs(self.growth_rates_per_s) < NOISE_GROWTH
        zeta = np.where(noise, 0.0, self.damping_ratios)
        growth = np.where(noise, 0.0, self.growth_rates_per_s)
        for i in range(len(self)):
            lab = self._label(i)
            lines.append(f"{i + 1:>3}  {_cols(lab, rotor)}{self.frequencies_hz[i]:>12.4f} "
                         f"{zeta[i]:>11.2e} {growth[i]:>13.3e}  {_shares(lab)}")
        if self.n_aperiodic:
            kept = len(self.aperiodic_eigenvalues)
            lines.append("")
            lines.append(f"real eigenvalues (no oscillation): {self.n_aperiodic} found"
                         + (f", the {kept} rightmost:" if kept < self.n_aperiodic else ":"))
            sub = cols + f"{'kind':<11} {'growth [1/s]':>13}  shares"
            lines += [sub, "-" * len(sub)]
            for i, (g, lab) in enumerate(zip(self.aperiodic_eigenvalues, self.aperiodic_labels,
                                             strict=True)):
                shown = 0.0 if abs(g) < NOISE_GROWTH else g
                lines.append(f"{i + 1:>3}  {_cols(lab, rotor)}{aperiodic_kind(g):<11} "
                             f"{shown:>13.3e}  {_shares(lab)}")
        return "\n".join(lines)

    def plot(self, ax: Any = None) -> Any:
        """Bar chart of frequencies coloured by family (see :mod:`rotorsim.plotting`)."""
        from rotorsim.plotting.modes import plot_modes

        return plot_modes(self, ax=ax)

    def plot_shape(self, rotor: Any, i: int, ax: Any = None) -> Any:
        """Span-wise u, v, w, alpha of mode ``i`` per blade (:mod:`rotorsim.plotting.shapes`).

        ``rotor`` (the :class:`~rotorsim.spec.RotorSpec`) supplies the geometry.
        """
        from rotorsim.plotting.shapes import plot_mode_shape

        return plot_mode_shape(rotor, self, i, ax=ax)


def _row(lab: ModeLabel | None) -> dict[str, Any]:
    if lab is None:
        return {"family": None, "order": None, "nodal_diameter": None, "whirl": None,
                "axis": None, "shares": {}}
    return {"family": lab.family, "order": lab.order, "nodal_diameter": lab.nodal_diameter,
            "whirl": lab.whirl, "axis": lab.axis,
            "shares": {k: round(v, 6) for k, v in lab.shares.items()}}


def _cols(lab: ModeLabel | None, rotor: bool) -> str:
    if lab is None:
        return f"{'-':<10} {'-':>5} " + (f"{'-':>3} {'':<5} " if rotor else "")
    nd = "-" if lab.nodal_diameter is None else str(lab.nodal_diameter)
    wh = {"progressive": "prog", "regressive": "regr"}.get(lab.whirl or "", "")
    return f"{lab.family:<10} {lab.order:>5} " + (f"{nd:>3} {wh:<5} " if rotor else "")


def _shares(lab: ModeLabel | None) -> str:
    if lab is None:
        return ""
    return " ".join(f"{n[:3]}={v:.2f}" for n, v in lab.shares.items() if v >= 0.005)


def describe_label(lab: ModeLabel | None) -> str:
    """Short text of a label, e.g. ``"lag 1 K1 regressive"`` (``"mode"`` for None)."""
    if lab is None:
        return "mode"
    k = "" if lab.nodal_diameter is None else f" K{lab.nodal_diameter}"
    return f"{lab.family} {lab.order}{k}" + (f" {lab.whirl}" if lab.whirl else "")


def aperiodic_kind(growth: float) -> str:
    """``rigid`` (0 within noise), ``divergent`` (> threshold) or ``overdamped``."""
    if abs(growth) < NOISE_GROWTH:
        return "rigid"
    return "divergent" if growth > GROWTH_THRESHOLD else "overdamped"
