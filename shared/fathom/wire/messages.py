"""Message schemas for everything that crosses a service boundary (pydantic v2, frozen).

Conventions: SI units; time ``stamp`` in seconds (float64) plus a ``seq`` number (uint32);
a pose is ``[x, y, z, qw, qx, qy, qz]`` with a unit quaternion, w first. Vector fields are
tuples of float and accept lists or numpy arrays (matrices are flattened row-major), so
``ArmTarget(stiffness=np.eye(6) * 500, ...)`` works. Every float must be finite.

Each class carries its wire type id (``WIRE_ID``) and, for the codec, which fields travel as
float32 blocks (``WIRE_F32``, flat float tuples) or as blocks of poses (``WIRE_POSES``).
"""

from __future__ import annotations

import math
import re
from typing import Annotated, Any, ClassVar, Literal

from pydantic import AfterValidator, BaseModel, BeforeValidator, ConfigDict, Field, model_validator

from fathom.wire.reasons import MAX_REASON_TEXT

UINT32_MAX = 2**32 - 1
# Unit-quaternion tolerance: loose enough for float32 round trips and operator-side
# integration drift, tight enough to catch a quaternion that is not one.
QUAT_NORM_TOL = 1e-3
MAX_NAME_LEN = 64
MAX_FRAMES = 32
MAX_PREDICTION_POSES = 2048
MAX_JPEG_BYTES = 4 * 1024 * 1024
MAX_H = 3  # at most P = 3 task frames weighted in an operator state


def _flatten(value: Any) -> Any:
    """Accept numpy arrays (any shape) and nested sequences of numbers as a flat tuple."""
    if hasattr(value, "tolist") and hasattr(value, "ravel"):
        return tuple(value.ravel().tolist())
    return value


def _check_len(n: int):
    def check(v: tuple[float, ...]) -> tuple[float, ...]:
        if len(v) != n:
            raise ValueError(f"expected {n} values, got {len(v)}")
        return v

    return check


def _check_unit_quaternion(pose: tuple[float, ...]) -> tuple[float, ...]:
    norm = math.sqrt(sum(c * c for c in pose[3:7]))
    if abs(norm - 1.0) > QUAT_NORM_TOL:
        raise ValueError(f"pose quaternion (w, x, y, z) must be unit length, norm is {norm:.6g}")
    return pose


def vector(n: int):
    """A tuple of exactly ``n`` finite floats (numpy arrays accepted)."""
    return Annotated[tuple[float, ...], BeforeValidator(_flatten), AfterValidator(_check_len(n))]


Vec6 = vector(6)
Mat6 = vector(36)  # 6x6, row-major
Pose = Annotated[
    tuple[float, ...],
    BeforeValidator(_flatten),
    AfterValidator(_check_len(7)),
    AfterValidator(_check_unit_quaternion),
]


def _as_pose_list(value: Any) -> Any:
    """A (n, 7) numpy array becomes a list of 7-tuples."""
    if hasattr(value, "tolist") and hasattr(value, "ndim"):
        if value.ndim != 2:
            raise ValueError(f"expected an (n, 7) array of poses, got shape {value.shape}")
        return [tuple(row) for row in value.tolist()]
    return value


Seq = Annotated[int, Field(ge=0, le=UINT32_MAX)]
Stamp = Annotated[float, Field(ge=0.0)]
Name = Annotated[str, Field(min_length=1, max_length=MAX_NAME_LEN)]
Label = Annotated[str, Field(min_length=1, max_length=32)]

_MODEL_ID = re.compile(r"^[0-9a-f]{16}$")


def _check_model_id(v: str) -> str:
    if not _MODEL_ID.match(v):
        raise ValueError("model_id must be 16 lowercase hex characters (first 8 bytes of the model sha256)")
    return v


ModelId = Annotated[str, AfterValidator(_check_model_id)]


def _check_optional_model_id(v: str) -> str:
    return v if v == "" else _check_model_id(v)


class WireMessage(BaseModel):
    """Base of every message: frozen, strict about extra fields, finite floats only."""

    model_config = ConfigDict(frozen=True, extra="forbid", allow_inf_nan=False)

    WIRE_ID: ClassVar[int] = 0
    WIRE_F32: ClassVar[frozenset[str]] = frozenset()
    WIRE_POSES: ClassVar[frozenset[str]] = frozenset()
    # a newer sender may append fields with defaults: decode what is known, ignore the rest
    WIRE_EXTENSIBLE: ClassVar[bool] = False


class _NamedPoses(WireMessage):
    seq: Seq
    stamp: Stamp
    names: Annotated[list[Name], Field(max_length=MAX_FRAMES)]
    poses: Annotated[list[Pose], BeforeValidator(_as_pose_list), Field(max_length=MAX_FRAMES)]

    WIRE_POSES: ClassVar[frozenset[str]] = frozenset({"poses"})

    @model_validator(mode="after")
    def _names_match_poses(self):
        if len(self.names) != len(self.poses):
            raise ValueError(f"{len(self.names)} names but {len(self.poses)} poses")
        if len(set(self.names)) != len(self.names):
            raise ValueError("frame names must be unique")
        return self


class OperatorState(WireMessage):
    """Operator pose and per-frame importance weights h_t (Eqs. 11-12), 50 Hz uplink."""

    seq: Seq
    stamp: Stamp
    model_id: ModelId
    pose: Pose
    h: Annotated[tuple[float, ...], BeforeValidator(_flatten), Field(max_length=MAX_H)]
    direct: bool = False

    WIRE_ID: ClassVar[int] = 1


class OperatorFrames(_NamedPoses):
    """The operator-side task frames, sent when they change."""

    WIRE_ID: ClassVar[int] = 2


class OperatorCommand(WireMessage):
    seq: Seq
    stamp: Stamp
    command: Literal["request_autonomous", "confirm", "abort"]

    WIRE_ID: ClassVar[int] = 3


class PerceivedFrames(_NamedPoses):
    """Task frames as perceived offshore (arm -> engine)."""

    WIRE_ID: ClassVar[int] = 4


class ArmTarget(WireMessage):
    """Impedance target for the torque loop (Sect. 3.4): pose, feed-forward twist, K, D."""

    seq: Seq
    stamp: Stamp
    pose: Pose
    twist: Vec6 = (0.0,) * 6
    stiffness: Mat6
    damping: Mat6
    mode: Literal["mixed", "autonomous", "hold", "direct"]

    WIRE_ID: ClassVar[int] = 5
    WIRE_F32: ClassVar[frozenset[str]] = frozenset({"pose", "twist", "stiffness", "damping"})


class ArmState(WireMessage):
    seq: Seq
    stamp: Stamp
    q: Vec6
    dq: Vec6
    tool_pose: Pose
    tool_twist: Vec6
    tau: Vec6
    grasped: bool
    valve_angle: float

    WIRE_ID: ClassVar[int] = 6
    WIRE_F32: ClassVar[frozenset[str]] = frozenset({"q", "dq", "tool_pose", "tool_twist", "tau"})


class EngineStatus(WireMessage):
    """The engine's mode and why (``reason``: a word of :mod:`fathom.wire.reasons`, with
    ``reason_text`` in plain words), and the reach check of the task's key poses in the robot's
    scene (``reach``; the pose that fails, robot base frame, and by how much). The reason and
    reach fields trail the others with defaults: a status from an older engine decodes to
    ``unknown``, and a receiver ignores trailing fields it does not know (``WIRE_EXTENSIBLE``).
    Trailing fields at their defaults are left off the wire (a reachable task: no miss, no pose)."""

    seq: Seq
    stamp: Stamp
    mode: Label
    model_id: Annotated[str, AfterValidator(_check_optional_model_id)]  # "" before a model is loaded
    h: Annotated[tuple[float, ...], BeforeValidator(_flatten), Field(max_length=MAX_FRAMES)]
    link_up: bool
    link_health: Label
    phase: Annotated[float, Field(ge=0.0, le=1.0)]
    distance_to_goal: Annotated[float, Field(ge=0.0)]
    reason: Label = "unknown"
    reason_text: Annotated[str, Field(max_length=MAX_REASON_TEXT)] = ""
    reach: Literal["unknown", "reachable", "near_limit", "unreachable"] = "unknown"
    reach_miss_m: Annotated[float, Field(ge=0.0, le=1e3)] = 0.0
    reach_miss_rad: Annotated[float, Field(ge=0.0, le=math.pi + 1e-6)] = 0.0
    reach_pose: Pose | None = None

    WIRE_ID: ClassVar[int] = 7
    WIRE_F32: ClassVar[frozenset[str]] = frozenset({"h"})
    WIRE_EXTENSIBLE: ClassVar[bool] = True


class EnginePrediction(WireMessage):
    """Predicted tool poses, ``dt`` seconds apart, starting at ``stamp``."""

    seq: Seq
    stamp: Stamp
    dt: Annotated[float, Field(gt=0.0)]
    poses: Annotated[list[Pose], BeforeValidator(_as_pose_list), Field(max_length=MAX_PREDICTION_POSES)]

    WIRE_ID: ClassVar[int] = 8
    WIRE_POSES: ClassVar[frozenset[str]] = frozenset({"poses"})


def _check_jpeg(v: bytes) -> bytes:
    if not v.startswith(b"\xff\xd8"):
        raise ValueError("jpeg must start with the JPEG SOI marker FF D8")
    return v


class CameraFrame(WireMessage):
    seq: Seq
    stamp: Stamp
    width: Annotated[int, Field(gt=0, le=8192)]
    height: Annotated[int, Field(gt=0, le=8192)]
    jpeg: Annotated[bytes, Field(min_length=2, max_length=MAX_JPEG_BYTES), AfterValidator(_check_jpeg)]

    WIRE_ID: ClassVar[int] = 9


class Heartbeat(WireMessage):
    """Sent by the link through its own shaped path, one per direction."""

    seq: Seq
    stamp: Stamp
    direction: Literal["uplink", "downlink"]

    WIRE_ID: ClassVar[int] = 10


class LinkStats(WireMessage):
    """Link accounting (free-form, JSON-like dict)."""

    stamp: Stamp
    body: dict[str, Any]

    WIRE_ID: ClassVar[int] = 11



class ArmLoopTiming(WireMessage):
    """The arm's 1 kHz loop, whole run so far (1 Hz, offshore only): a step is late when it
    ends after the next tick; skipped ticks count as late steps."""

    seq: Seq
    stamp: Stamp
    steps: Annotated[int, Field(ge=0)]
    late_steps: Annotated[int, Field(ge=0)]
    skipped: Annotated[int, Field(ge=0)]
    max_late_ms: Annotated[float, Field(ge=0.0)]
    step_us_p99: Annotated[float, Field(ge=0.0)]
    step_us_max: Annotated[float, Field(ge=0.0)]
    priority: Label  # how the loop thread is scheduled: "SCHED_FIFO 10", "nice -10", "normal"

    WIRE_ID: ClassVar[int] = 12

ALL_MESSAGES: tuple[type[WireMessage], ...] = (
    OperatorState,
    OperatorFrames,
    OperatorCommand,
    PerceivedFrames,
    ArmTarget,
    ArmState,
    EngineStatus,
    EnginePrediction,
    CameraFrame,
    Heartbeat,
    LinkStats,
    ArmLoopTiming,
)
BY_WIRE_ID: dict[int, type[WireMessage]] = {m.WIRE_ID: m for m in ALL_MESSAGES}
assert len(BY_WIRE_ID) == len(ALL_MESSAGES), "duplicate WIRE_ID"
