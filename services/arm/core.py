"""The arm core: Cartesian impedance torque control of the MuJoCo ROV arm at 1 kHz.

Pure and clock-injected: ``ArmCore(config).step(now, target) -> ArmOutputs`` advances the
physics by one ``dt``; ``now`` (seconds, any clock) is used only to age the target. No wall
clock, no sleeping, no transport: the service shell (service.py) and the in-process simulator
drive it.

Per step: measure q, dq (MuJoCo) -> tool pose, Jacobian J and gravity tau_G from Pinocchio ->
reference (fresh target, else a latched hold pose) -> wrench (impedance.py, Eqs. 9-10) ->
tau = J^T f + tau_G (Eq. 8) with joint-velocity braking and torque limits -> mj_step.
Grasp: with the tool within tolerance of the handle, the weld "grasp" engages at the current
relative pose (no jump); the valve then turns with the tool about the valve axis.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import mujoco
import numpy as np
import pinocchio as pin
from pydantic import ValidationError

from fathom import scene
from fathom.tphsmm import quaternion as quat

from . import impedance
from .config import ArmConfig
from .impedance import WrenchLimits, arm_torques
from .perception import FramePerception

MODES = ("mixed", "autonomous", "hold", "direct")

# bound once: the step below calls each of these every millisecond
_gravity = pin.computeGeneralizedGravity
_frame_jacobian = pin.computeFrameJacobian
_se3_to_xyzquat = pin.SE3ToXYZQUAT
_LOCAL_WORLD_ALIGNED = pin.LOCAL_WORLD_ALIGNED
_mj_step = mujoco.mj_step


@dataclass(frozen=True)
class Target:
    """An impedance target (the core's form of the wire ArmTarget)."""

    pose: np.ndarray  # (7,) [p, q wxyz]
    twist: np.ndarray = field(default_factory=lambda: np.zeros(6))  # feed-forward [v; w]
    stiffness: np.ndarray | None = None  # (6, 6); None or all zeros: the configured default
    damping: np.ndarray | None = None
    mode: str = "mixed"

    @classmethod
    def make(cls, pose, twist=None, stiffness=None, damping=None, mode: str = "mixed") -> "Target":
        """Validated target; a ValueError names the bad field."""
        p = scene.as_pose(pose, "target pose")
        tw = np.zeros(6) if twist is None else np.asarray(twist, dtype=float).reshape(-1)
        if tw.shape != (6,) or not np.all(np.isfinite(tw)):
            raise ValueError(f"target twist: expected 6 finite numbers, got {twist!r}")
        mats = []
        for name, m in (("stiffness", stiffness), ("damping", damping)):
            if m is None:
                mats.append(None)
                continue
            a = np.asarray(m, dtype=float)
            if a.size != 36 or not np.all(np.isfinite(a)):
                raise ValueError(f"target {name}: expected a finite 6x6 matrix (36 numbers), got shape {a.shape}")
            a = a.reshape(6, 6)
            if np.any(a):
                # a gain whose symmetric part has a negative direction injects energy: refuse it
                eig = np.linalg.eigvalsh(0.5 * (a + a.T))
                if eig[0] < -1e-9 * max(1.0, abs(eig[-1])):
                    raise ValueError(f"target {name}: not positive semi-definite (smallest eigenvalue of its symmetric part {eig[0]:.3g})")
            mats.append(None if not np.any(a) else a)
        if mode not in MODES:
            raise ValueError(f"target mode {mode!r} is not one of {MODES}")
        return cls(p, tw, mats[0], mats[1], mode)


@dataclass(slots=True)
class ArmOutputs:
    """What the arm measured at ``stamp`` and the torque it applied from then for one dt.

    Fresh arrays every step (the core keeps no reference to them); not frozen only because a
    frozen dataclass costs microseconds per step to build."""

    stamp: float
    sim_time: float
    q: np.ndarray
    dq: np.ndarray
    tool_pose: np.ndarray  # [p, q] world, qw >= 0
    tool_twist: np.ndarray  # [v; w] world-aligned
    tau: np.ndarray  # applied joint torques (after limits)
    grasped: bool
    valve_angle: float  # rad, 0 .. pi/2
    holding: bool  # True: tracking a latched hold pose, not a target
    hold_reason: str  # "" | "no_target" | "stale" | "hold_mode"
    target_age: float  # s since the last target arrived (inf if none)
    handle_pos_error: float  # m, tool to the handle grasp pose
    handle_rot_error: float  # rad


class ArmCore:
    def __init__(self, config: ArmConfig | None = None, **overrides):
        try:
            if config is None:
                config = ArmConfig(**overrides)
            elif overrides:
                config = ArmConfig(**{**config.model_dump(), **overrides})  # re-validated
        except ValidationError as exc:
            problems = "; ".join(f"{'.'.join(str(p) for p in e['loc'])}: {e['msg']}" for e in exc.errors())
            raise ValueError(f"invalid arm config: {problems}") from None
        self.config = config
        c = config
        self.dt = c.dt
        self.valve_pose = np.asarray(c.valve_pose, dtype=float)
        models = scene.build_scene(self.valve_pose, c.buoyancy)
        self.mj_model = models.mj_model
        self.mj_model.opt.timestep = c.dt
        # no geom in the scene collides (all contype = conaffinity = 0): skip collision detection
        self.mj_model.opt.disableflags |= mujoco.mjtDisableBit.mjDSBL_CONTACT
        # a handful of constraints (valve friction, weld, joint limits): island discovery costs more
        # than it saves (~2.5 us of the step); the one-piece solve agrees to within its tolerance
        self.mj_model.opt.disableflags |= mujoco.mjtDisableBit.mjDSBL_ISLAND
        self.mj_data = mujoco.MjData(self.mj_model)
        if self.mj_model.nu != len(scene.ARM_JOINTS):
            raise ValueError(f"scene has {self.mj_model.nu} actuators; the arm core drives exactly the {len(scene.ARM_JOINTS)} arm motors")
        self.pin_model = models.pin_model
        self.pin_data = self.pin_model.createData()
        self._fid = self.pin_model.getFrameId(scene.TOOL_SITE)
        self._tool_placement = self.pin_data.oMf[self._fid]  # a live reference: updated in place by Pinocchio
        self._valve_qadr = int(self.mj_model.jnt_qposadr[self.mj_model.joint(scene.VALVE_JOINT).id])  # a Python int indexes fastest
        self._weld = self.mj_model.equality(scene.GRASP_WELD).id
        self._b_grip = self.mj_model.body(scene.GRIPPER_BODY).id
        self._b_handle = self.mj_model.body(scene.HANDLE_BODY).id
        base_site = self.mj_model.site(scene.BASE_SITE).id
        mujoco.mj_kinematics(self.mj_model, self.mj_data)
        self.base_pose = np.concatenate([self.mj_data.site_xpos[base_site], quat.from_rotation_matrix(self.mj_data.site_xmat[base_site].reshape(3, 3))])

        self._limits = WrenchLimits(c.max_pos_error, c.max_rot_error, c.max_force, c.max_moment)
        self._K_default, self._D_default = np.diag(c.default_stiffness), np.diag(c.default_damping)
        self._KD_default = np.hstack([self._K_default, self._D_default])  # shared, never written
        self._KD_hold = np.hstack([np.diag(c.hold_stiffness), np.diag(c.hold_damping)])
        tau_max = np.minimum(np.asarray(c.torque_limit, dtype=float), self.mj_model.actuator_ctrlrange[:6, 1])
        qd_max = np.asarray(c.joint_velocity_limit, dtype=float)
        self._vlim_gain = float(c.velocity_limit_gain)
        self._timeout = float(c.target_timeout_s)
        self._ws_lo, self._ws_hi = [float(v) for v in c.workspace_min], [float(v) for v in c.workspace_max]
        self._ws_c = [float(v) for v in c.workspace_center]
        self._ws_r = tuple(c.workspace_radius)
        self._grasp_rot_tol = math.radians(c.grasp_rot_tol_deg)
        self._grasp_pos_tol = float(c.grasp_pos_tol)
        # grasp pose = valve (p, q) * Rz(angle) * GRASP_IN_VALVE, whose position part is zero
        # Rz(a) = cos(a/2) [1,0,0,0] + sin(a/2) [0,0,0,1], so the handle quaternion is
        # cos(a/2) A + sin(a/2) B with A, B fixed: 8 float multiply-adds per step
        valve_q, grasp_q = self.valve_pose[3:].copy(), scene.GRASP_IN_VALVE[3:].copy()
        A, B, vz = np.empty(4), np.empty(4), np.empty(4)
        mujoco.mju_mulQuat(A, valve_q, grasp_q)
        mujoco.mju_mulQuat(vz, valve_q, np.array([0.0, 0.0, 0.0, 1.0]))
        mujoco.mju_mulQuat(B, vz, grasp_q)
        self._handle_AB = tuple(zip(A.tolist(), B.tolist()))
        self._handle_p = self.valve_pose[:3].tolist()
        # the compiled step's constants and work arrays (impedance.arm_torques)
        self._params = impedance.kernel_params(self._limits, qd_max, tau_max, self._vlim_gain, self._handle_p, A, B)
        self._hold_ref = np.zeros(13)
        self._out = np.empty(impedance.N_OUT)
        self._perception = FramePerception(c.frame_noise_pos_std, c.frame_noise_rot_std, c.frame_bias_pos, c.frame_bias_rot, c.seed)
        self.reset(c.q0)
        self._compile_kernel()

    def _compile_kernel(self) -> None:
        """Compile (or load from Numba's disk cache) the control law now, on the real argument
        types: the first call in a process costs ~0.5 s, which must not land in a control tick."""
        pm, pd = self.pin_model, self.pin_data
        q, dq = self._qpos_arm.copy(), self._qvel_arm.copy()
        tau_g = _gravity(pm, pd, q)
        J = _frame_jacobian(pm, pd, q, self._fid, _LOCAL_WORLD_ALIGNED)
        arm_torques(_se3_to_xyzquat(self._tool_placement), J, dq, tau_g, np.zeros(13), self._KD_hold, self._params,
                    0.0, True, np.empty(impedance.N_OUT))

    # ----------------------------------------------------------------- state

    def reset(self, q0=None) -> None:
        """Arm at rest at ``q0`` (default: config q0), valve closed, no grasp, no target."""
        q0 = np.asarray(self.config.q0 if q0 is None else q0, dtype=float)
        if q0.shape != (6,) or not np.all(np.isfinite(q0)):
            raise ValueError(f"q0: expected 6 finite joint angles, got {q0!r}")
        m, d = self.mj_model, self.mj_data
        mujoco.mj_resetData(m, d)
        d.qpos[:6] = q0
        d.eq_active[self._weld] = 0
        self._weld_on = False
        mujoco.mj_forward(m, d)
        # views stay valid: MjData never reallocates its arrays
        self._qpos_all = d.qpos
        self._qpos_arm = d.qpos[:6]
        self._qvel_arm = d.qvel[:6]
        self._ctrl = d.ctrl
        self._target: Target | None = None
        self._target_time = -math.inf
        self._hold_latched = False  # _hold_ref holds where the tool was when holding began
        self._dwell = 0.0

    def snapshot(self) -> dict[str, np.ndarray]:
        """The simulated world's state (joints, valve, grasp weld), for a restarted process."""
        d = self.mj_data
        return {"qpos": d.qpos.copy(), "qvel": d.qvel.copy(), "time": np.array([d.time]),
                "weld": np.array([1.0 if self._weld_on else 0.0]), "weld_data": self.mj_model.eq_data[self._weld].copy()}

    def restore(self, snap: dict) -> None:
        """Resume the world from :meth:`snapshot` with no target: the arm holds where it is
        until a fresh target arrives. Raises ValueError on a snapshot of another scene."""
        m, d = self.mj_model, self.mj_data
        shapes = {"qpos": (m.nq,), "qvel": (m.nv,), "time": (1,), "weld": (1,), "weld_data": m.eq_data[self._weld].shape}
        arrays = {}
        for name, shape in shapes.items():
            value = np.asarray(snap.get(name), dtype=float) if name in snap else None
            if value is None or value.shape != shape or not np.all(np.isfinite(value)):
                raise ValueError(f"arm state: '{name}' missing or not {shape} finite values")
            arrays[name] = value
        self.reset(arrays["qpos"][:6])
        d.qpos[:] = arrays["qpos"]
        d.qvel[:] = arrays["qvel"]
        d.time = float(arrays["time"][0])
        if arrays["weld"][0] > 0.5:
            m.eq_data[self._weld] = arrays["weld_data"]
            d.eq_active[self._weld] = 1
            self._weld_on = True
        mujoco.mj_forward(m, d)

    @property
    def sim_time(self) -> float:
        return float(self.mj_data.time)

    @property
    def grasped(self) -> bool:
        return self._weld_on

    @property
    def valve_angle(self) -> float:
        return self.mj_data.qpos.item(self._valve_qadr)

    def handle_pose(self) -> np.ndarray:
        """Tool pose that grasps the handle now (follows the valve's turn)."""
        hp, hq = self._handle_lists_at(self.valve_angle)
        return np.array(hp + hq)

    def _handle_lists_at(self, angle: float) -> tuple[list[float], list[float]]:
        c, s = math.cos(0.5 * angle), math.sin(0.5 * angle)
        return self._handle_p, [c * a + s * b for a, b in self._handle_AB]

    def kinematics(self, q: np.ndarray):
        """Tool pose (7 floats, qw >= 0), world-aligned Jacobian (6, 6) [v; w] and gravity
        torques (6,) at q, from Pinocchio."""
        pm, pd = self.pin_model, self.pin_data
        tau_g = pin.computeGeneralizedGravity(pm, pd, q)
        J = pin.computeFrameJacobian(pm, pd, q, self._fid, pin.LOCAL_WORLD_ALIGNED)  # also places the frame
        x, y, z, qx, qy, qz, qw = pin.SE3ToXYZQUAT(pd.oMf[self._fid]).tolist()
        if qw < 0.0:
            qw, qx, qy, qz = -qw, -qx, -qy, -qz
        return [x, y, z, qw, qx, qy, qz], J, tau_g

    def perceived_frames(self) -> tuple[list[str], np.ndarray]:
        """Task frames as perception reports them: names ["base", "valve"], poses (2, 7)."""
        return ["base", "valve"], np.stack([self.base_pose.copy(), self._perception.perceive(self.valve_pose)])

    # ----------------------------------------------------------------- control

    def release(self) -> None:
        """Open the gripper: drop the weld."""
        self.mj_data.eq_active[self._weld] = 0
        self._weld_on = False
        self._dwell = 0.0

    def _clamp_workspace(self, p) -> list[float]:
        """Position (3 floats) into the workspace box, then into the shell lo <= |p - c| <= hi."""
        x, y, z = p
        (x0, y0, z0), (x1, y1, z1) = self._ws_lo, self._ws_hi
        x, y, z = (x0 if x < x0 else x), (y0 if y < y0 else y), (z0 if z < z0 else z)  # max(p, lo)
        x, y, z = (x1 if x > x1 else x), (y1 if y > y1 else y), (z1 if z > z1 else z)  # then min(., hi)
        cx, cy, cz = self._ws_c
        rx, ry, rz = x - cx, y - cy, z - cz
        n = math.sqrt(rx * rx + ry * ry + rz * rz)
        lo, hi = self._ws_r
        if n > hi:
            k = hi / n
        elif lo > n > 1e-9:
            k = lo / n
        else:
            return [x, y, z]
        return [cx + rx * k, cy + ry * k, cz + rz * k]

    def _accept(self, now: float, target: Target) -> None:
        """Take a new target: workspace-clamped reference and its gains, computed once."""
        if target is self._target:  # the same target again: only its age restarts
            self._target_time = float(now)
            return
        if not isinstance(target, Target):
            raise ValueError(f"target must be an arm Target, got {type(target).__name__}")
        pose = target.pose.tolist()
        K, D = target.stiffness, target.damping
        if K is None and D is None:
            KD = self._KD_default
        else:
            KD = np.hstack([self._K_default if K is None else K, self._D_default if D is None else D])
        self._target, self._target_time = target, float(now)
        self._ref = (np.array(self._clamp_workspace(pose[:3]) + pose[3:] + target.twist.tolist()), np.ascontiguousarray(KD))

    def step(self, now: float, target: Target | None = None, grasp: bool | None = None) -> ArmOutputs:
        """Advance one dt. ``target``: a target that arrived since the last step (or None).
        ``grasp``: True requests the weld (needed in "manual" mode), False releases it."""
        # This runs every control step of the faster-than-real-time simulator: the library
        # calls (Pinocchio, the compiled law, MuJoCo) and little Python between them.
        if target is not None:
            self._accept(now, target)
        if grasp is False:
            self.release()

        q = self._qpos_arm.copy()
        dq = self._qvel_arm.copy()
        # kinematics(q), inlined: this is the hot path
        pm, pd = self.pin_model, self.pin_data
        tau_g = _gravity(pm, pd, q)
        J = _frame_jacobian(pm, pd, q, self._fid, _LOCAL_WORLD_ALIGNED)  # also places the tool frame
        age = float(now) - self._target_time

        tgt = self._target
        if tgt is None:
            reason = "no_target"
        elif tgt.mode == "hold":
            reason = "hold_mode"
        elif age > self._timeout:
            reason = "stale"
        else:
            reason = ""
        latch = False
        if reason:
            latch = not self._hold_latched  # the kernel latches where the tool is now
            self._hold_latched = True
            ref, KD = self._hold_ref, self._KD_hold
        else:
            self._hold_latched = False
            ref, KD = self._ref

        # wrench (Eqs. 9-10), tau = J^T f + tau_G (Eq. 8) with speed braking and torque limits,
        # and the tool's errors to the handle, in one compiled call
        valve_angle = self._qpos_all.item(self._valve_qadr)
        o = self._out
        arm_torques(_se3_to_xyzquat(self._tool_placement), J, dq, tau_g, ref, KD, self._params, valve_angle, latch, o)
        pos_err, rot_err = o.item(impedance.HANDLE_POS_ERR), o.item(impedance.HANDLE_ROT_ERR)
        twist = o[impedance.TWIST:impedance.TAU].copy()

        # grasp check on the measured state, before the physics moves on
        if not self._weld_on:
            if pos_err <= self._grasp_pos_tol:
                self._update_grasp(pos_err, rot_err, twist, grasp)
            else:
                self._dwell = 0.0

        ctrl = self._ctrl
        ctrl[:6] = o[impedance.TAU:impedance.HANDLE_POS_ERR]  # the six arm motors are the model's only actuators
        d = self.mj_data
        _mj_step(self.mj_model, d)
        return ArmOutputs(
            float(now), d.time, q, dq, o[:impedance.TWIST].copy(), twist, ctrl.copy(), self._weld_on, valve_angle,
            bool(reason), reason, age, pos_err, rot_err,
        )

    def _update_grasp(self, pos_err: float, rot_err: float, twist: list[float], request: bool | None) -> None:
        c = self.config
        if c.grasp == "off" or request is False:
            return
        allowed = c.grasp == "auto" or request is True
        if (
            allowed
            and pos_err <= c.grasp_pos_tol
            and rot_err <= self._grasp_rot_tol
            and twist[0] ** 2 + twist[1] ** 2 + twist[2] ** 2 <= c.grasp_max_speed**2  # closing on a moving tool would yank it
        ):
            self._dwell += self.dt
            if self._dwell >= self.config.grasp_dwell_s - 1e-12:
                self._engage_weld()
        else:
            self._dwell = 0.0

    def _engage_weld(self) -> None:
        """Activate the weld at the current gripper-handle relative pose, so it holds the
        handle where it is instead of yanking it into a reference offset."""
        m, d = self.mj_model, self.mj_data
        mujoco.mj_kinematics(m, d)
        p1, q1 = d.xpos[self._b_grip], d.xquat[self._b_grip]
        p2, q2 = d.xpos[self._b_handle], d.xquat[self._b_handle]
        R1 = d.xmat[self._b_grip].reshape(3, 3)
        # MuJoCo weld data: anchor(3), relpose pos(3) + quat(4) of body2 in body1, torquescale
        m.eq_data[self._weld, 0:3] = 0.0
        m.eq_data[self._weld, 3:6] = R1.T @ (p2 - p1)
        m.eq_data[self._weld, 6:10] = quat.normalize(quat.mul(quat.conj(q1), q2))
        d.eq_active[self._weld] = 1
        self._weld_on = True
        self._dwell = 0.0
