"""Rotating-beam finite elements: blade and rotor eigenmodes (GYRBLAD and beyond).

Two assemblies stand behind :func:`fe_modes`. The paper's uniform clamped
blades with the default options take the GYRBLAD path described below
(:func:`rotorsim.reference.fe_assembly.assemble`, which reproduces Tables
7-10 to the printed digit). Every other description -- section tables,
twist, cg offset, point masses, hinges, rigid blades, differing blades --
and the options (Timoshenko shear, rotary inertia, trapeze effect,
propeller moment) take the general path
(:func:`rotorsim.reference.fe_rotor.assemble_rotor`, which equals the
GYRBLAD path to round-off where both apply); ``docs/fe-reference.md``
describes it.

Model (GYRBLAD path)
--------------------
Each blade is a straight Euler-Bernoulli beam of ``n_elements`` equal
elements: Hermite cubics for lag v and flap w (nodal DOFs v, v', w, w'),
linear elements for axial u and torsion alpha. The section rotations are
``(alpha, beta, gamma) = (alpha, -w', v')``. The mass is consistent and
includes the section's rotary inertia (rho*I_flap on w', rho*I_lag on v',
rho*(I_flap + I_lag) on alpha). Without a hub the blade root is clamped at
``root_offset`` from the spin axis; with a hub, every blade root is clamped
to one hub node with six springs (x, y, z, rx, ry, rz) that turn with the
rotor, the rotor plane ``shaft_offset`` above the node on a rigid massless
shaft. Blade k sits at azimuth psi_k = 2 pi k / N.

Rotating-frame terms (derivation)
---------------------------------
Everything is written in the frame spinning at Omega about z. A section of
blade k is a rigid body with centroid ``c = c0 + c1 + c2`` and orientation
``Q = Rot(phi) Rot(Rz(psi_k) theta) Rz(psi_k)`` (orders 0, 1, 2 in the
DOFs), where ``c0 = r Rz e_x + h e_z`` (r radius [m], h shaft offset),
``c1 = d + phi x c0 + Rz delta`` (d, phi: hub translation and rotation;
delta = (u, v, w)), ``c2 = phi x (phi x c0)/2 + phi x Rz delta`` plus the
foreshortening of the bent axis. Its kinetic energy is

    T = m/2 |c' + Omega e_z x c|^2 + 1/2 (Omega e_z + w_r)^T J (Omega e_z + w_r),

with J = Q J_b Q^T (J_b = diag(rho*I_p, rho*I_flap, rho*I_lag) per length)
and w_r the rotating-frame angular velocity. The quadratic part gives, with
chi = phi + Rz theta (first order), A = dc1/dq, B = dchi/dq, E the matrix of
``a^T E b = (a x b)_z`` and P = diag(1, 1, 0):

- mass   M = int m A^T A + B^T J0 B;
- Coriolis/gyroscopic  G = Omega int (-2 m A^T E A + B^T (I_zz E - J0 E - E J0) B)
  (terms c0 x c2' and e_z.chi2' are time derivatives and drop out);
- centrifugal  K_Omega = -Omega^2 int (m (A^T P A + Hess(Pc0 . c2))
  + B^T (S^T J0 S - I_zz P) B), S chi = chi x e_z.

For a single blade this is: Coriolis 2 Omega mu between u and v (``-2 Omega mu
v'`` in the u equation), gyroscopic 2 Omega rho*I_flap between alpha and beta,
softening -mu Omega^2 on u and v and -rho*I_flap Omega^2 on beta, torsion
stiffening (rho*I_lag - rho*I_flap) Omega^2 on alpha. The foreshortening
term of Hess(Pc0 . c2) integrates by parts into the geometric stiffness
``N_x (v'^2 + w'^2)/2``, ``N_x(r) = mu Omega^2 (R^2 - r^2)/2``, R = e + L,
integrated exactly (``axial_force="exact"``) or taken constant at each
element's midpoint (``"midpoint"``, GYRBLAD). The hub-rotation terms of
Hess(Pc0 . c2) integrate by parts the same way into N_x acting on the total
slopes (v' + phi_z, w' - phi_y) plus rigid-lever terms; the midpoint rule is
applied to the total slopes, which is what reproduces Table 10 to the printed
digit (applying it to the blade slopes only leaves errors up to 8e-5 Hz on
the hub-coupled ND0/ND1 modes at 6 Hz). The hub node adds its own rigid-body terms
(mass, inertia), the springs (``rotorsim.build.physics.hub_stiffness``; ``inf`` =
DOF struck out) and dampers. Blade damping is beta * K_elastic (``damping_time``). The
static axial stretch under the centrifugal load is not included (as GYRBLAD).

The first-order form ``[[0, I], [-K, -D]] z = lambda diag(I, M) z`` is solved
densely for small models and by shift-invert Arnoldi otherwise.

:func:`fe_modes` returns the modes as :class:`rotorsim.common.modes.Modes`,
the result every method shares, labelled by the same classifier
(:mod:`rotorsim.common.labels`) as the MuJoCo chain's, so that tables,
tracking and span-wise shapes work on them unchanged.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np
from numpy.typing import NDArray

from rotorsim.common.modes import Modes
from rotorsim.reference.fe_assembly import (
    KINDS,
    NODE_DOF_KINDS,
    NODE_DOFS,
    Assembly,
    assemble,
)
from rotorsim.reference.fe_options import FeOptions
from rotorsim.reference.fe_results import labelled, labelled_general
from rotorsim.reference.fe_rotor import assemble_rotor
from rotorsim.reference.fe_solve import solve
from rotorsim.spec import RotorSpec

__all__ = [
    "CG_OFFSET_NOTE",
    "NODE_DOFS",
    "NODE_DOF_KINDS",
    "Extrapolation",
    "FeOptions",
    "converged_blade_frequencies",
    "dominant_kinds",
    "fe_assemble",
    "fe_modes",
    "richardson",
]


def _check_args(rotor: RotorSpec, speed_hz: float, n_elements: int, n_modes: int) -> float:
    if not isinstance(rotor, RotorSpec):
        raise ValueError(f"rotor must be a RotorSpec, got {type(rotor).__name__}")
    number = (int, float, np.integer, np.floating)
    if isinstance(speed_hz, bool) or not isinstance(speed_hz, number):
        raise ValueError(f"speed_hz must be a number, got {speed_hz!r}")
    speed = float(speed_hz)
    if not math.isfinite(speed) or speed < 0:
        raise ValueError(f"speed_hz must be finite and non-negative, got {speed_hz!r}")
    for name, value in (("n_elements", n_elements), ("n_modes", n_modes)):
        if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < 1:
            raise ValueError(f"{name} must be an integer >= 1, got {value!r}")
    if rotor.support is not None:
        # Solving without it would answer for another rotor (blades on a
        # rigid shaft) under this one's name.
        raise ValueError(f"{rotor.name} stands on a fixed-frame support ([support]), which the "
                         "FE reference does not model: use the MuJoCo model (--method mbs), "
                         "or remove the support to analyse the rotor on a rigid shaft")
    for k, blade in enumerate(rotor.blades):
        table = blade.sections
        twisted = table is not None and table.has("twist_deg") and any(table.twist_deg)
        if twisted and ("flap" in blade.dofs) != ("lag" in blade.dofs):
            # The chain then bends about the twisted principal axis alone; the
            # FE would hold the rotor plane's v (or w) instead, another blade.
            kept = "flap" if "flap" in blade.dofs else "lag"
            raise ValueError(f"blade {k} is twisted and bends in {kept} only (blade.dofs "
                             f"{list(blade.dofs)}): the chain then bends about the twisted "
                             f"principal {kept} axis, which the FE reference cannot hold; keep "
                             "both flap and lag, or use --method mbs")
    return speed


def _gyrblad_path(rotor: RotorSpec, opts: FeOptions) -> bool:
    """Whether the (validated, bit-stable) GYRBLAD assembly applies."""
    return opts.is_gyrblad and rotor.identical_blades and rotor.blade.is_uniform


def _assemble(rotor: RotorSpec, speed: float, n_elements: int, opts: FeOptions,
              general: bool) -> Assembly:
    if not general and _gyrblad_path(rotor, opts):
        return assemble(rotor, speed, n_elements, opts.axial_force)
    return assemble_rotor(rotor, speed, n_elements, opts)


def fe_assemble(rotor: RotorSpec, speed_hz: float, *, n_elements: int = 32,
                axial_force: str = "midpoint", shear: str = "euler", kappa: float = 5.0 / 6.0,
                mass_shape: str = "element", rotary_inertia: bool = True,
                trapeze: bool = False, propeller_moment: bool = True,
                general: bool = False) -> Assembly:
    """Sparse matrices M, G, C, K of the rotating FE model (free DOFs only).

    Parameters
    ----------
    rotor : RotorSpec
        Rotor description.
    speed_hz : float
        Rotor speed n [Hz], >= 0.
    n_elements : int
        Elements per elastic blade, >= 1.
    axial_force, shear, kappa, mass_shape, rotary_inertia, trapeze, propeller_moment
        Modelling options, see :func:`fe_modes`.
    general : bool
        Use the general assembly even where the GYRBLAD one applies (for
        checks; the two agree to round-off).

    Returns
    -------
    Assembly
        See :class:`rotorsim.reference.fe_assembly.Assembly`.
    """
    speed = _check_args(rotor, speed_hz, n_elements, 1)
    opts = FeOptions(axial_force=axial_force, shear=shear, kappa=kappa,
                     mass_shape=mass_shape, rotary_inertia=rotary_inertia, trapeze=trapeze,
                     propeller_moment=propeller_moment)
    return _assemble(rotor, speed, int(n_elements), opts, general)


def _method_name(n_elements: int, opts: FeOptions) -> str:
    name = f"fe-{int(n_elements)}"
    if opts.axial_force != "midpoint":
        name += f"-{opts.axial_force}"
    if opts.shear != "euler":
        name += f"-{opts.shear}"
        if opts.kappa != 5.0 / 6.0:
            name += f"-kappa{opts.kappa:g}"
        if opts.mass_shape != "element":
            name += f"-{opts.mass_shape}mass"
    if not opts.rotary_inertia:
        name += "-norotary"
    if opts.trapeze:
        name += "-trapeze"
    if not opts.propeller_moment:
        name += "-nopropeller"
    return name


def fe_modes(rotor: RotorSpec, speed_hz: float, *, n_elements: int = 32,
             axial_force: str = "midpoint", n_modes: int = 20, shear: str = "euler",
             kappa: float = 5.0 / 6.0, mass_shape: str = "element",
             rotary_inertia: bool = True, trapeze: bool = False,
             propeller_moment: bool = True, general: bool = False) -> Modes:
    """Lowest oscillatory eigenmodes of a rotating blade or rotor.

    The defaults are the GYRBLAD model (``docs/paper-conventions.md``); the
    options and the general blades are described in ``docs/fe-reference.md``.

    Parameters
    ----------
    rotor : RotorSpec
        Rotor: ``n_blades`` blades (each ``rotor.blade_at(k)``: uniform,
        tabulated or rigid, with point masses and root hinges), clamped at
        ``blade.root_offset`` [m] (or hinged) on the rigid shaft when
        ``hub`` is None, else on the six-spring hub.
    speed_hz : float
        Rotor speed n [Hz] (Omega = 2 pi n), finite and >= 0.
    n_elements : int
        Finite elements per elastic blade (>= 1), from the hinge (or the
        root) to the tip.
    axial_force : str
        ``"midpoint"`` (default, GYRBLAD: N_x constant at each element's
        midpoint), ``"exact"`` (N_x(r) integrated exactly) or ``"average"``
        (constant at each element's mean, as a linear bar element carries).
    n_modes : int
        Number of modes wanted (>= 1); fewer come back if the model has fewer
        oscillatory modes.
    shear : str
        ``"euler"`` (default, Euler-Bernoulli) or ``"timoshenko"`` (shear
        flexible with ``kappa`` times the section's G*A; refused for a blade
        without ``ga``).
    kappa : float
        Shear coefficient [-] (default 5/6, a solid rectangle).
    mass_shape : str
        Mass interpolation of a Timoshenko element: ``"element"`` (default,
        its own shape functions) or ``"hermite"`` (the Euler-Bernoulli
        cubic's, as NASTRAN's beams; with it the FEMBS columns are matched,
        see ``docs/fe-reference.md``).
    rotary_inertia : bool
        Bending rotary inertia of the sections (default True). False keeps
        only their polar inertia as torsional mass.
    trapeze : bool
        Torsional stiffening N_x (I_y + I_z) / A added to G*J (default False).
    propeller_moment : bool
        The sections' centrifugal torsion moment (default True).
    general : bool
        Use the general assembly even for the paper's uniform blades (their
        GYRBLAD assembly is the default there; both agree to round-off).

    Returns
    -------
    Modes
        Eigenvalues [1/s] by frequency and labels (strain-energy shares per
        kind, nodal diameter, whirl); ``shapes`` over the DOFs ``hub/<x..rz>``
        (with a hub) then per blade ``blade<k>/hinge/<flap, lag, pitch>``
        (the hinges it has) and ``blade<k>/node<i>/<u, v, w, alpha, v', w'>``
        (nodes 1 .. n_elements; with ``shear="timoshenko"`` v', w' are the
        section rotations), normalised to unit modal mass (q^H M q = 1)
        with the largest component real positive, degenerate clusters of a
        rotor of identical blades re-based onto pure nodal diameters;
        ``weights``: the elastic stiffness diagonal (hub springs, 0 for rigid
        DOFs, then the blades; a hinge without spring: its centrifugal
        stiffness), the MAC metric; ``node_x`` and ``fe_shapes``: the
        span-wise u, v, w, alpha of every blade relative to its frame on the
        hub. Method ``fe-<n_elements>`` with a suffix per non-default option
        (``-exact``, ``-average``, ``-timoshenko``, ``-norotary``,
        ``-trapeze``, ``-nopropeller``).

    Raises
    ------
    ValueError
        For a bad ``rotor``, ``speed_hz``, ``n_elements``, ``n_modes`` or
        option, ``shear="timoshenko"`` on a blade without G*A, or a rotor on
        a fixed-frame support (not modelled).
    """
    speed = _check_args(rotor, speed_hz, n_elements, n_modes)
    opts = FeOptions(axial_force=axial_force, shear=shear, kappa=kappa,
                     mass_shape=mass_shape, rotary_inertia=rotary_inertia, trapeze=trapeze,
                     propeller_moment=propeller_moment)
    asm = _assemble(rotor, speed, int(n_elements), opts, general)
    lam, q = solve(asm, int(n_modes))
    nm = lam.size
    shares = {kind: 0.5 * np.real(np.sum(q.conj() * (asm.elastic[kind] @ q), axis=0))
              for kind in KINDS}
    total = sum(shares.values())
    total = np.where(total > 0, total, 1.0)
    shares = {kind: v / total for kind, v in shares.items()}
    full = np.zeros((asm.n_full, nm), dtype=complex)
    full[asm.free] = q
    method = _method_name(n_elements, opts)
    if not asm.dof_names:
        out = labelled(rotor, speed, asm, lam, full, shares, method=method, node_x=asm.node_x)
    else:
        out = labelled_general(rotor, speed, asm, lam, full, shares, method=method)
    if speed > 0.0 and _has_cg_offset(rotor):
        out = replace(out, solver_notes=(*out.solver_notes, CG_OFFSET_NOTE))
    return out


#: Note on an FE result at speed of a rotor with offset mass centres.
CG_OFFSET_NOTE = ("cg_offset at speed: the FE linearises about the undeformed blade and "
                  "leaves out the static lag bending the offset mass centre causes (its "
                  "effect grows as the offset squared; the MBS includes it; "
                  "docs/fe-reference.md)")


def _has_cg_offset(rotor: RotorSpec) -> bool:
    """Whether an elastic blade of ``rotor`` has a mass centre off its elastic axis."""
    return any(b.sections is not None and b.sections.has("cg_offset")
               and any(b.sections.cg_offset) for b in rotor.blades)


def _frozen(a: NDArray) -> NDArray:
    a = np.array(a)
    a.flags.writeable = False
    return a


def dominant_kinds(modes: Modes) -> list[str]:
    """Kind of the largest elastic-energy share of each mode.

    Parameters
    ----------
    modes : Modes
        Result of :func:`fe_modes`.

    Returns
    -------
    list of str
        ``"axial"``, ``"torsion"``, ``"flap"``, ``"lag"`` or ``"hub"`` per mode.
    """
    stack = np.stack([modes.shares[k] for k in KINDS])
    return [KINDS[i] for i in np.argmax(stack, axis=0)]


def _matched(modes: Modes) -> dict[tuple[str, int], float]:
    """Frequencies keyed by (dominant kind, order within that kind)."""
    out: dict[tuple[str, int], float] = {}
    count: dict[str, int] = {}
    for kind, f in zip(dominant_kinds(modes), modes.frequencies_hz, strict=True):
        count[kind] = count.get(kind, 0) + 1
        out[(kind, count[kind])] = float(f)
    return out


#: Theoretical convergence order of the frequencies per dominant kind.
_THEORY_ORDER = {"flap": 4.0, "lag": 4.0, "axial": 2.0, "torsion": 2.0, "hub": 4.0}


@dataclass(frozen=True, eq=False)
class Extrapolation:
    """Mesh-convergence study of the lowest modes (see :func:`richardson`).

    Attributes
    ----------
    elements : tuple of 3 int
        The meshes (elements per blade), each twice the previous.
    kinds : tuple of str
        Dominant energy kind of each mode.
    frequencies_hz : ndarray, (3, n_modes)
        Frequencies [Hz] on the three meshes.
    observed_order : ndarray, (n_modes,)
        log2((f1 - f2) / (f2 - f3)); NaN where the changes are not monotone
        or at round-off level (|f2 - f3| < 1e-8 f3).
    converged_hz : ndarray, (n_modes,)
        Extrapolated continuum frequencies [Hz], ascending.
    """

    elements: tuple[int, int, int]
    kinds: tuple[str, ...]
    frequencies_hz: NDArray[np.float64]
    observed_order: NDArray[np.float64]
    converged_hz: NDArray[np.float64]

    @property
    def labels(self) -> tuple[tuple[str, int], ...]:
        """(family, order) of each mode, as the classifier names them (axial: elongation)."""
        count: dict[str, int] = {}
        out = []
        for kind in self.kinds:
            fam = "elongation" if kind == "axial" else kind
            count[fam] = count.get(fam, 0) + 1
            out.append((fam, count[fam]))
        return tuple(out)


def richardson(rotor: RotorSpec, speed_hz: float, n_modes: int = 17,
               elements: tuple[int, int, int] = (64, 128, 256),
               method: str = "romberg", **options: object) -> Extrapolation:
    """Extrapolate the exact-rule FE frequencies to the continuum.

    The frequency error of this element family is a series in h^2: Hermite
    cubic bending converges as h^4, the linear axial and torsion elements as
    h^2, and at speed the lag modes carry an h^2 part through their Coriolis
    coupling to the axial DOF (observed orders 2 ... 4 there, 4.0 for flap,
    2.0 for torsion and elongation).

    Any blade works (tables, twist, cg offset, point masses, hinges): the
    series holds where every kink of the section data and every point mass
    sits on a node of all three meshes (otherwise the order drops); the
    tapered-blade fixture (stations at quarters, a tip mass) shows orders
    4.0 (flap), 2.0 (torsion, elongation) and 2 ... 4 (lag at speed), see
    ``docs/fe-reference.md``.

    Parameters
    ----------
    rotor : RotorSpec
        Rotor description.
    speed_hz : float
        Rotor speed n [Hz].
    n_modes : int
        Number of (lowest) modes returned.
    elements : tuple of 3 int
        Meshes (coarse, medium, fine), each twice the previous.
    method : str
        ``"romberg"`` (default): eliminate the h^2 and h^4 terms from the
        three meshes, f = (64 f3 - 20 f2 + f1)/45, right for pure and mixed
        orders; ``"observed"``: one Richardson step on the two finest meshes
        with the observed order (the theoretical order of the mode's kind
        where the observed one is undefined or outside [1, 8]).

    **options
        FE options of :func:`fe_modes` (``shear``, ``kappa``, ``mass_shape``,
        ``rotary_inertia``, ``trapeze``, ``propeller_moment``, ``general``);
        not ``axial_force`` (always ``"exact"``).

    Returns
    -------
    Extrapolation
        Frequencies on each mesh, observed orders and the extrapolation.
    """
    if (len(elements) != 3 or min(elements) < 1 or elements[1] != 2 * elements[0]
            or elements[2] != 2 * elements[1]):
        raise ValueError(f"elements must be three meshes each doubling, got {elements!r}")
    if method not in ("romberg", "observed"):
        raise ValueError(f"method must be 'romberg' or 'observed', got {method!r}")
    if "axial_force" in options:
        raise ValueError("richardson uses the exact axial-force rule (a per-element rule adds "
                         "its own h^2 error); do not pass axial_force")
    runs = [_matched(fe_modes(rotor, speed_hz, n_elements=ne, axial_force="exact",
                              n_modes=n_modes + 6, **options)) for ne in elements]
    keys = [key for key in runs[2] if key in runs[1] and key in runs[0]]
    freqs = np.array([[run[key] for key in keys] for run in runs])
    f1, f2, f3 = freqs
    d12, d23 = f1 - f2, f2 - f3
    with np.errstate(divide="ignore", invalid="ignore"):
        p_obs = np.where((d12 * d23 > 0) & (np.abs(d23) > 1e-8 * np.abs(f3)),
                         np.log2(np.abs(d12) / np.abs(d23)), np.nan)
    if method == "romberg":
        f_inf = (64.0 * f3 - 20.0 * f2 + f1) / 45.0
    else:
        theory = np.array([_THEORY_ORDER[key[0]] for key in keys])
        p = np.where((p_obs >= 1.0) & (p_obs <= 8.0), p_obs, theory)
        f_inf = f3 - d23 / (2.0**p - 1.0)
    idx = np.argsort(f_inf)[:n_modes]
    return Extrapolation(
        elements=(int(elements[0]), int(elements[1]), int(elements[2])),
        kinds=tuple(keys[i][0] for i in idx),
        frequencies_hz=_frozen(freqs[:, idx]),
        observed_order=_frozen(p_obs[idx]),
        converged_hz=_frozen(f_inf[idx]),
    )


def converged_blade_frequencies(rotor: RotorSpec, speed_hz: float, n_modes: int = 17, *,
                                elements: tuple[int, int, int] = (64, 128, 256),
                                **options: object) -> NDArray[np.float64]:
    """Converged (continuum) frequency estimate [Hz] of the lowest modes of any blade.

    Exact axial-force rule on 64, 128 and 256 elements per blade (or
    ``elements``), modes matched across meshes by dominant energy kind and
    order within the kind, h^2 and h^4 error terms eliminated
    (:func:`richardson`, ``"romberg"``). Round-off in the 256-element model
    limits the result to about 1e-7 relative on the lowest modes. This is
    the reference the MuJoCo chain of a blade converges to (less the
    chain's static stretch, see ``docs/convergence.md``).

    Parameters
    ----------
    rotor : RotorSpec
        Rotor description: a single blade, uniform, tabulated (twist, cg
        offset), with point masses, hinged or rigid (on a rotor the
        matching by kind does not separate nodal diameters). Put table
        stations and point masses on nodes of the meshes for the full order.
    speed_hz : float
        Rotor speed n [Hz], >= 0.
    n_modes : int
        Number of modes returned.
    elements : tuple of 3 int
        Meshes, each twice the previous.
    **options
        FE options (see :func:`richardson`).

    Returns
    -------
    ndarray, (n_modes,)
        Extrapolated rotating-frame frequencies [Hz], ascending.
    """
    return np.array(richardson(rotor, speed_hz, n_modes, elements, **options).converged_hz)
