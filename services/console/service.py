"""``fathom console``: the onshore operator station, a thin shell around :class:`ConsoleCore`.

Serves the page (http://HOST:PORT/?token=..., printed on start; only that browser gets in:
``access``) and its WebSocket; publishes, signed, what the scripted operator publishes (its
coded state stream at the scenario's rate, frames, commands) on the onshore island; shows the person what comes down the link (engine status,
the delayed arm state as a ghost, the wrist-camera video in direct mode) and the link's
accounting; cuts and restores the link through its control API.
"""

from __future__ import annotations

import json
import logging
import threading
import time
from collections import deque
from pathlib import Path

import numpy as np

from fathom.bus import open_session
from fathom.bus.subscribe import Inbox, subscribe
from fathom.linkcode import ArmDisplay, is_stream_packet
from fathom.scenario import load_scenario
from fathom.services.operator.api import publish, write_stream
from fathom.signals import StopOnSignal
from fathom.spool import RowSpool
from fathom.telemetry import Telemetry
from fathom.telemetry import entities as te
from fathom.tphsmm import Frame
from fathom.wire import keys
from fathom.wire.auth import Signer, Verifier, require_key
from fathom.wire.codec import WireError, decode
from fathom.wire.messages import ArmState, CameraFrame, EnginePrediction, EngineStatus, LinkStats

from .core import ConsoleCore, explain_mode
from .kinematics import ArmKinematics
from .settings import ConsoleSettings
from .web_server import PageServer

log = logging.getLogger("fathom.console")
READY_LINE = "fathom console ready"
WEB_DIR = Path(__file__).resolve().parent / "web"
_DOWN = {keys.ENGINE_STATUS: EngineStatus, keys.ENGINE_PREDICTION: EnginePrediction, keys.ARM_STATE_DOWN: ArmState,
         keys.ARM_CAMERA: CameraFrame}
MAX_STATS_BYTES = 256 * 1024
GHOST_BODIES = ("arm_base", "link1", "link2", "link3", "link4", "link5", "link6")


def ellipsoids(model, frame_poses: dict) -> list[dict]:
    """The model's states in the operator's scene (product over its frames) as position
    ellipsoids: centre, semi-axes (1 standard deviation) and orientation."""
    names = model.metadata["frame_names"]
    mu, sigma = model.gaussians_in([Frame.from_pose(frame_poses[n]) for n in names])
    out = []
    for k in range(len(mu)):
        w, v = np.linalg.eigh(sigma[k][:3, :3])
        if np.linalg.det(v) < 0:
            v[:, 0] = -v[:, 0]
        out.append({"centre": mu[k][:3].tolist(), "radii": np.sqrt(np.maximum(w, 1e-12)).tolist(), "axes": v.T.tolist()})
    return out


class LinkMeter:
    """kbit/s per direction from the link's accounting (published 1 Hz on each island)."""

    def __init__(self):
        self.prev: tuple[float, dict] | None = None
        self.kbit_s = {"uplink": 0.0, "downlink": 0.0}
        self.state = "unknown"
        self.at: float | None = None

    def update(self, now: float, body: dict) -> None:
        elapsed = float(body.get("elapsed_s", 0.0))
        totals = {d: sum(int(k.get("delivered", {}).get("bytes", 0)) for k in v.get("keys", {}).values())
                  for d, v in body.get("directions", {}).items()}
        if self.prev is not None and elapsed > self.prev[0]:
            for d, b in totals.items():
                self.kbit_s[d] = 8.0 * (b - self.prev[1].get(d, 0)) / (elapsed - self.prev[0]) / 1000.0
        self.prev = (elapsed, totals)
        self.state = str(body.get("state", "unknown"))
        self.at = now


def page_token(settings: ConsoleSettings) -> str | None:
    """The page's token from ``token_file`` (None: the page server makes a new one). Also
    refuses a non-loopback host without ``allow_remote`` (ValueError, one line)."""
    from .access import is_loopback

    if not is_loopback(settings.host):
        if not settings.allow_remote:
            raise ValueError(f"--host {settings.host} would serve the console to the network: add --allow-remote to mean it")
        log.warning("the console page is served on %s, beyond this machine: anyone who can reach it still needs the token",
                    settings.host)
    if settings.token_file is None:
        return None
    try:
        raw = Path(settings.token_file).read_bytes()[:4096]
    except OSError as exc:
        raise ValueError(f"console token file {settings.token_file}: {exc.strerror}") from None
    token = raw.decode("ascii", "replace").strip()
    if not 16 <= len(token) <= 128 or not token.replace("-", "").replace("_", "").isalnum():
        raise ValueError(f"console token file {settings.token_file}: expected 16 to 128 URL-safe characters")
    return token


def engine_reason(status: EngineStatus) -> dict:
    """The engine's own account of its mode, where its status carries one (older engines'
    do not): the reason, its text, the arm's reach and the key pose it cannot reach, that pose
    in the page's world frame (the status gives it in the robot's base frame)."""
    out: dict = {}
    names = []
    if getattr(status, "reason", None) not in (None, "unknown") or getattr(status, "reason_text", None):
        names += ["reason", "reason_text"]  # an engine that has no reason yet says "unknown": the page infers it
    if getattr(status, "reach", None) not in (None, "unknown"):
        names += ["reach", "reach_miss_m", "reach_miss_rad"]
    for name in names:
        value = getattr(status, name, None)
        if value is not None:
            out[name] = value if not isinstance(value, str) else value[:200]
    pose = getattr(status, "reach_pose", None)
    if pose is not None:
        try:
            p = np.asarray(pose, dtype=float).reshape(7)
        except (TypeError, ValueError):
            p = None
        if p is not None and np.all(np.isfinite(p)):
            out["reach_pose"] = p.tolist()
            out["reach_pose_world"] = base_to_world(p).tolist()
    return out


def engine_why(status: EngineStatus, last_command: str | None, status_age_s: float | None) -> str:
    """The engine's own words where its status has them (with the status's age when it is
    old), else what the console can infer."""
    text = getattr(status, "reason_text", None)
    if not text:
        return explain_mode(status, last_command, status_age_s)
    stale = status_age_s is not None and status_age_s > 3.0
    return str(text)[:200] + (f" (status {status_age_s:.0f} s old: the link may be down)" if stale else "")


def base_to_world(pose) -> np.ndarray:
    """A pose (position, quaternion w x y z) in the robot's base frame, in the world frame."""
    from scipy.spatial.transform import Rotation

    from fathom.scene import BASE_POSE

    b = np.asarray(BASE_POSE, dtype=float)
    rb = Rotation.from_quat(b[[4, 5, 6, 3]])
    r = rb * Rotation.from_quat(np.asarray(pose)[[4, 5, 6, 3]])
    q = r.as_quat()
    return np.concatenate([b[:3] + rb.apply(np.asarray(pose)[:3]), [q[3], q[0], q[1], q[2]]])


def main(settings: ConsoleSettings) -> int:
    logging.basicConfig(level=settings.log_level.upper(), format="%(asctime)s %(name)s %(levelname)s %(message)s")
    key = require_key(settings)
    scenario = load_scenario(settings.scenario)
    stop = StopOnSignal(exit_within_s=settings.stop_timeout_s, name="fathom console").event
    try:
        pages = PageServer(settings.web_dir or WEB_DIR, settings.host, settings.port, token=page_token(settings),
                           origins=tuple(settings.origins))
        session = open_session(settings.router)
    except (FileNotFoundError, ConnectionError, ValueError) as exc:
        log.error("%s", exc)
        print(f"fathom console: {exc}", flush=True)
        return 1
    with session:
        from fathom.registry.client import fetch_model

        model = fetch_model(session, settings, key, stop)
        if model is None:
            return 1
        log.info("model %s (%s) synchronized", model.short_id, model.task)
        station = Station(settings, scenario, model, session, key, pages)
        try:
            pages.start()
        except OSError as exc:
            log.error("%s", exc)
            return 1
        print(f"{READY_LINE}: {pages.url}", flush=True)
        log.info("operator station at %s", pages.url)
        try:
            station.run(stop)
        finally:
            pages.close()
            station.close()
    return 0


class Station:
    def __init__(self, settings: ConsoleSettings, scenario, model, session, key: bytes, pages: PageServer):
        self.settings, self.session, self.key, self.pages = settings, session, key, pages
        self.clock = time.monotonic
        self.codec = settings.codec or scenario.link.codec
        self.core = ConsoleCore(model, scenario.scene.operator_valve, rate_hz=scenario.operator.rate_hz,
                                page_timeout_s=settings.page_timeout_s, codec=scenario.link.codec_config(self.codec))
        # (stamp, pose) of every state: what the engine's reconstruction is measured against (on disk)
        self.true_stream = RowSpool(8) if self.core.encoder is not None else None
        self.core.direct = scenario.operator.mode == "direct"  # a direct-mode scenario starts direct (the page switches)
        self.kin = ArmKinematics(scenario.scene.operator_valve)
        self.kin.solve(self.core.pose)
        self._valve_pose = scenario.scene.operator_valve
        self.signer, self.verifier = Signer(key), Verifier(key)
        self.inbox = Inbox()
        self.subs = [subscribe(session, k, self.inbox)[0] for k in (*_DOWN, keys.LINK_STATS, keys.LINK_HEARTBEAT_DOWN)]
        self.tel = Telemetry.for_service("console", settings)
        self.frame_names = model.metadata["frame_names"]
        self.meter = LinkMeter()
        self.arm: ArmState | None = None
        self.arm_at: float | None = None
        # mixed mode's coded downlink: the tool pose between the sparse full states;
        # the ghost's joints then come from inverse kinematics, warm-started at the last full state
        self.arm_display = ArmDisplay()
        self._ghost_kin: ArmKinematics | None = None
        self.status_at: float | None = None
        self.heartbeat_at: float | None = None
        self.last_command: str | None = None
        self.notice = ""
        self.counts = {"states": 0, "frames": 0, "commands": 0, "refused": 0, "clamped": 0, "rejected_downlink": 0,
                       "video_frames": 0, "page_messages": 0, "page_errors": 0, "pages_gone": 0, "viewer_refused": 0,
                       "packets": 0}
        self.latencies_ms: deque = deque(maxlen=20_000)
        self.latency_parts: deque = deque(maxlen=20_000)
        self._pose_timing: tuple = (None, None)
        self._ik_pending = False
        self.publish_times: deque = deque(maxlen=200)
        self.page_fps: deque = deque(maxlen=600)
        self._last_lat_stamp = None
        self._controls: list = []
        pages.on_connect = lambda cid: self.scene_message()

    def scene_message(self) -> dict:
        c = self.core
        return {"type": "scene", "geometry": self.kin.geometry(), "bodies": self.kin.body_poses(),
                "frames": {n: p.tolist() for n, p in c.frame_poses.items()}, "ellipsoids": ellipsoids(c.model, c.frame_poses),
                "workspace": {"lo": list(c.workspace.lo), "hi": list(c.workspace.hi), "centre": list(c.workspace.centre),
                              "reach": c.workspace.reach_m},
                "pose": c.pose.tolist(), "valve": c.valve.tolist(), "rate_hz": 1.0 / c._period, "model_id": c.model.short_id,
                "frame_names": self.frame_names}

    # ------------------------------------------------------------------ the loop
    def run(self, stop: threading.Event) -> None:
        s = self.settings
        period = 1.0 / s.loop_hz
        view_period = 1.0 / s.view_hz
        next_view = 0.0
        end = None if s.run_for_s is None else self.clock() + s.run_for_s
        while not stop.is_set() and (end is None or self.clock() < end):
            now = self.clock()
            self._downlink(now)
            self._page_input(now)
            out = self.core.step(now)
            for event in out.events:
                log.info("%s", event)
            publish(self.session, self.signer, out, coded=self.core.encoder is not None)  # the operator's own path
            if out.state is not None:
                self.counts["states"] += 1
                if self.true_stream is not None:
                    self.true_stream.append([out.state.stamp, *out.state.pose])
                    self.counts["packets"] += out.packet is not None
                self.publish_times.append(now)
                stamp = self.core.published_input_stamp
                if stamp is not None and stamp != self._last_lat_stamp:
                    self._last_lat_stamp = stamp  # input (page event time, epoch ms) -> its first publish
                    wall_ms = time.time() * 1000.0
                    self.latencies_ms.append(wall_ms - stamp)
                    sent, received = self._pose_timing
                    if sent is not None:  # where it went: in the page, page -> console, console -> publish
                        self.latency_parts.append((sent - stamp, received - sent, wall_ms - received))
                te.operator_state(self.tel, out.state, self.frame_names)
            if out.frames is not None:
                self.counts["frames"] += 1
                te.frames(self.tel, "operator", out.frames.names, out.frames.poses)
            if out.command is not None:
                self.counts["commands"] += 1
                self.last_command = out.command.command
                self.tel.text("operator/command", out.command.command)
            if now >= next_view:
                next_view = now + view_period
                self.pages.broadcast(self.view_message(now))
            stop.wait(period)

    def _downlink(self, now: float) -> None:
        for item in self.inbox.drain():
            if item.key == keys.LINK_STATS:  # the link's own accounting on this island (unsigned, bounded)
                if len(item.payload) <= MAX_STATS_BYTES:
                    try:
                        self.meter.update(now, decode(item.payload, LinkStats).body)
                    except WireError:
                        self.counts["rejected_downlink"] += 1
                continue
            if not self.verifier.verify(item.key, item.payload, item.attachment, time.time()):
                self.counts["rejected_downlink"] += 1
                continue
            if item.key == keys.LINK_HEARTBEAT_DOWN:
                self.heartbeat_at = item.t_recv
                continue
            if item.key == keys.ARM_STATE_DOWN and is_stream_packet(item.payload):
                if not self.arm_display.on_packet(item.t_recv, item.payload):
                    self.counts["rejected_downlink"] += 1
                continue
            try:
                msg = decode(item.payload, _DOWN[item.key])
            except WireError:
                self.counts["rejected_downlink"] += 1
                continue
            if isinstance(msg, EngineStatus):
                if self.core.engine_status is None or self.core.engine_status.mode != msg.mode:
                    log.info("engine: %s (link %s)", msg.mode, msg.link_health)
                self.core.on_engine_status(item.t_recv, msg)
                self.status_at = item.t_recv
            elif isinstance(msg, ArmState):
                self.arm, self.arm_at = msg, item.t_recv
                self.arm_display.on_state(item.t_recv, msg)
                if self._ghost_kin is not None:
                    self._ghost_kin.q = np.asarray(msg.q, dtype=float)
            elif isinstance(msg, CameraFrame):
                self.counts["video_frames"] += 1
                self.pages.broadcast(msg.jpeg)  # the page shows it as the wrist camera
                te.camera_frame(self.tel, msg)

    def _page_input(self, now: float) -> None:
        while True:
            try:
                m = self.pages.inbox.get_nowait()
            except Exception:
                return
            if m.body is None:
                if m.control:
                    self.counts["pages_gone"] += 1
                    self.core.on_page_gone()
                    log.warning("the page in control went away: the operator state stream stops")
                continue
            self.counts["page_messages"] += 1
            if m.error:
                self._refuse(m.error)
                continue
            kind = m.body.get("type")
            if kind == "control":
                self.notice = str(m.body.get("note", ""))
                log.info("page %d: %s", m.client, self.notice)
                continue
            if not m.control:
                if kind != "hb":  # a viewer sees, it does not drive (nor keep the stream alive)
                    self.counts["viewer_refused"] += 1
                    log.warning("page %d is a viewer: its %s refused", m.client, str(kind)[:32])
                continue
            try:
                if kind == "pose":
                    stamp = m.body.get("t")
                    stamp = float(stamp) if isinstance(stamp, (int, float)) and np.isfinite(stamp) else None
                    sent = m.body.get("s")
                    self._pose_timing = (float(sent) if isinstance(sent, (int, float)) and np.isfinite(sent) else None, m.wall_ms)
                    verdict = self.core.on_pose(now, m.body.get("pose"), stamp)
                    if not verdict.accepted:
                        self.counts["refused"] += 1
                        self._refuse(verdict.reason)
                    elif verdict.clamped:
                        self.counts["clamped"] += 1
                        self.notice = verdict.reason
                    if verdict.accepted:
                        self._ik_pending = True  # solved once per view message, not per input
                elif kind == "button":
                    self.notice = self.core.on_button(now, str(m.body.get("name")))
                elif kind == "link":
                    self.core.on_page(now)
                    self._link_control(str(m.body.get("op")))
                elif kind == "hb":
                    self.core.on_page(now)
                    fps = m.body.get("fps")
                    if isinstance(fps, (int, float)) and np.isfinite(fps) and fps > 0:
                        self.page_fps.append(float(fps))
                else:
                    raise ValueError(f"unknown message type {str(kind)[:32]!r}")
            except ValueError as exc:
                self._refuse(str(exc))

    def _refuse(self, reason: str) -> None:
        self.counts["page_errors"] += 1
        self.notice = f"refused: {reason}"
        log.warning("page input refused: %s", reason)

    def _link_control(self, op: str) -> None:
        if op not in ("cut", "restore"):
            raise ValueError(f"link control {op!r}: the console offers cut and restore")

        def ask():
            from fathom.services.link.api import ControlError, request_link

            try:
                reply = request_link(self.session, op, key=self.key, timeout_s=3.0)
                self.notice = f"link {op}: {reply.get('state', 'ok')}"
            except ControlError as exc:
                self.notice = f"link {op} failed: {exc}"
            log.info("%s", self.notice)

        t = threading.Thread(target=ask, name=f"link-{op}", daemon=True)
        t.start()
        self._controls.append(t)

    def view_message(self, now: float) -> dict:
        c, st = self.core, self.core.engine_status
        if self._ik_pending:
            self._ik_pending = False
            self.kin.solve(c.pose)
        status_age = None if self.status_at is None else now - self.status_at
        times = list(self.publish_times)
        rate = (len(times) - 1) / (times[-1] - times[0]) if len(times) > 10 and times[-1] > times[0] else 0.0
        lat = np.array(self.latencies_ms) if self.latencies_ms else None
        hb_age = None if self.heartbeat_at is None else now - self.heartbeat_at
        valve_angle = 0.0 if self.arm is None else float(self.arm.valve_angle)
        ghost, ghost_q, ghost_age = None, None, None
        if self.arm is not None:
            ghost_q, ghost_age = list(self.arm.q), now - self.arm_at
            if self.arm_display.coded:  # the coded tool pose, newer than the last full state
                view = self.arm_display.tool_pose(now)
                if view is not None:
                    if self._ghost_kin is None:
                        self._ghost_kin = ArmKinematics(self._valve_pose)
                        self._ghost_kin.q = np.asarray(self.arm.q, dtype=float)
                    ghost_q = self._ghost_kin.solve(view[1])[0].tolist()
                    ghost_age = self.arm_display.decoder.predictor.lag_s  # it plays this far behind its newest data
            ghost = {n: p for n, p in self.kin.body_poses(ghost_q).items() if n in GHOST_BODIES}
        return {
            "type": "view", "pose": c.pose.tolist(), "q": self.kin.q.tolist(), "bodies": self.kin.body_poses(valve_angle=valve_angle),
            "ghost_bodies": ghost, "h": c.h.tolist(), "direct": c.direct,
            "frame_names": self.frame_names, "streaming": c.streaming,
            "ghost": None if self.arm is None else {"q": ghost_q, "valve_angle": self.arm.valve_angle,
                                                    "grasped": self.arm.grasped, "age_s": ghost_age},
            "engine": None if st is None else {"mode": st.mode, "why": engine_why(st, self.last_command, status_age),
                                               "h": list(st.h), "link_health": st.link_health, "link_up": st.link_up,
                                               "phase": st.phase, "distance": st.distance_to_goal, "age_s": status_age,
                                               **engine_reason(st)},
            "link": {"state": self.meter.state, "up_kbit_s": self.meter.kbit_s.get("uplink", 0.0),
                     "down_kbit_s": self.meter.kbit_s.get("downlink", 0.0), "heartbeat_age_s": hb_age},
            "console": {"publish_hz": rate, "states": self.counts["states"], "refused": self.counts["refused"],
                        "refused_pages": self.pages.refused, "viewer_refused": self.counts["viewer_refused"],
                        "clamped": self.counts["clamped"], "notice": self.notice,
                        "latency_ms_median": None if lat is None else float(np.median(lat)),
                        "latency_ms_p95": None if lat is None else float(np.percentile(lat, 95))},
        }

    def summary(self) -> dict:
        lat = np.array(self.latencies_ms)
        fps = np.array(self.page_fps)
        parts = np.array(self.latency_parts).reshape(-1, 3)
        return {"counts": self.counts, "refused_pages": self.pages.refused, "codec": self.codec,
                "latency_parts_ms_median": {} if not len(parts) else dict(zip(("in_page", "page_to_console", "console_to_publish"),
                                                                             np.median(parts, axis=0).round(2).tolist())),
                "latency_ms": {} if not len(lat) else {"n": int(len(lat)), "median": float(np.median(lat)),
                                                       "p95": float(np.percentile(lat, 95)), "max": float(lat.max())},
                "page_fps": {} if not len(fps) else {"n": int(len(fps)), "median": float(np.median(fps)), "min": float(fps.min())},
                "publish_hz": self.view_message(self.clock())["console"]["publish_hz"]}

    def close(self) -> None:
        if self.true_stream is not None:  # the run's reconstruction error and accounting (result.json's link_coding)
            write_stream(self.settings.run_dir, self.codec, self.core.encoder, self.true_stream)
        summary = self.summary()
        if self.settings.stats_file is not None:
            Path(self.settings.stats_file).write_text(json.dumps(summary, indent=1))
        self.tel.close()
        for sub in self.subs:
            sub.undeclare()
        log.info("stopped: %s", summary)
        print(f"fathom console: stopped {json.dumps(summary)}", flush=True)
