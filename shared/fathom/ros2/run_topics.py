"""A whole run as ROS 2 messages: the face's topics plus the operator and the link.

What ``run.mcap`` holds (:mod:`fathom.telemetry.mcap_writer`), as pure conversions with the
time passed in:

- the ROS 2 face's topics (:mod:`.face`): /joint_states, /tf, /tf_static, /fathom/tool_pose,
  /fathom/mode, /fathom/mode_reason;
- /fathom/operator/pose (``geometry_msgs/PoseStamped``) and /fathom/operator/h
  (``std_msgs/Float64MultiArray``, one weight per task frame, Eqs. 11-12): the operator's state
  as it was sent, each coded sample of a coded stream, or each raw state;
- /fathom/link (``diagnostic_msgs/DiagnosticArray``): one status per direction with its
  kbit/s over the last stats period, its one-way delay (median of the keys' medians, ms) and
  its drops (in the period and in all).
"""

from __future__ import annotations

from dataclasses import dataclass, field

from . import convert
from .convert import FrameIds
from .face import TOPICS as FACE_TOPICS
from .face import FaceCore

OPERATOR_POSE = "fathom/operator/pose"
OPERATOR_H = "fathom/operator/h"
LINK = "fathom/link"
TOPICS = (*((t, ty) for t, ty, _ in FACE_TOPICS), (OPERATOR_POSE, convert.POSE_STAMPED),
          (OPERATOR_H, convert.FLOAT64_MULTI_ARRAY), (LINK, convert.DIAGNOSTIC_ARRAY))
TYPE_OF = dict(TOPICS)
DIRECTIONS = ("uplink", "downlink")


def _median(values: list[float]) -> float:
    v = sorted(values)
    if not v:
        return float("nan")
    n = len(v)
    return v[n // 2] if n % 2 else 0.5 * (v[n // 2 - 1] + v[n // 2])


@dataclass
class RunTopics:
    joint_names: list[str]
    frames: FrameIds = field(default_factory=FrameIds)
    face: FaceCore = field(init=False)
    _last_link: dict | None = None

    def __post_init__(self):
        self.face = FaceCore(self.joint_names, self.frames)

    def operator(self, stamp: float, pose, h) -> list[tuple[str, object]]:
        return [(OPERATOR_POSE, convert.pose_stamped(stamp, self.frames.world, pose)),
                (OPERATOR_H, convert.float_array(h, "frames"))]

    def link(self, stamp: float, body: dict) -> list[tuple[str, object]]:
        """One LinkStats body (cumulative tallies per direction) -> per-direction rates."""
        dirs = body.get("directions") or {}
        now = {"t": float(body.get("elapsed_s", stamp)), "bytes": {}, "drops": {}}
        statuses = []
        for name in DIRECTIONS:
            d = dirs.get(name)
            if not isinstance(d, dict):
                continue
            totals = d.get("totals", {})
            delivered = float(totals.get("delivered", {}).get("bytes", 0.0))
            drops = int(sum(x.get("messages", 0) for x in totals.get("dropped", {}).values()))
            now["bytes"][name], now["drops"][name] = delivered, drops
            prev = self._last_link
            dt = now["t"] - prev["t"] if prev else 0.0
            kbit_s = 8e-3 * (delivered - prev["bytes"].get(name, 0.0)) / dt if prev and dt > 0 else 0.0
            drops_period = drops - prev["drops"].get(name, 0) if prev else drops
            delays = [k["latency_ms"]["p50"] for k in (d.get("keys") or {}).values()
                      if isinstance(k, dict) and k.get("latency_ms", {}).get("n")]
            statuses.append((name, str(body.get("state", "")), {
                "kbit_s": round(kbit_s, 3), "delay_ms": round(_median(delays), 3), "drops": drops_period,
                "drops_total": drops, "delivered_bytes": int(delivered)}))
        self._last_link = now
        return [(LINK, convert.diagnostics(stamp, statuses))] if statuses else []
