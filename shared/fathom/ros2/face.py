"""The ROS 2 face's core: which ROS 2 messages fathom's offshore state becomes, and when.

Pure and clock-injected (``now`` is an argument): the Zenoh shell (``services/ros2/face.py``)
and the MCAP writer (:mod:`fathom.telemetry.mcap_writer`) both use it, so a run's ``run.mcap``
holds exactly what the face put on the wire.

Topics (relative names go under the configured namespace):

================== ============================== ==========================================
topic              type                           from
================== ============================== ==========================================
joint_states       sensor_msgs/msg/JointState     every arm state (or ``rate_hz``)
tf                 tf2_msgs/msg/TFMessage         tool, and the valve handle as perceived
tf_static          tf2_msgs/msg/TFMessage         the arm's base on the ROV (latched)
fathom/tool_pose   geometry_msgs/msg/PoseStamped  the tool pose, with each joint state
fathom/mode        std_msgs/msg/String            the engine's mode, on change
fathom/mode_reason std_msgs/msg/String            the engine's reason in words, on change
================== ============================== ==========================================
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

from . import convert
from .convert import FrameIds
from .names import STATIC_QOS, QoS

JOINT_STATES = "joint_states"
TF = "tf"
TF_STATIC = "tf_static"
TOOL_POSE = "fathom/tool_pose"
MODE = "fathom/mode"
MODE_REASON = "fathom/mode_reason"

# (topic, type, QoS) of everything the face publishes
TOPICS: tuple[tuple[str, str, QoS], ...] = (
    (JOINT_STATES, convert.JOINT_STATE, QoS()),
    (TF, convert.TF_MESSAGE, QoS(depth=100)),  # tf2_ros' TransformBroadcaster profile
    (TF_STATIC, convert.TF_MESSAGE, STATIC_QOS),
    (TOOL_POSE, convert.POSE_STAMPED, QoS()),
    (MODE, convert.STRING, QoS()),
    (MODE_REASON, convert.STRING, QoS()),
)
TYPE_OF = {t: ty for t, ty, _ in TOPICS}


@dataclass
class FaceCore:
    joint_names: Sequence[str]
    frames: FrameIds = field(default_factory=FrameIds)
    rate_hz: float = 0.0  # 0: every arm state
    joint_states: bool = True  # False where the arm behind ros2_control publishes /joint_states itself
    _next_t: float = float("-inf")  # the stamp from which the next arm state goes out
    _valve: tuple | None = None
    _base: tuple | None = None
    _mode: tuple[str, str] | None = None

    def on_arm_state(self, state) -> list[tuple[str, object]]:
        """An arm state (fathom.wire ArmState) -> /joint_states, /tf and the tool pose, unless
        the configured rate says this one is skipped (decimated on the state's own stamp)."""
        t = float(state.stamp)
        if self.rate_hz > 0:
            period = 1.0 / self.rate_hz
            if t < self._next_t - 0.1 * period:  # a tenth of a period's slack for the stamps' jitter
                return []
            # the next slot on the rate's grid (a little jitter does not shift it; a gap restarts it)
            self._next_t += period
            if self._next_t <= t:
                self._next_t = t + period
        if len(state.q) != len(self.joint_names):
            raise ValueError(f"arm state has {len(state.q)} joints, the face is set for {len(self.joint_names)} ({', '.join(self.joint_names)})")
        out = [(JOINT_STATES, convert.joint_state(t, self.joint_names, state.q, state.dq, state.tau, self.frames.base))]
        return (out if self.joint_states else []) + [
            (TF, convert.tf_dynamic(t, self.frames, state.tool_pose, self._valve)),
            (TOOL_POSE, convert.pose_stamped(t, self.frames.world, state.tool_pose)),
        ]

    def on_frames(self, frames) -> list[tuple[str, object]]:
        """Perceived frames (fathom.wire PerceivedFrames): the valve is kept for /tf; the base
        goes out on /tf_static the first time and whenever it changes."""
        out = []
        poses = dict(zip(frames.names, frames.poses))
        if "valve" in poses:
            self._valve = tuple(poses["valve"])
        if "base" in poses and tuple(poses["base"]) != self._base:
            self._base = tuple(poses["base"])
            out.append((TF_STATIC, convert.tf_static(float(frames.stamp), self.frames, self._base)))
        return out

    def static(self, now: float) -> list[tuple[str, object]]:
        """/tf_static again (its periodic repeat), once the base is known."""
        return [] if self._base is None else [(TF_STATIC, convert.tf_static(now, self.frames, self._base))]

    def on_status(self, status) -> list[tuple[str, object]]:
        """An engine status -> /fathom/mode when the mode changed, /fathom/mode_reason when the
        reason did (a reason can change within a mode: the mode's topic stays the timeline)."""
        mode, reason = str(status.mode), convert.engine_reason(status)
        last_mode, last_reason = self._mode or (None, None)
        self._mode = (mode, reason)
        out: list[tuple[str, object]] = []
        if mode != last_mode:
            out.append((MODE, convert.string(mode)))
        if reason != last_reason:
            out.append((MODE_REASON, convert.string(reason)))
        return out
