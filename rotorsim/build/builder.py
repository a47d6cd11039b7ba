"""Builders: ``RotorSpec -> mujoco.MjSpec -> MjModel / MJCF``.

The model tree is::

    world
      rotor            (hinge "drive" about z, huge armature, velocity actuator)
        hub            (only with a compliant hub: up to six spring joints,
                        placed hub.shaft_offset below the rotor plane)
          frame blade0 (azimuth 0, at the blade root)  <- blade spec attached
          frame blade1 ...                               with prefix "blade1/"

One blade is built once as its own ``MjSpec`` and attached at every hub frame
with a name prefix, so blades never collide in names. Each blade is a chain
of rigid bodies joined by spring joints (see :mod:`rotorsim.build.names` and
``docs/discretisation.md``).
"""

from __future__ import annotations

import hashlib
import math

import mujoco
import numpy as np

from rotorsim.build import names
from rotorsim.build.physics import hub_stiffness
from rotorsim.spec import HUB_DOFS, BladeSpec, RotorSpec

__all__ = [
    "DRIVE_ARMATURE",
    "build_model",
    "build_spec",
    "fingerprint",
    "omega_max_estimate",
    "sim_timestep",
    "to_xml",
]

#: Rotational inertia [kg m^2] given to the drive so the blades cannot
#: accelerate it: the rotor speed is then prescribed to better than 1e-9.
DRIVE_ARMATURE = 1.0e9
#: Time constant [s] of the drive's speed governor (velocity actuator).
GOVERNOR_TIME = 0.05
# MuJoCo refuses moving bodies with zero mass; massless nodes of the paper
# (the hub) get this much instead: 1e-12 of a blade, below any printed digit.
_MASS_FLOOR = 1.0e-9

_JOINT_AXES = {
    "axial": (mujoco.mjtJoint.mjJNT_SLIDE, (1.0, 0.0, 0.0)),
    "torsion": (mujoco.mjtJoint.mjJNT_HINGE, (1.0, 0.0, 0.0)),
    "flap": (mujoco.mjtJoint.mjJNT_HINGE, (0.0, -1.0, 0.0)),
    "lag": (mujoco.mjtJoint.mjJNT_HINGE, (0.0, 0.0, 1.0)),
}
_HUB_AXES = {
    "x": (mujoco.mjtJoint.mjJNT_SLIDE, (1.0, 0.0, 0.0)),
    "y": (mujoco.mjtJoint.mjJNT_SLIDE, (0.0, 1.0, 0.0)),
    "z": (mujoco.mjtJoint.mjJNT_SLIDE, (0.0, 0.0, 1.0)),
    "rx": (mujoco.mjtJoint.mjJNT_HINGE, (1.0, 0.0, 0.0)),
    "ry": (mujoco.mjtJoint.mjJNT_HINGE, (0.0, 1.0, 0.0)),
    "rz": (mujoco.mjtJoint.mjJNT_HINGE, (0.0, 0.0, 1.0)),
}


def _set_spring(joint: mujoco.MjsJoint, k: float, c: float = 0.0) -> None:
    # MuJoCo 4 stores polynomial spring and damper coefficients; the linear
    # one comes first.
    joint.stiffness = [k] + [0.0] * (len(joint.stiffness) - 1)
    joint.damping = [c] + [0.0] * (len(joint.damping) - 1)


def _segment_inertia(blade: BladeSpec, length: float) -> tuple[float, list[float]]:
    """Mass [kg] and principal inertia about the centre [kg m^2] of a box segment."""
    s = blade.section
    m = s.mass_per_length * length
    bend = m * length**2 / 12.0
    return m, [
        length * s.rot_inertia_polar,
        bend + length * s.rot_inertia_flap,
        bend + length * s.rot_inertia_lag,
    ]


def _add_box(body: mujoco.MjsBody | mujoco.MjsFrame, blade: BladeSpec, x0: float,
             length: float, name: str = "", rgba: tuple[float, ...] = (0.3, 0.5, 0.8, 1)) -> None:
    s = blade.section
    body.add_geom(
        name=name,
        type=mujoco.mjtGeom.mjGEOM_BOX,
        pos=[x0 + length / 2.0, 0.0, 0.0],
        size=[length / 2.0, s.chord / 2.0, s.thickness / 2.0],
        contype=0,
        conaffinity=0,
        density=0.0,
        group=1,
        rgba=list(rgba),
    )


def blade_layout(blade: BladeSpec) -> tuple[float, list[tuple[float, float]]]:
    """Root-piece length [m] and (joint position, body length) [m] of each body.

    Positions are measured from the blade root. ``hencky``: joints at
    (i + 1/2) d, rigid root piece d/2, half-length tip body. ``uniform``:
    joints at i d, N equal bodies, no root piece.
    """
    n = blade.n_bodies
    d = blade.length / n
    if blade.scheme == "hencky":
        bodies = [((i + 0.5) * d, d if i < n - 1 else d / 2.0) for i in range(n)]
        return d / 2.0, bodies
    return 0.0, [(i * d, d) for i in range(n)]


def _blade_spec(blade: BladeSpec) -> mujoco.MjSpec:
    """One blade as its own spec, root at the origin, span along +x."""
    spec = mujoco.MjSpec()
    spec.compiler.inertiafromgeom = mujoco.mjtInertiaFromGeom.mjINERTIAFROMGEOM_FALSE
    width = names.segment_width(blade.n_bodies)
    root_len, bodies = blade_layout(blade)
    parent: mujoco.MjsBody = spec.worldbody
    if root_len > 0:
        # The root piece moves with the hub: a welded body keeps its own
        # inertia (without it Table 8's hub-lag rows are 0.5 % off).
        root = parent.add_body(name="root")
        m, inertia = _segment_inertia(blade, root_len)
        root.mass, root.ipos, root.inertia = m, [root_len / 2, 0, 0], inertia
        root.explicitinertial = True
        _add_box(root, blade, 0.0, root_len, name="root", rgba=(0.5, 0.5, 0.5, 1))
        parent = root
    x_prev = 0.0
    for i, (x, length) in enumerate(bodies):
        body = parent.add_body(name=names.segment_body(i, width), pos=[x - x_prev, 0.0, 0.0])
        m, inertia = _segment_inertia(blade, length)
        body.mass, body.ipos, body.inertia = m, [length / 2.0, 0.0, 0.0], inertia
        body.explicitinertial = True
        for dof in blade.dofs:
            jtype, axis = _JOINT_AXES[dof]
            k = blade.joint_stiffness(dof)
            joint = body.add_joint(name=names.segment_joint(i, dof, width), type=jtype,
                                   axis=list(axis))
            _set_spring(joint, k, blade.damping_time * k)
        rgba = (0.3, 0.5, 0.8, 1) if i % 2 else (0.85, 0.6, 0.2, 1)
        _add_box(body, blade, 0.0, length, rgba=rgba)
        if i == len(bodies) - 1:
            body.add_site(name="tip", pos=[length, 0.0, 0.0], size=[0.01, 0, 0])
        parent, x_prev = body, x
    return spec


def _add_scenery(spec: mujoco.MjSpec, rotor: RotorSpec) -> None:
    """Sky, a ground grid and lighting, so the viewer and videos read well.

    Visual only: the floor has no mass and collides with nothing.
    """
    extent = rotor.blade.length + rotor.blade.root_offset
    spec.add_texture(name="sky", type=mujoco.mjtTexture.mjTEXTURE_SKYBOX,
                     builtin=mujoco.mjtBuiltin.mjBUILTIN_GRADIENT, rgb1=[0.45, 0.6, 0.75],
                     rgb2=[0.05, 0.05, 0.1], width=512, height=3072)
    spec.add_texture(name="grid", type=mujoco.mjtTexture.mjTEXTURE_2D,
                     builtin=mujoco.mjtBuiltin.mjBUILTIN_CHECKER, rgb1=[0.25, 0.3, 0.35],
                     rgb2=[0.18, 0.22, 0.26], width=512, height=512)
    grid = spec.add_material(name="grid", texrepeat=[10, 10], reflectance=0.05)
    grid.textures[int(mujoco.mjtTextureRole.mjTEXROLE_RGB)] = "grid"
    height = rotor.hub.shaft_offset if rotor.hub is not None else 0.0
    spec.worldbody.add_geom(
        name="floor", type=mujoco.mjtGeom.mjGEOM_PLANE, material="grid",
        pos=[0.0, 0.0, -height - 0.5 * extent], size=[2.0 * extent, 2.0 * extent, 0.1],
        contype=0, conaffinity=0, group=0,
    )
    spec.visual.headlight.ambient = [0.35, 0.35, 0.35]
    spec.visual.headlight.diffuse = [0.6, 0.6, 0.6]


def build_spec(rotor: RotorSpec, *, drive_armature: float = DRIVE_ARMATURE) -> mujoco.MjSpec:
    """Build the MuJoCo spec of a rotor.

    Parameters
    ----------
    rotor : RotorSpec
        The rotor description.
    drive_armature : float
        Rotational inertia of the drive [kg m^2]; large so that the rotor
        speed is prescribed (see ``docs/linearisation.md``).

    Returns
    -------
    mujoco.MjSpec
        An editable spec; compile it with ``spec.compile()``.
    """
    spec = mujoco.MjSpec()
    spec.modelname = rotor.name
    spec.compiler.inertiafromgeom = mujoco.mjtInertiaFromGeom.mjINERTIAFROMGEOM_FALSE
    spec.option.gravity = [0.0, 0.0, 0.0]
    spec.option.integrator = mujoco.mjtIntegrator.mjINT_EULER
    spec.option.timestep = sim_timestep(rotor)
    spec.visual.global_.offwidth = 1280
    spec.visual.global_.offheight = 720
    spec.stat.extent = rotor.blade.length + rotor.blade.root_offset
    spec.stat.center = [0.0, 0.0, 0.0]

    world = spec.worldbody
    world.add_light(name="sun", pos=[0, 0, 3 * spec.stat.extent], dir=[0, 0, -1])
    _add_scenery(spec, rotor)
    rotor_body = world.add_body(name=names.ROTOR_BODY)
    rotor_body.mass, rotor_body.ipos, rotor_body.inertia = 1.0, [0.0, 0.0, 0.0], [1.0, 1.0, 1.0]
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

    parent.add_geom(name="hub", type=mujoco.mjtGeom.mjGEOM_SPHERE, pos=[0.0, 0.0, height],
                    size=[max(0.03 * spec.stat.extent, 2.0 * rotor.blade.section.chord), 0, 0],
                    contype=0, conaffinity=0, density=0.0, rgba=[0.7, 0.7, 0.7, 1])
    blade = _blade_spec(rotor.blade)
    for k in range(rotor.n_blades):
        psi = 2.0 * math.pi * k / rotor.n_blades
        e = rotor.blade.root_offset
        frame = parent.add_frame(
            name=f"blade{k}",
            pos=[e * math.cos(psi), e * math.sin(psi), height],
            quat=[math.cos(psi / 2.0), 0.0, 0.0, math.sin(psi / 2.0)],
        )
        spec.attach(blade.copy(), prefix=names.blade_prefix(k), frame=frame)
    return spec


def build_model(rotor: RotorSpec, **kwargs: float) -> mujoco.MjModel:
    """Compile the rotor's model from its MJCF (see :func:`build_spec` for keywords).

    The model is loaded from the XML text rather than compiled from the spec,
    so that the model analysed is exactly the one written to ``mjcf/``, shown
    in the viewer and attached to logs (MJCF stores 6 significant digits).
    """
    return mujoco.MjModel.from_xml_string(to_xml(rotor, **kwargs))


def to_xml(rotor: RotorSpec, **kwargs: float) -> str:
    """The rotor's MJCF text, byte-identical for identical inputs."""
    spec = build_spec(rotor, **kwargs)
    spec.compile()
    return spec.to_xml()


def fingerprint(model: mujoco.MjModel) -> str:
    """Short SHA-256 of everything that defines a compiled model's dynamics."""
    h = hashlib.sha256()
    for name in ("qpos0", "body_mass", "body_inertia", "body_pos", "body_quat", "body_ipos",
                 "body_iquat", "jnt_stiffness", "jnt_stiffnesspoly", "jnt_axis", "jnt_pos",
                 "dof_armature", "dof_damping", "jnt_type", "body_parentid"):
        h.update(np.ascontiguousarray(getattr(model, name)).tobytes())
    h.update(np.array([model.opt.timestep, model.opt.integrator]).tobytes())
    return h.hexdigest()[:16]


def omega_max_estimate(rotor: RotorSpec, *, damped: bool = False) -> float:
    """Upper estimate of the spectral radius of the chain's dynamics [rad/s or 1/s].

    Twice the frequency of one full segment on its joint spring, per DOF
    kind (the zig-zag mode of a uniform chain), maximised over kinds.

    Parameters
    ----------
    rotor : RotorSpec
        The rotor.
    damped : bool
        Include the joint damping (``blade.damping_time`` beta), which an
        explicit integrator (RK4) must resolve too: the zig-zag mode's
        fastest root is a + sqrt(a^2 - omega^2), a = 2 beta k / m, once it
        is overdamped (about 4 beta k / m; -1e4 ... -1e6 1/s for beta = 1e-3 s
        on stiff axial joints). Semi-implicit Euler integrates joint damping
        implicitly and needs only the undamped estimate.
    """
    blade = rotor.blade
    seg = blade.length / blade.n_bodies
    m, inertia = _segment_inertia(blade, seg)
    mass_of = {"axial": m, "torsion": inertia[0], "flap": inertia[1], "lag": inertia[2]}
    out = 0.0
    for d in blade.dofs:
        k, mass = blade.joint_stiffness(d), mass_of[d]
        omega = 2.0 * math.sqrt(k / mass)
        a = 2.0 * blade.damping_time * k / mass if damped else 0.0
        out = max(out, a + math.sqrt(a * a - omega * omega) if a > omega else omega)
    return out


def sim_timestep(rotor: RotorSpec, *, damped: bool = False) -> float:
    """Time step [s] for the integrators: 0.5 / omega_max.

    Symplectic Euler is stable for omega*dt < 2; a quarter of that keeps the
    frequency error of the highest modes below 1 % and of the low modes far
    below (error ~ (omega dt)^2 / 24). ``damped``: as in
    :func:`omega_max_estimate` (for RK4).
    """
    return 0.5 / omega_max_estimate(rotor, damped=damped)
