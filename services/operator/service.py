"""``fathom operator``: the onshore VR stand-in's Zenoh shell around :class:`OperatorCore`.

Gets the synchronized model from the onshore registry, then performs the scenario's task in
its own scene and publishes its state (50 Hz), frames and commands, signed, to the link.
Listens to what comes down: engine status and predicted motion (what the operator's display
would show, Sect. 5.6), and in direct mode the arm state and camera frames it closes the loop on.
"""

from __future__ import annotations

import logging
import time

from fathom.bus import open_session
from fathom.bus.subscribe import Inbox, subscribe
from fathom.linkcode import is_stream_packet
from fathom.registry.client import fetch_model
from fathom.scenario import load_scenario
from fathom.signals import StopOnSignal
from fathom.spool import RowSpool, save_run_file
from fathom.telemetry import Telemetry
from fathom.telemetry import entities as te
from fathom.wire import keys
from fathom.wire.auth import Signer, Verifier, require_key
from fathom.wire.codec import WireError, decode
from fathom.wire.messages import ArmState, CameraFrame, EnginePrediction, EngineStatus

from .core import OperatorCore
from .settings import OperatorSettings
from .uplink import publish, write_stream

log = logging.getLogger("fathom.operator")
READY_LINE = "fathom operator ready"

DISPLAY_SAMPLE_S = 0.02  # the arm display's error is sampled at 50 Hz
_DOWN = {keys.ENGINE_STATUS: EngineStatus, keys.ENGINE_PREDICTION: EnginePrediction, keys.ARM_STATE_DOWN: ArmState,
         keys.ARM_CAMERA: CameraFrame}


def main(settings: OperatorSettings) -> int:
    logging.basicConfig(level=settings.log_level.upper(), format="%(asctime)s %(name)s %(levelname)s %(message)s")
    key = require_key(settings)
    scenario = load_scenario(settings.scenario)
    stop = StopOnSignal(exit_within_s=settings.stop_timeout_s, name="fathom operator").event
    signer, verifier = Signer(key), Verifier(key, not_before=time.time())  # no replays from before this start
    counts = {"video_frames": 0, "video_bytes": 0, "status": 0, "predictions": 0, "arm_packets": 0, "rejected": 0}
    try:
        session = open_session(settings.router)
    except ConnectionError as exc:
        log.error("%s", exc)
        return 1
    with session:
        model = fetch_model(session, settings, key, stop)
        if model is None:
            return 1
        log.info("model %s (%s) synchronized", model.short_id, model.task)
        inbox = Inbox()
        subs = [subscribe(session, k, inbox)[0] for k in _DOWN]
        clock = time.monotonic
        codec = settings.codec or scenario.link.codec
        tel = Telemetry.for_service("operator", settings)  # no-op outside a recorded run
        core = OperatorCore(scenario.operator, model, scenario.scene.operator_valve,
                            robot_valve=scenario.scene.robot_valve, codec=scenario.link.codec_config(codec))
        # the performance's clock starts once the recording is open and the core built (each can
        # take seconds on a busy machine: a core timed from before had its task half over)
        core.start_at(clock())
        log.info("operator stream codec: %s", codec)
        # (stamp, pose) of every tick: what the engine's reconstruction is measured against; 50
        # rows a second for as long as the operator runs, so on disk, not in memory (RowSpool)
        true_stream = RowSpool(8)
        # (wall time, time shown, pose) of the arm as the coded downlink shows it while mixed, for
        # the display's error (``arm_display.json``); 50 rows a second at most, on disk
        display_rows, next_display = RowSpool(9), 0.0
        frame_names = model.metadata["frame_names"]
        print(READY_LINE, flush=True)
        end = clock() + (settings.run_for_s or scenario.time_limit_s + scenario.operator.start_delay_s)
        period = 1.0 / settings.loop_hz
        try:
            while not stop.is_set() and clock() < end:
                for item in inbox.drain():
                    if not verifier.verify(item.key, item.payload, item.attachment, time.time()):
                        counts["rejected"] += 1
                        continue
                    if item.key == keys.ARM_STATE_DOWN and is_stream_packet(item.payload):
                        # mixed mode's display stream: the arm's coded tool pose
                        counts["arm_packets"] += 1
                        if not core.on_arm_packet(item.t_recv, item.payload):
                            counts["rejected"] += 1
                        continue
                    try:
                        msg = decode(item.payload, _DOWN[item.key])
                    except WireError:
                        counts["rejected"] += 1
                        continue
                    if isinstance(msg, EngineStatus):
                        counts["status"] += 1
                        if core.engine_status is None or core.engine_status.mode != msg.mode:
                            log.info("engine: %s (link %s)", msg.mode, msg.link_health)
                        core.on_engine_status(item.t_recv, msg)
                    elif isinstance(msg, EnginePrediction):
                        counts["predictions"] += 1
                        core.on_prediction(item.t_recv, msg)
                        te.engine_prediction(tel, msg, entity="operator/prediction")
                    elif isinstance(msg, ArmState):
                        core.on_arm_state(item.t_recv, msg)
                    else:
                        counts["video_frames"] += 1
                        counts["video_bytes"] += len(msg.jpeg)
                        te.camera_frame(tel, msg)
                out = core.step(clock())
                if core.arm_display.coded and clock() >= next_display:
                    next_display = clock() + DISPLAY_SAMPLE_S
                    view = core.arm_display.tool_pose(clock())
                    status = core.engine_status
                    if view is not None:
                        if tel.due("operator/arm_display", 10.0):
                            te.arm_display(tel, *view)
                        if status is not None and status.mode == "mixed":  # shown on the arm's clock, age on the wall's
                            display_rows.append([time.time(), view[0], *view[1]])
                for event in out.events:
                    log.info("%s", event)
                publish(session, signer, out, coded=core.encoder is not None)
                if out.state is not None:
                    te.operator_state(tel, out.state, frame_names)
                    if core.encoder is not None:
                        true_stream.append([out.state.stamp, *out.state.pose])
                if out.frames is not None:
                    te.frames(tel, "operator", out.frames.names, out.frames.poses)
                if out.command is not None:
                    tel.text("operator/command", out.command.command)
                stop.wait(period)
        finally:
            tel.close()
            for sub in subs:
                sub.undeclare()
            if core.encoder is not None:
                counts.update(codec=codec, samples=core.encoder.stats.samples, packets=core.encoder.stats.packets,
                              hedges=core.encoder.stats.hedges, repeats=core.encoder.stats.repeats)
                write_stream(settings.run_dir, codec, core.encoder, true_stream)
            if core.arm_display.coded:
                _write_display(settings.run_dir, core, display_rows)
    log.info("stopped: %s", counts)
    print(f"fathom operator: stopped {counts}", flush=True)
    return 0


def _write_display(run_dir, core: OperatorCore, rows) -> None:
    """The arm as the coded downlink showed it and the decoder's counts (``arm_display.json``)."""
    st = core.arm_display.decoder.stats
    save_run_file(run_dir, "arm_display.json", {"received": st.packets, "missed": st.missed, "rejected": st.rejected},
                  "shown", rows)
