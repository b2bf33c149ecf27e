"""``fathom engine``: the cognitive engine's Zenoh shell around :class:`EngineCore`.

Offshore island client. Subscribes to the operator's state, frames and commands (arriving
through the link, verified with the pre-shared key), the arm's state and perceived frames
(local), and watches the link's health; runs the core at ``rate_hz`` and publishes arm targets
(local), status and predictions (down through the link, signed). Models come from the registry
across the link, are checked (sha256 by the client, full validation by the loader) and cached.
"""

from __future__ import annotations

import json
import logging
import os
import threading
import time

from fathom.bus import open_session
from fathom.bus.health import LinkMonitor
from fathom.bus.subscribe import Inbox, subscribe
from fathom.signals import StopOnSignal
from fathom.linkcode import is_stream_packet
from fathom.spool import RowSpool, save_run_file
from fathom.telemetry import NullTelemetry, Telemetry
from fathom.telemetry import entities as te
from fathom.tphsmm import TPHSMM
from fathom.wire import keys
from fathom.wire.auth import Signer, Verifier, require_key
from fathom.wire.codec import WireError, decode, encode
from fathom.wire.messages import ArmState, OperatorCommand, OperatorFrames, OperatorState, PerceivedFrames

from .cache import ModelCache
from .core import EngineCore
from .settings import EngineSettings

log = logging.getLogger("fathom.engine")
READY_LINE = "fathom engine ready"

_UPLINK = {keys.OPERATOR_STATE: OperatorState, keys.OPERATOR_FRAMES: OperatorFrames, keys.OPERATOR_COMMAND: OperatorCommand}


class EngineService:
    def __init__(self, settings: EngineSettings, clock=time.monotonic, wall=time.time):
        self.settings = settings
        self.key = require_key(settings)
        self.clock, self.wall = clock, wall
        self.core = EngineCore(settings)
        self.cache = ModelCache(settings.cache_dir)
        # not_before: nothing sent before this process started can be replayed into it
        self.verifier = Verifier(self.key, not_before=wall())
        self.signer = Signer(self.key)
        self.decode_errors = 0
        # (sender time, pose) while mixed, for the run's error: up to 50 rows a second, on disk (RowSpool)
        self.reconstruction = RowSpool(8)
        self._fetching = threading.Lock()
        self._wanted: str | None = None
        self._last_fetch = -1e9
        self._stop = threading.Event()
        self.tel = NullTelemetry()  # the run's recording once serve() opens it
        self._scene_view = te.ModelView(self.tel)

    # -------------------------------------------------------------- models
    def _initial_model(self) -> TPHSMM | None:
        s = self.settings
        if s.model_file is not None:
            return self.cache.put(s.model_file.read_bytes())
        return self.cache.latest(s.task)

    def _fetch(self, session, model_id: str | None) -> None:
        """Fetch a model in the background (a GEO link takes seconds for tens of kB)."""
        from fathom.registry.client import RegistryClient

        def work():
            try:
                client = RegistryClient(session, key=self.key, timeout=self.settings.fetch_timeout_s)
                if model_id is not None:
                    data = client.get_by_id(model_id)
                else:
                    data = client.get(self.settings.task, self.settings.model_ref)
                model = self.cache.put(data)
                log.info("model %s fetched and verified (%d B)", model.short_id, len(data))
                self.core.set_model(model)
            except Exception as exc:  # registry down, link cut, bad file: keep holding, retry later
                log.warning("model fetch (%s) failed: %s", model_id or f"{self.settings.task}@{self.settings.model_ref}", exc)
            finally:
                self._fetching.release()

        if not self._fetching.acquire(blocking=False):
            return
        self._last_fetch = self.clock()
        threading.Thread(target=work, name="engine-fetch", daemon=True).start()

    def _maybe_fetch(self, session, want: str | None) -> None:
        if self.clock() - self._last_fetch < self.settings.fetch_retry_s:
            return
        if want is not None:
            cached = self.cache.get(want)
            if cached is not None:
                self.core.set_model(cached)
                return
            self._fetch(session, want)
        elif self.core.model is None:
            self._fetch(session, None)

    # -------------------------------------------------------------- loop
    def _feed(self, inbox: Inbox) -> None:
        now = self.clock()
        for item in inbox.drain():
            cls = _UPLINK.get(item.key)
            try:
                # every key is signed, the arm's too (an unsigned ArmState must not end the task)
                if not self.verifier.verify(item.key, item.payload, item.attachment, self.wall()):
                    continue
                if cls is not None:
                    if cls is OperatorState and is_stream_packet(item.payload):
                        # a coded packet (fathom.linkcode), authenticated as one message
                        if not self.core.on_operator_packet(item.t_recv, item.payload):
                            self.decode_errors += 1
                        continue
                    msg = decode(item.payload, cls)
                    if cls is OperatorState:
                        self.core.on_operator_state(item.t_recv, msg)
                    elif cls is OperatorFrames:
                        self.core.on_operator_frames(now, msg)
                    else:
                        self.core.on_command(now, msg)
                elif item.key == keys.ARM_STATE:
                    self.core.on_arm_state(item.t_recv, decode(item.payload, ArmState))
                elif item.key == keys.ARM_FRAMES:
                    frames = decode(item.payload, PerceivedFrames)
                    self.core.on_perceived_frames(now, frames)
                    self._scene_view.frames(frames.names, frames.poses)
            except WireError as exc:
                self.decode_errors += 1
                log.debug("dropped a malformed message on %s: %s", item.key, exc)

    def _put_signed(self, session, key: str, payload: bytes) -> None:
        session.put(key, payload, attachment=self.signer.sign(key, payload, self.wall()))

    # -------------------------------------------------------------- restart
    @property
    def _mode_file(self):
        return self.settings.cache_dir / "engine_mode.json"

    def _resume_mode(self) -> None:
        """A previous process of this engine left its mode beside the model cache: take it up."""
        try:
            doc = json.loads(self._mode_file.read_text())
            mode, reason = str(doc["mode"]), str(doc["reason"])
        except FileNotFoundError:
            return
        except (OSError, ValueError, KeyError, TypeError) as exc:
            log.warning("engine mode file %s unreadable (%s): starting afresh", self._mode_file, exc)
            return
        self.core.resume(self.clock(), mode, reason)
        log.warning("restarted: the previous engine was %s (%s); resuming", mode, reason)

    def _record_mode(self) -> None:
        try:
            tmp = self._mode_file.with_suffix(".tmp")
            tmp.write_text(json.dumps({"mode": self.core.mode, "reason": self.core.reason}))
            os.replace(tmp, self._mode_file)
        except OSError as exc:
            log.warning("cannot record the engine mode: %s", exc)

    def serve(self, on_ready=None) -> None:
        s = self.settings
        model = self._initial_model()
        if model is not None:
            self.core.set_model(model)
            log.info("starting with cached model %s", model.short_id)
        self._resume_mode()
        with open_session(s.router) as session:
            inbox = Inbox()
            subs = [subscribe(session, k, inbox)[0] for k in (*_UPLINK, keys.ARM_STATE, keys.ARM_FRAMES)]
            monitor = LinkMonitor(session, self.key, "uplink", timeout_s=s.heartbeat_timeout_s, not_before=self.wall())
            tel = self.tel = Telemetry.for_service("engine", s)  # no-op outside a recorded run
            self._scene_view, tel_mode, tel_said = te.ModelView(tel), None, None
            try:
                period = 1.0 / s.rate_hz
                next_t = self.clock()
                if on_ready:
                    on_ready()
                while not self._stop.is_set():
                    self._feed(inbox)
                    now = self.clock()
                    self.core.on_link_health(now, monitor.state())
                    out = self.core.step(now)
                    for event in out.events:
                        log.info("%s", event)
                    if out.events:  # a mode change: a restarted engine takes it up from here
                        self._record_mode()
                    if out.target is not None:
                        self._put_signed(session, keys.ARM_TARGET, encode(out.target))
                        te.arm_target(tel, out.target)
                    if out.status is not None:
                        self._put_signed(session, keys.ENGINE_STATUS, encode(out.status))
                        tel_mode = te.engine_status(tel, out.status, tel_mode)
                        base = None if self.core._reach_checker is None else self.core._reach_checker.kin.base_pose
                        tel_said = te.status_reason(tel, out.status, tel_said, base)  # the engine's words, the pose out of reach
                    if out.prediction is not None:
                        self._put_signed(session, keys.ENGINE_PREDICTION, encode(out.prediction))
                        te.engine_prediction(tel, out.prediction)
                    rec = self.core.last_reconstruction
                    if rec is not None and self.core.mode == "mixed" and (self.reconstruction.last is None or rec[0] != self.reconstruction.last[0]):
                        self.reconstruction.append([rec[0], *rec[1].tolist()])
                        if tel.due("engine/operator", 25.0):
                            tel.pose("engine/operator_reconstructed", rec[1])
                            st = self.core.stream_stats
                            tel.scalar("engine/stream/missed_packets", float(st.missed))
                            tel.scalar("engine/stream/waited_s", float(st.waited_s))  # the waiting receiver's losses
                    self._scene_view.model(self.core.model)
                    self._maybe_fetch(session, out.want_model)
                    next_t += period
                    delay = next_t - self.clock()
                    if delay > 0:
                        self._stop.wait(delay)
                    else:
                        next_t = self.clock()  # overran: do not try to catch up in a burst
            finally:
                tel.close()
                monitor.close()
                self._write_stream()
                self._write_reach()
                for sub in subs:
                    sub.undeclare()

    def stop(self) -> None:
        self._stop.set()

    def _write_reach(self) -> None:
        """The engine's reach checks and reasons (``engine_reach.json``, its monotonic clock:
        the judge's), for the run's failure class and how soon "unreachable" was said."""
        from pathlib import Path

        if self.settings.run_dir is None:
            return
        doc = {"located_at": self.core.located_at, "checks": [list(c) for c in self.core.reach_log],
               "reasons": [list(r) for r in self.core.reasons[-1000:]]}
        try:
            Path(self.settings.run_dir).mkdir(parents=True, exist_ok=True)
            (Path(self.settings.run_dir) / "engine_reach.json").write_text(json.dumps(doc))
        except OSError as exc:
            log.warning("cannot write engine_reach.json: %s", exc)

    def _write_stream(self) -> None:
        """The reconstructed operator stream and the decoder's counts (``engine_stream.json``),
        for the run's reconstruction error (``fathom up``); nothing for a raw stream."""
        st = self.core.stream_stats
        if st is None:
            return
        save_run_file(self.settings.run_dir, "engine_stream.json", {"received": st.packets, "missed": st.missed,
                                                                    "recovered": st.recovered, "rejected": st.rejected,
                                                                    "waited_s": st.waited_s, "skipped_s": st.skipped_s}, "stream", self.reconstruction)


def main(settings: EngineSettings) -> int:
    logging.basicConfig(level=settings.log_level.upper(), format="%(asctime)s %(name)s %(levelname)s %(message)s")
    service = EngineService(settings)
    StopOnSignal(then=service.stop, exit_within_s=settings.stop_timeout_s, name="fathom engine")
    try:
        service.serve(on_ready=lambda: print(READY_LINE, flush=True))
    except ConnectionError as exc:
        log.error("%s", exc)
        return 1
    return 0
