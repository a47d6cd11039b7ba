"""Builders: ``RotorSpec -> mujoco.MjSpec -> MjModel / MJCF``.

The model tree is::

    world
      support          (only with a [support]: fixed-frame slides x, y, z and
                        hinges roll, pitch, yaw at the roll/pitch centre, each
                        with its spring, damper and effective mass as armature)
      rotor            (hinge "drive" about z, huge armature, velocity actuator)
        hub            (only with a compliant hub: up to six spring joints,
                        placed hub.shaft_offset below the rotor plane)
          frame blade0 (azimuth 0, at the blade root)  <- blade spec attached
          frame blade1 ...                               with prefix "blade1/"

Each distinct blade (:meth:`RotorSpec.blade_at` may differ per azimuth) is
built once as its own ``MjSpec`` and attached at its hub frames with a name
prefix, so blades never collide in names. Each blade is a chain of rigid
bodies joined by spring joints, possibly on root hinges, or one rigid body on
its hinges; :mod:`rotorsim.build.discretise` works out the bodies and joints
(see :mod:`rotorsim.build.names` and ``docs/discretisation.md``).
"""

from __future__ import annotations

import itertools
import math
import re

import mujoco
import numpy as np

from rotorsim.build import names
from rotorsim.build.discretise import (
    CHAIN_AXES,
    HINGE_NEXT,
    BodyPlan,
    Inertial,
    blade_layout,
    chain_stiffness,
    hinge_x,
    plan_blade,
    table_span,
    twist_at,
    twisted_axis,
    uniform_section,
    uniform_span,
)
from rotorsim.build.physics import hub_stiffness, rigid_inertia
from rotorsim.build.sources import fingerprint, load_model
from rotorsim.spec import HUB_DOFS, BladeSpec, RotorSpec

__all__ = [
    "DRIVE_ARMATURE",
    "HINGE_OMEGA_FLOOR",
    "blade_layout",
    "build_model",
    "build_spec",
    "drive_armature_for",
    "fingerprint",
    "hinge_floor",
    "omega_max_estimate",
    "sim_timestep",
    "support_omega",
    "to_xml",
]

#: Least rotational inertia [kg m^2] given to the drive so the blades cannot
#: accelerate it: the rotor speed is then prescribed to better than 1e-9.
DRIVE_ARMATURE = 1.0e9
#: The drive gets at least this many times the rigid rotor's spin inertia.
#: 1e9 alone is 81 times an NREL 5-MW blade's (1.23e7 kg m^2), which let the
#: rotor turn with the lag mode and put lag 1 0.5 % above the FE; the paper's
#: rotors have 3.5e4 ... 2e5 times, and keep 1e9.
DRIVE_ARMATURE_RATIO = 3.0e4
#: Time constant [s] of the drive's speed governor (velocity actuator).
GOVERNOR_TIME = 0.05
# MuJoCo refuses moving bodies with zero mass; massless nodes of the paper
# (the hub) get this much instead: 1e-12 of a blade, below any printed digit.
_MASS_FLOOR = 1.0e-9

_HUB_AXES = {
    "x": (mujoco.mjtJoint.mjJNT_SLIDE, (1.0, 0.0, 0.0)),
    "y": (mujoco.mjtJoint.mjJNT_SLIDE, (0.0, 1.0, 0.0)),
    "z": (mujoco.mjtJoint.mjJNT_SLIDE, (0.0, 0.0, 1.0)),
    "rx": (mujoco.mjtJoint.mjJNT_HINGE, (1.0, 0.0, 0.0)),
    "ry": (mujoco.mjtJoint.mjJNT_HINGE, (0.0, 1.0, 0.0)),
    "rz": (mujoco.mjtJoint.mjJNT_HINGE, (0.0, 0.0, 1.0)),
}


_SUPPORT_AXES = {
    "x": _HUB_AXES["x"], "y": _HUB_AXES["y"], "z": _HUB_AXES["z"],
    "roll": _HUB_AXES["rx"], "pitch": _HUB_AXES["ry"], "yaw": _HUB_AXES["rz"],
}


def _set_spring(joint: mujoco.MjsJoint, k: float, c: float = 0.0) -> None:
    # MuJoCo 4 stores polynomial spring and damper coefficients; the linear
    # one comes first.
    joint.stiffness = [k] + [0.0] * (len(joint.stiffness) - 1)
    joint.damping = [c] + [0.0] * (len(joint.damping) - 1)


def _principal(inertia: np.ndarray) -> tuple[list[float], list[float]]:
    """Quaternion of the principal axes and the principal moments [kg m^2].

    Each eigenvector is matched to the blade axis it lies closest to and
    made to point along it, so the quaternion stays near the twist rotation
    (readable MJCF) instead of MuJoCo's sorted axes.
    """
    values, vectors = np.linalg.eigh(inertia)
    perm = max(itertools.permutations(range(3)),
               key=lambda p: sum(abs(vectors[a, p[a]]) for a in range(3)))
    rot = vectors[:, list(perm)] * np.sign([vectors[a, perm[a]] or 1.0 for a in range(3)])
    if np.linalg.det(rot) < 0:
        rot[:, 0] = -rot[:, 0]
    quat = np.zeros(4)
    mujoco.mju_mat2Quat(quat, rot.ravel())
    return quat.tolist(), values[list(perm)].tolist()


def _set_inertial(body: mujoco.MjsBody, inertial: Inertial) -> None:
    body.mass, body.ipos = inertial.mass, inertial.com.tolist()
    if inertial.is_diagonal:
        body.inertia = np.diag(inertial.inertia).tolist()
    else:
        body.iquat, body.inertia = _principal(inertial.inertia)
    body.explicitinertial = True


def _add_box(body: mujoco.MjsBody, plan: BodyPlan, name: str = "",
             rgba: tuple[float, ...] = (0.3, 0.5, 0.8, 1)) -> None:
    geom = body.add_geom(
        name=name,
        type=mujoco.mjtGeom.mjGEOM_BOX,
        pos=[plan.length / 2.0, 0.0, 0.0],
        size=[plan.length / 2.0, plan.chord / 2.0, plan.thickness / 2.0],
        contype=0,
        conaffinity=0,
        density=0.0,
        group=1,
        rgba=list(rgba),
    )
    if plan.twist != 0.0:
        geom.quat = [math.cos(plan.twist / 2.0), math.sin(plan.twist / 2.0), 0.0, 0.0]


_GREY = (0.5, 0.5, 0.5, 1)


def _blade_spec(blade: BladeSpec) -> mujoco.MjSpec:
    """One blade as its own spec, root at the origin, span along +x."""
    spec = mujoco.MjSpec()
    spec.compiler.inertiafromgeom = mujoco.mjtInertiaFromGeom.mjINERTIAFROMGEOM_FALSE
    plan = plan_blade(blade)
    parent: mujoco.MjsBody = spec.worldbody
    i_seg = 0
    for n, bp in enumerate(plan.bodies):
        # The Hencky root piece is a body of its own even without joints: it
        # keeps its inertia (without it Table 8's hub-lag rows are 0.5 % off).
        body = parent.add_body(name=bp.name, pos=[bp.pos, 0.0, 0.0])
        _set_inertial(body, bp.inertial)
        for jp in bp.joints:
            jtype = mujoco.mjtJoint.mjJNT_SLIDE if jp.slide else mujoco.mjtJoint.mjJNT_HINGE
            joint = body.add_joint(name=jp.name, type=jtype, axis=list(jp.axis))
            _set_spring(joint, jp.stiffness, jp.damping)
        if bp.kind in ("root", "inboard"):
            _add_box(body, bp, name=bp.name, rgba=_GREY)
        else:
            _add_box(body, bp, rgba=(0.3, 0.5, 0.8, 1) if i_seg % 2 else (0.85, 0.6, 0.2, 1))
            i_seg += 1
        if n == len(plan.bodies) - 1:
            body.add_site(name="tip", pos=[bp.length, 0.0, 0.0], size=[0.01, 0, 0])
        parent = body
    return spec


def _extent(rotor: RotorSpec) -> float:
    """Largest blade tip radius [m] (viewer scale)."""
    return max(b.length + b.root_offset for b in rotor.blades)


def _distinct(rotor: RotorSpec) -> tuple[list[BladeSpec], list[int]]:
    """The distinct blades and, per azimuth, which of them sits there."""
    distinct: list[BladeSpec] = []
    which = []
    for b in rotor.blades:
        if b not in distinct:
            distinct.append(b)
        which.append(distinct.index(b))
    return distinct, which


def _add_scenery(spec: mujoco.MjSpec, rotor: RotorSpec) -> None:
    """Sky, a ground grid and lighting, so the viewer and videos read well.

    Visual only: the floor has no mass and collides with nothing.
    """
    extent = _extent(rotor)
    # A smooth gradient needs few texels: at 512 x 512 per face the sky cost
    # 39 of the 51 ms of every compile (twice per build: to_xml compiles
    # too); at 128 it costs 2.5 ms and renders the same (bilinear filtering).
    spec.add_texture(name="sky", type=mujoco.mjtTexture.mjTEXTURE_SKYBOX,
                     builtin=mujoco.mjtBuiltin.mjBUILTIN_GRADIENT, rgb1=[0.45, 0.6, 0.75],
                     rgb2=[0.05, 0.05, 0.1], width=128, height=768)
    spec.add_texture(name="grid", type=mujoco.mjtTexture.mjTEXTURE_2D,
                     builtin=mujoco.mjtBuiltin.mjBUILTIN_CHECKER, rgb1=[0.25, 0.3, 0.35],
                     rgb2=[0.18, 0.22, 0.26], width=512, height=512)
    grid = spec.add_material(name="grid", texrepeat=[10, 10], reflectance=0.05)
    grid.textures[int(mujoco.mjtTextureRole.mjTEXROLE_RGB)] = "grid"
    height = rotor.hub.shaft_offset if rotor.hub is not None else 0.0
    if rotor.support is not None:
        height += max(rotor.support.height, 0.0)
    spec.worldbody.add_geom(
        name="floor", type=mujoco.mjtGeom.mjGEOM_PLANE, material="grid",
        pos=[0.0, 0.0, -height - 0.5 * extent], size=[2.0 * extent, 2.0 * extent, 0.1],
        contype=0, conaffinity=0, group=0,
    )
    spec.visual.headlight.ambient = [0.35, 0.35, 0.35]
    spec.visual.headlight.diffuse = [0.6, 0.6, 0.6]


def _add_support(world: mujoco.MjsBody, rotor: RotorSpec, extent: float) -> mujoco.MjsBody:
    """The support body at the roll/pitch centre with one joint per support axis.

    Each axis's effective mass (or inertia) is the armature of its joint:
    armature adds to that joint's diagonal of the mass matrix alone, so the
    support's own mass matrix is diagonal with exactly the given values and
    x and y may differ, whatever the chain order. A real body's mass would
    move with every joint inboard of it instead. The body itself carries the
    mass floor only (gravity is off, so the armature's missing weight does
    not matter).
    """
    sup = rotor.support
    assert sup is not None
    body = world.add_body(name=names.SUPPORT_BODY, pos=[0.0, 0.0, -sup.height])
    body.mass, body.ipos, body.inertia = _MASS_FLOOR, [0.0, 0.0, 0.0], [_MASS_FLOOR] * 3
    body.explicitinertial = True
    for ax in sup.axes:
        jtype, axis = _SUPPORT_AXES[ax.axis]
        joint = body.add_joint(name=names.support_joint(ax.axis), type=jtype, axis=list(axis))
        _set_spring(joint, ax.stiffness, ax.damping)
        joint.armature = ax.generalised_mass
    # Drawing only: the airframe below the rotor, and the mast up to the hub.
    body.add_geom(name="airframe", type=mujoco.mjtGeom.mjGEOM_BOX, pos=[0.0, 0.0, 0.0],
                  size=[0.2 * extent, 0.06 * extent, 0.04 * extent], contype=0, conaffinity=0,
                  density=0.0, rgba=[0.35, 0.4, 0.3, 1])
    if sup.height > 0.0:
        body.add_geom(name="mast", type=mujoco.mjtGeom.mjGEOM_CYLINDER,
                      fromto=[0, 0, 0, 0, 0, sup.height], size=[0.05, 0, 0], contype=0,
                      conaffinity=0, density=0.0, rgba=[0.4, 0.4, 0.4, 1])
    return body


def drive_armature_for(rotor: RotorSpec) -> float:
    """Default drive armature [kg m^2]: max(1e9, 3e4 x the rigid rotor's spin inertia)."""
    return max(DRIVE_ARMATURE, DRIVE_ARMATURE_RATIO * rigid_inertia(rotor)[1][2])


def build_spec(rotor: RotorSpec, *, drive_armature: float | None = None) -> mujoco.MjSpec:
    """Build the MuJoCo spec of a rotor.

    Parameters
    ----------
    rotor : RotorSpec
        The rotor description.
    drive_armature : float or None
        Rotational inertia of the drive [kg m^2]; large so that the rotor
        speed is prescribed (see ``docs/linearisation.md``). None:
        :func:`drive_armature_for` the rotor.

    Returns
    -------
    mujoco.MjSpec
        An editable spec; compile it with ``spec.compile()``.
    """
    if drive_armature is None:
        drive_armature = drive_armature_for(rotor)
    spec = mujoco.MjSpec()
    spec.modelname = rotor.name
    spec.compiler.inertiafromgeom = mujoco.mjtInertiaFromGeom.mjINERTIAFROMGEOM_FALSE
    spec.option.gravity = [0.0, 0.0, 0.0]
    spec.option.integrator = mujoco.mjtIntegrator.mjINT_EULER
    spec.option.timestep = sim_timestep(rotor)
    spec.visual.global_.offwidth = 1280
    spec.visual.global_.offheight = 720
    spec.stat.extent = _extent(rotor)
    spec.stat.center = [0.0, 0.0, 0.0]

    world = spec.worldbody
    world.add_light(name="sun", pos=[0, 0, 3 * spec.stat.extent], dir=[0, 0, -1])
    _add_scenery(spec, rotor)
    if rotor.support is None:
        rotor_body = world.add_body(name=names.ROTOR_BODY)
        rotor_body.mass, rotor_body.inertia = 1.0, [1.0, 1.0, 1.0]
    else:
        support = _add_support(world, rotor, spec.stat.extent)
        rotor_body = support.add_body(name=names.ROTOR_BODY, pos=[0.0, 0.0, rotor.support.height])
        # The support's masses are exact only if the rotor body adds none of
        # its own: it moves with every support DOF.
        rotor_body.mass, rotor_body.inertia = _MASS_FLOOR, [_MASS_FLOOR] * 3
    rotor_body.ipos = [0.0, 0.0, 0.0]
    rotor_body.explicitinertial = True
    drive = rotor_body.add_joint(
        name=names.DRIVE_JOINT, type=mujoco.mjtJoint.mjJNT_HINGE, axis=[0.0, 0.0, 1.0]
    )
    drive.armature = drive_armature
    spec.add_actuator(
        name=names.DRIVE_ACTUATOR,
        target=names.DRIVE_JOINT,
        trntype=mujoco.mjtTrn.mjTRN_JOINT,
        gaintype=mujoco.mjtGain.mjGAIN_FIXED,
        biastype=mujoco.mjtBias.mjBIAS_AFFINE,
        gainprm=[drive_armature / GOVERNOR_TIME] + [0.0] * 9,
        biasprm=[0.0, 0.0, -drive_armature / GOVERNOR_TIME] + [0.0] * 7,
        ctrlrange=[-1e4, 1e4],
        ctrllimited=mujoco.mjtLimited.mjLIMITED_TRUE,
    )

    parent = rotor_body
    height = 0.0
    if rotor.hub is not None:
        height = rotor.hub.shaft_offset
        hub = rotor_body.add_body(name=names.HUB_BODY, pos=[0.0, 0.0, -height])
        hub.mass, hub.ipos = max(rotor.hub.mass, _MASS_FLOOR), [0.0, 0.0, 0.0]
        hub.inertia = [max(v, _MASS_FLOOR) for v in rotor.hub.inertia]
        hub.explicitinertial = True
        for dof, k, c in zip(HUB_DOFS, hub_stiffness(rotor), rotor.hub.damping, strict=True):
            if math.isinf(k):
                continue
            jtype, axis = _HUB_AXES[dof]
            joint = hub.add_joint(name=names.hub_joint(dof), type=jtype, axis=list(axis))
            _set_spring(joint, k, c)
        if height != 0.0:
            hub.add_geom(
                name="shaft", type=mujoco.mjtGeom.mjGEOM_CYLINDER,
                fromto=[0, 0, 0, 0, 0, height], size=[0.05, 0, 0],
                contype=0, conaffinity=0, density=0.0, rgba=[0.4, 0.4, 0.4, 1],
            )
        parent = hub

    chord = max(b.chord for b in rotor.blades)
    parent.add_geom(name="hub", type=mujoco.mjtGeom.mjGEOM_SPHERE, pos=[0.0, 0.0, height],
                    size=[max(0.03 * spec.stat.extent, 2.0 * chord), 0, 0],
                    contype=0, conaffinity=0, density=0.0, rgba=[0.7, 0.7, 0.7, 1])
    # Each distinct blade is built once and attached wherever it sits.
    distinct, which = _distinct(rotor)
    specs = [_blade_spec(b) for b in distinct]
    for k in range(rotor.n_blades):
        pos, quat = blade_frame(rotor, k)
        frame = parent.add_frame(name=f"blade{k}", pos=pos, quat=quat)
        spec.attach(specs[which[k]].copy(), prefix=names.blade_prefix(k), frame=frame)
    return spec


def build_model(rotor: RotorSpec, **kwargs: float) -> mujoco.MjModel:
    """Compile the rotor's model from its MJCF (see :func:`build_spec` for keywords).

    The model is loaded from the XML text rather than compiled from the spec,
    so that the model analysed is exactly the one written to ``mjcf/``, shown
    in the viewer and attached to logs (MJCF stores 6 significant digits).
    """
    return load_model(to_xml(rotor, **kwargs))


def _turn(k: int, n: int, half: bool = False) -> tuple[float, float]:
    """cos and sin of 2 pi k / n (of pi k / n with ``half``), exact at quarter turns."""
    num, den = (k, 2 * n) if half else (k, n)
    if (4 * num) % den == 0:
        quarter = (4 * num // den) % 4
        return ((1.0, 0.0), (0.0, 1.0), (-1.0, 0.0), (0.0, -1.0))[quarter]
    angle = 2.0 * math.pi * num / den
    return math.cos(angle), math.sin(angle)


def blade_frame(rotor: RotorSpec, k: int) -> tuple[list[float], list[float]]:
    """Position [m] and quaternion of blade k's frame: azimuth 2 pi k / N, root offset, height."""
    e = rotor.blade_at(k).root_offset
    height = rotor.hub.shaft_offset if rotor.hub is not None else 0.0
    c, s = _turn(k, rotor.n_blades)
    ch, sh = _turn(k, rotor.n_blades, half=True)
    return [e * c, e * s, height], [ch, 0.0, 0.0, sh]


def _number(value: float) -> str:
    """Shortest text that reads back as exactly ``value`` ("0", "2", "0.8660254037844386")."""
    text = repr(float(value) + 0.0)
    return text[:-2] if text.endswith(".0") else text


def to_xml(rotor: RotorSpec, **kwargs: float) -> str:
    """The rotor's MJCF text, byte-identical for identical inputs.

    MuJoCo writes 6 significant digits; the blades' frames are rewritten in
    full precision, so that N blades are evenly spaced to round-off (with 6
    digits blade 1 of a 3-blade rotor sits 4e-7 rad off 120 deg, which
    breaks the cyclic symmetry: the equilibrium's hub moves off-centre by
    1.4e-6 m and near-degenerate modes move by up to 3e-4).
    """
    # to_xml compiles the spec itself: compiling it first as well doubled
    # the cost (60 of 117 ms for the 32-body blade), for the same text.
    text = build_spec(rotor, **kwargs).to_xml()
    for k in range(rotor.n_blades):
        pos, quat = blade_frame(rotor, k)
        attrs = f'name="blade{k}"'
        if any(pos):
            attrs += f' pos="{" ".join(_number(v) for v in pos)}"'
        if quat != [1.0, 0.0, 0.0, 0.0]:
            attrs += f' quat="{" ".join(_number(v) for v in quat)}"'
        text, count = re.subn(rf'<frame name="blade{k}"[^>]*>', f"<frame {attrs}>", text, count=1)
        if count != 1:
            raise RuntimeError(f"blade{k}'s frame not found in the MJCF")
    return text


def _zigzag(k: float, inertia: float, beta: float, damped: bool) -> float:
    """Fastest root [rad/s or 1/s] of the chain's zig-zag mode on a joint spring k.

    Twice the frequency of one segment of inertia ``inertia`` on k; with
    ``damped`` the damper beta k too: roots -a +- sqrt(a^2 - omega^2),
    a = 2 beta k / inertia.
    """
    if not inertia > 0.0:  # a massless joint, which plan_blade refuses by name
        return math.inf
    omega = 2.0 * math.sqrt(k / inertia)
    a = 2.0 * beta * k / inertia if damped else 0.0
    return a + math.sqrt(a * a - omega * omega) if a > omega else omega


def chain_omega(blade: BladeSpec, *, damped: bool = False) -> float:
    """Highest zig-zag root of the blade's chain joints [rad/s or 1/s], 0 for a rigid blade.

    Per joint and DOF: k_i of the joint and the inertia of the full segment
    [i d, (i+1) d] it stands for (its mass, or its inertia about its mass
    centre about the joint's axis). A uniform section gives the original
    estimate (one segment, EI / d). Point masses are left out: added mass
    only lowers the frequencies, so the estimate stays an upper one.
    """
    if blade.rigid is not None:
        return 0.0
    xh = hinge_x(blade)
    d = (blade.length - xh) / blade.n_bodies
    beta = blade.damping_time
    out = 0.0
    sec = uniform_section(blade)
    if sec is not None:
        seg = uniform_span(sec, d)
        mass_of = {"axial": seg.mass, "torsion": seg.inertia[0, 0],
                   "flap": seg.inertia[1, 1], "lag": seg.inertia[2, 2]}
        for dof in blade.dofs:
            out = max(out, _zigzag(chain_stiffness(blade, dof, 0.0, d), mass_of[dof], beta,
                                   damped))
        return out
    for i in range(blade.n_bodies):
        x0 = xh + i * d
        seg = table_span(blade.table, blade.length, x0, x0 + d)
        theta = twist_at(blade, xh + (i + 0.5 if blade.scheme == "hencky" else i) * d)
        for dof in blade.dofs:
            axis = np.array(twisted_axis(CHAIN_AXES[dof], theta))
            inertia = seg.mass if dof == "axial" else float(axis @ seg.inertia @ axis)
            out = max(out, _zigzag(chain_stiffness(blade, dof, x0, d), inertia, beta, damped))
    return out


def hinge_omega(blade: BladeSpec, *, damped: bool = False) -> float:
    """Highest root [rad/s or 1/s] of the hinge springs and dampers, 0 without hinges.

    The body B carrying the hinges (root piece, first segment or the rigid
    blade) turns on the hinge spring k_h and on the next chain joint of the
    same kind k_n: omega^2 = (k_h + k_n) / J_B, J_B its inertia about the
    hinge axis; with ``damped`` the roots of J_B s^2 + (c_h + beta k_n) s +
    k_h + k_n. Centrifugal stiffening is not in it (it needs the rotor
    speed); the builder's floor covers it.
    """
    if blade.hinge is None:
        return 0.0
    plan = plan_blade(blade)
    carriers = [i for i, b in enumerate(plan.bodies) if any(j.hinge for j in b.joints)]
    i = carriers[0]
    body = plan.bodies[i]
    outboard = plan.bodies[i + 1].joints if i + 1 < len(plan.bodies) else ()
    about_hinge = body.inertial.about(np.zeros(3))
    out = 0.0
    for j in body.joints:
        if not j.hinge:
            continue
        axis = np.array(j.axis)
        inertia = float(axis @ about_hinge @ axis)
        k_next = next((o.stiffness for o in outboard if o.dof == HINGE_NEXT[j.dof]), 0.0)
        k = j.stiffness + k_next
        a = (j.damping + blade.damping_time * k_next) / (2.0 * inertia) if damped else 0.0
        omega = math.sqrt(k / inertia)
        out = max(out, a + math.sqrt(a * a - omega * omega) if a > omega else omega)
    return out


#: Rotor speed [Hz] up to which a hinged blade's time step resolves the motion
#: the rotor speed governs (centrifugal stiffness of unsprung hinges, the spin).
HINGED_MAX_SPEED_HZ = 10.0
#: Time steps per rotor revolution at :data:`HINGED_MAX_SPEED_HZ`.
HINGED_STEPS_PER_REV = 200
#: Smallest omega_max [rad/s] of a rotor with hinges: 0.5 / dt with dt =
#: 1 / (200 x 10 Hz) = 0.5 ms. A flap mode near 1/rev at 10 Hz then has
#: omega dt = 0.03 (frequency error (omega dt)^2 / 24 ~ 5e-5).
HINGE_OMEGA_FLOOR = 0.5 * HINGED_STEPS_PER_REV * HINGED_MAX_SPEED_HZ


def hinge_floor(speed_hz: float = 0.0) -> float:
    """Smallest omega_max [rad/s] of a rotor with hinges run at ``speed_hz`` [Hz].

    :data:`HINGED_STEPS_PER_REV` steps per revolution at the larger of
    ``speed_hz`` and :data:`HINGED_MAX_SPEED_HZ`: :data:`HINGE_OMEGA_FLOOR`
    up to 10 Hz, proportional to the speed above (an unsprung hinge's
    frequencies scale with it).
    """
    speed = speed_hz if speed_hz > HINGED_MAX_SPEED_HZ else HINGED_MAX_SPEED_HZ
    return 0.5 * HINGED_STEPS_PER_REV * speed


def omega_max_estimate(rotor: RotorSpec, *, damped: bool = False,
                       speed_hz: float = 0.0) -> float:
    """Upper estimate of the spectral radius of the blades' dynamics [rad/s or 1/s].

    Chains: twice the frequency of one full segment on its joint spring, per
    joint and DOF (the zig-zag mode of a uniform chain; for a non-uniform
    chain the segment [i d, (i+1) d] of each joint), maximised over joints,
    DOFs and blades (:func:`chain_omega`). Hinges:
    the body on the hinge turning on its spring and the next joint's
    (:func:`hinge_omega`), and at least :func:`hinge_floor` of
    ``speed_hz``, because an unsprung hinge's frequency is set by the rotor
    speed, which the model does not carry.

    Parameters
    ----------
    rotor : RotorSpec
        The rotor.
    damped : bool
        Include the joint damping (``blade.damping_time`` beta and the hinge
        dampers), which an explicit integrator (RK4) must resolve too: the
        zig-zag mode's fastest root is a + sqrt(a^2 - omega^2), a = 2 beta k / m,
        once it is overdamped (about 4 beta k / m; -1e4 ... -1e6 1/s for
        beta = 1e-3 s on stiff axial joints). Semi-implicit Euler integrates
        joint damping implicitly and needs only the undamped estimate.
    speed_hz : float
        Rotor speed [Hz] the model will run at (0: unknown; the MJCF's own
        step): raises the hinge floor above 10 Hz.
    """
    distinct, _ = _distinct(rotor)
    out = max(chain_omega(b, damped=damped) for b in distinct)
    if any(b.hinge is not None for b in distinct):
        out = max(out, hinge_floor(speed_hz),
                  *(hinge_omega(b, damped=damped) for b in distinct))
    if rotor.support is not None:
        out = max(out, support_omega(rotor, damped=damped))
    return out


def support_omega(rotor: RotorSpec, *, damped: bool = False) -> float:
    """Highest root [rad/s or 1/s] of the support axes, 0 without a support.

    Each axis on its own: its spring and damper on its effective mass plus
    the rigid rotor's mass (translations) or its inertia about the hub axes
    (rotations; the roll/pitch centre below the hub only adds inertia, so
    the estimate stays an upper one). With ``damped`` the roots of
    m s^2 + c s + k, as in :func:`hinge_omega`.
    """
    if rotor.support is None:
        return 0.0
    mass, inertia = rigid_inertia(rotor)
    rotor_part = {"x": mass, "y": mass, "z": mass, "roll": inertia[0], "pitch": inertia[1],
                  "yaw": inertia[2]}
    out = 0.0
    for ax in rotor.support.axes:
        m = ax.generalised_mass + rotor_part[ax.axis]
        omega = math.sqrt(ax.stiffness / m)
        a = ax.damping / (2.0 * m) if damped else 0.0
        out = max(out, a + math.sqrt(a * a - omega * omega) if a > omega else omega)
    return out


def sim_timestep(rotor: RotorSpec, *, damped: bool = False, speed_hz: float = 0.0) -> float:
    """Time step [s] for the integrators: 0.5 / omega_max.

    Symplectic Euler is stable for omega*dt < 2; a quarter of that keeps the
    frequency error of the highest modes below 1 % and of the low modes far
    below (error ~ (omega dt)^2 / 24). ``damped`` and ``speed_hz`` [Hz]: as in
    :func:`omega_max_estimate` (for RK4; the speed of the run).
    """
    return 0.5 / omega_max_estimate(rotor, damped=damped, speed_hz=speed_hz)
