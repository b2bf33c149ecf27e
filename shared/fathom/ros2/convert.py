"""fathom's wire messages as ROS 2 messages (rosbags' classes), and back where ROS 2 talks to us.

Poses on fathom's wire are ``[x, y, z, qw, qx, qy, qz]`` in the ROV frame (the arm's world);
ROS 2 orders a quaternion ``x, y, z, w``. Stamps are float seconds on the wire and
``builtin_interfaces/Time`` (sec, nanosec) in ROS 2.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from .types import msg

JOINT_STATE = "sensor_msgs/msg/JointState"
TF_MESSAGE = "tf2_msgs/msg/TFMessage"
POSE_STAMPED = "geometry_msgs/msg/PoseStamped"
STRING = "std_msgs/msg/String"
FLOAT64_MULTI_ARRAY = "std_msgs/msg/Float64MultiArray"
JOINT_TRAJECTORY = "trajectory_msgs/msg/JointTrajectory"
DIAGNOSTIC_ARRAY = "diagnostic_msgs/msg/DiagnosticArray"


@dataclass(frozen=True)
class FrameIds:
    """The tf frame names fathom publishes under (settings: ``ros2.frames``)."""

    world: str = "rov"  # the ROV body: every wire pose is in it
    base: str = "base"  # the arm's mounting plate (static)
    tool: str = "tool"
    valve: str = "valve_handle_perceived"  # the valve handle as perception reports it


def time_msg(t: float):
    t = max(0.0, float(t))
    sec = int(math.floor(t))
    nsec = min(999_999_999, int(round((t - sec) * 1e9)))
    return msg("builtin_interfaces/msg/Time", sec=sec, nanosec=nsec)


def seconds(stamp) -> float:
    return stamp.sec + stamp.nanosec * 1e-9


def header(t: float, frame_id: str):
    return msg("std_msgs/msg/Header", stamp=time_msg(t), frame_id=frame_id)


def pose_msg(p: Sequence[float]):
    return msg("geometry_msgs/msg/Pose",
               position=msg("geometry_msgs/msg/Point", x=float(p[0]), y=float(p[1]), z=float(p[2])),
               orientation=msg("geometry_msgs/msg/Quaternion", x=float(p[4]), y=float(p[5]), z=float(p[6]), w=float(p[3])))


def pose_of(pose_msg_) -> np.ndarray:
    """ROS 2 Pose -> fathom ``[x, y, z, qw, qx, qy, qz]``."""
    p, q = pose_msg_.position, pose_msg_.orientation
    return np.array([p.x, p.y, p.z, q.w, q.x, q.y, q.z])


def transform(t: float, parent: str, child: str, p: Sequence[float]):
    return msg("geometry_msgs/msg/TransformStamped", header=header(t, parent), child_frame_id=child,
               transform=msg("geometry_msgs/msg/Transform",
                             translation=msg("geometry_msgs/msg/Vector3", x=float(p[0]), y=float(p[1]), z=float(p[2])),
                             rotation=msg("geometry_msgs/msg/Quaternion", x=float(p[4]), y=float(p[5]), z=float(p[6]), w=float(p[3]))))


def joint_state(t: float, names: Sequence[str], q, dq, tau, frame_id: str = ""):
    return msg(JOINT_STATE, header=header(t, frame_id), name=list(names),
               position=np.asarray(q, dtype=np.float64), velocity=np.asarray(dq, dtype=np.float64),
               effort=np.asarray(tau, dtype=np.float64))


def tf_dynamic(t: float, frames: FrameIds, tool_pose, valve_pose=None):
    """/tf: the tool, and the valve handle as perceived (when there is a perception yet)."""
    transforms = [transform(t, frames.world, frames.tool, tool_pose)]
    if valve_pose is not None:
        transforms.append(transform(t, frames.world, frames.valve, valve_pose))
    return msg(TF_MESSAGE, transforms=transforms)


def tf_static(t: float, frames: FrameIds, base_pose):
    """/tf_static: the arm's base on the ROV (bolted: it never moves)."""
    return msg(TF_MESSAGE, transforms=[transform(t, frames.world, frames.base, base_pose)])


def pose_stamped(t: float, frame_id: str, p):
    return msg(POSE_STAMPED, header=header(t, frame_id), pose=pose_msg(p))


def string(text: str):
    return msg(STRING, data=str(text))


def float_array(values, label: str = ""):
    values = np.asarray(values, dtype=np.float64).ravel()
    dim = msg("std_msgs/msg/MultiArrayDimension", label=label, size=len(values), stride=len(values))
    return msg(FLOAT64_MULTI_ARRAY, layout=msg("std_msgs/msg/MultiArrayLayout", dim=[dim], data_offset=0), data=values)


def joint_trajectory(t: float, names: Sequence[str], q, time_from_start_s: float, dq=None):
    """One point: reach ``q`` (with ``dq``) ``time_from_start_s`` after the header's stamp."""
    sec = int(math.floor(time_from_start_s))
    dur = msg("builtin_interfaces/msg/Duration", sec=sec, nanosec=int(round((time_from_start_s - sec) * 1e9)))
    empty = np.zeros(0, dtype=np.float64)
    point = msg("trajectory_msgs/msg/JointTrajectoryPoint", positions=np.asarray(q, dtype=np.float64),
                velocities=empty if dq is None else np.asarray(dq, dtype=np.float64), accelerations=empty, effort=empty,
                time_from_start=dur)
    return msg(JOINT_TRAJECTORY, header=header(t, ""), joint_names=list(names), points=[point])


def diagnostics(t: float, statuses: Sequence[tuple[str, str, dict[str, float | str]]]):
    """``diagnostic_msgs/DiagnosticArray``: (name, message, {key: value}) per status, level OK."""
    out = []
    for name, message, values in statuses:
        kv = [msg("diagnostic_msgs/msg/KeyValue", key=str(k), value=str(v)) for k, v in values.items()]
        out.append(msg("diagnostic_msgs/msg/DiagnosticStatus", level=0, name=name, message=message,
                       hardware_id="", values=kv))
    return msg(DIAGNOSTIC_ARRAY, header=header(t, ""), status=out)


def engine_reason(status) -> str:
    """The engine's reason in words: ``reason_text`` where the status carries it, else its reason
    word, else (an older engine, or one that has no reason yet: ``unknown``) the mode."""
    text = getattr(status, "reason_text", None)
    if text:
        return str(text)
    reason = getattr(status, "reason", None)
    return str(reason) if reason and reason != "unknown" else str(status.mode)
