"""The robot and its scene: load models/valve_scene.xml (MuJoCo) and models/rov_arm.xml
(Pinocchio), with the valve pose and buoyancy applied to the spec before compiling.

Task frames (all poses [x, y, z, qw, qx, qy, qz] in the world = ROV frame):
- "base": the arm mounting plate (site "base"), fixed on the ROV.
- "valve": the valve at angle 0; origin at the centre of the handle bar, z out of the panel
  towards the arm, x along the handle bar.
The tool pose at a successful grasp is ``GRASP_IN_VALVE`` expressed in the valve frame: the
tool point at the handle centre, the tool approach axis (z) into the panel (-z of the valve),
the jaws' x along the bar. Turning the valve by an angle a rotates that grasp about valve z.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Mapping

import numpy as np

from fathom.tphsmm import quaternion as quat

ARM_JOINTS = ("j1", "j2", "j3", "j4", "j5", "j6")
ARM_LINKS = ("link1", "link2", "link3", "link4", "link5", "link6")
TOOL_SITE = "tool"
BASE_SITE = "base"
VALVE_BODY = "valve"
VALVE_JOINT = "valve_hinge"
HANDLE_BODY = "valve_handle"
GRIPPER_BODY = "link6"
GRASP_WELD = "grasp"

#: tool pose at grasp, in the valve frame: at the origin, rotated 180 deg about valve x.
GRASP_IN_VALVE = np.array([0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0])
#: valve pose of the stock scene file (in front of the arm, panel facing it).
DEFAULT_VALVE_POSE = np.array([1.5, 0.0, -0.2, 0.7071067811865476, 0.0, -0.7071067811865476, 0.0])
#: arm base pose (fixed in rov_arm.xml).
BASE_POSE = np.array([0.65, 0.0, -0.2, 1.0, 0.0, 0.0, 0.0])
#: a retracted start configuration with the tool ~0.3 m in front of the default valve.
HOME_Q = np.array([0.0, -1.2, 2.4, 0.0, -1.2, 0.0])
#: the arm's tool pose at its home configuration (ROV frame); the operator starts there too.
HOME_TOOL_POSE = np.array([1.218, 0.0, -0.1534, 0.0, 0.7071067811865476, 0.0, 0.7071067811865476])


def models_dir() -> Path:
    """Folder with the MJCF files: $FATHOM_MODELS_DIR, else models/ of the project root
    ($FATHOM_HOME or the checkout, see :func:`fathom.scenario.project_root`)."""
    from fathom.environment import environment
    from fathom.scenario import project_root

    given = environment().models_dir
    if given is not None:
        return given

    return project_root() / "models"


def as_pose(value, what: str = "pose") -> np.ndarray:
    """Validate a 7-vector pose and return it with a unit quaternion (qw >= 0 kept as given)."""
    try:
        p = np.asarray(value, dtype=float).reshape(-1)
    except (TypeError, ValueError):
        raise ValueError(f"{what}: expected 7 numbers [x y z qw qx qy qz], got {value!r}") from None
    if p.shape != (7,) or not np.all(np.isfinite(p)):
        raise ValueError(f"{what}: expected 7 finite numbers [x y z qw qx qy qz], got {value!r}")
    try:
        q = quat.normalize(p[3:])
    except ValueError as exc:
        raise ValueError(f"{what}: {exc}") from None
    return np.concatenate([p[:3], q])


def grasp_pose(valve_pose, turn: float = 0.0) -> np.ndarray:
    """World tool pose that grasps the handle of a valve at ``valve_pose`` turned by ``turn`` rad."""
    turned = quat.pose_compose(as_pose(valve_pose, "valve_pose"), np.concatenate([np.zeros(3), quat.from_axis_angle([0, 0, 1], turn)]))
    return quat.pose_compose(turned, GRASP_IN_VALVE)


def pregrasp_pose(valve_pose, standoff: float) -> np.ndarray:
    """Grasp pose backed off by ``standoff`` metres along the valve axis (towards the arm)."""
    v = quat.pose_compose(as_pose(valve_pose, "valve_pose"), np.array([0.0, 0.0, standoff, 1.0, 0.0, 0.0, 0.0]))
    return quat.pose_compose(v, GRASP_IN_VALVE)


def buoyancy_map(buoyancy: float | Mapping[str, float]) -> dict[str, float]:
    """Per-link buoyancy fraction (0: none, 1: neutrally buoyant) from a number or a mapping."""
    if isinstance(buoyancy, Mapping):
        unknown = set(buoyancy) - set(ARM_LINKS)
        if unknown:
            raise ValueError(f"buoyancy: unknown arm links {sorted(unknown)}; links are {list(ARM_LINKS)}")
        out = {name: float(buoyancy.get(name, 0.0)) for name in ARM_LINKS}
    else:
        out = {name: float(buoyancy) for name in ARM_LINKS}
    for name, b in out.items():
        if not (0.0 <= b <= 1.5):
            raise ValueError(f"buoyancy of {name} must be in [0, 1.5], got {b}")
    return out


@dataclass(frozen=True)
class SceneModels:
    """Compiled MuJoCo scene + the matching Pinocchio arm (gravity scaled for buoyancy)."""

    mj_model: object  # mujoco.MjModel
    pin_model: object  # pinocchio.Model
    valve_pose: np.ndarray
    buoyancy: dict


def build_mujoco(valve_pose=DEFAULT_VALVE_POSE, buoyancy: float | Mapping[str, float] = 0.0, scene_file: Path | None = None):
    """Compile the MuJoCo scene with the valve at ``valve_pose`` and per-link gravcomp."""
    import mujoco

    pose = as_pose(valve_pose, "valve_pose")
    path = Path(scene_file) if scene_file else models_dir() / "valve_scene.xml"
    if not path.exists():
        raise ValueError(f"scene file not found: {path}")
    spec = mujoco.MjSpec.from_file(str(path))
    valve = spec.body(VALVE_BODY)
    valve.pos = pose[:3]
    valve.quat = pose[3:]
    # buoyancy as gravity compensation: it must be set before compile (MuJoCo sets
    # ngravcomp at compile time).
    for name, b in buoyancy_map(buoyancy).items():
        spec.body(name).gravcomp = b
    return spec.compile()


def build_pinocchio(buoyancy: float | Mapping[str, float] = 0.0, arm_file: Path | None = None):
    """Pinocchio model of the arm alone, link masses scaled by (1 - buoyancy) for gravity.

    Only the Jacobian and the gravity torques are taken from it, so scaling mass (and rotational
    inertia with it) reproduces MuJoCo's gravcomp exactly without touching the kinematics.
    """
    import pinocchio as pin

    path = Path(arm_file) if arm_file else models_dir() / "rov_arm.xml"
    if not path.exists():
        raise ValueError(f"arm file not found: {path}")
    model = pin.buildModelFromMJCF(str(path))
    if model.nq != len(ARM_JOINTS):
        raise ValueError(f"{path}: expected a {len(ARM_JOINTS)}-joint arm, Pinocchio found nq={model.nq}")
    bmap = buoyancy_map(buoyancy)
    for jname, link in zip(ARM_JOINTS, ARM_LINKS):
        jid = model.getJointId(jname)
        inertia = model.inertias[jid]
        scale = 1.0 - bmap[link]
        model.inertias[jid] = pin.Inertia(inertia.mass * scale, inertia.lever.copy(), inertia.inertia * scale)
    return model


def build_scene(valve_pose=DEFAULT_VALVE_POSE, buoyancy: float | Mapping[str, float] = 0.0) -> SceneModels:
    pose = as_pose(valve_pose, "valve_pose")
    return SceneModels(build_mujoco(pose, buoyancy), build_pinocchio(buoyancy), pose, buoyancy_map(buoyancy))
