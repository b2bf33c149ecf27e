"""``fathom ros2 record``: a run's ROS 2 messages into ``run.mcap`` while it runs.

A watcher on both islands (the deployment's ``watch`` user): offshore it takes the arm's state
and perceived frames, the engine's status and the link's stats; onshore the operator's state
as it leaves (raw states, or the samples of a coded stream's packets). Every message is
verified with the deployment's key first, then turned into ROS 2 messages
(:class:`fathom.ros2.run_topics.RunTopics`) and written as it arrives, stamped with the message's
own time (the sender's stamp), so a message's log time is when it was made.

It only listens: it puts nothing on either island.
"""

from __future__ import annotations

import logging
import threading
import time
from pathlib import Path

from fathom.bus import open_session, subscribe
from fathom.bus.subscribe import Inbox
from fathom.linkcode.packet import PacketError, decode_packet, is_stream_packet
from fathom.ros2.convert import FrameIds
from fathom.ros2.run_topics import TYPE_OF, RunTopics
from fathom.telemetry.mcap_writer import McapRun
from fathom.wire import keys
from fathom.wire.auth import Verifier, require_key
from fathom.wire.codec import WireError, decode
from fathom.wire.messages import ArmState, EngineStatus, LinkStats, OperatorState, PerceivedFrames

from .settings import Ros2Settings

log = logging.getLogger("fathom.ros2.record")

OFFSHORE = {keys.ARM_STATE: ArmState, keys.ARM_FRAMES: PerceivedFrames, keys.ENGINE_STATUS: EngineStatus,
            keys.LINK_STATS: LinkStats}
ONSHORE = {keys.OPERATOR_STATE: OperatorState}


class Recorder:
    def __init__(self, settings: Ros2Settings, onshore: str, offshore: str, out: Path, stop: threading.Event | None = None):
        self.key = require_key(settings)
        self.verifier = Verifier(self.key, not_before=time.time() - 1.0)
        self.topics = RunTopics(settings.joint_names, FrameIds(settings.frame_world, settings.frame_base,
                                                               settings.frame_tool, settings.frame_valve))
        self.mcap = McapRun(out, settings.namespace)
        self.inbox = Inbox(maxsize=20000)
        self.sessions = [open_session(connect=[ep], retry_s=settings.connect_wait_s, stop=stop, user="watch")
                         for ep in (offshore, onshore)]
        self._subs = [subscribe(self.sessions[0], k, self.inbox)[0] for k in OFFSHORE]
        self._subs += [subscribe(self.sessions[1], k, self.inbox)[0] for k in ONSHORE]
        self.refused = 0
        self._last_op_stamp = -1.0

    def step(self, timeout: float = 0.2) -> None:
        item = self.inbox.get(timeout)
        for it in [] if item is None else [item, *self.inbox.drain()]:
            if not self.verifier.verify(it.key, it.payload, it.attachment, time.time()):
                self.refused += 1
                continue
            try:
                self._write(self._convert(it))
            except (WireError, PacketError, ValueError) as exc:
                self.refused += 1
                log.warning("refused a message on %s: %s", it.key, exc)

    def _convert(self, it) -> list[tuple[str, object, float]]:
        if it.key == keys.OPERATOR_STATE:
            if is_stream_packet(it.payload):
                pkt = decode_packet(it.payload)
                out = []
                for s in reversed(pkt.samples):  # oldest first; samples a packet repeats are written once
                    if s.stamp > self._last_op_stamp:
                        self._last_op_stamp = s.stamp
                        out += [(t, m, s.stamp) for t, m in self.topics.operator(s.stamp, (*s.position, *s.quaternion), s.h)]
                return out
            m = decode(it.payload, OperatorState)
            return [(t, x, m.stamp) for t, x in self.topics.operator(m.stamp, m.pose, m.h)]
        cls = OFFSHORE[it.key]
        m = decode(it.payload, cls)
        stamp = float(m.stamp)
        if cls is ArmState:
            out = self.topics.face.on_arm_state(m)
        elif cls is PerceivedFrames:
            out = self.topics.face.on_frames(m)
        elif cls is EngineStatus:
            out = self.topics.face.on_status(m)
        else:
            out = self.topics.link(stamp, m.body)
        return [(t, x, stamp) for t, x in out]

    def _write(self, out) -> None:
        for topic, message, stamp in out:
            self.mcap.write(topic, TYPE_OF[topic], message, stamp)

    def close(self) -> dict:
        for s in self._subs:
            s.undeclare()
        for s in self.sessions:
            s.close()
        self.mcap.close()
        return {"messages": dict(self.mcap.counts), "refused": self.refused}


def serve(settings: Ros2Settings, onshore: str, offshore: str, out: Path, stop: threading.Event, ready=print) -> dict:
    rec = Recorder(settings, onshore, offshore, out, stop)
    try:
        ready(f"fathom ros2 record ready: {out}", flush=True)
        while not stop.is_set():
            rec.step()
        rec.step(0.0)  # what arrived with the stop
    finally:
        stats = rec.close()
    return stats
