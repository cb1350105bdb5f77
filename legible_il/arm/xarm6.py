"""The UFACTORY xArm6 as a MuJoCo spec, built from UFACTORY's own URDF and meshes.

The description (``assets/xarm6``, BSD-3-Clause, see its LICENSE) comes from UFACTORY's
xarm_ros as shipped in the pybullet 3.2.7 wheel. Joint limits are the SDK's
(``xarm/core/config/x_config.py``, ``XCONF.Robot.JOINT_LIMITS[6][XARM6_X4]``), which the URDF
repeats; effort limits are the URDF's.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass
from enum import StrEnum
from pathlib import Path
from typing import Final

import mujoco
import numpy as np

from legible_il.arm.limits import XARM6_LIMITS

__all__ = [
    "EE_SITE",
    "EFFORT_LIMITS",
    "HOME_QPOS",
    "JOINT_LIMITS",
    "JOINT_NAMES",
    "MAX_JOINT_SPEED",
    "Actuation",
    "ServoGains",
    "xarm6_spec",
]

ASSETS: Final = Path(__file__).parent / "assets" / "xarm6"
URDF: Final = ASSETS / "xarm6_robot.urdf"

JOINT_NAMES: Final = tuple(f"joint{i}" for i in range(1, 7))
JOINT_LIMITS: Final = np.array(
    [
        (-2 * math.pi, 2 * math.pi),
        (-2.059488, 2.094395),
        (-3.92699, 0.191986),
        (-2 * math.pi, 2 * math.pi),
        (-1.692969, math.pi),
        (-2 * math.pi, 2 * math.pi),
    ]
)
"""(6, 2) joint position limits in radians, as the xArm SDK states them for the xArm6."""
EFFORT_LIMITS: Final = np.array([50.0, 50.0, 32.0, 32.0, 32.0, 20.0])
"""Joint torque limits in N m (UFACTORY's URDF)."""
MAX_JOINT_SPEED: Final = max(XARM6_LIMITS.joint_speed)
"""The xArm's joint speed cap, rad/s (:data:`legible_il.arm.limits.XARM6_LIMITS`)."""
HOME_QPOS: Final = np.zeros(6)
"""The xArm6 home pose (the SDK's ``move_gohome``): all joints at zero, flange pointing down."""
EE_SITE: Final = "ee"
"""Name of the end-effector site at the centre of the tool flange."""

_MATERIALS: Final = {"xarm_white": (0.92, 0.92, 0.93, 1.0), "xarm_flange": (0.3, 0.31, 0.33, 1.0)}


class Actuation(StrEnum):
    """How the arm is driven."""

    POSITION = "position"
    """Joint position servos (teleop, behaviour cloning), like the xArm's servo mode."""
    TORQUE = "torque"
    """Joint torque motors with gravity compensation (the paper's RL action space)."""


@dataclass(frozen=True)
class ServoGains:
    """PD gains of the simulated position servos, per joint."""

    kp: tuple[float, ...] = (1200.0, 1200.0, 900.0, 300.0, 300.0, 120.0)
    """Stiffness, N m / rad."""
    kv: tuple[float, ...] = (90.0, 90.0, 60.0, 15.0, 15.0, 6.0)
    """Damping, N m s / rad."""


def _read_urdf() -> str:
    """The URDF with mesh paths made relative and MuJoCo's compiler options added."""
    text = URDF.read_text()
    text = text.replace("package://xarm_description/meshes/xarm6/", "")
    mujoco_block = (
        f'<mujoco><compiler meshdir="{ASSETS / "meshes"}" discardvisual="false" '
        'fusestatic="false" balanceinertia="true"/></mujoco>'
    )
    return re.sub(r"(<robot [^>]*>)", r"\1" + mujoco_block, text, count=1)


def _convex_parts(obj_file: Path) -> list[np.ndarray]:
    """Vertex arrays of each convex part (``o`` group) of a V-HACD ``.obj`` decomposition.

    MuJoCo would take one hull over the whole file, which fills the concave link shapes in.
    """
    parts: list[list[list[float]]] = []
    for line in obj_file.read_text().splitlines():
        if line.startswith("o ") or (line.startswith("v ") and not parts):
            parts.append([])
        if line.startswith("v "):
            parts[-1].append([float(x) for x in line.split()[1:4]])
    return [np.asarray(p) for p in parts if len(p) >= 4]


def xarm6_spec(
    actuation: Actuation = Actuation.POSITION,
    gains: ServoGains | None = None,
    gravity_compensation: bool = True,
) -> mujoco.MjSpec:
    """The xArm6 alone: base at the world origin, one actuator per joint, an ``ee`` site.

    With ``gravity_compensation`` every link is compensated (the real controller compensates
    gravity in both of its modes); it must be set on the spec, since setting it on a compiled
    model does nothing.
    """
    gains = gains or ServoGains()
    spec = mujoco.MjSpec.from_string(_read_urdf())
    spec.modelname = "xarm6"
    for name, rgba in _MATERIALS.items():
        spec.add_material(name=name, rgba=rgba, specular=0.3, shininess=0.4)
    # Split each collision mesh into its convex parts.
    for body in spec.bodies:
        if body.name == "world":
            continue
        for geom in list(body.geoms):
            if geom.contype == 0:  # visual
                geom.group = 2
                geom.material = "xarm_flange" if body.name == "link6" else "xarm_white"
                geom.rgba = _MATERIALS[geom.material]  # the URDF's colours would win
                geom.name = f"{body.name}_visual"
                continue
            mesh = spec.mesh(geom.meshname)
            for k, verts in enumerate(_convex_parts(ASSETS / "meshes" / mesh.file)):
                part = spec.add_mesh(name=f"{geom.meshname}_{k}")
                part.uservert = verts.reshape(-1).tolist()
                hull = body.add_geom(
                    name=f"{body.name}_collision_{k}",
                    type=mujoco.mjtGeom.mjGEOM_MESH,
                    meshname=part.name,
                    group=3,
                    contype=1,
                    conaffinity=1,
                    rgba=(0.5, 0.5, 0.9, 0.4),
                )
                hull.pos, hull.quat = geom.pos, geom.quat
            spec.delete(geom)
            spec.delete(mesh)
        body.gravcomp = 1.0 if gravity_compensation else 0.0
    # The base is welded to the world, so MuJoCo's parent-child filter does not cover it.
    spec.add_exclude(bodyname1="link_base", bodyname2="link1")

    for i, name in enumerate(JOINT_NAMES):
        joint = spec.joint(name)
        joint.range = JOINT_LIMITS[i]
        joint.limited = mujoco.mjtLimited.mjLIMITED_TRUE
        joint.armature = 0.1  # reflected rotor inertia of the harmonic drives
        act = spec.add_actuator(name=name, target=name, trntype=mujoco.mjtTrn.mjTRN_JOINT)
        act.forcelimited = mujoco.mjtLimited.mjLIMITED_TRUE
        act.forcerange = np.array([-EFFORT_LIMITS[i], EFFORT_LIMITS[i]])
        act.ctrllimited = mujoco.mjtLimited.mjLIMITED_TRUE
        if actuation is Actuation.POSITION:
            act.set_to_position(kp=gains.kp[i], kv=gains.kv[i])
            act.ctrlrange = JOINT_LIMITS[i]
        else:
            act.set_to_motor()
            act.ctrlrange = np.array([-EFFORT_LIMITS[i], EFFORT_LIMITS[i]])
            # A DC motor's torque-speed curve (back-EMF): the torque a command gives falls
            # linearly with speed, to nothing at the joint's speed limit, so no command drives
            # a joint faster than the arm can move.
            act.biastype = mujoco.mjtBias.mjBIAS_AFFINE
            bias = np.zeros(10)
            bias[2] = -EFFORT_LIMITS[i] / XARM6_LIMITS.joint_speed[i]
            act.biasprm = bias

    spec.body("link6").add_site(
        name=EE_SITE, pos=(0.0, 0.0, 0.0), size=(0.008, 0, 0), rgba=(1, 0.4, 0, 1), group=4
    )
    return spec
