"""``fathom arm``: the Zenoh shell around the arm core.

Subscribes ARM_TARGET; steps the core at 1 kHz (wall clock, or a virtual clock when headless);
publishes ARM_STATE (>= 100 Hz), ARM_FRAMES (perceived task frames, ~10 Hz), ARM_STATE_DOWN
(low rate, for the downlink) and, when enabled, ARM_CAMERA (JPEG). Zenoh callbacks only copy and
enqueue (fathom.bus.subscribe); the loop thread decodes the newest target each step.
"""

from __future__ import annotations

import logging
import threading
import time

from fathom.bus import open_session, subscribe
from fathom.telemetry import Telemetry
from fathom.telemetry import entities as te
from fathom.telemetry.robot import RobotView
from fathom.wire import codec, keys
from fathom.wire.auth import Signer, load_key
from fathom.wire.messages import ArmTarget

from . import scene
from .config import ArmConfig
from .core import ArmCore
from .loop import LoopStats, RealtimeSchedule, VirtualSchedule
from .settings import ArmSettings
from .wire_convert import frames_to_wire, state_to_wire, target_from_wire

log = logging.getLogger("fathom.arm")


def _every(rate_hz: float, dt: float) -> int:
    """Steps between publications for a rate (0 rate: never)."""
    return 0 if rate_hz <= 0 else max(1, int(round(1.0 / (rate_hz * dt))))


class ArmService:
    def __init__(self, settings: ArmSettings, session=None, stop: threading.Event | None = None):
        self.settings = settings
        # the key first: a bad key file is an error before any wait for the router
        key = load_key(settings.auth_key_file)
        core_fields = set(ArmConfig.model_fields)
        self.core = ArmCore(ArmConfig(**{k: v for k, v in settings.model_dump().items() if k in core_fields}))
        self._own_session = session is None
        self.session = session if session is not None else open_session(
            connect=[settings.router], retry_s=settings.connect_wait_s, stop=stop, announce=log.info)
        self._sub, self._inbox = subscribe(self.session, keys.ARM_TARGET)
        self._pub_state = self.session.declare_publisher(keys.ARM_STATE)
        self._pub_frames = self.session.declare_publisher(keys.ARM_FRAMES)
        self._pub_down = self.session.declare_publisher(keys.ARM_STATE_DOWN)
        # what goes down through the link is signed (with the link's key, when one is configured)
        self._signer = Signer(key)
        dt = self.core.dt
        self._n_state = _every(settings.state_rate_hz, dt)
        self._n_frames = _every(settings.frames_rate_hz, dt)
        self._n_down = _every(settings.state_down_rate_hz, dt)
        self._n_camera = _every(settings.camera_rate_hz, dt)
        self._camera = None
        if self._n_camera:
            from .camera import CameraPublisher  # needs an offscreen GL (MUJOCO_GL=egl|osmesa)

            self._camera = CameraPublisher(self.core.mj_model, self.session, settings.camera_width, settings.camera_height, settings.camera_quality,
                                           signer=Signer(key))
        self.stats = LoopStats()
        self.counts = {"targets": 0, "targets_rejected": 0, "state": 0, "frames": 0, "state_down": 0, "camera": 0}
        self._seq = {"state": 0, "frames": 0, "state_down": 0}
        self._last_reject_log = -1e9
        self._tel = Telemetry.open("arm", settings.run_dir, settings.recording_id)  # no-op outside a recorded run
        # the arm and valve drawn from the MJCF, joints measured vs commanded (no-op without telemetry)
        self._robot_view = RobotView(self._tel, self.core.mj_model, scene.ARM_JOINTS, scene.TOOL_SITE, scene.VALVE_JOINT)
        self._target_pose = None  # the newest commanded tool pose, for the recording

    # -- context management: close what we opened
    def close(self) -> None:
        self._tel.close()
        if self._camera is not None:
            self._camera.close()
        for ent in (self._sub, self._pub_state, self._pub_frames, self._pub_down):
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

    def _newest_target(self, now: float):
        """Decode queued targets, newest valid one wins; bad ones are counted and logged."""
        target = None
        for item in self._inbox.drain():
            try:
                target = target_from_wire(codec.decode(item.payload, ArmTarget))
                self.counts["targets"] += 1
            except ValueError as exc:
                self.counts["targets_rejected"] += 1
                if now - self._last_reject_log > 1.0:
                    log.warning("rejected an arm target: %s", exc)
                    self._last_reject_log = now
        return target

    def _publish(self, k: int, out, stamp: float) -> None:
        if k % self._n_state == 0:
            self._seq["state"] += 1
            msg = state_to_wire(out, self._seq["state"], stamp)
            self._pub_state.put(codec.encode(msg))
            te.arm_state(self._tel, msg)  # <= 50 Hz, buffered: a few µs
            self._robot_view.update(msg, self._target_pose)  # <= 25 Hz body poses, <= 5 Hz commanded joints
            self.counts["state"] += 1
        if k % self._n_frames == 0:
            self._seq["frames"] += 1
            names, poses = self.core.perceived_frames()
            self._pub_frames.put(codec.encode(frames_to_wire(names, poses, self._seq["frames"], stamp)))
            self.counts["frames"] += 1
        if self._n_down and k % self._n_down == 0:
            self._seq["state_down"] += 1
            payload = codec.encode(state_to_wire(out, self._seq["state_down"], stamp))
            self._pub_down.put(payload, attachment=self._signer.sign(keys.ARM_STATE_DOWN, payload, stamp))
            self.counts["state_down"] += 1
        if self._camera is not None and k % self._n_camera == 0:
            self._camera.submit(self.core.mj_data.qpos, stamp)

    def run(self, stop: threading.Event) -> dict:
        """Run the loop until ``stop`` is set (or duration_s elapsed); returns the statistics."""
        s = self.settings
        dt = self.core.dt
        if s.rt_priority and not s.headless:
            _raise_priority(s.rt_priority)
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
                    "t=%.0fs steps=%d overruns=%d skipped=%d step p50=%.0fus p99=%.0fus targets=%d rejected=%d holding=%s grasped=%s valve=%.1fdeg",
                    elapsed, st["steps"], st["overruns"], st["skipped"], st["step_us_median"], st["step_us_p99"],
                    self.counts["targets"], self.counts["targets_rejected"], out.holding, out.grasped, out.valve_angle * 57.29578,
                )
        if self._camera is not None:
            self.counts["camera"] = self._camera.published
        return {**self.stats.summary(), **self.counts, "sim_time_s": self.core.sim_time}


def _raise_priority(priority: int) -> None:
    """SCHED_FIFO for the calling (loop) thread, so other processes cannot preempt a step.
    Needs CAP_SYS_NICE; without it the loop runs on at normal priority, with a warning."""
    import os

    try:
        os.sched_setscheduler(0, os.SCHED_FIFO, os.sched_param(priority))
        log.info("loop thread runs SCHED_FIFO priority %d", priority)
    except (AttributeError, PermissionError, OSError) as exc:
        log.warning("could not raise the loop to SCHED_FIFO %d (%s); running at normal priority", priority, exc)


def serve(settings: ArmSettings, stop: threading.Event) -> dict:
    with ArmService(settings, stop=stop) as arm:
        mode = "headless (virtual clock)" if settings.headless else "real time 1 kHz"
        print(f"fathom arm ready: {mode}, router {settings.router}, valve at {[round(v, 3) for v in settings.valve_pose]}", flush=True)
        return arm.run(stop)
