"""Eigen-solution of a :class:`LinearSystem`: frequencies, damping, labelled modes."""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from rotorsim.analysis.classify import KINDS, ModeLabel, label_modes, symmetry_adapt
from rotorsim.analysis.eigsolve import (
    DENSE_LIMIT,
    GROWTH_THRESHOLD,
    NOISE_GROWTH,
    REAL_TOL,
    EigenSolution,
    gyroscopic,
    is_oscillatory,
    lowest_modes,
)
from rotorsim.analysis.linearise import LinearSystem
from rotorsim.build.names import parse_dof

__all__ = [
    "EigenvalueViews",
    "Modes",
    "blade_layout_of",
    "describe_label",
    "eigen",
    "label_eigenpairs",
    "modes",
]

class EigenvalueViews:
    """Frequencies, growth rates and damping of an ``eigenvalues`` array.

    Shared by every modal result (MBS, FE, analytic).
    """

    eigenvalues: np.ndarray

    @property
    def frequencies_hz(self) -> np.ndarray:
        """Damped frequencies Im(lambda)/(2 pi) [Hz], rotating frame."""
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
class Modes(EigenvalueViews):
    """Eigenmodes at one rotor speed, ascending in frequency.

    Attributes
    ----------
    speed_hz : float
        Rotor speed [Hz].
    method : str
        Linearisation path (``transition`` or ``inverse``; ``fe`` for the FE).
    eigenvalues : numpy.ndarray
        Complex continuous eigenvalues lambda [1/s], one per mode (Im >= 0).
    dof_names : tuple of str
        DOF names, the columns of ``shapes``.
    shapes : numpy.ndarray
        Complex (m, n) mode shapes (positions part) by DOF [m or rad], phase
        set so the largest-energy component is real and positive, scaled so
        the largest component of the mode's own family is 1.
    labels : tuple of ModeLabel
        Family, order, nodal diameter and energy shares of each mode.
    n_blades : int
        Blade count of the rotor.
    fingerprint : str
        Fingerprint of the model.
    dt : float
        Step [s] of the differentiated Euler step (0 when none).
    aperiodic_eigenvalues : numpy.ndarray
        Real eigenvalues [1/s] found (rigid-body modes near 0, overdamped
        modes < 0, divergence > 0), rightmost first, at most as many as the
        oscillatory modes asked for; listed apart so that they never crowd
        the oscillatory modes out of the table.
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
    """

    speed_hz: float
    method: str
    eigenvalues: np.ndarray
    dof_names: tuple[str, ...]
    shapes: np.ndarray
    labels: tuple[ModeLabel, ...]
    n_blades: int
    fingerprint: str
    dt: float = 0.0
    aperiodic_eigenvalues: np.ndarray = field(default_factory=lambda: np.zeros(0))
    aperiodic_shapes: np.ndarray = field(default_factory=lambda: np.zeros((0, 0), complex))
    aperiodic_labels: tuple[ModeLabel, ...] = ()
    n_aperiodic: int = 0
    solver: str = ""
    solver_notes: tuple[str, ...] = ()
    extra: dict[str, Any] = field(default_factory=dict, compare=False)

    def shape(self, i: int) -> dict[str, complex]:
        """Mode ``i`` as {DOF name: complex amplitude}."""
        return dict(zip(self.dof_names, self.shapes[i].tolist(), strict=True))

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready summary (no shapes).

        ``modes`` are the oscillatory modes by frequency; ``aperiodic`` the
        real eigenvalues kept apart (rightmost first), ``n_aperiodic`` how
        many were found, ``unstable`` the warnings of :meth:`warnings`.
        """
        out = [dict(self._row(lab), frequency_hz=float(self.frequencies_hz[i]),
                    growth_rate_per_s=float(self.growth_rates_per_s[i]),
                    damping_ratio=float(self.damping_ratios[i]))
               for i, lab in enumerate(self.labels)]
        aper = [dict(self._row(lab), growth_rate_per_s=float(g), kind=_aperiodic_kind(g))
                for g, lab in zip(self.aperiodic_eigenvalues, self.aperiodic_labels,
                                  strict=True)]
        return {"speed_hz": self.speed_hz, "method": self.method, "modes": out,
                "aperiodic": aper, "n_aperiodic": self.n_aperiodic, "solver": self.solver,
                "solver_notes": list(self.solver_notes), "unstable": self.warnings()}

    @staticmethod
    def _row(lab: ModeLabel) -> dict[str, Any]:
        return {"family": lab.family, "order": lab.order, "nodal_diameter": lab.nodal_diameter,
                "whirl": lab.whirl, "shares": {k: round(v, 6) for k, v in lab.shares.items()}}

    def warnings(self) -> list[str]:
        """One line per unstable mode found (growth rate above the threshold)."""
        out = []
        for i, lab in enumerate(self.labels):
            g = float(self.growth_rates_per_s[i])
            if g > GROWTH_THRESHOLD:
                out.append(f"unstable at n = {self.speed_hz:g} Hz: {describe_label(lab)} at "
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
        for i, lab in enumerate(self.labels):
            lines.append(f"{i + 1:>3}  {self._cols(lab, rotor)}{self.frequencies_hz[i]:>12.4f} "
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
                lines.append(f"{i + 1:>3}  {self._cols(lab, rotor)}{_aperiodic_kind(g):<11} "
                             f"{shown:>13.3e}  {_shares(lab)}")
        return "\n".join(lines)

    @staticmethod
    def _cols(lab: ModeLabel, rotor: bool) -> str:
        nd = "-" if lab.nodal_diameter is None else str(lab.nodal_diameter)
        wh = {"progressive": "prog", "regressive": "regr"}.get(lab.whirl or "", "")
        return f"{lab.family:<10} {lab.order:>5} " + (f"{nd:>3} {wh:<5} " if rotor else "")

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


def _shares(lab: ModeLabel) -> str:
    return " ".join(f"{n[:3]}={v:.2f}" for n, v in lab.shares.items() if v >= 0.005)


def describe_label(lab: ModeLabel) -> str:
    k = "" if lab.nodal_diameter is None else f" K{lab.nodal_diameter}"
    return f"{lab.family} {lab.order}{k}" + (f" {lab.whirl}" if lab.whirl else "")


def _aperiodic_kind(growth: float) -> str:
    """``rigid`` (0 within noise), ``divergent`` (> threshold) or ``overdamped``."""
    if abs(growth) < NOISE_GROWTH:
        return "rigid"
    return "divergent" if growth > GROWTH_THRESHOLD else "overdamped"


def blade_layout_of(dof_names: tuple[str, ...]) -> tuple[int, np.ndarray, list[str]]:
    """Blade count, index array (n_blades, n_blade_dofs) into the DOFs, and DOF kinds.

    Every blade has the same DOF layout (same builder), ordered by segment
    and kind; the index array maps blade k's j-th DOF to its column.
    """
    per_blade: dict[int, list[tuple[int, int, str]]] = {}
    for col, name in enumerate(dof_names):
        p = parse_dof(name)
        if p.blade >= 0:
            per_blade.setdefault(p.blade, []).append((p.segment, col, p.kind))
    if not per_blade:
        return 0, np.zeros((0, 0), dtype=int), []
    blades = sorted(per_blade)
    rows = [sorted(per_blade[b]) for b in blades]
    index = np.array([[col for _, col, _ in r] for r in rows], dtype=int)
    kinds = [kind for _, _, kind in rows[0]]
    return len(blades), index, kinds


def eigen(lin: LinearSystem, n_want: int, how: str = "exact") -> EigenSolution:
    """Continuous eigenvalues [1/s] and position parts of the eigenvectors.

    Holds at least the ``n_want`` lowest oscillatory modes (see
    :func:`rotorsim.analysis.eigsolve.lowest_modes` for how the solver is
    chosen and what it falls back to).

    ``how="exact"``: eigenvalues of :meth:`LinearSystem.state_matrix` (for
    the transition path, the Euler step undone exactly). ``how="log"``:
    log(z)/dt of the discrete transition eigenvalues z, which carries the
    integrator's own error (frequency ~ (omega dt)^2/24; growth rates of
    gyroscopically coupled modes ~ dt, e.g. +0.029 1/s on the Princeton
    blade's elongation mode at 6 Hz with dt = 1e-5 s).
    """
    if how == "log":
        if lin.transition is None:
            raise ValueError("eigen='log' needs the transition path")
        # (T - I)/dt has T's eigenvectors and eigenvalues (z - 1)/dt near the
        # continuous ones, so the same shifts about 0 find the lowest modes.
        size = lin.transition.shape[0]
        sol = lowest_modes((lin.transition - np.eye(size)) / lin.dt, lin.n_dof, n_want)
        z = 1.0 + lin.dt * sol.eigenvalues.astype(complex)
        return dataclasses.replace(sol, eigenvalues=np.log(z) / lin.dt)
    if how != "exact":
        raise ValueError(f"eigen must be 'exact' or 'log', got {how!r}")
    state = lin.state_matrix()
    conservative = None
    if 2 * lin.n_dof <= DENSE_LIMIT:
        conservative = gyroscopic(lin.mass, state, lin.n_dof, n_want)
    return lowest_modes(state, lin.n_dof, n_want, conservative=conservative)


def label_eigenpairs(lin: LinearSystem, lam: np.ndarray, vec: np.ndarray
                     ) -> tuple[np.ndarray, tuple[ModeLabel, ...]]:
    """Normalised shapes and labels of eigenpairs of ``lin``.

    Parameters
    ----------
    lin : LinearSystem
        The system the eigenpairs belong to.
    lam : numpy.ndarray
        Eigenvalues [1/s], one per mode, in the order wanted.
    vec : numpy.ndarray
        Complex (m, n_dof) position parts of the eigenvectors, rows as ``lam``.

    Returns
    -------
    shapes : numpy.ndarray
        The rows re-phased (largest-energy component real positive) and
        scaled (largest component of the dominant kind 1); degenerate
        clusters of a rotor re-based onto pure nodal diameters.
    labels : tuple of ModeLabel
    """
    vec = np.array(vec, dtype=complex)
    if len(lam) == 0:
        return vec.reshape(0, lin.n_dof), ()
    k = lin.spring_stiffness
    n_blades, index, _ = blade_layout_of(lin.dof_names)
    if n_blades > 1:
        vec = symmetry_adapt(lam, vec, index, k)
    kinds = np.array(["hub" if n.startswith("hub/") else parse_dof(n).kind for n in lin.dof_names])
    energy = np.abs(vec) ** 2 * k
    kinetic = np.abs(vec) ** 2 * np.abs(np.diag(lin.mass))
    # A rigid-body mode (a free hub at n = 0) strains no spring: its shares
    # come from the kinetic energy instead, so it is labelled by what moves.
    # Rayleigh frequency below 1e-3 rad/s: FD noise on a zero eigenvalue.
    rigid = energy.sum(axis=1) <= 1e-6 * kinetic.sum(axis=1)
    energy = np.where(rigid[:, None], kinetic, energy)
    total = energy.sum(axis=1, keepdims=True)
    total[total == 0] = 1.0
    shares = {kind: (energy[:, kinds == kind].sum(axis=1) / total[:, 0]) for kind in KINDS}

    # Phase: the largest-energy component real positive; scale: largest
    # component of the mode's dominant kind is 1.
    for i in range(len(lam)):
        j = int(np.argmax(energy[i]))
        dom = kinds[j]
        ph = vec[i, j] / abs(vec[i, j]) if vec[i, j] != 0 else 1.0
        mag = np.max(np.abs(vec[i, kinds == dom]))
        vec[i] = vec[i] / (ph * (mag if mag > 0 else 1.0))

    hub = kinds == "hub"
    hub_kinetic = None
    if hub.any():
        m = lin.mass
        t_all = np.einsum("md,de,me->m", vec.conj(), m, vec).real
        t_hub = np.einsum("md,de,me->m", vec[:, hub].conj(), m[np.ix_(hub, hub)], vec[:, hub]).real
        hub_kinetic = t_hub / np.where(t_all > 0, t_all, 1.0)
    freqs = np.asarray(lam).imag / (2 * math.pi)
    if n_blades > 1:
        labels = label_modes(freqs, shares, vec[:, index], k[index[0]], hub_kinetic,
                             speed_hz=lin.speed_hz)
    else:
        labels = label_modes(freqs, shares, None, None, hub_kinetic, speed_hz=lin.speed_hz)
    return vec, tuple(labels)


def modes(lin: LinearSystem, n_modes: int = 20, eigen_method: str = "exact") -> Modes:
    """Eigenmodes of a linear system: the lowest ``n_modes`` oscillatory ones.

    Parameters
    ----------
    lin : LinearSystem
        From :func:`rotorsim.analysis.linearise`.
    n_modes : int
        Number of oscillatory modes to keep, by frequency (a conjugate pair
        counts once). Real eigenvalues (rigid-body, overdamped, divergent)
        never take their places: the rightmost ``n_modes`` of those found are
        kept apart, in :attr:`Modes.aperiodic_eigenvalues`.
    eigen_method : str
        ``"exact"`` or ``"log"`` (see :func:`eigen`).
    """
    if n_modes < 1:
        raise ValueError(f"n_modes must be at least 1, got {n_modes!r}")
    sol = eigen(lin, n_modes, eigen_method)
    lam, vec = sol.eigenvalues, sol.vectors
    found = np.abs(lam) <= sol.complete_below
    if eigen_method == "log":
        # Beyond omega*dt = 1 the Euler step no longer resolves the mode.
        found &= np.abs(lam.imag) * lin.dt < 1.0
    osc = found & is_oscillatory(lam)
    real = found & (np.abs(lam.imag) <= REAL_TOL * (np.abs(lam) + 1e-300))
    io = np.nonzero(osc)[0]
    io = io[np.lexsort((lam[io].real, lam[io].imag))][:n_modes]
    ir = np.nonzero(real)[0]
    ir = ir[np.argsort(-lam[ir].real, kind="stable")]
    n_real = len(ir)
    ir = ir[:n_modes]
    shapes, labels = label_eigenpairs(lin, lam[io], vec[:, io].T)
    lam_r = lam[ir].real + 0j
    shapes_r, labels_r = label_eigenpairs(lin, lam_r, vec[:, ir].T)
    n_blades, _, _ = blade_layout_of(lin.dof_names)
    return Modes(
        speed_hz=lin.speed_hz,
        method=lin.method if eigen_method == "exact" else f"{lin.method}-log",
        eigenvalues=lam[io],
        dof_names=lin.dof_names,
        shapes=shapes,
        labels=labels,
        n_blades=max(n_blades, 1),
        fingerprint=lin.fingerprint,
        dt=lin.dt,
        aperiodic_eigenvalues=lam_r.real.copy(),
        aperiodic_shapes=shapes_r,
        aperiodic_labels=labels_r,
        n_aperiodic=n_real,
        solver=sol.solver,
        solver_notes=sol.notes,
        extra={"weights": lin.spring_stiffness},
    )
