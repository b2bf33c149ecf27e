"""The arm and the valve as a person sees them in the recording, from the MJCF the arm simulates.

:class:`RobotView` logs the scene's geometry once (static: MuJoCo's primitives, each under its
body) and then, from each ArmState (joint positions ``q`` and the valve's angle), every body's
pose over time, so the 3-D view shows the arm moving and the valve turning. It also logs the
joint positions per joint, measured (``arm/q/j<i>/measured``) and commanded
(``arm/q/j<i>/commanded``). The arm is driven by a Cartesian impedance law, so there is no joint
target on the wire: the commanded joint positions are those that put the tool on the pose the
engine commands (damped least squares from the measured ``q``, a few iterations): the
per-joint picture of what the controller is pulling towards.

The valve's geometry is also logged under the operator's valve frame
(``operator/frames/valve/model``), so the operator's virtual scene shows the same valve where
the operator sees it.
"""

from __future__ import annotations

import numpy as np

from .recording import NullTelemetry

ROBOT_HZ = 25.0  # body poses: smooth enough to watch, cheap beside a 1 kHz loop
IK_HZ = 5.0  # each solve ~0.1 ms in the arm loop thread: rare enough to leave its p99 alone
VALVE_BODIES = ("valve", "valve_handle")
SCENE_ROOT = "robot/scene"
WIREFRAME_BODIES = ("rov",)


def _rgba(rgba) -> list[int]:
    return [int(round(255 * float(c))) for c in rgba]


def geometry(model, geom_id: int, wireframe: bool = False):
    """The Rerun archetype for one MuJoCo geom, in its own frame (None: a type not drawn)."""
    import mujoco
    import rerun as rr

    t = int(model.geom_type[geom_id])
    size = model.geom_size[geom_id]
    colour = _rgba(model.geom_rgba[geom_id])
    if t == mujoco.mjtGeom.mjGEOM_BOX:
        return rr.Boxes3D(half_sizes=[size[:3]], colors=[colour], fill_mode="majorwireframe" if wireframe else "solid")
    if t == mujoco.mjtGeom.mjGEOM_CAPSULE:  # along local z, centred: Rerun's starts at its origin
        return rr.Capsules3D(lengths=[2 * size[1]], radii=[size[0]], translations=[[0, 0, -size[1]]], colors=[colour])
    if t == mujoco.mjtGeom.mjGEOM_CYLINDER:
        return rr.Cylinders3D(lengths=[2 * size[1]], radii=[size[0]], colors=[colour], fill_mode="solid")
    if t == mujoco.mjtGeom.mjGEOM_SPHERE:
        return rr.Ellipsoids3D(radii=[size[0]], colors=[colour], fill_mode="solid")
    if t == mujoco.mjtGeom.mjGEOM_ELLIPSOID:
        return rr.Ellipsoids3D(half_sizes=[size[:3]], colors=[colour], fill_mode="solid")
    if t == mujoco.mjtGeom.mjGEOM_MESH:
        mesh = int(model.geom_dataid[geom_id])
        v0, nv = model.mesh_vertadr[mesh], model.mesh_vertnum[mesh]
        f0, nf = model.mesh_faceadr[mesh], model.mesh_facenum[mesh]
        return rr.Mesh3D(vertex_positions=model.mesh_vert[v0:v0 + nv], triangle_indices=model.mesh_face[f0:f0 + nf],
                         albedo_factor=colour)
    return None  # planes, height fields: not part of this scene


def _name(model, kind, i: int, fallback: str) -> str:
    import mujoco

    return mujoco.mj_id2name(model, kind, i) or fallback


class RobotView:
    """Geometry once, body poses and joint positions over time (see the module docstring)."""

    def __init__(self, tel: NullTelemetry, model, arm_joints, tool_site: str, valve_joint: str):
        self.tel = tel
        self.enabled = tel.enabled
        if not self.enabled:
            return
        import mujoco

        self._mj = mujoco
        self.model = model
        self.data = mujoco.MjData(model)
        self._ik_data = mujoco.MjData(model)
        self.arm_qadr = [int(model.jnt_qposadr[model.joint(j).id]) for j in arm_joints]
        self.arm_dadr = [int(model.jnt_dofadr[model.joint(j).id]) for j in arm_joints]
        self.valve_qadr = int(model.jnt_qposadr[model.joint(valve_joint).id])
        self.tool_site = model.site(tool_site).id
        self.joint_names = [f"j{i}" for i in range(len(arm_joints))]
        # the bodies that carry geometry (the world body's static geoms too)
        self.bodies = sorted({int(b) for b in model.geom_bodyid})
        self.body_names = {b: _name(model, mujoco.mjtObj.mjOBJ_BODY, b, f"body{b}") for b in self.bodies}
        self.moving = [b for b in self.bodies if _moves(model, b)]  # the rest: one static pose
        self._log_static()

    # ------------------------------------------------------------------ once
    def _log_static(self) -> None:
        import rerun as rr

        m, tel = self.model, self.tel
        mujoco = self._mj
        for g in range(m.ngeom):
            # the vehicle's hull as a wireframe: solid, it hides the arm mounted on its front
            shape = geometry(m, g, wireframe=self.body_names.get(int(m.geom_bodyid[g])) in WIREFRAME_BODIES)
            if shape is None or m.geom_rgba[g][3] == 0:
                continue
            body = int(m.geom_bodyid[g])
            gname = _name(m, mujoco.mjtObj.mjOBJ_GEOM, g, f"geom{g}")
            pose = np.concatenate([m.geom_pos[g], m.geom_quat[g]])  # in the body's frame
            for root in self._roots(body):
                entity = f"{root}/{gname}"
                tel.log(entity, rr.Transform3D(translation=pose[:3], quaternion=pose[[4, 5, 6, 3]]), shape, static=True)
        mujoco.mj_kinematics(m, self.data)
        for b in self.bodies:
            if b not in self.moving and b != 0:
                tel.log(f"{SCENE_ROOT}/{self.body_names[b]}", rr.Transform3D(
                    translation=self.data.xpos[b], quaternion=self.data.xquat[b][[1, 2, 3, 0]]), static=True)
        # the valve as the operator sees it: its geometry in the valve frame (the frame's pose
        # is the operator's, logged by the operator as operator/frames/valve)
        valve = m.body("valve").id if "valve" in self.body_names.values() else None
        if valve is not None:
            mujoco.mj_kinematics(m, self.data)
            R0, p0 = self.data.xmat[valve].reshape(3, 3), self.data.xpos[valve]
            for b in self.bodies:
                if self.body_names[b] not in VALVE_BODIES:
                    continue
                rel_p = R0.T @ (self.data.xpos[b] - p0)
                rel_q = np.empty(4)
                mujoco.mju_mulQuat(rel_q, _conj(self.data.xquat[valve]), self.data.xquat[b])
                tel.log(f"operator/frames/valve/model/{self.body_names[b]}",
                        rr.Transform3D(translation=rel_p, quaternion=rel_q[[1, 2, 3, 0]]), static=True)

    def _roots(self, body: int) -> list[str]:
        name = self.body_names[body]
        roots = [f"{SCENE_ROOT}/{name}"]
        if name in VALVE_BODIES:
            roots.append(f"operator/frames/valve/model/{name}")
        return roots

    # ------------------------------------------------------------------ over time
    def update(self, msg, target_pose=None) -> None:
        """From an ArmState: body poses (<= ROBOT_HZ), joint positions, commanded ones (<= IK_HZ)."""
        tel = self.tel
        if not self.enabled or not tel.due("robot/scene", ROBOT_HZ):
            return
        m, d = self.model, self.data
        t = tel.now()
        q = np.asarray(msg.q, dtype=float)
        d.qpos[self.arm_qadr] = q
        d.qpos[self.valve_qadr] = float(msg.valve_angle)
        self._mj.mj_kinematics(m, d)
        for b in self.moving:
            tel.pose(f"{SCENE_ROOT}/{self.body_names[b]}", np.concatenate([d.xpos[b], d.xquat[b]]), t=t, axes=False)
        for name, v in zip(self.joint_names, q):
            tel.scalar(f"arm/q/{name}/measured", v, t=t)
        if target_pose is not None and tel.due("arm/q/commanded", IK_HZ):
            q_cmd = self.inverse_kinematics(q, np.asarray(target_pose, dtype=float))
            for name, v in zip(self.joint_names, q_cmd):
                tel.scalar(f"arm/q/{name}/commanded", v, t=t)

    def inverse_kinematics(self, q0: np.ndarray, pose: np.ndarray, iterations: int = 3, damping: float = 0.05) -> np.ndarray:
        """Joint positions that put the tool site on ``pose`` ([p, q wxyz]): damped least
        squares on the site Jacobian, started at ``q0`` (where the arm is)."""
        mujoco, m, d = self._mj, self.model, self._ik_data
        q = np.array(q0, dtype=float)
        jp, jr = np.zeros((3, m.nv)), np.zeros((3, m.nv))
        target_q = pose[3:] / np.linalg.norm(pose[3:])
        for _ in range(iterations):
            d.qpos[self.arm_qadr] = q
            mujoco.mj_kinematics(m, d)
            mujoco.mj_comPos(m, d)
            err_p = pose[:3] - d.site_xpos[self.tool_site]
            site_q = np.empty(4)
            mujoco.mju_mat2Quat(site_q, d.site_xmat[self.tool_site])
            dq = np.empty(4)
            mujoco.mju_mulQuat(dq, target_q, _conj(site_q))
            if dq[0] < 0:
                dq = -dq
            err_r = np.empty(3)
            mujoco.mju_quat2Vel(err_r, dq, 1.0)
            mujoco.mj_jacSite(m, d, jp, jr, self.tool_site)
            J = np.vstack([jp[:, self.arm_dadr], jr[:, self.arm_dadr]])
            e = np.concatenate([err_p, err_r])
            q += J.T @ np.linalg.solve(J @ J.T + damping ** 2 * np.eye(6), e)
            lo, hi = m.jnt_range[[m.dof_jntid[i] for i in self.arm_dadr]].T
            limited = m.jnt_limited[[m.dof_jntid[i] for i in self.arm_dadr]].astype(bool)
            q = np.where(limited, np.clip(q, lo, hi), q)
        return q


def _moves(model, body: int) -> bool:
    """Whether a joint between the world and ``body`` can move it."""
    while body > 0:
        if model.body_jntnum[body] > 0:
            return True
        body = int(model.body_parentid[body])
    return False


def _conj(q) -> np.ndarray:
    return np.array([q[0], -q[1], -q[2], -q[3]])
