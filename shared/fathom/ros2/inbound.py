"""What arrives on a ROS 2 topic, refused unless it is what the receiver expects.

Every check before anything reaches an arm: the sample's size (before decoding), its
attachment (rmw_zenoh's 33-byte layout), its CDR (rosbags' deserializer; any exception is a
refusal), its joint names and count, finite values, and joint limits. A refusal is an
:class:`Refused` with a ``cause`` (the counter it goes in) and one line saying what was wrong.
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from . import attachment, convert, types

CAUSES = ("oversize", "attachment", "malformed_cdr", "joint_names", "joint_count", "not_finite", "out_of_limits", "empty")


class Refused(ValueError):
    def __init__(self, cause: str, text: str):
        super().__init__(text)
        self.cause = cause


@dataclass(frozen=True)
class JointReading:
    stamp: float
    position: np.ndarray
    velocity: np.ndarray
    effort: np.ndarray
    extra: dict[str, float]  # other joints the message carried (a gripper, a valve), by name


def _decode(payload: bytes, att: bytes | None, type_name: str, max_bytes: int):
    if len(payload) + (len(att) if att else 0) > max_bytes:
        raise Refused("oversize", f"{len(payload)} B on a {type_name} topic, over the {max_bytes} B bound")
    if att is not None:
        try:
            attachment.unpack(att)
        except attachment.AttachmentError as exc:
            raise Refused("attachment", str(exc)) from None
    try:
        return types.deserialize(payload, type_name)
    except Exception as exc:  # rosbags raises whatever the bytes make it raise: all are refusals
        raise Refused("malformed_cdr", f"not a valid CDR {type_name} ({type(exc).__name__}: {str(exc)[:80]})") from None


def _counted(counts: Counter, read, payload: bytes, att: bytes | None):
    """``read(payload, att)``, counted: ``accepted``, or the refusal's cause (then re-raised)."""
    try:
        out = read(payload, att)
    except Refused as exc:
        counts[exc.cause] += 1
        raise
    counts["accepted"] += 1
    return out


def _finite_within(name: str, values: np.ndarray, lower: np.ndarray | None, upper: np.ndarray | None, joints) -> None:
    if not np.all(np.isfinite(values)):
        bad = [j for j, v in zip(joints, values) if not np.isfinite(v)]
        raise Refused("not_finite", f"{name} not finite for joint(s) {', '.join(bad)}")
    if lower is not None and upper is not None:
        out = [(j, v, lo, hi) for j, v, lo, hi in zip(joints, values, lower, upper) if not lo <= v <= hi]
        if out:
            j, v, lo, hi = out[0]
            raise Refused("out_of_limits", f"{name} of {j} is {v:.4g}, outside [{lo:.4g}, {hi:.4g}]"
                          + (f" (and {len(out) - 1} more)" if len(out) > 1 else ""))


@dataclass
class JointStateReader:
    """/joint_states for an arm of ``joints`` (by name, any order, other joints allowed)."""

    joints: Sequence[str]
    lower: np.ndarray | None = None  # joint position limits (rad), with ``margin`` of slack
    upper: np.ndarray | None = None
    margin: float = 0.05
    max_bytes: int = 4096
    counts: Counter = field(default_factory=Counter)

    def read(self, payload: bytes, att: bytes | None = None) -> JointReading:
        return _counted(self.counts, self._read, payload, att)

    def _read(self, payload, att) -> JointReading:
        m = _decode(payload, att, convert.JOINT_STATE, self.max_bytes)
        names = list(m.name)
        n = len(names)
        if len(set(names)) != n:
            raise Refused("joint_names", "joint names repeat")
        missing = [j for j in self.joints if j not in names]
        if missing:
            raise Refused("joint_names", f"joint state lacks {', '.join(missing)} (has {', '.join(names[:8]) or 'none'})")
        pos, vel, eff = (np.asarray(a, dtype=float) for a in (m.position, m.velocity, m.effort))
        if len(pos) != n or len(vel) not in (0, n) or len(eff) not in (0, n):
            raise Refused("joint_count", f"{n} names but {len(pos)} positions, {len(vel)} velocities, {len(eff)} efforts")
        idx = [names.index(j) for j in self.joints]
        vel = vel if len(vel) else np.zeros(n)
        eff = eff if len(eff) else np.zeros(n)
        if not (np.all(np.isfinite(pos)) and np.all(np.isfinite(vel)) and np.all(np.isfinite(eff))):
            bad = [names[i] for i in range(n) if not (np.isfinite(pos[i]) and np.isfinite(vel[i]) and np.isfinite(eff[i]))]
            raise Refused("not_finite", f"joint state not finite for joint(s) {', '.join(bad)}")
        lo = None if self.lower is None else np.asarray(self.lower) - self.margin
        hi = None if self.upper is None else np.asarray(self.upper) + self.margin
        _finite_within("position", pos[idx], lo, hi, self.joints)
        extra = {names[i]: float(pos[i]) for i in range(n) if i not in idx}
        return JointReading(convert.seconds(m.header.stamp), pos[idx], vel[idx], eff[idx], extra)


@dataclass
class CommandReader:
    """A controller's command: ``trajectory`` (JointTrajectory, its last point's positions) or
    ``forward`` (Float64MultiArray, one position per joint in the controller's order)."""

    kind: str
    joints: Sequence[str]
    lower: np.ndarray | None = None
    upper: np.ndarray | None = None
    max_bytes: int = 4096
    counts: Counter = field(default_factory=Counter)

    @property
    def type_name(self) -> str:
        return convert.JOINT_TRAJECTORY if self.kind == "trajectory" else convert.FLOAT64_MULTI_ARRAY

    def read(self, payload: bytes, att: bytes | None = None) -> np.ndarray:
        """The commanded positions (``read_with_velocity`` also gives a trajectory's velocities)."""
        return self.read_with_velocity(payload, att)[0]

    def read_with_velocity(self, payload: bytes, att: bytes | None = None) -> tuple[np.ndarray, np.ndarray | None]:
        return _counted(self.counts, self._read, payload, att)

    def _read(self, payload, att) -> tuple[np.ndarray, np.ndarray | None]:
        m = _decode(payload, att, self.type_name, self.max_bytes)
        v = None
        if self.kind == "trajectory":
            names = list(m.joint_names)
            if sorted(names) != sorted(self.joints):
                raise Refused("joint_names", f"trajectory for {', '.join(names) or 'no joints'}, expected {', '.join(self.joints)}")
            if not m.points:
                raise Refused("empty", "trajectory without points")
            q = np.asarray(m.points[-1].positions, dtype=float)
            if len(q) != len(names):
                raise Refused("joint_count", f"trajectory point has {len(q)} positions for {len(names)} joints")
            order = [names.index(j) for j in self.joints]
            q = q[order]
            v = np.asarray(m.points[-1].velocities, dtype=float)
            if len(v) not in (0, len(names)):
                raise Refused("joint_count", f"trajectory point has {len(v)} velocities for {len(names)} joints")
            v = v[order] if len(v) else None
            if v is not None and not np.all(np.isfinite(v)):
                raise Refused("not_finite", "trajectory velocities not finite")
        else:
            q = np.asarray(m.data, dtype=float)
            if len(q) != len(self.joints):
                raise Refused("joint_count", f"{len(q)} commands for {len(self.joints)} joints")
        _finite_within("command", q, self.lower, self.upper, self.joints)
        return q, v
