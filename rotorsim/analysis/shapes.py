"""Span-wise mode shapes: u, v, w, alpha along each blade from joint-coordinate modes.

An MBS mode (:class:`~rotorsim.analysis.modal.Modes` of a model built by
:func:`rotorsim.build.build_model`) lives in joint coordinates: hub springs
``hub/x`` ... ``hub/rz`` and per blade joint ``axial`` slides and
``torsion``/``flap``/``lag`` hinges. Its span-wise displacements follow from
the chain kinematics linearised about the undeformed blade (small angles,
first order). In blade k's frame (x along the blade from its root, z up,
y toward the direction of rotation, azimuth psi_k = 2 pi k / N) a point on
the blade axis at span x moves by

- u(x) = sum of the axial slides with x_j <= x,
- v(x) = sum of lag angles gamma_j (x - x_j) over x_j <= x,
- w(x) = sum of flap angles theta_j (x - x_j) over x_j <= x,
- alpha(x) = sum of torsion angles with x_j <= x,

plus the rigid hub motion: the hub translation d and small rotation phi
(rotating hub axes, about the hub node) move the point at
c = (e + x) e_psi + h e_z (root offset e, shaft offset h) by d + phi x c,
expressed in the blade frame, and twist the blade by phi . e_psi. At a joint
station the value just outboard of the joint is given (a slide there is
included). Every map is linear, so :func:`span_operator` returns it as a
matrix that applies to any joint-coordinate vector.

FE modes (``Modes.method`` starting with ``"fe"``) carry their own span-wise
shapes (``Modes.extra["fe_shapes"]``, blade-relative); :func:`spanwise_shapes`
returns those, plus the same hub rigid motion when ``hub=True``.
"""

from __future__ import annotations

import dataclasses
import math
from typing import Any

import mujoco
import numpy as np

from rotorsim.analysis.modal import Modes
from rotorsim.build import blade_layout
from rotorsim.build.names import DRIVE_JOINT, HUB_BODY, blade_prefix, parse_dof, segment_body
from rotorsim.build.names import segment_width as _segment_width
from rotorsim.spec import RotorSpec

__all__ = [
    "COMPONENTS",
    "SpanShape",
    "blade_frames",
    "blade_points",
    "blade_stations",
    "default_scale",
    "mode_qpos",
    "mode_title",
    "span_operator",
    "spanwise_shapes",
]

#: Span-wise components, in the order of :func:`span_operator`'s first axis:
#: axial u [m], lag v [m], flap w [m], torsion alpha [rad].
COMPONENTS: tuple[str, ...] = ("u", "v", "w", "alpha")
_HUB_TRANSLATION = {"x": 0, "y": 1, "z": 2}
_HUB_ROTATION = {"rx": 0, "ry": 1, "rz": 2}
# Station positions closer than this [m] count as the same station.
_STATION_TOL = 1e-9


def _frozen(a: np.ndarray) -> np.ndarray:
    a = np.array(a)
    a.setflags(write=False)
    return a


@dataclasses.dataclass(frozen=True)
class SpanShape:
    """Span-wise displacement components of one mode, per blade.

    Attributes
    ----------
    x : numpy.ndarray
        (n_stations,) span stations [m], measured from the blade root along
        the undeformed blade, root first, tip last.
    u : numpy.ndarray
        Complex (n_blades, n_stations) axial displacement [m].
    v : numpy.ndarray
        Complex (n_blades, n_stations) lag displacement [m] (+y, toward the
        direction of rotation).
    w : numpy.ndarray
        Complex (n_blades, n_stations) flap displacement [m] (+z, tip up).
    alpha : numpy.ndarray
        Complex (n_blades, n_stations) torsion angle [rad] (about +x).
    mode : int
        Index of the mode in its :class:`~rotorsim.analysis.modal.Modes`.
    eigenvalue : complex
        Continuous eigenvalue lambda [1/s].
    label : str
        Readable label, e.g. ``"1st flap, K=1, progressive"``.
    method : str
        Method of the modes (``transition``, ``inverse``, ``fe-32`` ...).
    speed_hz : float
        Rotor speed [Hz].
    hub_included : bool
        Whether the hub's rigid motion is part of the displacements (False:
        relative to the blade's root frame).
    """

    x: np.ndarray
    u: np.ndarray
    v: np.ndarray
    w: np.ndarray
    alpha: np.ndarray
    mode: int
    eigenvalue: complex
    label: str
    method: str
    speed_hz: float
    hub_included: bool

    @property
    def n_blades(self) -> int:
        """Blade count."""
        return int(self.u.shape[0])

    @property
    def frequency_hz(self) -> float:
        """Damped frequency Im(lambda) / (2 pi) [Hz], rotating frame."""
        return float(self.eigenvalue.imag / (2.0 * math.pi))

    @property
    def damping_ratio(self) -> float:
        """-Re(lambda) / |lambda| [-] (0 for lambda = 0)."""
        mag = abs(self.eigenvalue)
        return float(-self.eigenvalue.real / mag) if mag > 0 else 0.0

    def component(self, name: str) -> np.ndarray:
        """One component by name (``u``, ``v``, ``w`` [m] or ``alpha`` [rad])."""
        if name not in COMPONENTS:
            raise ValueError(f"component must be one of {', '.join(COMPONENTS)}, got {name!r}")
        return getattr(self, name)

    def tip(self) -> dict[str, np.ndarray]:
        """Complex tip values (n_blades,) of each component [m or rad]."""
        return {c: self.component(c)[:, -1] for c in COMPONENTS}

    def normalised(self) -> SpanShape:
        """The same shape scaled and phased so its largest displacement is 1 [m], real.

        The reference is the complex u, v or w value of largest magnitude
        over all blades and stations (alpha when the mode does not
        translate), which makes MBS and FE shapes (scaled differently)
        directly comparable.
        """
        disp = np.stack([self.u, self.v, self.w])
        pool = disp if np.max(np.abs(disp), initial=0.0) > 0 else self.alpha[None]
        ref = pool.flat[int(np.argmax(np.abs(pool)))]
        if ref == 0:
            return self
        return dataclasses.replace(self, **{c: _frozen(self.component(c) / ref)
                                            for c in COMPONENTS})

    def at_phase(self, phase: float = 0.0) -> dict[str, np.ndarray]:
        """Real snapshot Re(shape exp(i phase)) (n_blades, n_stations) per component.

        Parameters
        ----------
        phase : float
            Phase [rad] of the oscillation.
        """
        rot = complex(math.cos(phase), math.sin(phase))
        return {c: np.real(self.component(c) * rot) for c in COMPONENTS}


def blade_stations(rotor: RotorSpec) -> np.ndarray:
    """Span stations [m] of a blade's chain: root, every joint, tip (from the root).

    For the ``uniform`` scheme the root is the first joint (one station).
    """
    _, bodies = blade_layout(rotor.blade)
    xs = [0.0] + [x for x, _ in bodies] + [rotor.blade.length]
    out: list[float] = []
    for x in xs:
        if not out or x - out[-1] > _STATION_TOL:
            out.append(float(x))
    return np.array(out)


def _hub_columns(rotor: RotorSpec, x: np.ndarray, axis: str) -> np.ndarray:
    """(4, n_blades, n_stations) span components of a unit hub DOF ``axis``."""
    n = rotor.n_blades
    e = rotor.blade.root_offset
    h = rotor.hub.shaft_offset if rotor.hub is not None else 0.0
    out = np.zeros((4, n, x.size))
    for k in range(n):
        psi = 2.0 * math.pi * k / n
        ex = np.array([math.cos(psi), math.sin(psi), 0.0])
        ey = np.array([-math.sin(psi), math.cos(psi), 0.0])
        ez = np.array([0.0, 0.0, 1.0])
        if axis in _HUB_TRANSLATION:
            disp = np.zeros((x.size, 3))
            disp[:, _HUB_TRANSLATION[axis]] = 1.0
            twist = 0.0
        else:
            r = np.zeros(3)
            r[_HUB_ROTATION[axis]] = 1.0
            c = (e + x)[:, None] * ex[None, :] + h * ez[None, :]
            disp = np.cross(r[None, :], c)
            twist = float(r @ ex)
        out[0, k] = disp @ ex
        out[1, k] = disp @ ey
        out[2, k] = disp @ ez
        out[3, k] = twist
    return out


def span_operator(rotor: RotorSpec, dof_names: tuple[str, ...], *, hub: bool = True,
                  x: np.ndarray | None = None) -> np.ndarray:
    """Linear map from joint coordinates to span-wise components.

    Parameters
    ----------
    rotor : RotorSpec
        The rotor the DOFs belong to (layout, root and shaft offsets).
    dof_names : tuple of str
        Joint names of the coordinate vector (e.g. ``Modes.dof_names``); the
        ``drive`` angle, if present, acts as a hub rotation about z.
    hub : bool
        Include the hub DOFs' rigid motion of the blades.
    x : numpy.ndarray, optional
        Span stations [m] from the root (default :func:`blade_stations`);
        for the hub part any stations work, for blade joints they are
        evaluated just outboard of joints at equal positions.

    Returns
    -------
    numpy.ndarray
        Real (4, n_blades, n_stations, n_dof) matrix ``T``: component c
        (:data:`COMPONENTS`) of blade k at station s is
        ``T[c, k, s] @ q`` for a coordinate vector q [m, rad].

    Raises
    ------
    ValueError
        For a joint name outside rotorsim's scheme or one that does not fit
        the rotor (blade or segment index out of range).
    """
    xs = blade_stations(rotor) if x is None else np.asarray(x, dtype=float)
    n = rotor.n_blades
    _, bodies = blade_layout(rotor.blade)
    op = np.zeros((4, n, xs.size, len(dof_names)))
    for col, name in enumerate(dof_names):
        p = parse_dof(name)
        if p.kind == "drive":
            if hub:
                op[..., col] = _hub_columns(rotor, xs, "rz")
            continue
        if p.kind == "hub":
            if hub:
                op[..., col] = _hub_columns(rotor, xs, p.axis)
            continue
        if not (0 <= p.blade < n and 0 <= p.segment < len(bodies)):
            raise ValueError(f"joint {name!r} does not fit the rotor "
                             f"({n} blades of {len(bodies)} bodies)")
        xj = bodies[p.segment][0]
        inboard = xs >= xj - _STATION_TOL
        arm = np.where(inboard, xs - xj, 0.0)
        if p.kind == "axial":
            op[0, p.blade, :, col] = inboard
        elif p.kind == "lag":
            op[1, p.blade, :, col] = arm
        elif p.kind == "flap":
            op[2, p.blade, :, col] = arm
        else:  # torsion
            op[3, p.blade, :, col] = inboard
    return op


def _ordinal(n: int) -> str:
    if 10 <= n % 100 <= 20:
        return f"{n}th"
    return f"{n}{ {1: 'st', 2: 'nd', 3: 'rd'}.get(n % 10, 'th') }"


def mode_title(modes: Modes, i: int) -> str:
    """Readable label of mode ``i``, e.g. ``"1st flap, K=1, progressive"``."""
    lab = modes.labels[i]
    parts = [f"{_ordinal(lab.order)} {lab.family}" if lab.order > 0 else lab.family]
    if lab.nodal_diameter is not None:
        parts.append(f"K={lab.nodal_diameter}")
    if lab.whirl:
        parts.append(lab.whirl)
    return ", ".join(parts)


def _check_index(modes: Modes, i: int) -> int:
    if isinstance(i, bool) or not isinstance(i, (int, np.integer)):
        raise ValueError(f"mode index must be an integer, got {i!r}")
    if not -len(modes) <= i < len(modes):
        raise ValueError(f"mode index {i} out of range for {len(modes)} modes")
    return int(i) % len(modes)


def spanwise_shapes(rotor: RotorSpec, modes: Modes, i: int, *, hub: bool = True) -> SpanShape:
    """Span-wise u, v, w, alpha of mode ``i`` on every blade.

    Parameters
    ----------
    rotor : RotorSpec
        The rotor the modes were computed for.
    modes : Modes
        MBS modes in joint coordinates, or FE modes (method ``fe...``).
    i : int
        Mode index (0 = lowest).
    hub : bool
        Include the hub's rigid motion (translation and rotation of the
        blade roots, see the module docstring); False gives the displacements
        relative to each blade's root frame (what the FE stores).

    Returns
    -------
    SpanShape
        Complex shapes [m, rad] at the joint stations and the tip (MBS) or
        at the FE nodes (FE), in the scaling of ``modes.shapes``.

    Raises
    ------
    ValueError
        For a bad index, a blade count that differs from the rotor's, or
        modes without span-wise information (e.g. analytic ones).
    """
    i = _check_index(modes, i)
    if modes.n_blades != rotor.n_blades:
        raise ValueError(f"modes have {modes.n_blades} blades, the rotor {rotor.n_blades}")
    if modes.method.startswith("fe"):
        if "fe_shapes" not in modes.extra or "node_x" not in modes.extra:
            raise ValueError("FE modes lack extra['fe_shapes'] / extra['node_x']")
        fe = modes.extra["fe_shapes"]
        x = np.asarray(modes.extra["node_x"], dtype=float) - rotor.blade.root_offset
        comps = [np.array(fe[c][i], dtype=complex) for c in COMPONENTS]
        hub_names = tuple(n for n in modes.dof_names if n.startswith("hub/"))
        if hub and hub_names:
            cols = [modes.dof_names.index(n) for n in hub_names]
            op = span_operator(rotor, hub_names, hub=True, x=x)
            extra = op @ modes.shapes[i, cols]
            comps = [c + extra[j] for j, c in enumerate(comps)]
        included = hub and bool(hub_names)
    else:
        try:
            op = span_operator(rotor, modes.dof_names, hub=hub)
        except ValueError as exc:
            raise ValueError(f"modes of method {modes.method!r} have no span-wise shapes: "
                             f"{exc}") from None
        x = blade_stations(rotor)
        values = op @ modes.shapes[i]
        comps = [values[j] for j in range(4)]
        included = hub and any(n.startswith("hub/") or n == DRIVE_JOINT
                               for n in modes.dof_names)
    return SpanShape(
        x=_frozen(x), u=_frozen(comps[0]), v=_frozen(comps[1]), w=_frozen(comps[2]),
        alpha=_frozen(comps[3]), mode=i, eigenvalue=complex(modes.eigenvalues[i]),
        label=mode_title(modes, i), method=modes.method, speed_hz=float(modes.speed_hz),
        hub_included=included,
    )


# ------------------------------------------------------------ MuJoCo side


def _qpos_of(eq_qpos: Any, model: mujoco.MjModel) -> np.ndarray:
    if eq_qpos is None:
        return model.qpos0.copy()
    q = np.array(getattr(eq_qpos, "qpos", eq_qpos), dtype=float)
    if q.shape != (model.nq,):
        raise ValueError(f"qpos has shape {q.shape}, the model needs ({model.nq},)")
    return q


def mode_qpos(model: mujoco.MjModel, eq_qpos: Any, modes: Modes, i: int, *,
              scale: float = 1.0, phase: float = 0.0) -> np.ndarray:
    """Joint positions of the model deformed in mode ``i``.

    Parameters
    ----------
    model : mujoco.MjModel
        The model the (MBS) modes belong to.
    eq_qpos : numpy.ndarray or Equilibrium or None
        Equilibrium joint positions [m, rad] (an
        :class:`~rotorsim.analysis.equilibrium.Equilibrium` works too);
        None for ``model.qpos0``.
    modes : Modes
        MBS modes whose ``dof_names`` are joints of ``model``.
    i : int
        Mode index.
    scale : float
        Amplitude factor [-] applied to the mode shape.
    phase : float
        Phase [rad]: qpos = eq + scale Re(shape exp(i phase)).

    Returns
    -------
    numpy.ndarray
        (nq,) joint positions [m, rad].
    """
    i = _check_index(modes, i)
    q = _qpos_of(eq_qpos, model)
    vec = np.real(modes.shapes[i] * complex(math.cos(phase), math.sin(phase)))
    for name, val in zip(modes.dof_names, vec, strict=True):
        jid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, name)
        if jid < 0:
            raise ValueError(f"model has no joint {name!r}: the modes belong to another model")
        q[model.jnt_qposadr[jid]] += scale * val
    return q


def _body_id(model: mujoco.MjModel, name: str) -> int:
    return mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, name)


def _blade_bodies(model: mujoco.MjModel, rotor: RotorSpec, k: int) -> list[int]:
    width = _segment_width(rotor.blade.n_bodies)
    pre = blade_prefix(k)
    ids = [_body_id(model, pre + segment_body(j, width)) for j in range(rotor.blade.n_bodies)]
    if min(ids) < 0:
        raise ValueError(f"model lacks the segment bodies of blade {k}: does it match the rotor?")
    return ids


def blade_frames(model: mujoco.MjModel, data: mujoco.MjData, rotor: RotorSpec
                 ) -> tuple[np.ndarray, np.ndarray]:
    """World position [m] and rotation of every blade's root frame in ``data``.

    The root frame moves with the hub (not with the blade's own joints).

    Returns
    -------
    (numpy.ndarray, numpy.ndarray)
        Positions (n_blades, 3) and rotation matrices (n_blades, 3, 3) whose
        columns are the blade frame's x, y, z axes in world coordinates.
    """
    pos = np.zeros((rotor.n_blades, 3))
    rot = np.zeros((rotor.n_blades, 3, 3))
    for k in range(rotor.n_blades):
        seg0 = _blade_bodies(model, rotor, k)[0]
        parent = int(model.body_parentid[seg0])
        pmat = data.xmat[parent].reshape(3, 3)
        root = _body_id(model, blade_prefix(k) + "root")
        if root >= 0:
            pos[k], rot[k] = data.xpos[root], data.xmat[root].reshape(3, 3)
        else:
            # uniform scheme: seg00 sits at the root; its frame before its own joints
            q = np.zeros(9)
            mujoco.mju_quat2Mat(q, model.body_quat[seg0])
            pos[k] = data.xpos[parent] + pmat @ model.body_pos[seg0]
            rot[k] = pmat @ q.reshape(3, 3)
    return pos, rot


def blade_points(model: mujoco.MjModel, rotor: RotorSpec, qpos: np.ndarray
                 ) -> dict[str, np.ndarray]:
    """World positions along every blade and the hub for joint positions ``qpos``.

    Runs ``mujoco.mj_kinematics``.

    Parameters
    ----------
    model : mujoco.MjModel
        A model built from ``rotor``.
    rotor : RotorSpec
        The rotor.
    qpos : numpy.ndarray
        (nq,) joint positions [m, rad].

    Returns
    -------
    dict
        ``"points"``: (n_blades, n_bodies + 2, 3) [m] root, segment body
        origins (the joint stations), tip; ``"chord"``: (n_blades,
        n_bodies + 1, 3) unit chord (body y) directions at the root and each
        body; ``"hub"``: (2, 3) [m] hub node and rotor-plane centre.
    """
    data = mujoco.MjData(model)
    data.qpos[:] = qpos
    mujoco.mj_kinematics(model, data)
    roots, frames = blade_frames(model, data, rotor)
    nb = rotor.blade.n_bodies
    pts = np.zeros((rotor.n_blades, nb + 2, 3))
    chord = np.zeros((rotor.n_blades, nb + 1, 3))
    last_len = blade_layout(rotor.blade)[1][-1][1]
    for k in range(rotor.n_blades):
        ids = _blade_bodies(model, rotor, k)
        pts[k, 0], chord[k, 0] = roots[k], frames[k][:, 1]
        pts[k, 1:nb + 1] = data.xpos[ids]
        chord[k, 1:] = data.xmat[ids].reshape(-1, 3, 3)[:, :, 1]
        tip_mat = data.xmat[ids[-1]].reshape(3, 3)
        pts[k, -1] = data.xpos[ids[-1]] + tip_mat[:, 0] * last_len
    hub = _body_id(model, HUB_BODY)
    if hub >= 0 and rotor.hub is not None:
        hmat = data.xmat[hub].reshape(3, 3)
        node = data.xpos[hub].copy()
        centre = node + hmat[:, 2] * rotor.hub.shaft_offset
    else:
        node = centre = np.zeros(3)
    return {"points": pts, "chord": chord, "hub": np.array([node, centre])}


def default_scale(rotor: RotorSpec, modes: Modes, i: int, *, fraction: float = 0.1,
                  max_twist: float = 0.5) -> float:
    """Amplitude factor [-] for drawing mode ``i`` at a visible, readable size.

    The largest translation amplitude of any station (the tip, mostly)
    becomes ``fraction`` of the blade length, unless that twists a section
    by more than ``max_twist`` [rad] (torsion modes).

    Parameters
    ----------
    rotor : RotorSpec
        The rotor.
    modes : Modes
        MBS or FE modes.
    i : int
        Mode index.
    fraction : float
        Largest displacement as a fraction of the blade length [-].
    max_twist : float
        Largest torsion angle allowed [rad].
    """
    shape = spanwise_shapes(rotor, modes, i)
    disp = np.sqrt(np.abs(shape.u) ** 2 + np.abs(shape.v) ** 2 + np.abs(shape.w) ** 2)
    d_max = float(np.max(disp)) if disp.size else 0.0
    a_max = float(np.max(np.abs(shape.alpha))) if shape.alpha.size else 0.0
    candidates = []
    if d_max > 0:
        candidates.append(fraction * rotor.blade.length / d_max)
    if a_max > 0:
        candidates.append(max_twist / a_max)
    return min(candidates) if candidates else 1.0
