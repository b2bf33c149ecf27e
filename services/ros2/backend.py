"""``fathom arm --backend ros2``: the engine's arm is an arm behind ros2_control.

To the engine this process is the arm: it takes the engine's signed ``ARM_TARGET`` and puts
signed ``ARM_STATE``, ``ARM_FRAMES`` and the operator's downlink copy ``ARM_STATE_DOWN`` (the
full state at its rate, and in mixed mode the coded tool pose), as the MuJoCo arm does. Behind it, on the offshore
island only, it speaks ROS 2 with rmw_zenoh's conventions:

- it subscribes to ``/joint_states``; each sample is bounded, decoded and checked
  (:class:`fathom.ros2.inbound.JointStateReader`: size, CDR, names, count, NaN, joint limits);
  a refused one is counted and logged, never used;
- from the newest valid joint state it computes the tool pose and twist (Pinocchio, the arm's
  model) and puts them as the ArmState; a ``grasp_joint`` and a ``valve_joint`` in the
  message, where the arm reports them, become ``grasped`` and ``valve_angle``;
- it turns the engine's Cartesian target into joint positions (damped least-squares inverse
  kinematics on the arm's model, started from the measured joints, each joint moving at most
  ``max_joint_step_rad`` from where it is per command, within the joint limits; a trajectory
  point also carries the joint velocities of the target's feed-forward twist) and sends them at
  ``command_rate_hz`` as the controller expects: ``trajectory_msgs/JointTrajectory`` (a
  JointTrajectoryController) or ``std_msgs/Float64MultiArray`` (a forward command controller);
- no valid ``/joint_states`` for ``state_timeout_s``: it sends no command (the controller keeps
  its last position), puts no ArmState (the engine and the run's watcher see the arm silent),
  and says so in one log line, again when joint states come back.

The perceived task frames are the arm's configured ones through the same noise model as the
MuJoCo arm's (a real deployment replaces them with its perception).
"""

from __future__ import annotations

import logging
import threading
import time

import numpy as np

from fathom.bus import open_session, subscribe
from fathom.bus.subscribe import Inbox
from fathom.linkcode import ARM_STREAM_TYPE, StreamEncoder
from fathom.ros2 import convert
from fathom.ros2.inbound import JointReading, JointStateReader, Refused
from fathom.tphsmm import quaternion as quat
from fathom.wire import codec, keys
from fathom.wire.auth import Signer, Verifier, require_key
from fathom.wire.messages import ArmState, ArmTarget, PerceivedFrames

from .node import RosNode
from .settings import Ros2Settings

log = logging.getLogger("fathom.ros2.backend")

IK_DAMPING = 1e-2  # damped least squares: lambda^2 on J J^T (Nakamura & Hanafusa)
IK_ITERATIONS = 8  # per command: the joint target is where the model reaches the Cartesian one


class BackendCore:
    """Pure: joint readings and targets in, arm states and joint commands out (time injected).

    ``kinematics(q) -> (tool_pose, J)``: the arm's model (world-aligned Jacobian [v; w])."""

    def __init__(self, kinematics, lower, upper, max_step: float, state_timeout_s: float,
                 grasp_joint: str = "grasp", valve_joint: str = "valve_hinge"):
        self.kinematics = kinematics
        self.lower, self.upper = np.asarray(lower, dtype=float), np.asarray(upper, dtype=float)
        self.max_step = float(max_step)
        self.state_timeout_s = float(state_timeout_s)
        self.grasp_joint, self.valve_joint = grasp_joint, valve_joint
        self.reading: JointReading | None = None
        self.t_reading = -np.inf
        self.target: ArmTarget | None = None

    def on_joint_state(self, now: float, reading: JointReading) -> ArmState:
        self.reading, self.t_reading = reading, now
        pose, J = self.kinematics(reading.position)
        twist = J @ reading.velocity
        return ArmState(seq=0, stamp=0.0, q=reading.position, dq=reading.velocity, tool_pose=pose, tool_twist=twist,
                        tau=reading.effort, grasped=reading.extra.get(self.grasp_joint, 0.0) >= 0.5,
                        valve_angle=float(np.clip(reading.extra.get(self.valve_joint, 0.0), 0.0, np.pi)))

    def on_target(self, target: ArmTarget) -> None:
        self.target = target

    def state_fresh(self, now: float) -> bool:
        return now - self.t_reading <= self.state_timeout_s

    def command(self, now: float) -> np.ndarray | None:
        """Joint positions for the controller, or None (no fresh state, or no target yet)."""
        out = self.command_with_velocity(now)
        return None if out is None else out[0]

    def command_with_velocity(self, now: float) -> tuple[np.ndarray, np.ndarray] | None:
        """Joint positions and the joint velocities of the target's feed-forward twist there."""
        if self.reading is None or self.target is None or not self.state_fresh(now):
            return None
        q = self.reading.position
        goal = np.asarray(self.target.pose, dtype=float)
        qi = np.array(q, dtype=float)
        for _ in range(IK_ITERATIONS):  # damped least squares on the model, from the measured joints
            pose, J = self.kinematics(qi)
            err = np.concatenate([goal[:3] - np.asarray(pose[:3]), quat.rotation_error(goal[3:], np.asarray(pose[3:]))])
            if np.linalg.norm(err) < 1e-6:
                break
            qi = np.clip(qi + J.T @ np.linalg.solve(J @ J.T + IK_DAMPING**2 * np.eye(6), err), self.lower, self.upper)
        dq = qi - q
        biggest = np.max(np.abs(dq))
        if biggest > self.max_step:
            dq *= self.max_step / biggest
        q_cmd = np.clip(q + dq, self.lower, self.upper)
        _, J = self.kinematics(q_cmd)
        v = J.T @ np.linalg.solve(J @ J.T + IK_DAMPING**2 * np.eye(6), np.asarray(self.target.twist, dtype=float))
        return q_cmd, v


class Ros2Backend:
    def __init__(self, arm_settings, settings: Ros2Settings, session=None, stop: threading.Event | None = None,
                 clock=time.monotonic, wall=time.time):
        from fathom.services.arm.api import ArmConfig, ArmCore

        self.settings, self.clock, self.wall = settings, clock, wall
        key = require_key(arm_settings)
        fields = set(ArmConfig.model_fields)
        self.model = ArmCore(ArmConfig(**{k: v for k, v in arm_settings.model_dump().items() if k in fields}))
        rng = self.model.mj_model.jnt_range[:6]
        self.joints = list(settings.joint_names)
        if len(self.joints) != 6:
            raise ValueError(f"the arm has 6 joints; ros2.joint_names lists {len(self.joints)}")
        self.core = BackendCore(lambda q: self.model.kinematics(np.asarray(q, dtype=float))[:2], rng[:, 0], rng[:, 1],
                                settings.max_joint_step_rad, settings.state_timeout_s)
        self.reader = JointStateReader(self.joints, rng[:, 0], rng[:, 1], max_bytes=settings.max_message_bytes)
        self.signer, self.verifier = Signer(key), Verifier(key, not_before=wall())
        self._own = session is None
        self.session = session if session is not None else open_session(
            connect=[settings.router], retry_s=settings.connect_wait_s, stop=stop, announce=log.info)
        self.node = RosNode(self.session, settings.backend_node_name, settings.namespace, settings.domain_id)
        self.js = self.node.subscription("/joint_states", convert.JOINT_STATE, settings.max_message_bytes)
        kind = convert.JOINT_TRAJECTORY if settings.command == "trajectory" else convert.FLOAT64_MULTI_ARRAY
        self.cmd = self.node.publisher(settings.resolved_command_topic(), kind)
        self.targets = Inbox(maxsize=256)
        self._target_sub = subscribe(self.session, keys.ARM_TARGET, self.targets)[0]
        self.state_pub = self.session.declare_publisher(keys.ARM_STATE)
        # the operator's copy for the downlink, as the MuJoCo arm sends it: the full state at
        # state_down_rate_hz and, in mixed mode, the tool pose as a coded stream on the same key
        self.down_pub = self.session.declare_publisher(keys.ARM_STATE_DOWN)
        self.down_hz = arm_settings.state_down_rate_hz
        coding = arm_settings.state_down_coding
        self.down_encoder = (StreamEncoder(coding.codec_config(), type_id=ARM_STREAM_TYPE)
                             if coding is not None and coding.codec != "raw" else None)
        self.coded_hz = coding.sample_hz if self.down_encoder is not None else 0.0
        self._next_down = self._next_coded = 0.0
        self.frames_pub = self.session.declare_publisher(keys.ARM_FRAMES)
        self.seq = {"state": 0, "frames": 0, "state_down": 0, "coded": 0}
        self.refused_targets = 0
        self.commands = 0
        self._silent_since: float | None = self.clock()
        self._said_silent = False
        self._next_cmd = self._next_frames = 0.0

    def _put(self, pub, key: str, msg) -> None:
        p = codec.encode(msg)
        pub.put(p, attachment=self.signer.sign(key, p, self.wall()))

    def step(self, timeout: float = 0.002) -> None:
        now = self.clock()
        item = self.js.inbox.get(timeout)
        for it in [] if item is None else [item, *self.js.inbox.drain()]:
            try:
                reading = self.reader.read(it.payload, it.attachment)
            except Refused as exc:
                log.warning("refused a /joint_states sample (%s: %s); refused so far: %d", exc.cause, exc,
                            sum(v for k, v in self.reader.counts.items() if k != "accepted"))
                continue
            st = self.core.on_joint_state(it.t_recv, reading)
            self.seq["state"] += 1
            st = st.model_copy(update={"seq": self.seq["state"], "stamp": self.wall()})
            self._put(self.state_pub, keys.ARM_STATE, st)
            self._downlink(now, st)
            if self._said_silent:
                log.info("/joint_states is back after %.1f s: driving the arm again", now - (self._silent_since or now))
            self._silent_since, self._said_silent = None, False
        for it in self.targets.drain():
            if not self.verifier.verify(it.key, it.payload, it.attachment, self.wall()):
                self.refused_targets += 1
                continue
            try:
                self.core.on_target(codec.decode(it.payload, ArmTarget))
            except codec.WireError:
                self.refused_targets += 1
        now = self.clock()
        if not self.core.state_fresh(now):
            if self._silent_since is None:
                self._silent_since = self.core.t_reading
            if not self._said_silent and now - self._silent_since >= self.settings.state_timeout_s:
                heard = "never" if not np.isfinite(self.core.t_reading) else f"{now - self.core.t_reading:.1f} s ago"
                log.warning("no valid /joint_states on %s (last %s): holding, no commands and no arm state until it is back",
                            self.js.key, heard)
                self._said_silent = True
        if now >= self._next_cmd:
            self._next_cmd = now + 1.0 / self.settings.command_rate_hz
            cmd = self.core.command_with_velocity(now)
            if cmd is not None:
                q, v = cmd
                if self.settings.command == "trajectory":
                    m = convert.joint_trajectory(self.wall(), self.joints, q, 1.0 / self.settings.command_rate_hz, dq=v)
                else:
                    m = convert.float_array(q)
                self.cmd.publish(m)
                self.commands += 1
        if now >= self._next_frames:
            self._next_frames = now + 0.1
            names, poses = self.model.perceived_frames()
            self.seq["frames"] += 1
            self._put(self.frames_pub, keys.ARM_FRAMES, PerceivedFrames(seq=self.seq["frames"], stamp=self.wall(),
                                                                        names=names, poses=poses))

    def _downlink(self, now: float, st: ArmState) -> None:
        if self.down_hz > 0 and now >= self._next_down:
            self._next_down = now + 1.0 / self.down_hz
            self.seq["state_down"] += 1
            self._put(self.down_pub, keys.ARM_STATE_DOWN, st.model_copy(update={"seq": self.seq["state_down"]}))
        if self.down_encoder is not None and now >= self._next_coded:
            self._next_coded = now + 1.0 / self.coded_hz
            self.seq["coded"] += 1
            packet = self.down_encoder.offer(st.stamp, self.seq["coded"], np.asarray(st.tool_pose), velocity=np.asarray(st.tool_twist))
            if packet is not None:
                self.down_pub.put(packet, attachment=self.signer.sign(keys.ARM_STATE_DOWN, packet, st.stamp, compact=True))

    def stats(self) -> dict:
        return {"joint_states": dict(self.reader.counts), "commands": self.commands, "refused_targets": self.refused_targets,
                "targets_verified": dict(self.verifier.counts)}

    def close(self) -> None:
        self._target_sub.undeclare()
        self.state_pub.undeclare()
        self.down_pub.undeclare()
        self.frames_pub.undeclare()
        self.node.close()
        if self._own:
            self.session.close()


def serve(arm_settings, settings: Ros2Settings, stop: threading.Event) -> dict:
    b = Ros2Backend(arm_settings, settings, stop=stop)
    try:
        print(f"fathom arm ready: ROS 2 backend, commands on {b.cmd.topic} ({settings.command}), state from {b.js.topic}",
              flush=True)
        while not stop.is_set():
            b.step()
        return b.stats()
    finally:
        b.close()
