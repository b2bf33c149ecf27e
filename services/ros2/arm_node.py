"""``fathom ros2 arm-node``: the MuJoCo arm as a ROS 2 node, standing in for an arm behind
ros2_control (the ROS 2 backend's end-to-end tests and demonstrations).

It does what a ros2_control arm with a position controller does, with rmw_zenoh's conventions:
it subscribes to the controller's command topic (``JointTrajectory`` or ``Float64MultiArray``,
each sample bounded and checked by :class:`fathom.ros2.inbound.CommandReader`: a malformed,
wrong-length, NaN or out-of-limit command is counted, logged and never reaches the arm) and
publishes ``/joint_states`` at ``state_rate_hz``: the six arm joints, plus ``grasp`` (1 while
the gripper holds the handle) and ``valve_hinge`` (the valve's angle), which a real arm's
driver would report from its gripper and which a real valve would not.

Underneath it is fathom's MuJoCo arm (:class:`fathom.services.arm.core.ArmCore`, 1 kHz, real
time): a commanded joint vector becomes the tool pose it puts the arm at (forward kinematics),
and a trajectory's joint velocities the tool twist there, which the arm's impedance loop tracks; so the joint command is followed as a stiff position
controller would, and grasping and turning the valve work as in the MuJoCo arm.
"""

from __future__ import annotations

import logging
import threading
import time

import numpy as np

from fathom.ros2 import convert
from fathom.ros2.inbound import CommandReader, Refused

from .node import RosNode
from .settings import Ros2Settings

log = logging.getLogger("fathom.ros2.arm_node")

GRASP_JOINT, VALVE_JOINT = "grasp", "valve_hinge"


class ArmNode:
    def __init__(self, arm_settings, settings: Ros2Settings, session=None, stop: threading.Event | None = None):
        from fathom.bus import open_session
        from fathom.services.arm.api import ArmConfig, ArmCore

        fields = set(ArmConfig.model_fields)
        self.core = ArmCore(ArmConfig(**{k: v for k, v in arm_settings.model_dump().items() if k in fields}))
        rng = self.core.mj_model.jnt_range[:6]
        self.joints = list(settings.joint_names)
        self.names = [*self.joints, GRASP_JOINT, VALVE_JOINT]
        self.reader = CommandReader(settings.command, self.joints, rng[:, 0], rng[:, 1], max_bytes=settings.max_message_bytes)
        self.state_every = max(1, int(round(1.0 / (arm_settings.state_rate_hz * self.core.dt))))
        self._own = session is None
        self.session = session if session is not None else open_session(
            connect=[settings.router], retry_s=settings.connect_wait_s, stop=stop, announce=log.info)
        self.node = RosNode(self.session, settings.arm_node_name, settings.namespace, settings.domain_id)
        self.sub = self.node.subscription(settings.resolved_command_topic(), self.reader.type_name, settings.max_message_bytes)
        self.pub = self.node.publisher("/joint_states", convert.JOINT_STATE)
        self.target = None
        self.late = 0

    def _commands(self) -> None:
        from fathom.services.arm.api import Target

        for it in self.sub.inbox.drain():
            try:
                q, v = self.reader.read_with_velocity(it.payload, it.attachment)
            except Refused as exc:
                log.warning("refused a command on %s (%s: %s); refused so far: %d", self.sub.topic, exc.cause, exc,
                            sum(v for k, v in self.reader.counts.items() if k != "accepted"))
                continue
            pose, J, _ = self.core.kinematics(q)
            self.target = Target.make(pose, twist=None if v is None else J @ v, mode="mixed")

    def run(self, stop: threading.Event, duration_s: float | None = None) -> dict:
        dt = self.core.dt
        t0 = time.monotonic()
        k = 0
        while not stop.is_set() and (duration_s is None or k * dt < duration_s):
            self._commands()
            due = t0 + k * dt
            now = time.monotonic()
            if now < due:
                time.sleep(due - now)
            elif now - due > 20 * dt:  # far behind: skip ahead instead of catching up
                self.late += 1
                k = int((now - t0) / dt)
            out = self.core.step(k * dt, self.target)
            self.target = None  # a target is taken once; the core holds it until the next
            if k % self.state_every == 0:
                self.pub.publish(convert.joint_state(time.time(), self.names, [*out.q, 1.0 if out.grasped else 0.0, out.valve_angle],
                                                     [*out.dq, 0.0, 0.0], [*out.tau, 0.0, 0.0]))
            k += 1
        return {"steps": k, "skipped_ahead": self.late, "commands": dict(self.reader.counts),
                "valve_angle_deg": float(np.degrees(self.core.valve_angle)), "grasped": bool(self.core.grasped)}

    def close(self) -> None:
        self.node.close()
        if self._own:
            self.session.close()


def serve(arm_settings, settings: Ros2Settings, stop: threading.Event) -> dict:
    n = ArmNode(arm_settings, settings, stop=stop)
    try:
        print(f"fathom ros2 arm-node ready: commands from {n.sub.topic}, /joint_states at {arm_settings.state_rate_hz:g} Hz",
              flush=True)
        return n.run(stop, arm_settings.duration_s)
    finally:
        n.close()
