"""The arm's kinematics for reach checks: Pinocchio on the arm's MJCF file, tool frame, limits.

Immutable model (:class:`ArmKinematics`) and a mutable workspace per user
(:meth:`ArmKinematics.data`). Poses are ``[x, y, z, qw, qx, qy, qz]`` in the arm file's world
frame (the ROV frame of ``models/rov_arm.xml``).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from fathom.tphsmm import quaternion as quat

TOOL_FRAME = "tool"
BASE_FRAME = "base"


@dataclass(frozen=True)
class ArmKinematics:
    model: object  # pinocchio.Model
    tool_id: int
    base_pose: np.ndarray  # the mounting plate (frame "base"), world
    shoulder: np.ndarray  # first joint whose axis is not the base's yaw: the reach sphere's centre
    lower: np.ndarray
    upper: np.ndarray
    reach_m: float  # shoulder to tool point, arm straight (an upper bound of the reach)
    wrist_in_tool: np.ndarray  # the wrist centre (where the last joint axes meet), tool frame
    wrist_reach_m: float  # shoulder to wrist centre, arm straight

    def wrist_out_of_reach(self, pose) -> float:
        """How far (m) the wrist centre of a tool pose lies beyond the shoulder's reach (<= 0:
        within). No joint configuration can do better: the wrist centre is fixed by the pose."""
        pose = np.asarray(pose, dtype=float)
        wc = pose[:3] + quat.to_rotation_matrix(pose[3:]) @ self.wrist_in_tool
        return float(np.linalg.norm(wc - self.shoulder)) - self.wrist_reach_m

    @classmethod
    def from_mjcf(cls, path: str | Path | None = None) -> "ArmKinematics":
        import pinocchio as pin

        if path is None:
            from fathom.scenario import project_root

            path = project_root() / "models" / "rov_arm.xml"
        path = Path(path)
        if not path.exists():
            raise ValueError(f"arm file not found: {path}")
        model = pin.buildModelFromMJCF(str(path))
        if not model.existFrame(TOOL_FRAME):
            raise ValueError(f"{path}: no frame {TOOL_FRAME!r} (a site of that name) for the tool")
        data = model.createData()
        q0 = pin.neutral(model)
        pin.forwardKinematics(model, data, q0)
        pin.updateFramePlacements(model, data)
        tool_id = model.getFrameId(TOOL_FRAME)
        base = data.oMf[model.getFrameId(BASE_FRAME)] if model.existFrame(BASE_FRAME) else data.oMi[1]
        shoulder = np.array(data.oMi[min(2, model.njoints - 1)].translation)
        # an upper bound: the straight-line lengths of the chain from the shoulder to the tool
        points = [np.array(data.oMi[j].translation) for j in range(2, model.njoints)] + [np.array(data.oMf[tool_id].translation)]
        reach = float(sum(np.linalg.norm(b - a) for a, b in zip(points[:-1], points[1:])))
        base_pose = np.concatenate([base.translation, quat.from_rotation_matrix(base.rotation)])
        # a spherical wrist: the last three joint axes meet at the origin of the fifth joint
        wrist_j = max(2, model.njoints - 2)
        tool = data.oMf[tool_id]
        wrist_in_tool = tool.rotation.T @ (np.array(data.oMi[wrist_j].translation) - tool.translation)
        wrist_reach = float(sum(np.linalg.norm(b - a) for a, b in zip(points[:wrist_j - 2], points[1:wrist_j - 1])))
        return cls(model, tool_id, base_pose, shoulder, np.array(model.lowerPositionLimit), np.array(model.upperPositionLimit), reach,
                   wrist_in_tool, wrist_reach)

    @property
    def nq(self) -> int:
        return int(self.model.nq)

    def data(self):
        return self.model.createData()

    def tool_pose(self, q, data=None) -> np.ndarray:
        import pinocchio as pin

        data = data or self.data()
        pin.framesForwardKinematics(self.model, data, np.asarray(q, dtype=float))
        M = data.oMf[self.tool_id]
        return np.concatenate([M.translation, quat.from_rotation_matrix(M.rotation)])

    def in_base(self, pose) -> np.ndarray:
        """A world pose in the arm's base frame."""
        return quat.pose_compose(quat.pose_inverse(self.base_pose), np.asarray(pose, dtype=float))


__all__ = ["ArmKinematics", "TOOL_FRAME", "BASE_FRAME"]
