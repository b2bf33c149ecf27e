"""The arm on the page: its geometry from the MJCF, forward kinematics for the delayed robot
state (the ghost) and damped-least-squares inverse kinematics for the operator's virtual arm
following the tool the person drags (pure: MuJoCo as a library, no clock)."""

from __future__ import annotations

import numpy as np

from fathom import scene

_GEOM_TYPES = {2: "sphere", 3: "capsule", 5: "cylinder", 6: "box"}  # mjtGeom values used in models/


class ArmKinematics:
    def __init__(self, valve_pose=scene.DEFAULT_VALVE_POSE):
        import mujoco

        self._mj = mujoco
        self.model = scene.build_mujoco(valve_pose)
        self.data = mujoco.MjData(self.model)
        m = self.model
        self.joint_qpos = [m.jnt_qposadr[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, j)] for j in scene.ARM_JOINTS]
        self.joint_dof = [m.jnt_dofadr[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, j)] for j in scene.ARM_JOINTS]
        self.lower = np.array([m.jnt_range[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, j)][0] for j in scene.ARM_JOINTS])
        self.upper = np.array([m.jnt_range[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, j)][1] for j in scene.ARM_JOINTS])
        self.tool = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_SITE, scene.TOOL_SITE)
        self.arm_bodies = [mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, b) for b in ("arm_base",) + scene.ARM_LINKS]
        self.q = scene.HOME_Q.copy()

    def geometry(self) -> list[dict]:
        """Every visual geom: its body, type, MuJoCo size, pose in the body and colour."""
        m = self.model
        out = []
        for g in range(m.ngeom):
            kind = _GEOM_TYPES.get(int(m.geom_type[g]))
            if kind is None:
                continue
            body = self._mj.mj_id2name(m, self._mj.mjtObj.mjOBJ_BODY, int(m.geom_bodyid[g]))
            out.append({"body": body, "type": kind, "size": m.geom_size[g].tolist(), "pos": m.geom_pos[g].tolist(),
                        "quat": m.geom_quat[g].tolist(), "rgba": m.geom_rgba[g].tolist()})
        return out

    def body_poses(self, q=None, valve_angle: float = 0.0) -> dict[str, list[float]]:
        """World pose [x y z qw qx qy qz] of every body at joint angles ``q`` (default: the
        last IK solution) and the valve at ``valve_angle``."""
        d = self.data
        d.qpos[self.joint_qpos] = self.q if q is None else np.asarray(q, dtype=float)
        hinge = self._mj.mj_name2id(self.model, self._mj.mjtObj.mjOBJ_JOINT, scene.VALVE_JOINT)
        d.qpos[self.model.jnt_qposadr[hinge]] = valve_angle
        self._mj.mj_kinematics(self.model, d)
        names = (self._mj.mj_id2name(self.model, self._mj.mjtObj.mjOBJ_BODY, b) for b in range(1, self.model.nbody))
        return {n: d.xpos[b].tolist() + d.xquat[b].tolist() for b, n in enumerate(names, start=1)}

    def tool_pose(self, q) -> np.ndarray:
        d = self.data
        d.qpos[self.joint_qpos] = np.asarray(q, dtype=float)
        self._mj.mj_kinematics(self.model, d)
        quat = np.zeros(4)
        self._mj.mju_mat2Quat(quat, d.site_xmat[self.tool])
        return np.concatenate([d.site_xpos[self.tool].copy(), quat])

    def solve(self, pose, iterations: int = 30, damping: float = 0.05) -> tuple[np.ndarray, float]:
        """Joint angles that put the tool at ``pose`` (warm-started from the last solution,
        within the joint ranges) and the position error left (m)."""
        mj, m, d = self._mj, self.model, self.data
        target = np.asarray(pose, dtype=float)
        q = self.q.copy()
        jacp, jacr = np.zeros((3, m.nv)), np.zeros((3, m.nv))
        err = np.zeros(6)
        cur, neg, dq_rot = np.zeros(4), np.zeros(4), np.zeros(4)
        for _ in range(iterations):
            d.qpos[self.joint_qpos] = q
            mj.mj_kinematics(m, d)
            mj.mj_comPos(m, d)
            err[:3] = target[:3] - d.site_xpos[self.tool]
            mj.mju_mat2Quat(cur, d.site_xmat[self.tool])
            mj.mju_negQuat(neg, cur)
            mj.mju_mulQuat(dq_rot, target[3:], neg)
            mj.mju_quat2Vel(err[3:], dq_rot, 1.0)
            if np.linalg.norm(err[:3]) < 1e-4 and np.linalg.norm(err[3:]) < 1e-3:
                break
            mj.mj_jacSite(m, d, jacp, jacr, self.tool)
            J = np.vstack([jacp[:, self.joint_dof], jacr[:, self.joint_dof]])
            step = J.T @ np.linalg.solve(J @ J.T + damping**2 * np.eye(6), err)
            q = np.clip(q + step, self.lower, self.upper)
        self.q = q
        return q, float(np.linalg.norm(err[:3]))
