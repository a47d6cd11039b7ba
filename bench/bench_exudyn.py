"""Per-speed cost of rotorsim's single-blade pipeline against Exudyn on the same chain.

Issue 12: the 32-body Princeton blade per rotor speed -- ``equilibrium`` +
``linearise`` + ``modes(lin, 20)`` -- against Exudyn (``pip install
rotorsim[bench]``, exudyn >= 1.13) on the same Hencky chain, in the same run:

    python bench/bench_exudyn.py [--repeat 15] [--speed 6.0] [--bodies 32]

The Exudyn model is read from rotorsim's compiled MuJoCo model (the MJCF of
``rotorsim.build.to_xml``), so that masses, inertias, mass centres, joint
offsets, axes, springs and spring references are the same numbers: one
``ObjectKinematicTree`` link per MuJoCo joint, in MuJoCo's order (drive
RevoluteZ; per segment PrismaticX axial, RevoluteX torsion, RevoluteY flap,
RevoluteZ lag), the body's mass on the last link of its joints, bodies without
joints (the rotor body and the Hencky root piece) lumped into the link they
are fixed to; the joint springs are the tree's P "control" (jointPControlVector,
jointPositionOffsetVector = MuJoCo's qpos_spring). MuJoCo's flap axis is
(0, -1, 0); Exudyn's RevoluteY turns about +y, so its flap coordinate is minus
MuJoCo's (same dynamics, the spring is symmetric). The hub speed is prescribed
by a CoordinateConstraint holding the drive angle (its velocity is the
initial velocity 2 pi n, which the static solver keeps): ``mbs.SolveStatic``
gives the spun-up equilibrium, and ``mbs.ComputeODE2Eigenvalues(
computeComplexEigenvalues=True)`` the complex eigenvalues with Coriolis
(Exudyn's velocity Jacobian at the spun-up state) on the nullspace of the
constraint, i.e. without the drive. Exudyn's ``constrainedCoordinates``
cannot be used for this: with ``computeComplexEigenvalues`` it fails in 1.13.6
(it sizes its zero blocks with the unreduced coordinate count). The Exudyn
system is rebuilt per speed, and its time is the whole per-speed work: build,
assemble, static solve, Jacobians and eigen-solve.

Validation (printed first): the lowest 20 frequencies of both at 0 Hz and at
``--speed``. On the 32-body blade (0 and 6 Hz) they agree to 6e-9 relative,
except the lag modes, where rotorsim is up to 2.4e-6 (lag 1; lag 2 6e-8,
lag 3 8e-9 ... 2e-8) above: rotorsim's drive is not exactly prescribed but a
joint with 1e9 kg m^2 of armature, which the blade (about 4.8e3 kg m^2 about
the spin axis) turns a little. The "Exudyn+armature" column shows it: Exudyn
with a free drive carrying that armature matches all 20 of rotorsim's
frequencies to 5.4e-9 (0 Hz; 2e-11 with ``analytic_vel``) and 1.1e-8 (6 Hz),
the finite-difference level of the two linearisations (Exudyn's Jacobian
step is set to 1e-5 relative, see ``_settings``).

Timing: rotorsim's model is built once (as in a speed sweep); per speed, each
rotorsim variant (``linearisation="transition"``, ``"analytic_vel"`` and
whatever ``linearise``'s default is at run time, called without the keyword)
and Exudyn are called in turn, the order rotated each round, so that load on
the shared cores hits all of them; medians over ``--repeat`` rounds. BLAS is
pinned to one thread (threadpoolctl) for both. Columns: median and least
time [ms], the ratio of medians to Exudyn's, "paired" (the median over
rounds of the ratio to that round's Exudyn time, steadier under load) and the
ratio to "Exudyn lean", a cheaper Exudyn pipeline given for reference: the
same Jacobians, the drive deleted, ``scipy.linalg.eigvals`` of the
first-order matrix without eigenvectors. Nothing here is asserted.
"""

from __future__ import annotations

import argparse
import inspect
import statistics
import time
from dataclasses import dataclass, field

import mujoco
import numpy as np
import scipy.linalg
import threadpoolctl

from rotorsim import build_model, equilibrium, linearise, modes
from rotorsim.examples import princeton_blade

try:
    import exudyn as exu
    from exudyn.itemInterface import (
        MarkerNodeCoordinate,
        NodeGenericODE2,
        NodePointGround,
        ObjectConnectorCoordinate,
        ObjectKinematicTree,
    )
except ImportError as err:  # pragma: no cover - optional bench dependency
    raise SystemExit("bench_exudyn needs exudyn: pip install 'rotorsim[bench]'") from err

#: Oscillatory modes kept per speed (as ``modes(lin, 20)``).
N_MODES = 20


@dataclass
class Link:
    """One Exudyn link = one MuJoCo joint, with the mass that moves with it alone."""

    joint_type: str
    offset: np.ndarray
    stiffness: float
    reference: float
    name: str
    parts: list = field(default_factory=list)
    mass: float = 0.0
    com: np.ndarray = field(default_factory=lambda: np.zeros(3))
    inertia: np.ndarray = field(default_factory=lambda: np.zeros((3, 3)))


def _quat2mat(q: np.ndarray) -> np.ndarray:
    r = np.zeros(9)
    mujoco.mju_quat2Mat(r, np.asarray(q, dtype=float))
    return r.reshape(3, 3)


def mujoco_chain(model: mujoco.MjModel) -> list[Link]:
    """The MuJoCo chain (world -> rotor -> blade bodies) as KinematicTree links.

    Supports what the single-blade Hencky chain uses: a serial chain, body
    frames without rotation, joints at the body origin along +-x, +-y, +-z;
    anything else raises. Inertias may have any principal axes (iquat).
    """
    links: list[Link] = []
    carried = np.zeros(3)  # position of the current body frame in the last link's frame
    for b in range(1, model.nbody):
        if model.body_parentid[b] != b - 1 or not np.allclose(model.body_quat[b], [1, 0, 0, 0]):
            raise NotImplementedError("only a serial chain of unrotated body frames")
        rot = _quat2mat(model.body_iquat[b])
        inertia = rot @ np.diag(model.body_inertia[b]) @ rot.T
        mass, com = float(model.body_mass[b]), model.body_ipos[b].copy()
        n_jnt = int(model.body_jntnum[b])
        if n_jnt == 0:  # welded to the last link
            carried = carried + model.body_pos[b]
            links[-1].parts.append((mass, carried + com, inertia))
            continue
        offset = carried + model.body_pos[b]
        for k in range(n_jnt):
            j = int(model.body_jntadr[b]) + k
            axis = model.jnt_axis[j]
            i = int(np.argmax(np.abs(axis)))
            if not np.isclose(abs(axis[i]), 1.0) or not np.allclose(model.jnt_pos[j], 0.0):
                raise NotImplementedError("only joints at the body origin along a body axis")
            sign = float(np.sign(axis[i]))
            slide = model.jnt_type[j] == mujoco.mjtJoint.mjJNT_SLIDE
            links.append(Link(
                joint_type=("Prismatic" if slide else "Revolute") + "XYZ"[i],
                offset=offset if k == 0 else np.zeros(3),
                stiffness=float(model.jnt_stiffness[j]),
                # Exudyn's coordinate is sign x MuJoCo's (axis -y -> RevoluteY).
                reference=sign * float(model.qpos_spring[model.jnt_qposadr[j]]),
                name=mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_JOINT, j),
            ))
        links[-1].parts.append((mass, com, inertia))
        carried = np.zeros(3)
    for link in links:
        link.mass = sum(p[0] for p in link.parts)
        if link.mass > 0.0:
            link.com = sum(p[0] * p[1] for p in link.parts) / link.mass
        for m_i, c_i, i_i in link.parts:  # parallel axes to the link's mass centre
            d = c_i - link.com
            link.inertia = link.inertia + i_i + m_i * (d @ d * np.eye(3) - np.outer(d, d))
    return links


def _settings() -> exu.SimulationSettings:
    sims = exu.SimulationSettings()
    sims.staticSolver.verboseMode = 0
    sims.staticSolver.newton.relativeTolerance = 1e-10
    sims.staticSolver.newton.absoluteTolerance = 1e-10
    # Step of Exudyn's numerical Jacobians (K, and D with Coriolis): the default
    # 1e-7 (x max(|q|, 0.01)) is roundoff-bound and moves Coriolis-coupled close
    # pairs by 1e-6 (8 bodies, 6 Hz: lag / elongation near 158 Hz); 1e-5 is
    # converged (1e-4 gives the same to 1e-10). It costs no time.
    sims.staticSolver.newton.numericalDifferentiation.relativeEpsilon = 1e-5
    sims.solution.file.write = False
    sims.linearSolver.solverType = exu.LinearSolverType.EXUdense
    return sims


def exudyn_system(links: list[Link], speed_hz: float, *, drive_armature: float | None = None):
    """The chain as an Exudyn KinematicTree spinning at ``speed_hz``.

    The drive (link 0) is held by a CoordinateConstraint; with
    ``drive_armature`` it is free instead and carries that much extra inertia
    about z (rotorsim's MuJoCo drive), for the validation only.
    """
    sc = exu.SystemContainer()
    mbs = sc.AddSystem()
    n = len(links)
    qt0 = np.zeros(n)
    qt0[0] = 2.0 * np.pi * speed_hz
    node = mbs.AddNode(NodeGenericODE2(
        referenceCoordinates=[0.0] * n, initialCoordinates=[0.0] * n,
        initialCoordinates_t=qt0.tolist(), numberOfODE2Coordinates=n))
    inertias = [link.inertia for link in links]
    stiffness = [link.stiffness for link in links]
    if drive_armature is not None:
        inertias[0] = inertias[0] + np.diag([0.0, 0.0, drive_armature])
        stiffness[0] = 1.0e6  # holds the drive angle in the static solve; removed below
    tree = mbs.AddObject(ObjectKinematicTree(
        nodeNumber=node,
        jointTypes=[getattr(exu.JointType, link.joint_type) for link in links],
        linkParents=list(range(-1, n - 1)),
        jointTransformations=exu.Matrix3DList([np.eye(3)] * n),
        jointOffsets=exu.Vector3DList([link.offset.tolist() for link in links]),
        linkInertiasCOM=exu.Matrix3DList(inertias),
        linkCOMs=exu.Vector3DList([link.com.tolist() for link in links]),
        linkMasses=[link.mass for link in links],
        jointPControlVector=stiffness,
        jointDControlVector=[0.0] * n,
        jointPositionOffsetVector=[link.reference for link in links],
        jointVelocityOffsetVector=qt0.tolist(),
    ))
    if drive_armature is None:
        ground = mbs.AddNode(NodePointGround())
        m_ground = mbs.AddMarker(MarkerNodeCoordinate(nodeNumber=ground, coordinate=0))
        m_drive = mbs.AddMarker(MarkerNodeCoordinate(nodeNumber=node, coordinate=0))
        mbs.AddObject(ObjectConnectorCoordinate(markerNumbers=[m_ground, m_drive]))
    mbs.Assemble()
    return sc, mbs, tree


def _oscillatory_hz(eigenvalues: np.ndarray, n_modes: int) -> np.ndarray:
    lam = np.asarray(eigenvalues, dtype=complex)
    return np.sort(lam.imag[lam.imag > 1e-6])[:n_modes] / (2.0 * np.pi)


def _lean_eigenvalues(mbs, sims, fixed: list[int]) -> np.ndarray:
    """Eigenvalues only, from the same Jacobians as ``ComputeODE2Eigenvalues``.

    M, K = -d(rhs)/dq and D = -d(rhs)/dq_t of Exudyn's static solver at the
    initial state, the ``fixed`` coordinates deleted, then the eigenvalues
    (no vectors) of the first-order system [[0, I], [-M^-1 K, -M^-1 D]].
    """
    solver = exu.MainSolverStatic()
    solver.InitializeSolver(mbs, sims)
    n = solver.GetODE2size()
    solver.ComputeMassMatrix(mbs)
    mass = np.array(solver.GetSystemMassMatrix())
    solver.ComputeJacobianODE2RHS(mbs, scalarFactor_ODE2=-1.0, scalarFactor_ODE2_t=0.0,
                                  scalarFactor_ODE1=0.0)
    stiff = np.array(solver.GetSystemJacobian())[:n, :n]
    solver.ComputeJacobianODE2RHS(mbs, scalarFactor_ODE2=0.0, scalarFactor_ODE2_t=-1.0,
                                  scalarFactor_ODE1=0.0)
    damp = np.array(solver.GetSystemJacobian())[:n, :n]
    solver.FinalizeSolver(mbs, sims)
    keep = np.setdiff1d(np.arange(n), fixed)
    mass, stiff, damp = (a[np.ix_(keep, keep)] for a in (mass, stiff, damp))
    m = len(keep)
    rhs = np.linalg.solve(mass, np.hstack([stiff, damp]))
    a = np.block([[np.zeros((m, m)), np.eye(m)], [-rhs[:, :m], -rhs[:, m:]]])
    return scipy.linalg.eigvals(a, overwrite_a=True, check_finite=False)


def exudyn_modes(links: list[Link], speed_hz: float, n_modes: int = N_MODES, *,
                 drive_armature: float | None = None, lean: bool = False,
                 phases: dict | None = None) -> np.ndarray:
    """Build, spin-up equilibrium, complex eigenvalues: the lowest frequencies [Hz].

    ``lean``: :func:`_lean_eigenvalues` instead of ``mbs.ComputeODE2Eigenvalues``.
    """
    t0 = time.perf_counter()
    sc, mbs, tree = exudyn_system(links, speed_hz, drive_armature=drive_armature)
    sims = _settings()
    t1 = time.perf_counter()
    mbs.SolveStatic(sims)
    # ComputeODE2Eigenvalues works at the initial state: make the equilibrium it.
    q = mbs.systemData.GetODE2Coordinates()
    mbs.systemData.SetODE2Coordinates(q, configuration=exu.ConfigurationType.Initial)
    if drive_armature is not None:  # free drive: drop its static holding spring
        free = [0.0] + [link.stiffness for link in links[1:]]
        mbs.SetObjectParameter(tree, "jointPControlVector", free)
    t2 = time.perf_counter()
    if lean:
        lam = _lean_eigenvalues(mbs, sims, fixed=[] if drive_armature is not None else [0])
    else:
        lam, _ = mbs.ComputeODE2Eigenvalues(sims, computeComplexEigenvalues=True,
                                            useAbsoluteValues=False)
    out = _oscillatory_hz(lam, n_modes)
    del mbs, sc
    t3 = time.perf_counter()
    if phases is not None:
        for key, t in (("build", t1 - t0), ("static", t2 - t1), ("eigen", t3 - t2)):
            phases.setdefault(key, []).append(t)
    return out


def rotorsim_modes(model: mujoco.MjModel, speed_hz: float, linearisation: str | None,
                   n_modes: int = N_MODES, *, phases: dict | None = None) -> np.ndarray:
    """rotorsim per speed: equilibrium + linearise + modes(lin, 20); None: the default."""
    t0 = time.perf_counter()
    eq = equilibrium(model, speed_hz)
    t1 = time.perf_counter()
    kw = {} if linearisation is None else {"linearisation": linearisation}
    lin = linearise(model, eq, **kw)
    t2 = time.perf_counter()
    out = modes(lin, n_modes).frequencies_hz
    t3 = time.perf_counter()
    if phases is not None:
        for key, t in (("equilibrium", t1 - t0), ("linearise", t2 - t1), ("modes", t3 - t2)):
            phases.setdefault(key, []).append(t)
    return out


def _default_linearisation() -> str:
    return str(inspect.signature(linearise).parameters["linearisation"].default)


def validate(model, links, speeds, n_show: int) -> None:
    drive_armature = float(model.dof_armature[0])
    for speed in speeds:
        f_rs = rotorsim_modes(model, speed, "transition")
        f_rs_av = rotorsim_modes(model, speed, "analytic_vel")
        f_ex = exudyn_modes(links, speed)
        f_arm = exudyn_modes(links, speed, drive_armature=drive_armature)
        f_lean = exudyn_modes(links, speed, lean=True)
        counts = [len(f) for f in (f_rs, f_rs_av, f_ex, f_arm, f_lean)]
        if min(counts) < N_MODES:
            print(f"note: fewer than {N_MODES} modes came back (rotorsim transition, "
                  f"analytic_vel, Exudyn, +armature, lean): {counts}")
        n = min(counts)
        print(f"\n{speed:g} Hz: lowest {min(n_show, n)} frequencies [Hz]")
        head = (f"{'#':>3} {'rotorsim':>13} {'Exudyn':>13} {'rs/ex - 1':>10} "
                f"{'analytic_vel/ex-1':>18} {'Exudyn+armature':>16} {'rs/(ex+arm)-1':>14}")
        print(head)
        print("-" * len(head))
        for i in range(min(n_show, n)):
            print(f"{i + 1:>3} {f_rs[i]:>13.8f} {f_ex[i]:>13.8f} {f_rs[i] / f_ex[i] - 1:>10.1e} "
                  f"{f_rs_av[i] / f_ex[i] - 1:>18.1e} {f_arm[i]:>16.8f} "
                  f"{f_rs[i] / f_arm[i] - 1:>14.1e}")
        print(f"max |rs/ex - 1| over the lowest {n}: {np.max(np.abs(f_rs[:n] / f_ex[:n] - 1)):.1e}"
              f"; against Exudyn with the drive armature "
              f"{drive_armature:.0e} kg m^2: {np.max(np.abs(f_rs[:n] / f_arm[:n] - 1)):.1e}"
              f"; Exudyn lean against Exudyn: {np.max(np.abs(f_lean[:n] / f_ex[:n] - 1)):.1e}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=15, help="timed rounds (default 15)")
    parser.add_argument("--speed", type=float, default=6.0, help="rotor speed [Hz] (default 6)")
    parser.add_argument("--bodies", type=int, default=32, help="bodies in the chain (default 32)")
    parser.add_argument("--show", type=int, default=12, help="frequencies printed per speed")
    args = parser.parse_args()

    default = _default_linearisation()
    print(f"exudyn {exu.__version__}, mujoco {mujoco.__version__}; princeton-blade x"
          f"{args.bodies}; linearise's default linearisation: {default!r}; BLAS: 1 thread")
    with threadpoolctl.threadpool_limits(1):
        model = build_model(princeton_blade(n_bodies=args.bodies))
        links = mujoco_chain(model)
        print(f"MuJoCo nv = {model.nv}; Exudyn links = {len(links)} "
              f"({' '.join(link.joint_type for link in links[:5])} ...)")
        validate(model, links, sorted({0.0, args.speed}), args.show)

        phases: dict[str, dict[str, list[float]]] = {"Exudyn": {}, "transition": {},
                                                     "analytic_vel": {}}
        variants: dict[str, object] = {
            "rotorsim transition": lambda: rotorsim_modes(
                model, args.speed, "transition", phases=phases["transition"]),
            "rotorsim analytic_vel": lambda: rotorsim_modes(
                model, args.speed, "analytic_vel", phases=phases["analytic_vel"]),
            f"rotorsim default ({default})": lambda: rotorsim_modes(model, args.speed, None),
        }
        variants["Exudyn"] = lambda: exudyn_modes(links, args.speed, phases=phases["Exudyn"])
        variants["Exudyn lean (eigenvalues only)"] = lambda: exudyn_modes(links, args.speed,
                                                                         lean=True)
        names = list(variants)
        for f in variants.values():  # warm-up, untimed
            f()
        for p in phases.values():
            p.clear()
        times: dict[str, list[float]] = {k: [] for k in names}
        for r in range(args.repeat):
            order = names[r % len(names):] + names[:r % len(names)]
            for name in order:
                t = time.perf_counter()
                variants[name]()
                times[name].append(time.perf_counter() - t)

    ex = statistics.median(times["Exudyn"])
    lean = statistics.median(times["Exudyn lean (eigenvalues only)"])
    print(f"\nper speed at {args.speed:g} Hz, {args.repeat} alternated rounds")
    head = (f"{'pipeline':<36} {'median ms':>10} {'min ms':>8} {'/ Exudyn':>9} {'paired':>7} "
            f"{'/ lean':>7}")
    print(head)
    print("-" * len(head))
    for name in names:
        med = statistics.median(times[name])
        paired = statistics.median(a / b for a, b in zip(times[name], times["Exudyn"],
                                                          strict=True))
        print(f"{name:<36} {1e3 * med:>10.1f} {1e3 * min(times[name]):>8.1f} {med / ex:>9.2f} "
              f"{paired:>7.2f} {med / lean:>7.2f}")
    print("/ Exudyn: ratio of medians; paired: median over rounds of the ratio to that "
          "round's Exudyn time; / lean: ratio of medians to Exudyn lean")
    for who, ph in phases.items():
        print(f"{who} phases (median ms): " + ", ".join(
            f"{k} {1e3 * statistics.median(v):.1f}" for k, v in ph.items()))
    print("issue 12 target: rotorsim / Exudyn <= 0.6")


if __name__ == "__main__":
    main()
