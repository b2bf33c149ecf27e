"""``fathom arm``: the Zenoh shell around the arm core.

Subscribes ARM_TARGET; steps the core at 1 kHz (wall clock, or a virtual clock when headless);
publishes ARM_STATE (>= 100 Hz), ARM_FRAMES (perceived task frames, ~10 Hz), ARM_STATE_DOWN
(low rate, for the downlink), ARM_LOOP (the loop's timing, 1 Hz) and, when enabled, ARM_CAMERA
(JPEG, rendered in a separate process: :mod:`.camera`), every one signed.

The loop keeps its deadline on a small, busy machine by scheduling, not by luck: its thread asks
for SCHED_FIFO (``rt_priority``), else a lower nice value (``loop_nice``), else runs as it is and
says so; the interpreter's thread switch interval is cut to 0.5 ms so another thread of this
process (Zenoh callbacks, the telemetry flusher) hands the GIL back within a fraction of a step.

The loop never encodes or publishes either (in real time): a step whose tick is due for a
message leaves the step's outputs in a bounded queue, and a publisher thread (one priority below
the loop) encodes, signs, puts and records them, so a slow put or a recording flush costs the
publisher, never the loop's deadline. Headless runs publish inline, in step order, losing none.

The loop never decodes: Zenoh callbacks refuse a sample over the key's size bound with a length
check and copy the rest into a queue; a reader thread verifies each target's tag (an unsigned,
forged or replayed target is counted and dropped), decodes it and leaves the newest valid one
in a slot the loop takes each step.
"""

from __future__ import annotations

import collections
import gc
import logging
import os
import sys
import threading
import time
from pathlib import Path

import numpy as np

from fathom.bus import open_session, subscribe
from fathom.linkcode import ARM_STREAM_TYPE, StreamEncoder
from fathom.spool import RowSpool, save_run_file
from fathom.telemetry import Telemetry
from fathom.telemetry import entities as te
from fathom.telemetry.robot import RobotView
from fathom.wire import codec, keys
from fathom.wire.auth import Signer, Verifier, require_key
from fathom.wire.messages import ArmLoopTiming, ArmTarget

from fathom import scene
from .config import ArmConfig
from .core import ArmCore
from .loop import LoopStats, RealtimeSchedule, VirtualSchedule
from .settings import ArmSettings
from .wire_convert import frames_to_wire, state_to_wire, target_from_wire

log = logging.getLogger("fathom.arm")


PUBLISH_QUEUE = 64  # due publications waiting for the publisher thread (~0.3 s at 200 Hz)
ARM_SWITCH_INTERVAL_S = 1e-4  # the GIL switch interval while the loop runs (see run())
# The arm receives targets only (a few kB): Zenoh reassembles nothing larger for it, so a big
# message on its key is dropped in Rust, fragment by fragment, and never reaches Python.
RX_MAX_MESSAGE_BYTES = 64 * 1024


def _every(rate_hz: float, dt: float) -> int:
    """Steps between publications for a rate (0 rate: never)."""
    return 0 if rate_hz <= 0 else max(1, int(round(1.0 / (rate_hz * dt))))


class ArmService:
    def __init__(self, settings: ArmSettings, session=None, stop: threading.Event | None = None):
        self.settings = settings
        # the key first: a missing or bad key is an error before any wait for the router;
        # everything is signed, and targets are verified (not_before: nothing sent before this
        # process started can be replayed into it)
        key = require_key(settings)
        core_fields = set(ArmConfig.model_fields)
        self.core = ArmCore(ArmConfig(**{k: v for k, v in settings.model_dump().items() if k in core_fields}))
        self._own_session = session is None
        self.session = session if session is not None else open_session(
            connect=[settings.router], retry_s=settings.connect_wait_s, stop=stop, announce=log.info,
            max_message_bytes=RX_MAX_MESSAGE_BYTES)
        self._sub, self._inbox = subscribe(self.session, keys.ARM_TARGET)
        self._latest_lock = threading.Lock()
        self._latest = None  # the newest valid target, left by the reader thread
        self._reader_stop = threading.Event()
        self._reader = threading.Thread(target=self._read_targets, name="arm-target-reader", daemon=True)
        self._pub_state = self.session.declare_publisher(keys.ARM_STATE)
        self._pub_frames = self.session.declare_publisher(keys.ARM_FRAMES)
        self._pub_down = self.session.declare_publisher(keys.ARM_STATE_DOWN)
        self._pub_loop = self.session.declare_publisher(keys.ARM_LOOP)
        self._signer = Signer(key)
        self._verifier = Verifier(key, not_before=time.time())
        dt = self.core.dt
        self._n_state = _every(settings.state_rate_hz, dt)
        self._n_frames = _every(settings.frames_rate_hz, dt)
        self._n_down = _every(settings.state_down_rate_hz, dt)
        # mixed mode's display: the tool pose as a coded stream on the same key
        coding = settings.state_down_coding
        self._down_encoder = None if coding is None or coding.codec == "raw" else StreamEncoder(
            coding.codec_config(), type_id=ARM_STREAM_TYPE)
        self._n_coded = _every(coding.sample_hz, dt) if self._down_encoder is not None else 0
        # (stamp, tool pose) of every coded sample: what the display's error is measured against
        # (``arm_stream.json``, ``fathom up``); 50 rows a second, on disk (RowSpool)
        self._down_truth = RowSpool(8) if self._down_encoder is not None else None
        self._n_camera = _every(settings.camera_rate_hz, dt)
        self._camera = None
        if self._n_camera:
            from .camera import CameraProcess  # its own process; needs an offscreen GL (MUJOCO_GL=egl|osmesa)

            self._camera = CameraProcess(self.core.mj_model, settings.router, settings.camera_width, settings.camera_height,
                                         settings.camera_quality, settings.camera_rate_hz, key_file=settings.auth_key_file)
            if not self._camera.wait_ready(60.0):  # the arm is ready when its camera is
                log.error("camera process not ready within 60 s; the arm runs on without a camera")
        self.resumed = False
        if settings.state_file is not None and Path(settings.state_file).exists():
            self._resume(Path(settings.state_file))
        self._n_state_file = _every(settings.state_file_hz, dt) if settings.state_file is not None else 0
        self._snapshot_slot: list = []  # the newest snapshot, for the writer thread
        self._snapshot_ready = threading.Event()
        self._writer = threading.Thread(target=self._write_snapshots, name="arm-state-writer", daemon=True)
        self.priority = "normal"
        self.stats = LoopStats()
        self.counts = {"targets": 0, "targets_rejected": 0, "targets_unauthenticated": 0, "state": 0, "frames": 0,
                       "state_down": 0, "state_down_packets": 0, "camera": 0}
        self._seq = {"state": 0, "frames": 0, "state_down": 0, "coded": 0, "loop": 0}
        self._n_loop = _every(1.0, dt)
        self._late_reported = 0
        self._last_reject_log = -1e9
        self._tel = Telemetry.for_service("arm", settings)  # no-op outside a recorded run
        # the arm and valve drawn from the MJCF, joints measured vs commanded (no-op without telemetry)
        self._robot_view = RobotView(self._tel, self.core.mj_model, scene.ARM_JOINTS, scene.TOOL_SITE, scene.VALVE_JOINT)
        self._target_pose = None  # the newest commanded tool pose, for the recording
        # real time: the loop hands due publications to this thread (see the module docstring)
        self._outbox: collections.deque = collections.deque(maxlen=PUBLISH_QUEUE)
        self._outbox_ready = threading.Event()
        self._publisher = threading.Thread(target=self._publish_queued, name="arm-publisher", daemon=True)
        self.counts["publish_dropped"] = 0
        self._threaded_publish = False  # set by run(): real time only
        self._send_lock = threading.Lock()  # one sender at a time (the publisher, or the loop's final figures)

    # -- context management: close what we opened
    def close(self) -> None:
        self._reader_stop.set()
        self._outbox_ready.set()
        for thread in (self._reader, self._writer, self._publisher):
            if thread.is_alive():
                thread.join(timeout=1.0)
        self._tel.close()
        if self._camera is not None:
            self._camera.close()
        for ent in (self._sub, self._pub_state, self._pub_frames, self._pub_down, self._pub_loop):
            try:
                ent.undeclare()
            except Exception:  # already gone with the session
                pass
        if self._own_session:
            self.session.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def _read_targets(self) -> None:
        """Reader thread: verify, decode, keep the newest valid target (off the loop's thread)."""
        while not self._reader_stop.is_set():
            item = self._inbox.get(timeout=0.1)
            if item is None:
                continue
            self.take_target(item, time.time())

    def take_target(self, item, wall: float) -> bool:
        """One received target: True if authentic, valid and now the newest."""
        if not self._verifier.verify(item.key, item.payload, item.attachment, wall):
            self.counts["targets_unauthenticated"] += 1
            return False
        try:
            target = target_from_wire(codec.decode(item.payload, ArmTarget))
        except ValueError as exc:
            self.counts["targets_rejected"] += 1
            now = time.monotonic()
            if now - self._last_reject_log > 1.0:
                log.warning("rejected an arm target: %s", exc)
                self._last_reject_log = now
            return False
        with self._latest_lock:
            self._latest = target
        self.counts["targets"] += 1
        return True

    def _newest_target(self, now: float):
        """The newest valid target since the last step (None: none arrived)."""
        if self._latest is None:
            return None
        with self._latest_lock:
            target, self._latest = self._latest, None
        return target

    # -- the simulated world's state across a restart of this process
    def _resume(self, path: Path) -> None:
        try:
            with np.load(path) as data:
                self.core.restore({k: data[k] for k in data.files})
        except (OSError, ValueError, KeyError) as exc:  # unreadable or another scene's: start fresh, say so
            log.warning("arm state file %s not resumed (%s): starting at rest", path, exc)
            return
        self.resumed = True
        log.warning("resumed the world from %s: valve %.1f deg, grasped %s; holding until a fresh target",
                    path, np.degrees(self.core.valve_angle), self.core.grasped)

    def _write_snapshots(self) -> None:
        """Writer thread: the newest snapshot to the state file, atomically (never in the loop)."""
        path = Path(self.settings.state_file)
        tmp = path.with_name(path.name + ".tmp.npz")
        while not self._reader_stop.is_set():
            if not self._snapshot_ready.wait(0.2):
                continue
            self._snapshot_ready.clear()
            snap = self._snapshot_slot[-1]
            try:
                np.savez(tmp, **snap)
                os.replace(tmp, path)
            except OSError as exc:
                log.warning("cannot write the arm state file %s: %s", path, exc)

    def _put_signed(self, publisher, key: str, payload: bytes, stamp: float) -> None:
        publisher.put(payload, attachment=self._signer.sign(key, payload, stamp))

    def _due(self, k: int, out, stamp: float):
        """What step ``k`` must publish, taken from the core now (it moves on next step): None
        when nothing is due. The world snapshot and the camera's joint positions are handed to
        their own consumers here (copies of small arrays)."""
        state = k % self._n_state == 0
        frames = self.core.perceived_frames() if k % self._n_frames == 0 else None
        down = bool(self._n_down) and k % self._n_down == 0
        coded = bool(self._n_coded) and k % self._n_coded == 0
        timing = k % self._n_loop == 0
        if self._n_state_file and k % self._n_state_file == 0:
            self._snapshot_slot[:] = [self.core.snapshot()]
            self._snapshot_ready.set()
        if self._camera is not None and k % self._n_camera == 0:
            self._camera.submit(self.core.mj_data.qpos, stamp)
        if state or frames is not None or down or coded or timing:
            return out, stamp, state, frames, down, coded, timing, self._target_pose
        return None

    def _publish(self, k: int, out, stamp: float) -> None:
        """Headless: publish what step ``k`` owes inline. Real time: queue it for the publisher."""
        due = self._due(k, out, stamp)
        if due is None:
            return
        if not self._threaded_publish:
            self._send(*due)
            return
        if len(self._outbox) == self._outbox.maxlen:
            self.counts["publish_dropped"] += 1  # the oldest goes: the newest state matters most
        self._outbox.append(due)
        self._outbox_ready.set()

    def _drain_outbox(self, timeout_s: float = 1.0) -> None:
        """At the loop's end: let the publisher send what is queued (the final figures follow it)."""
        deadline = time.monotonic() + timeout_s
        while self._outbox and self._publisher.is_alive() and time.monotonic() < deadline:
            self._outbox_ready.set()
            time.sleep(0.005)

    def _publish_queued(self) -> None:
        """Publisher thread: send what the loop queued, in step order."""
        while not self._reader_stop.is_set():
            if not self._outbox_ready.wait(0.2):
                continue
            self._outbox_ready.clear()
            while self._outbox:
                try:
                    with self._send_lock:
                        self._send(*self._outbox.popleft())
                except Exception as exc:  # a closed session at shutdown; never kill the thread silently
                    log.warning("arm publisher: %s", exc)

    def _send(self, out, stamp: float, state: bool, frames, down: bool, coded: bool, timing: bool, target_pose) -> None:
        if state:
            self._seq["state"] += 1
            msg = state_to_wire(out, self._seq["state"], stamp)
            self._put_signed(self._pub_state, keys.ARM_STATE, codec.encode(msg), stamp)
            te.arm_state(self._tel, msg)  # <= 50 Hz, buffered: a few µs
            self._robot_view.update(msg, target_pose)  # <= 25 Hz body poses, <= 5 Hz commanded joints
            self.counts["state"] += 1
        if frames is not None:
            self._seq["frames"] += 1
            names, poses = frames
            self._put_signed(self._pub_frames, keys.ARM_FRAMES,
                             codec.encode(frames_to_wire(names, poses, self._seq["frames"], stamp)), stamp)
            self.counts["frames"] += 1
        if down:
            self._seq["state_down"] += 1
            payload = codec.encode(state_to_wire(out, self._seq["state_down"], stamp))
            self._put_signed(self._pub_down, keys.ARM_STATE_DOWN, payload, stamp)
            self.counts["state_down"] += 1
        if coded:
            self._seq["coded"] += 1
            packet = self._down_encoder.offer(stamp, self._seq["coded"], out.tool_pose, velocity=out.tool_twist)
            self._down_truth.append([stamp, *out.tool_pose])
            if packet is not None:  # one compact tag a packet, as the operator's stream
                self._pub_down.put(packet, attachment=self._signer.sign(keys.ARM_STATE_DOWN, packet, stamp, compact=True))
                self.counts["state_down_packets"] += 1
        if timing:
            self._publish_loop(stamp)

    def _publish_loop(self, stamp: float) -> None:
        """The loop's timing so far: ARM_LOOP, the recording, and a warning when steps were late."""
        st = self.stats
        self._seq["loop"] += 1
        p99 = st.quantile_us(0.99)
        msg = ArmLoopTiming(seq=self._seq["loop"], stamp=stamp, steps=st.steps, late_steps=st.late_steps,
                            skipped=st.skipped, max_late_ms=1e3 * st.max_late_s, step_us_p99=p99,
                            step_us_max=1e6 * st.max_step_s, priority=self.priority)
        self._put_signed(self._pub_loop, keys.ARM_LOOP, codec.encode(msg), stamp)
        te.arm_loop(self._tel, msg)
        if st.late_steps > self._late_reported:
            log.warning("loop missed deadlines: %d late step(s) in the last second (%d of %d so far, max %.2f ms late)",
                        st.late_steps - self._late_reported, st.late_steps, st.steps + st.skipped, 1e3 * st.max_late_s)
            self._late_reported = st.late_steps

    def run(self, stop: threading.Event) -> dict:
        """Run the loop until ``stop`` is set (or duration_s elapsed); returns the statistics."""
        s = self.settings
        # the reader and writer threads first: _raise_priority lifts every thread of the process
        # (one below the loop), so none of them can hold the GIL at an ordinary priority
        if not self._reader.is_alive():
            self._reader.start()
        if self._n_state_file and not self._writer.is_alive():
            self._writer.start()
        self._threaded_publish = not s.headless
        if self._threaded_publish and not self._publisher.is_alive():
            self._publisher.start()
        restore = None
        switch = sys.getswitchinterval()
        if not s.headless:
            self.priority, restore = _raise_priority(s.rt_priority, s.loop_nice)
            # The loop shares the GIL with this process's publisher, reader, recording and camera
            # threads: a thread holding it gives it up only when asked, after the switch
            # interval. At 0.5 ms a step that waited for it ran past its 1 ms tick (fathom up,
            # every scenario: 0.16-1.18 % of the steps late, p99 step 630-690 us); at 0.1 ms
            # 0.006-0.07 %, p99 290-440 us
            sys.setswitchinterval(ARM_SWITCH_INTERVAL_S)
            # Everything imported and built so far (MuJoCo, Pinocchio, Numba's compiled law) is
            # moved out of the collector's reach: a full collection over it takes tens of ms,
            # and it would run inside whichever step happened to allocate.
            gc.collect()
            gc.freeze()
        try:
            return self._loop(stop)
        finally:
            sys.setswitchinterval(switch)
            if restore is not None:
                restore()

    def _loop(self, stop: threading.Event) -> dict:
        s = self.settings
        dt = self.core.dt
        if s.headless:
            sched = VirtualSchedule(dt, self.stats, s.time_scale)
        else:
            sched = RealtimeSchedule(dt, s.max_catchup_steps, self.stats, s.spin_us * 1e-6)
        wall0, t_first = time.time(), None
        next_log = s.stats_interval_s
        n_max = None if s.duration_s is None else int(round(s.duration_s / dt))
        k = 0
        while not stop.is_set():
            now = sched.wait()
            t_started = time.monotonic()
            if t_first is None:
                t_first = now
            elapsed = now - t_first
            if n_max is not None and k >= n_max:
                break
            target = self._newest_target(now)
            if target is not None:
                self._target_pose = target.pose
            out = self.core.step(now, target)
            self._publish(k, out, wall0 + elapsed)  # stamps: epoch seconds on the loop's timeline
            sched.done(t_started)
            k += 1
            if elapsed >= next_log:
                next_log += s.stats_interval_s
                st = self.stats.summary()
                log.info(
                    "t=%.0fs steps=%d late=%d skipped=%d max-late=%.2fms step p50=%.0fus p99=%.0fus targets=%d rejected=%d holding=%s grasped=%s valve=%.1fdeg",
                    elapsed, st["steps"], st["late_steps"], st["skipped"], st["max_late_ms"], st["step_us_median"], st["step_us_p99"],
                    self.counts["targets"], self.counts["targets_rejected"], out.holding, out.grasped, out.valve_angle * 57.29578,
                )
        if self._camera is not None:  # stopped first: a frame rendered after the count would be missed
            self._camera.stop()
            self.counts["camera"] = self._camera.published
        self._drain_outbox()
        with self._send_lock:
            self._publish_loop(time.time())
            self._write_down_stream()
        return {**self.stats.summary(), **self.counts, "targets_oversize": self._inbox.oversize,
                "targets_overflow": self._inbox.overflow, "resumed": self.resumed, "sim_time_s": self.core.sim_time,
                "priority": self.priority}


    def _write_down_stream(self) -> None:
        """The coded display stream's true samples and counts (``arm_stream.json``), for the
        run's display error (``fathom up``); nothing when the downlink is not coded."""
        if self._down_encoder is None:
            return
        st = self._down_encoder.stats
        save_run_file(self.settings.run_dir, "arm_stream.json", {"samples": st.samples, "packets": st.packets,
                                                                 "payload_bytes": st.bytes}, "stream", self._down_truth)


def _threads() -> list[int]:
    try:
        return [int(t) for t in os.listdir("/proc/self/task")]
    except OSError:
        return [threading.get_native_id()]


def _raise_priority(rt_priority: int, nice: int):
    """Raise the calling (loop) thread to SCHED_FIFO ``rt_priority`` (0: skip), else to nice
    ``nice`` (0: skip), else leave it; returns (what it got, a function that undoes it).

    The process's other threads (Zenoh's, the telemetry flusher) go one step below the loop, not
    left behind: the loop waits for the GIL whenever one of them holds it, and a holder that
    ordinary processes can preempt would make the loop wait for them (priority inversion).
    SCHED_FIFO needs CAP_SYS_NICE or RLIMIT_RTPRIO (compose: ``ulimits: rtprio``) and, where the
    kernel has RT group scheduling, an RT budget for the cgroup; a lower nice needs CAP_SYS_NICE
    or RLIMIT_NICE (compose: ``ulimits: nice``)."""
    me = threading.get_native_id()
    others = [t for t in _threads() if t != me]
    errors = []
    if rt_priority:
        undo = []
        try:
            for tid, prio in [(me, rt_priority), *((t, max(1, rt_priority - 1)) for t in others)]:
                try:
                    before = os.sched_getscheduler(tid), os.sched_getparam(tid)
                    os.sched_setscheduler(tid, os.SCHED_FIFO, os.sched_param(prio))
                    undo.append((tid, before))
                except ProcessLookupError:  # a thread that ended meanwhile
                    pass
            log.info("loop thread runs SCHED_FIFO priority %d (the process's %d other threads %d)",
                     rt_priority, len(others), max(1, rt_priority - 1))
            return f"SCHED_FIFO {rt_priority}", lambda: _undo_fifo(undo)
        except (AttributeError, OSError) as exc:
            _undo_fifo(undo)
            errors.append(f"SCHED_FIFO {rt_priority}: {exc.strerror if isinstance(exc, OSError) else exc}")
    if nice:
        undo_nice = []
        try:
            for tid in [me, *others]:  # a thread id: that thread only (Linux)
                try:
                    before_nice = os.getpriority(os.PRIO_PROCESS, tid)
                    os.setpriority(os.PRIO_PROCESS, tid, nice)
                    undo_nice.append((tid, before_nice))
                except ProcessLookupError:
                    pass
            log.info("loop thread (and the process's other threads) at nice %d; no real-time scheduling (%s)",
                     nice, "; ".join(errors) or "not asked")
            return f"nice {nice}", lambda: _undo_nice(undo_nice)
        except (AttributeError, OSError) as exc:
            _undo_nice(undo_nice)
            errors.append(f"nice {nice}: {exc.strerror if isinstance(exc, OSError) else exc}")
    if errors:
        log.warning("loop thread runs at normal priority (%s): other processes may delay its steps", "; ".join(errors))
    return "normal", None


def _undo_fifo(undo) -> None:
    for tid, (policy, param) in reversed(undo):
        try:
            os.sched_setscheduler(tid, policy, param)
        except OSError:
            pass


def _undo_nice(undo) -> None:
    for tid, value in reversed(undo):
        try:
            os.setpriority(os.PRIO_PROCESS, tid, value)
        except OSError:
            pass


def serve(settings: ArmSettings, stop: threading.Event) -> dict:
    with ArmService(settings, stop=stop) as arm:
        mode = "headless (virtual clock)" if settings.headless else "real time 1 kHz"
        print(f"fathom arm ready: {mode}, router {settings.router}, valve at {[round(v, 3) for v in settings.valve_pose]}", flush=True)
        return arm.run(stop)
