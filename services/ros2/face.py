"""``fathom ros2 face``: fathom's offshore state as ROS 2 topics, the way rmw_zenoh puts them.

A separate process on the offshore island (the arm's 1 kHz loop does nothing for it): it
subscribes to the arm's state and perceived frames and to the engine's status (all signed,
verified here like anywhere else), turns them into ROS 2 messages (:class:`fathom.ros2.face.FaceCore`)
and puts them as CDR on rmw_zenoh's keys with rmw_zenoh's attachment, announcing the node and
each publisher with liveliness tokens, so ``ros2 topic list`` / ``echo`` on a ROS 2 system using
rmw_zenoh (its router bridged to this island) sees them.

It publishes only: it declares no subscription on a ROS 2 topic, so nothing ROS 2 sends can
reach the arm through it. The island's router lets it put only its own topics.
"""

from __future__ import annotations

import logging
import threading
import time

from fathom.bus import open_session, subscribe
from fathom.bus.subscribe import Inbox
from fathom.ros2 import face as fc
from fathom.ros2 import types
from fathom.ros2.convert import FrameIds
from fathom.wire import keys
from fathom.wire.auth import Verifier, require_key
from fathom.wire.codec import WireError, decode
from fathom.wire.messages import ArmState, EngineStatus, PerceivedFrames

from .node import RosNode
from .settings import Ros2Settings

log = logging.getLogger("fathom.ros2.face")

_INPUTS = {keys.ARM_STATE: ArmState, keys.ARM_FRAMES: PerceivedFrames, keys.ENGINE_STATUS: EngineStatus}


class Face:
    def __init__(self, settings: Ros2Settings, session=None, stop: threading.Event | None = None):
        self.settings = settings
        self.key = require_key(settings)
        self.verifier = Verifier(self.key, not_before=time.time())
        self._own_session = session is None
        self.session = session if session is not None else open_session(
            connect=[settings.router], retry_s=settings.connect_wait_s, stop=stop, announce=log.info)
        self.core = fc.FaceCore(settings.joint_names, FrameIds(settings.frame_world, settings.frame_base,
                                                              settings.frame_tool, settings.frame_valve), settings.rate_hz,
                                joint_states=settings.face_joint_states)
        self.node = RosNode(self.session, settings.node_name, settings.namespace, settings.domain_id)
        self.pubs = {topic: self.node.publisher(topic, type_name, qos) for topic, type_name, qos in fc.TOPICS
                     if topic != fc.JOINT_STATES or settings.face_joint_states}
        self.inbox = Inbox(maxsize=4096)
        self._subs = [subscribe(self.session, k, self.inbox)[0] for k in _INPUTS]
        self.dropped = 0  # inputs refused (unsigned, stale, malformed, wrong joint count)
        self._next_static = 0.0
        self.warm = WarmAhead(settings.warm_lead_s, Verifier(self.key),
                              fc.FaceCore(settings.joint_names, self.core.frames, 0.0, joint_states=settings.face_joint_states),
                              {topic: pub.type_name for topic, pub in self.pubs.items()})

    def step(self, timeout: float = 0.1) -> int:
        """Wait for inputs (at most ``timeout``), publish what they become; the number put."""
        item = self.warm.wait(self.inbox, timeout)
        items = [] if item is None else [item, *self.inbox.drain()]
        self.warm.seen(items)
        n = 0
        for it in items:
            cls = _INPUTS.get(it.key)
            if cls is None or not self.verifier.verify(it.key, it.payload, it.attachment, time.time()):
                self.dropped += 1
                continue
            try:
                m = decode(it.payload, cls)
                out = (self.core.on_arm_state(m) if cls is ArmState else
                       self.core.on_frames(m) if cls is PerceivedFrames else self.core.on_status(m))
            except (WireError, ValueError) as exc:
                self.dropped += 1
                log.warning("refused a message on %s: %s", it.key, exc)
                continue
            n += self._put(out)
        now = time.monotonic()
        if now >= self._next_static:
            self._next_static = now + self.settings.static_period_s
            n += self._put(self.core.static(time.time()))
        return n

    def _put(self, out) -> int:
        for topic, message in out:
            self.pubs[topic].publish(message)
        return len(out)

    def stats(self) -> dict:
        return {"sent": {p.topic: p.sent for p in self.node.publishers}, "dropped": self.dropped, "warm_runs": self.warm.runs,
                "verifier": dict(self.verifier.counts), "overflow": self.inbox.overflow, "oversize": self.inbox.oversize}

    def close(self) -> None:
        for s in self._subs:
            s.undeclare()
        self.node.close()
        if self._own_session:
            self.session.close()


class WarmAhead:
    """The face's wait for its next input, with the work on an arm state done once ahead of it.

    Arm states come at a steady rate. When the face has slept most of a period, the code and
    data its work on a state touches have left the caches (other processes run meanwhile), and
    that work takes several times longer than on states back to back (measured on the 2-core
    machine: 0.34 ms after a 10 ms sleep against 0.04 ms, verify + decode + the ROS 2 messages
    and their CDR). So ``lead_s`` before the next state is due (the period from the states'
    arrivals), the same work runs once on the last state, with a verifier and a core of its own
    (the real ones' counts, sequence windows and rate stay as they were) and nothing published,
    then the wait goes on. At 1 kHz the period is shorter than the lead: no extra run."""

    def __init__(self, lead_s: float, verifier: Verifier, core: fc.FaceCore, type_names: dict[str, str]):
        self.lead_s, self.verifier, self.core, self.type_names = lead_s, verifier, core, type_names
        self.runs = 0
        self._last = None  # the last arm state received (Received)
        self._period: float | None = None
        self._due: float | None = None

    def wait(self, inbox: Inbox, timeout: float):
        """The next input within ``timeout`` (None if none came)."""
        if self.lead_s <= 0 or self._due is None:
            return inbox.get(timeout)
        start = time.monotonic()
        nap = self._due - self.lead_s - start
        if nap <= 0 or nap >= timeout:
            return inbox.get(timeout)
        item = inbox.get(nap)
        if item is not None:
            return item
        self._run(self._last)
        return inbox.get(max(0.0, timeout - (time.monotonic() - start)))

    def seen(self, items) -> None:
        """Inputs just taken: the arm states' arrivals set the period and the next due time."""
        for it in items:
            if it.key != keys.ARM_STATE:
                continue
            if self._last is not None:
                gap = it.t_recv - self._last.t_recv
                if gap > 0.1:  # a pause in the stream: start over
                    self._period = None
                elif gap > 0:
                    self._period = gap if self._period is None else 0.9 * self._period + 0.1 * gap
            self._last = it
            self._due = None if self._period is None else it.t_recv + self._period

    def _run(self, it) -> None:
        self._due = None  # once per period
        try:
            self.verifier.verify(it.key, it.payload, it.attachment, time.time())
            for topic, message in self.core.on_arm_state(decode(it.payload, ArmState)):
                types.serialize(message, self.type_names[topic])
        except (WireError, ValueError, KeyError):  # a state the real path refused: nothing to warm
            return
        self.runs += 1


def _renice(nice: int) -> str:
    """The whole process (its Zenoh threads too) at ``nice`` where permitted; what it got."""
    import os

    try:
        os.setpriority(os.PRIO_PROCESS, 0, nice)
    except (PermissionError, OSError):
        return f"nice {os.getpriority(os.PRIO_PROCESS, 0)} (could not set {nice})"
    return f"nice {nice}"


def serve(settings: Ros2Settings, stop: threading.Event, ready=print) -> dict:
    priority = _renice(settings.nice) if settings.nice else "nice 0"
    face = Face(settings, stop=stop)
    try:
        ready(f"fathom ros2 face ready: node {face.node.namespace.rstrip('/')}/{settings.node_name}, domain {settings.domain_id}, "
              f"{len(face.pubs)} topics, {priority}", flush=True)
        while not stop.is_set():
            face.step()
        return face.stats()
    finally:
        face.close()
