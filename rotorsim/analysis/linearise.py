"""Linearisation about the spun-up equilibrium, with the rotor speed prescribed.

Three paths (the first two independent):

``transition`` (default)
    ``mjd_transitionFD`` gives the discrete transition matrix of one
    semi-implicit Euler step, ``x+ = A x``, in the state (q, v). The drive has a
    huge armature (:data:`rotorsim.build.DRIVE_ARMATURE`), so the blades cannot
    change its speed; the drive's angle and speed rows and columns are then
    struck, which prescribes the speed exactly. Continuous eigenvalues are
    ``log(z) / dt``; the step ``dt`` is chosen small enough that the
    integrator's own frequency error, about (omega dt)^2 / 24, stays below
    1e-5 for the modes of interest (``dt = 1e-5 s``: 1e-5 relative at 250 Hz).
``inverse``
    ``mjd_inverseFD`` gives M = df/da, C = df/dv, K = df/dq of the
    second-order system ``M a + C v + K q = 0``; striking the drive's row and
    column is exact. No integrator is involved.
``analytic_vel``
    The cheap one: da/dv = M^-1 qDeriv from MuJoCo's analytic velocity
    derivative (``mjd_smooth_vel``: joint damping, actuator gains, Coriolis),
    and da/dq = M^-1 dG/dq from centred differences of the residual force
    G(q) = F(q, v*) - M(q) a*, which needs neither the mass matrix nor its
    factorisation per evaluation. A third of the transition path's time on
    the 32-body blade, a fifth on the 4 x 32 rotor (docs/linearisation.md).

The first two are cross-checked in the tests (1e-4 relative on the 17 lowest
frequencies of the Princeton blade).
"""

from __future__ import annotations

from dataclasses import dataclass
from types import SimpleNamespace
from typing import Any

import mujoco
import numpy as np

from rotorsim.analysis.companion import (
    blade0_columns,
    companion,
    critical_scale,
    difference_rows,
    full_velocity_rows,
    smooth_vel,
)
from rotorsim.analysis.cyclic import Cyclic, cyclic_layout, model_asymmetry, object_names
from rotorsim.analysis.equilibrium import Equilibrium, drive_dof, state_data

__all__ = ["LINEARISATIONS", "LINEARISE_DT", "LinearSystem", "linearise"]

#: The linearisation paths :func:`linearise` offers (the default: ``analytic_vel``).
LINEARISATIONS = ("transition", "inverse", "analytic_vel")

#: Time step [s] of the Euler step that ``mjd_transitionFD`` differentiates.
LINEARISE_DT = 1.0e-5
#: Default finite-difference step [m or rad].
FD_EPS = 1.0e-6


@dataclass(frozen=True)
class LinearSystem:
    """The linearised dynamics about an equilibrium, drive struck.

    Attributes
    ----------
    speed_hz : float
        Rotor speed [Hz].
    dof_names : tuple of str
        Names of the retained joints (all but ``drive``), in DOF order.
    linearisation : str
        ``"transition"``, ``"inverse"`` or ``"analytic_vel"``.
    dt : float
        Time step [s] of the differentiated Euler step (transition only, else 0).
    eps : float
        Finite-difference step [m or rad].
    transition : numpy.ndarray or None
        Discrete transition matrix (2n x 2n) in the state (q, v).
    mass : numpy.ndarray
        Joint-space mass matrix M [kg, kg m^2] at the equilibrium (all paths;
        used for kinetic-energy shares).
    damping, stiffness : numpy.ndarray or None
        C [N s/m, N m s/rad], K [N/m, N m/rad] of the second-order form with
        the drive prescribed (inverse and analytic_vel).
    spring_stiffness : numpy.ndarray
        Joint spring constants (n,) [N/m or N m/rad], for modal energy shares.
    fingerprint : str
        Fingerprint of the model.
    accel_q, accel_v : numpy.ndarray or None
        d(qacc)/dq [1/s^2] and d(qacc)/dv [1/s] of the retained DOFs
        (``analytic_vel`` only, else None).
    cyclic : Cyclic or None
        The rotor's cyclic symmetry on the retained DOFs, where the model has
        one (identical blades, isotropic hub and support): the eigen-solvers
        then work per nodal diameter (:mod:`rotorsim.analysis.cyclic`).
    cyclic_note : str
        Why ``cyclic`` is None ("" when it is not).
    differenced : str
        ``analytic_vel``: which DOFs were differenced on which model (with a
        symmetry, blade 0's on its one-blade companion where the model has
        one: :mod:`rotorsim.analysis.companion`); "" for the other paths.
    """

    speed_hz: float
    dof_names: tuple[str, ...]
    linearisation: str
    dt: float
    eps: float
    transition: np.ndarray | None
    mass: np.ndarray
    damping: np.ndarray | None
    stiffness: np.ndarray | None
    spring_stiffness: np.ndarray
    fingerprint: str
    accel_q: np.ndarray | None = None
    accel_v: np.ndarray | None = None
    cyclic: Cyclic | None = None
    cyclic_note: str = ""
    differenced: str = ""

    @property
    def n_dof(self) -> int:
        """Number of retained DOFs."""
        return len(self.dof_names)

    def accel_jacobian(self) -> np.ndarray:
        """d(qacc)/dq [1/s^2] of the retained DOFs (for warm-started equilibria).

        The block of :meth:`state_matrix`, taken without assembling the whole
        2n x 2n matrix (sweeps call this once per speed).
        """
        n = self.n_dof
        if self.accel_q is not None:
            return self.accel_q
        if self.transition is not None:
            return self.transition[n:, :n] / self.dt
        assert self.stiffness is not None
        return -np.linalg.solve(self.mass, self.stiffness)

    def state_matrix(self) -> np.ndarray:
        """Continuous first-order matrix dx/dt = S x in the state (q, v).

        Inverse path: [[0, I], [-M^-1 K, -M^-1 C]]. Transition path: the
        semi-implicit Euler step is v+ = v + dt a(q, v), q+ = q + dt v+, so
        its velocity rows are exactly I + dt [da/dq, da/dv]; undoing that
        gives the continuous Jacobian with no integrator error at all.
        """
        n = self.n_dof
        if self.accel_q is not None and self.accel_v is not None:
            return np.block([[np.zeros((n, n)), np.eye(n)], [self.accel_q, self.accel_v]])
        if self.transition is not None:
            a = self.transition
            return np.block([[np.zeros((n, n)), np.eye(n)],
                             [a[n:, :n] / self.dt, (a[n:, n:] - np.eye(n)) / self.dt]])
        assert self.stiffness is not None and self.damping is not None
        minv_k = np.linalg.solve(self.mass, self.stiffness)
        minv_c = np.linalg.solve(self.mass, self.damping)
        return np.block([[np.zeros((n, n)), np.eye(n)], [-minv_k, -minv_c]])


def _dof_names(model: mujoco.MjModel, keep: np.ndarray) -> tuple[str, ...]:
    joints = object_names(model, mujoco.mjtObj.mjOBJ_JOINT)
    return tuple(joints[j] for j in model.dof_jntid[keep])


#: What ``LinearSystem.differenced`` says for each ``analytic_vel`` path.
_ALL_ON_FULL = "every DOF differenced on the full model"
_DIRECT_ON_FULL = "blade 0, hub and support differenced on the full model"
_ON_COMPANION = "blade 0 on its one-blade companion, hub and support on the full model"


def _analytic_vel(model: mujoco.MjModel, data: mujoco.MjData, eq: Equilibrium,
                  keep: np.ndarray, eps: float, centered: bool, cyclic: bool | None
                  ) -> dict[str, Any]:
    """The ``analytic_vel`` matrices of the retained DOFs (see :func:`linearise`).

    ``data`` is at the equilibrium (``state_data``) on entry and on return.
    Returns ``accel_q`` (da/dq, finite differences), ``accel_v`` (da/dv =
    M^-1 qDeriv, analytic), ``stiffness`` and ``damping`` (K = -dG/dq and
    C = -qDeriv, the second-order form with the drive prescribed), ``mass``
    and the cyclic symmetry used.
    """
    # Constraint forces would depend on q and v through the solver, and are
    # in neither qDeriv nor the force differenced below; rotorsim models
    # have none (no contacts, limits or equalities), so refuse others.
    if data.nefc:
        raise ValueError("linearisation='analytic_vel' needs a model without active "
                         f"constraints (found {data.nefc}); use 'transition'")
    nv = model.nv
    full = np.zeros((nv, nv))
    mujoco.mj_fullM(model, data, full)
    # M(q) a = F(q, v) gives da/dq = M^-1 d(F - M(q) a*)/dq at a* = qacc(eq):
    # the residual force G(q) = F(q) - M(q) a* needs no mass matrix or
    # factorisation, the position stage's expensive part (dense for a chain).
    state = SimpleNamespace(qpos=eq.qpos, qvel=eq.qvel)

    def rows_of(dofs: np.ndarray) -> np.ndarray:
        return difference_rows(model, data, state, dofs, eps, centered=centered)

    cyc, note = (None, "not asked for") if cyclic is False else _symmetry(model)
    how = _ALL_ON_FULL
    dfdv = None
    if cyc is None:
        dgdq = rows_of(keep)
    else:
        dgdq, dfdv, cyc, note, how = _cyclic_columns(model, data, state, eq, cyc, keep, eps,
                                                     centered, rows_of, full)
    if cyclic is True and cyc is None:
        raise ValueError(f"cyclic=True, but the rotor has no cyclic symmetry: {note}")
    if dfdv is None:
        data.qpos[:], data.qvel[:] = eq.qpos, eq.qvel
        mujoco.mj_forward(model, data)
        dfdv = np.ascontiguousarray(smooth_vel(model, data).T[keep])
    # Back at the equilibrium, so that data.qLD factorises M there.
    data.qpos[:], data.qvel[:] = eq.qpos, eq.qvel
    mujoco.mj_forwardSkip(model, data, mujoco.mjtStage.mjSTAGE_NONE, 1)
    # mj_solveM solves M x = y for each row y: the rows given are dG/dq_j
    # and qDeriv's columns (the rows of its transpose), so the results are
    # the columns of da/dq and da/dv. The full M keeps the drive's huge
    # armature in, as the transition path does.
    sol_q, sol_v = np.zeros((keep.size, nv)), np.zeros((keep.size, nv))
    if cyc is None:
        mujoco.mj_solveM(model, data, sol_q, dgdq)
        mujoco.mj_solveM(model, data, sol_v, dfdv)
    else:
        # M commutes with P too: solve for blade 0's rows (and the hub's and
        # support's), turn them into the other blades'.
        _cyclic_solve(model, data, cyc, keep, dgdq, sol_q)
        _cyclic_solve(model, data, cyc, keep, dfdv, sol_v)
    return {"accel_q": np.ascontiguousarray(sol_q.T[keep]),
            "accel_v": np.ascontiguousarray(sol_v.T[keep]),
            "stiffness": -np.ascontiguousarray(dgdq[:, keep].T),
            "damping": -np.ascontiguousarray(dfdv[:, keep].T),
            "mass": _submatrix(full, keep),
            "cyclic": None if cyc is None else _restrict(cyc, keep),
            "cyclic_note": note, "differenced": how}


def _submatrix(matrix: np.ndarray, keep: np.ndarray) -> np.ndarray:
    """``matrix[keep][:, keep]``, C-contiguous; by slicing where ``keep`` is a run.

    Fancy indexing of both axes took 9 ms on the 518 DOFs of the 4 x 32
    rotor, slicing 0.3 ms (the retained DOFs are all but the drive).
    """
    if keep.size and np.array_equal(keep, np.arange(keep[0], keep[0] + keep.size)):
        run = slice(int(keep[0]), int(keep[0]) + keep.size)
        return np.ascontiguousarray(matrix[run, run])
    return np.ascontiguousarray(matrix[np.ix_(keep, keep)])


def _cyclic_columns(model: mujoco.MjModel, data: mujoco.MjData, state: SimpleNamespace,
                    eq: Equilibrium, cyc: Cyclic, keep: np.ndarray, eps: float,
                    centered: bool, rows_of: Any, mass: np.ndarray
                    ) -> tuple[np.ndarray, np.ndarray | None, Cyclic | None, str, str]:
    """dG/dq and dG/dv rows of ``keep`` with blade 0's from its companion where it has one.

    Returns the two (dG/dv None where it is left to qDeriv on the full
    model), the symmetry (None if dropped), why it was dropped, and how
    blade 0's columns were found.
    """
    comp = companion(model, cyc.n_blades)
    if comp is None:
        dgdq, cyc, note = _cyclic_rows(cyc, keep, rows_of)
        return dgdq, None, cyc, note, _DIRECT_ON_FULL
    omega = eq.omega
    on_blade0 = np.isin(keep, cyc.index[0])
    comp_q, comp_v = blade0_columns(comp, model, data, state, keep[on_blade0], eps, centered)
    comp_row = {int(j): r for r, j in enumerate(keep[on_blade0])}

    def rows_of_v(dofs: np.ndarray) -> np.ndarray:
        return full_velocity_rows(model, data, state, dofs, omega)

    def direct(from_companion: np.ndarray, on_full: Any) -> Any:
        """Rows of ``dofs``: blade 0's from the companion, the others ``on_full``."""
        def rows(dofs: np.ndarray) -> np.ndarray:
            mine = np.isin(dofs, cyc.index[0])
            out = np.zeros((dofs.size, model.nv))
            out[mine] = from_companion[[comp_row[int(j)] for j in dofs[mine]]]
            out[~mine] = on_full(dofs[~mine])
            return out
        return rows

    dgdq, sym, note = _cyclic_rows(cyc, keep, rows_of, direct=direct(comp_q, rows_of))
    if sym is None:
        return dgdq, None, None, note, _ALL_ON_FULL
    k_diag = np.zeros(cyc.size)
    k_diag[keep] = np.abs(dgdq[np.arange(keep.size), keep])
    scale = critical_scale(k_diag, np.diag(mass), omega)
    dfdv, sym_v, note_v = _cyclic_rows(sym, keep, rows_of_v, direct=direct(comp_v, rows_of_v),
                                       scale=scale)
    if sym_v is None:
        # The velocity terms break the symmetry: qDeriv of the full model.
        return dgdq, None, None, note_v, _ALL_ON_FULL
    return dgdq, dfdv, sym, "", _ON_COMPANION


#: Largest difference between an entry dG_i/dq_j of a finite-differenced
#: row of blade k and blade 0's turned by the symmetry, relative to
#: sqrt(|K_ii K_jj|) (measured: see docs/linearisation.md, "Cyclic symmetry").
_CYCLIC_CHECK_RTOL = 1e-6


def _symmetry(model: mujoco.MjModel) -> tuple[Cyclic | None, str]:
    """The cyclic symmetry of ``model`` on all its DOFs (drive included), or None and why."""
    names = _dof_names(model, np.arange(model.nv))
    cyc, why = cyclic_layout(names)
    if cyc is None:
        return None, why
    why = model_asymmetry(model)
    return (None, why) if why else (cyc, "")


def _row_of(size: int, keep: np.ndarray) -> np.ndarray:
    """Position of each of ``size`` DOFs among the retained ``keep`` (-1 if struck)."""
    row_of = np.full(size, -1, dtype=int)
    row_of[keep] = np.arange(keep.size)
    return row_of


def _restrict(cyc: Cyclic, keep: np.ndarray) -> Cyclic:
    """``cyc`` (on all DOFs) on the retained DOFs ``keep``."""
    pos = _row_of(cyc.size, keep)
    return Cyclic(pos[cyc.index], tuple((int(pos[x]), int(pos[y])) for x, y in cyc.pairs),
                  int(keep.size), cyc.sign)


def _cyclic_rows(cyc: Cyclic, keep: np.ndarray, rows_of: Any, *, direct: Any = None,
                 scale: np.ndarray | None = None) -> tuple[np.ndarray, Cyclic | None, str]:
    """Rows (d/dx_j of G) of the DOFs ``keep``, blades 1 ... N-1 from blade 0's by the symmetry.

    ``rows_of(dofs)`` differences the rows of ``dofs`` on the full model;
    ``direct(dofs)`` (default ``rows_of``) gives those of blade 0, hub and
    support. Blade k's root DOF (and blade 1's tip) are differenced as well
    and must match blade 0's turned by P^k, for one sense of turning; with
    ``direct`` given, blade 0's root and tip must match their full-model
    rows too. Each entry (i, j) is measured against sqrt(s_i s_j), ``scale``
    (default: the diagonal |dG_i/dx_i|). If a check fails, every row is
    differenced on the full model and the symmetry is dropped (with the
    reason).
    """
    index, n_b = cyc.index, cyc.n_blades
    row_of = _row_of(cyc.size, keep)
    others = set(int(i) for i in index[1:].ravel())
    direct_dofs = np.array([j for j in keep if int(j) not in others], dtype=int)
    out = np.zeros((keep.size, cyc.size))
    out[row_of[direct_dofs]] = (rows_of if direct is None else direct)(direct_dofs)
    checks = [(b, 0) for b in range(1, n_b)] + [(1, index.shape[1] - 1)]
    own = [(0, 0), (0, index.shape[1] - 1)] if direct is not None else []
    measured = rows_of(np.array([index[b, j] for b, j in checks + own], dtype=int))
    # Each entry dG_i/dq_j is measured against sqrt(|K_ii K_jj|), the
    # diagonal stiffnesses (blade 0's for every blade): the stiff axial
    # springs make a row's norm 1e9 times its lag-coupling entries, which
    # must match too. The drive (struck later) is left out.
    if scale is None:
        diag = np.zeros(cyc.size)
        diag[direct_dofs] = np.abs(out[row_of[direct_dofs], direct_dofs])
    else:
        diag = np.asarray(scale, dtype=float).copy()
    for b in range(1, n_b):
        diag[index[b]] = diag[index[0]]
    outputs = np.zeros(cyc.size, dtype=bool)
    outputs[keep] = True
    diag = np.maximum(diag, 1e-300)

    def error(pred: np.ndarray, row: np.ndarray, dof: int) -> float:
        return float(np.max((np.abs(pred - row) / np.sqrt(diag * diag[dof]))[outputs]))

    def everything(why: str) -> tuple[np.ndarray, None, str]:
        rest = np.array(sorted(others), dtype=int)
        out[row_of[rest]] = rows_of(rest)
        if direct is not None:
            out[row_of[direct_dofs]] = rows_of(direct_dofs)
        return out, None, why + ": every DOF differenced"

    own_err = max((error(out[row_of[index[0, j]]], row, index[0, j])
                   for (_, j), row in zip(own, measured[len(checks):], strict=True)),
                  default=0.0)
    if own_err > _CYCLIC_CHECK_RTOL:
        return everything(f"blade 0's rows from its one-blade companion differ from the full "
                          f"model's (relative {own_err:.2g})")
    worst, chosen = np.inf, None
    for sign in (1.0, -1.0):
        c = cyc.with_sign(sign)
        err = 0.0
        for (b, j), row in zip(checks, measured, strict=False):
            pred = c.shift_rows(out[row_of[index[0, j]]][None, :], b)[0]
            err = max(err, error(pred, row, index[b, j]))
        if err < worst:
            worst, chosen = err, c
    if chosen is None or worst > _CYCLIC_CHECK_RTOL:
        return everything(f"the other blades' differenced rows differ from blade 0's turned "
                          f"by the symmetry (relative {worst:.2g})")
    src = out[row_of[index[0]]]
    for b in range(1, n_b):
        out[row_of[index[b]]] = chosen.shift_rows(src, b)
    return out, chosen, ""


def _cyclic_solve(model: mujoco.MjModel, data: mujoco.MjData, cyc: Cyclic, keep: np.ndarray,
                  rhs: np.ndarray, out: np.ndarray) -> None:
    """Rows of M^-1 ``rhs`` into ``out``: solved for all but blades 1 ... N-1, turned for those."""
    row_of = _row_of(cyc.size, keep)
    others = np.zeros(cyc.size, dtype=bool)
    others[cyc.index[1:].ravel()] = True
    direct = row_of[keep[~others[keep]]]
    part = np.zeros((direct.size, cyc.size))
    mujoco.mj_solveM(model, data, part, np.ascontiguousarray(rhs[direct]))
    out[direct] = part
    src = out[row_of[cyc.index[0]]]
    for b in range(1, cyc.n_blades):
        out[row_of[cyc.index[b]]] = cyc.shift_rows(src, b)


def linearise(
    model: mujoco.MjModel,
    eq: Equilibrium,
    *,
    linearisation: str = "analytic_vel",
    eps: float = FD_EPS,
    dt: float = LINEARISE_DT,
    centered: bool = True,
    data: mujoco.MjData | None = None,
    cyclic: bool | None = None,
) -> LinearSystem:
    """Linearise the model about ``eq`` with the rotor speed prescribed.

    Parameters
    ----------
    model : mujoco.MjModel
        The model the equilibrium belongs to.
    eq : Equilibrium
        The spun-up equilibrium.
    linearisation : str
        ``"analytic_vel"`` (default: analytic velocity derivatives, centred
        differences of the forces in q only: about 3x faster than
        ``"transition"`` on the 32-body blade, frequencies within 1e-8 of it;
        models with active constraints are refused), ``"transition"``
        (``mjd_transitionFD``) or ``"inverse"`` (``mjd_inverseFD``).
    eps : float
        Finite-difference step [m or rad].
    centered : bool
        Centred (default) or forward differences. Forward differences cost
        half the model evaluations (2 nv + 1 instead of 4 nv + 1) and keep the
        Princeton blade's 17 frequencies within 6e-7 of centred ones, but
        bias the velocity Jacobian by O(eps): neutral modes then show
        spurious growth rates up to 1.3e-4 1/s at 6 Hz, above the stability
        threshold. Use them for frequencies only. With ``"analytic_vel"``
        only positions are differenced (velocities are analytic), so the
        bias of neutral growth rates is 1.1e-8 1/s there. The ``"inverse"``
        path ignores it (``mjd_inverseFD`` has no such option).
    dt : float
        Time step [s] of the differentiated Euler step (transition only).
    data : mujoco.MjData, optional
        Scratch data to reuse (overwritten); saves an allocation per call
        where many linearisations of one model are made (Floquet samples).
    cyclic : bool, optional
        Use the cyclic symmetry of a rotor of identical, evenly spaced blades
        on an isotropic hub and support (:mod:`rotorsim.analysis.cyclic`).
        None (default): where the model has it. ``analytic_vel`` then
        differences only blade 0's, the hub's and the support's DOFs and
        turns blade 0's rows into the others' (checked against differenced
        rows of the other blades); every path records it in
        :attr:`LinearSystem.cyclic`, so that the eigen-solvers work per nodal
        diameter. False: the full linearisation, all DOFs differenced and no
        symmetry recorded. True: as None, but a rotor without the symmetry is
        an error.

    Returns
    -------
    LinearSystem
    """
    if linearisation not in LINEARISATIONS:
        raise ValueError(f"linearisation must be one of {', '.join(map(repr, LINEARISATIONS))}, "
                         f"got {linearisation!r}")
    if not (eps > 0):
        raise ValueError(f"eps must be positive, got {eps!r}")
    nv = model.nv
    drive = drive_dof(model)
    keep = np.array([i for i in range(nv) if i != drive], dtype=int)
    springs = model.jnt_stiffness[model.dof_jntid[keep]].copy()
    names = _dof_names(model, keep)
    common: dict[str, Any] = dict(speed_hz=eq.speed_hz, dof_names=names, eps=eps,
                                  spring_stiffness=springs, fingerprint=eq.fingerprint)
    if linearisation != "analytic_vel":
        cyc, note = (None, "not asked for") if cyclic is False else _symmetry(model)
        if cyclic is True and cyc is None:
            raise ValueError(f"cyclic=True, but the rotor has no cyclic symmetry: {note}")
        common.update(cyclic=None if cyc is None else _restrict(cyc, keep), cyclic_note=note)
    if linearisation == "analytic_vel":
        data = state_data(model, eq, data)
        mats = _analytic_vel(model, data, eq, keep, eps, centered, cyclic)
        return LinearSystem(linearisation="analytic_vel", dt=0.0, transition=None, **mats,
                            **common)
    if linearisation == "inverse":
        data = state_data(model, eq, data)
        data.qacc[:] = 0.0
        dfdq, dfdv = np.zeros((nv, nv)), np.zeros((nv, nv))
        # M = df/da exactly: take it from mj_fullM instead of differencing.
        # flg_actuation = 1: actuator forces (a damper as a servo) are forces
        # of the system, as on the other paths. (Its place once held
        # ``centered``, which mjd_inverseFD has no use for.)
        mujoco.mjd_inverseFD(model, data, eps, 1, dfdq, dfdv, None, None, None, None, None)
        full = np.zeros((nv, nv))
        mujoco.mj_fullM(model, data, full)
        sub = np.ix_(keep, keep)
        # mjd_inverseFD returns transposed Jacobians (column = output).
        return LinearSystem(linearisation="inverse", dt=0.0, transition=None,
                            mass=full[sub].copy(), damping=dfdv.T[sub].copy(),
                            stiffness=dfdq.T[sub].copy(), **common)

    if not (dt > 0):
        raise ValueError(f"dt must be positive, got {dt!r}")
    data = state_data(model, eq, data)
    full = np.zeros((nv, nv))
    mujoco.mj_fullM(model, data, full)
    saved = (model.opt.timestep, model.opt.integrator, model.opt.disableflags)
    model.opt.timestep = dt
    model.opt.integrator = mujoco.mjtIntegrator.mjINT_EULER
    # Explicit damping keeps the step v+ = v + dt a(q, v) exactly, so that
    # the continuous Jacobian can be recovered from it (see state_matrix()).
    model.opt.disableflags |= int(mujoco.mjtDisableBit.mjDSBL_EULERDAMP)
    try:
        a = np.zeros((2 * nv + model.na, 2 * nv + model.na))
        mujoco.mjd_transitionFD(model, data, eps, int(centered), a, None, None, None)
    finally:
        model.opt.timestep, model.opt.integrator, model.opt.disableflags = saved
    rows = np.concatenate([keep, nv + keep])
    return LinearSystem(linearisation="transition", dt=dt, transition=a[np.ix_(rows, rows)].copy(),
                        mass=full[np.ix_(keep, keep)].copy(), damping=None, stiffness=None,
                        **common)
