"""``fathom sim``: the whole system in one process on a virtual clock (no Zenoh).

The same cores as the services: operator, link shaper (LinkCore), engine and arm (ArmCore at
1 kHz). Messages are the real wire messages, encoded to count their bytes; the link delays,
drops and cuts them as the service would, heartbeats included. Deterministic for a seed.
Not exercised here (``fathom up`` does): Zenoh transport, authentication (its 37 B envelope is
counted; 27 B for the coded stream's packets), and model synchronisation through the registry
(the engine starts with the model).
"""

from __future__ import annotations

import bisect
import math
import time
from collections.abc import Callable

import numpy as np

from fathom.failure import RunTrace, classify, joint_margin, reach_summary
from fathom.orchestration.runner.result import (ScenarioResult, bandwidth_by_mode, display_error, reconstruction_error,
                                  summarize_bandwidth)
from fathom.scenario import DIRECT_STATE_DOWN_HZ, Scenario
from fathom.linkcode import ARM_STREAM_TYPE, StreamEncoder
from fathom.linkcode.errors import stream_errors
from fathom.reach import grasp_error
from fathom import scene
from fathom.services.arm.core import ArmCore, Target
from fathom.services.arm.wire_convert import frames_to_wire, state_to_wire
from fathom.services.engine.config import EngineConfig
from fathom.services.engine.core import EngineCore
from fathom.services.link.core import LinkCore, heartbeat_carried
from fathom.services.link.profile import load_profile
from fathom.services.operator.core import OperatorCore
from fathom.tphsmm import TPHSMM
from fathom.tphsmm import quaternion as quat
from fathom.wire import keys
from fathom.wire.auth import COMPACT_ENVELOPE_BYTES, ENVELOPE_BYTES
from fathom.wire.codec import encode
from fathom.wire.messages import CameraFrame, Heartbeat

# Rates of the in-process run, chosen for speed: the arm's torque loop and physics at 500 Hz
# (the service runs 1 kHz) and the engine's targets at 50 Hz (the service: 200 Hz). A test
# checks that verdicts agree with ``fathom up``. (A 250 Hz torque loop is not enough: its
# explicit damping and speed braking chatter on the wrist joints in some poses.)
ARM_DT = 0.002
ENGINE_RATE_HZ = 50.0
FRAMES_HZ = 10.0
CAMERA_HZ = 25.0


class _Camera:
    """Offscreen wrist-camera JPEGs for the direct baseline (real bytes for the accounting)."""

    def __init__(self, arm: ArmCore, width: int = 320, height: int = 240, quality: int = 70):
        import mujoco

        from fathom.services.arm.camera import encode_jpeg

        self._mj = mujoco
        self._encode = encode_jpeg
        self._data = mujoco.MjData(arm.mj_model)
        self._renderer = mujoco.Renderer(arm.mj_model, height, width)
        self._arm = arm
        self.quality = quality
        self.size = (width, height)
        self._last: bytes | None = None
        self._last_qpos = None
        self.rendered = self.reused = 0

    # Below this joint motion (rad) since the last picture the image has not changed: the arm's
    # tip moves < 0.1 mm, a thirtieth of a pixel of the 55-degree, 240-line camera 0.8 m away.
    # The last picture is sent again (same bytes on the link) instead of rendered.
    STILL_RAD = 1e-4

    def frame(self) -> bytes:
        qpos = self._arm.mj_data.qpos
        if self._last is not None and float(np.max(np.abs(qpos - self._last_qpos))) < self.STILL_RAD:
            self.reused += 1
            return self._last  # software rendering is ~3 ms a frame: skip it for a still arm
        self._data.qpos[:] = qpos
        self._mj.mj_forward(self._arm.mj_model, self._data)
        self._renderer.update_scene(self._data, camera="arm_cam")
        self._last = self._encode(self._renderer.render(), self.quality)
        self._last_qpos = qpos.copy()
        self.rendered += 1
        return self._last

    def close(self) -> None:
        self._renderer.close()


def run_sim(scenario: Scenario, *, seed: int | None = None, model: TPHSMM | None = None,
            progress: Callable[[str], None] | None = None, video: bool | None = None,
            arm_dt: float = ARM_DT, codec: str | None = None, observer: Callable | None = None) -> ScenarioResult:
    """One scenario on the virtual clock. ``arm_dt``: the arm's torque-loop and physics step
    (s); the engine's, operator's and downlink's periods must be whole multiples of it.
    ``codec`` overrides the scenario's ``link.codec`` (raw, deadband, predictive).
    ``observer(now, arm_out, engine, link, operator)``: called at each engine tick after the
    arm's step (a recording of the run; it must not change what it sees)."""
    t_wall = time.perf_counter()
    seed = scenario.operator.seed if seed is None else seed
    model = model or TPHSMM.load(scenario.path(scenario.model))
    sc = scenario
    robot_valve = np.asarray(sc.scene.robot_valve, dtype=float)
    arm = ArmCore(valve_pose=robot_valve.tolist(), dt=arm_dt, frame_noise_pos_std=sc.scene.perception_noise_m,
                  frame_bias_pos=sc.scene.perception_bias_m, seed=seed)
    engine = EngineCore(EngineConfig(restore_policy=sc.engine.restore_policy, operator_timeout_s=sc.engine.operator_timeout_s,
                                     reach_check=sc.engine.reach_check), model if sc.engine.preloaded_model else None)
    # without a preloaded model the engine fetches it across the link (the registry's answer:
    # the model file's bytes from the onshore registry, on the uplink), asked again every 3 s until it is in
    model_bytes = len(scenario.path(scenario.model).read_bytes()) if not sc.engine.preloaded_model else 0
    fetch = {"next": 0.0}
    op_plan = sc.operator.model_copy(update={"seed": seed})
    codec = codec or sc.link.codec
    operator = OperatorCore(op_plan, model, sc.scene.operator_valve, robot_valve=robot_valve, codec=sc.link.codec_config(codec),
                            keep_pose_log=True)
    true_t: list[float] = []  # the operator's true stream, for the reconstruction error
    recon_err: list[tuple[float, float]] = []
    profile = load_profile(sc.path(sc.link.profile))
    link = LinkCore(profile, 0.0, seed=sc.link.seed + seed, bin_s=0.1)  # 0.1 s bins: traffic per engine mode
    direct = sc.operator.mode == "direct"
    camera = None
    if (direct if video is None else video):
        try:
            camera = _Camera(arm)
        except Exception as exc:  # no offscreen GL here: the video bytes cannot be measured
            if progress:
                progress(f"no offscreen rendering ({exc}); video not simulated")
    t0_op = operator.t_start
    cuts = [(t0_op + o.start_s, o.duration_s) for o in sc.link.outages]
    if sc.link.cut_at_fraction is not None:
        cuts.append((t0_op + sc.link.cut_at_fraction * operator.nominal_duration_s, None))
    cuts.sort(key=lambda c: c[0])
    hb_period = 1.0 / profile.heartbeat_hz
    last_hb_up = -hb_period  # the first heartbeat goes at t = 0
    hb_seq = 0
    last_delivery = {"uplink": -math.inf, "downlink": -math.inf}  # the last data out of each direction
    target = None
    out = arm.step(0.0, None)
    n_engine = int(round(1.0 / (ENGINE_RATE_HZ * arm_dt)))
    n_down = int(round(1.0 / ((DIRECT_STATE_DOWN_HZ if direct else sc.link.downlink.full_state_hz) * arm_dt)))
    # mixed mode's display stream: the arm's tool pose coded against the shared predictor
    down_config = None if direct else sc.link.downlink.codec_config()
    down_encoder = None if down_config is None else StreamEncoder(down_config, type_id=ARM_STREAM_TYPE)
    n_coded = int(round(1.0 / (sc.link.downlink.sample_hz * arm_dt))) if down_encoder is not None else 0
    coded_seq = 0
    arm_truth: list[list[float]] = []  # (t, tool pose) at the coder's rate, for the display's error
    shown: list[tuple[float, float, np.ndarray]] = []  # (now, time shown, pose) while mixed
    n_frames = int(round(1.0 / (FRAMES_HZ * arm_dt)))
    n_cam = int(round(1.0 / (CAMERA_HZ * arm_dt)))
    n_op = max(1, int(round(1.0 / (sc.operator.rate_hz * arm_dt))))
    if n_coded and n_coded % n_engine and n_coded % n_op:
        raise ValueError(f"link.downlink.sample_hz {sc.link.downlink.sample_hz:g} must divide the engine's or the operator's rate")
    grasp = None  # (t, pos err, rot err)
    done_at = None
    seq = 0
    limit = t0_op + sc.time_limit_s
    steps = int(np.ceil(limit / arm_dt))
    next_progress = 5.0
    link_state, link_states = "up", []  # the link's state word on each change (printed with progress)
    ahead_until = -1  # the step up to which the operator's ticks are evaluated ahead

    tool_path: list[np.ndarray] = []  # the robot's tool position at the engine's ticks
    # for the failure's class: the arm at 5 Hz, and when the operator's side heard "unreachable"
    limits = np.array([arm.mj_model.joint(n).range for n in scene.ARM_JOINTS])
    arm_trace: list[tuple] = []
    n_trace = int(round(0.2 / arm_dt))
    heard = {"unreachable": None}

    def engine_status(t, msg):
        if msg.reach == "unreachable" and heard["unreachable"] is None:
            heard["unreachable"] = t
        operator.on_engine_status(t, msg)

    def send(now, direction, key, msg, item=None):
        payload = encode(msg) if not isinstance(msg, bytes) else msg
        # a coded packet (bytes) goes under the compact envelope, as the operator service signs it
        envelope = COMPACT_ENVELOPE_BYTES if isinstance(msg, bytes) else ENVELOPE_BYTES
        link.offer(now, direction, key, len(payload), envelope, item=(key, msg if item is None else item))

    def heartbeat_up(t, msg):
        engine.last_heartbeat = t

    def operator_state(t, msg):
        if isinstance(msg, bytes):
            engine.on_operator_packet(t, msg)  # a coded packet (fathom.linkcode)
        else:
            engine.on_operator_state(t, msg)

    def reconstruction(now):
        """The engine's operator pose against the true stream at the same sender time."""
        if codec == "raw" or engine.last_reconstruction is None or engine.mode != "mixed":
            return
        ts, pose = engine.last_reconstruction
        j = min(bisect.bisect_right(true_t, ts) - 1, len(true_t) - 2)
        if 0 <= j:
            rows = [[t, *x] for t, x, _ in operator.pose_log[j:j + 2]]
            recon_err.extend(stream_errors(rows, [[ts, *pose]]))

    # (direction, key) -> the receiving core's input, called with the delivery time
    receivers = {
        ("uplink", keys.OPERATOR_STATE): operator_state,
        ("uplink", keys.OPERATOR_FRAMES): engine.on_operator_frames,
        ("uplink", keys.OPERATOR_COMMAND): engine.on_command,
        ("uplink", keys.REGISTRY_GET): lambda t, msg: engine.model is None and engine.set_model(model),
        ("uplink", keys.LINK_HEARTBEAT_UP): heartbeat_up,
        ("downlink", keys.ENGINE_STATUS): engine_status,
        ("downlink", keys.ENGINE_PREDICTION): operator.on_prediction,
        ("downlink", keys.ARM_STATE_DOWN): lambda t, msg: (operator.on_arm_packet(t, msg) if isinstance(msg, bytes)
                                                           else operator.on_arm_state(t, msg)),
    }

    def tick(i, now, out):
        """Everything but the arm, at a step where the operator or the engine steps: the cuts
        and heartbeats since the last visit (each at its own time), the operator, what the link
        delivered (each message stamped with its delivery time, as a subscriber would see it),
        the engine and the downlink. Returns the engine's new target, if any (the arm ages its
        target itself, as the service's does between arrivals)."""
        target = None
        nonlocal last_hb_up, hb_seq, seq, ahead_until, coded_seq
        # the link's own events since the last visit, in time order
        while True:
            t_hb = last_hb_up + hb_period
            t_cut = cuts[0][0] if cuts else np.inf
            if min(t_hb, t_cut) > now:
                break
            if t_cut <= t_hb:
                link.cut(t_cut, cuts.pop(0)[1])  # scheduled cuts through the control path
            else:
                last_hb_up = t_hb
                hb_seq += 1
                for direction, key in (("uplink", keys.LINK_HEARTBEAT_UP), ("downlink", keys.LINK_HEARTBEAT_DOWN)):
                    if heartbeat_carried(profile, last_delivery[direction], t_hb):
                        # data came out within the period: the far end publishes it (0 B on the link)
                        if direction == "uplink":
                            heartbeat_up(t_hb, None)
                        continue
                    send(t_hb, direction, key, Heartbeat(seq=hb_seq, stamp=t_hb, direction=direction))
        # the onshore operator, at its own rate
        if i % n_op == 0:
            if i > ahead_until:  # the scripted operator's next ticks in one batch (same values)
                ahead_until = i + 63 * n_op
                operator.prefetch([j * arm_dt for j in range(i, min(steps, ahead_until + 1), n_op)])
            o_out = operator.step(now)
            if o_out.state is not None:
                true_t.append(now)
            state = o_out.state if operator.encoder is None else o_out.packet
            for key, msg in ((keys.OPERATOR_FRAMES, o_out.frames), (keys.OPERATOR_STATE, state), (keys.OPERATOR_COMMAND, o_out.command)):
                if msg is not None:
                    send(now, "uplink", key, msg)
        # what the link delivered by now, to whoever receives it on the far side
        for d in link.advance(now):
            key, msg = d.item
            if key not in (keys.LINK_HEARTBEAT_UP, keys.LINK_HEARTBEAT_DOWN):
                last_delivery[d.direction] = max(last_delivery[d.direction], d.t_deliver)
            receive = receivers.get((d.direction, key))
            if receive is not None:
                receive(d.t_deliver, msg)
        # the offshore engine
        state_msg = None
        if i % n_engine == 0:
            seq += 1
            tool_path.append(out.tool_pose[:3])
            state_msg = state_to_wire(out, seq, now)
            engine.on_arm_state(now, state_msg)
            if i % n_frames == 0:
                names, poses = arm.perceived_frames()
                engine.on_perceived_frames(now, frames_to_wire(names, poses, seq, now))
            hb_age = now - getattr(engine, "last_heartbeat", -1e9)
            engine.on_link_health(now, "up" if hb_age <= 1.5 else "outage")
            e_out = engine.step(now)
            if engine.model is None and now >= fetch["next"]:
                fetch["next"] = now + 3.0
                send(now, "uplink", keys.REGISTRY_GET, b"\0" * model_bytes)
            reconstruction(now)
            if e_out.target is not None:
                target = _core_target(e_out.target)
            if e_out.status is not None:
                send(now, "downlink", keys.ENGINE_STATUS, e_out.status)
            if e_out.prediction is not None:
                send(now, "downlink", keys.ENGINE_PREDICTION, e_out.prediction)
        if i % n_down == 0:
            send(now, "downlink", keys.ARM_STATE_DOWN, state_msg or state_to_wire(out, seq, now))
        if n_coded and i % n_coded == 0:
            coded_seq += 1
            packet = down_encoder.offer(now, coded_seq, out.tool_pose, velocity=out.tool_twist)
            if packet is not None:
                send(now, "downlink", keys.ARM_STATE_DOWN, packet)
        if not direct and i % n_engine == 0:
            arm_truth.append([now, *out.tool_pose])
        if not direct and i % n_engine == 0 and engine.mode == "mixed":
            view = operator.arm_display.tool_pose(now)
            if view is not None:
                shown.append((now, *view))
        if camera is not None and i % n_cam == 0:
            jpeg = camera.frame()
            frame = CameraFrame(seq=i, stamp=now, width=camera.size[0], height=camera.size[1], jpeg=jpeg)
            send(now, "downlink", keys.ARM_CAMERA, frame)
        return target

    turn_rad = np.radians(sc.success.turn_deg)
    for i in range(steps):
        now = i * arm_dt
        # Most steps only advance the arm; the rest of the system is visited when the engine
        # or the operator steps (nothing else acts on what the link carries)
        if i % n_engine == 0 or i % n_op == 0:
            target = tick(i, now, out)
        # the arm, every step
        out = arm.step(now, target)
        target = None
        if observer is not None and i % n_engine == 0:
            observer(now, out, engine, link, operator)
        if out.grasped and grasp is None:
            grasp = (now, *grasp_error(out.tool_pose, scene.grasp_pose(robot_valve), robot_valve))  # either side of the bar
        if i % n_trace == 0:
            arm_trace.append((now, float(out.handle_pos_error), bool(out.grasped), float(np.degrees(out.valve_angle)),
                              *joint_margin(out.q, limits[:, 0], limits[:, 1])))
        if done_at is None and out.valve_angle >= turn_rad:
            done_at = now
        if done_at is not None and now >= done_at + 0.5:
            break
        if i % n_engine == 0 and link.state(now) != link_state:  # the moment it changes
            link_state = link.state(now)
            link_states.append((now, link_state))
            if progress:
                progress(f"t={now:5.1f}s link={link_state}")
        if progress and now >= next_progress:
            next_progress += 5.0
            progress(f"t={now:5.1f}s mode={engine.mode:<10} link={link.state(now):<6} to-handle={out.handle_pos_error:.3f} m valve={np.degrees(out.valve_angle):5.1f} deg")
    if camera is not None:
        camera.close()
    sim_s = now
    stats = link.stats(now, timeline=True)
    modes = [(t, m, r) for t, m, r in engine.timeline]  # run time: the virtual clock's zero is the run's start
    autonomous = any(m == "autonomous" for _, m, _ in modes)
    success = done_at is not None
    reason = "valve turned" if success else f"valve at {np.degrees(out.valve_angle):.1f} deg after {sc.time_limit_s:.0f} s"
    requirement = grasp_off = None
    if success and sc.success.require_autonomous and not autonomous:
        success, reason = False, "finished without the autonomous mode the scenario asks for"
        requirement = reason
    if success and grasp is not None and (grasp[1] > sc.success.pos_tol_m or grasp[2] > sc.success.rot_tol_deg):
        success, reason = False, f"grasped {grasp[1]*100:.1f} cm / {grasp[2]:.1f} deg off the handle"
        grasp_off = reason
    trace = RunTrace(success=success, ended=reason, end_s=now, turn_deg=float(sc.success.turn_deg), reasons=list(engine.reasons),
                     reach=[(t, v, m, r, txt) for t, v, m, r, _, txt in engine.reach_log], arm=arm_trace,
                     link=list(link_states), located_s=engine.located_at,
                     requirement=requirement, grasp_off=grasp_off)
    failure = classify(trace)
    if not success:
        words = failure["text"] if failure["text"].startswith(failure["class"]) else f"{failure['class']}: {failure['text']}"
        reason = f"{reason}; {words}"
    return ScenarioResult(
        scenario=sc.name, runner="sim", success=success, reason=reason,
        time_to_complete_s=None if done_at is None else done_at - t0_op,
        grasp_time_s=None if grasp is None else grasp[0] - t0_op,
        grasp_pos_error_m=None if grasp is None else grasp[1],
        grasp_rot_error_deg=None if grasp is None else grasp[2],
        valve_angle_deg=float(np.degrees(out.valve_angle)),
        modes=modes, autonomous=autonomous,
        operator_moves=operator.direct.moves if operator.direct is not None else None,
        direction_change_rad=direction_changes([p[:3] for _, p, _ in operator.pose_log]),
        tool_direction_change_rad=direction_changes(tool_path),
        bandwidth=summarize_bandwidth(stats), bandwidth_by_mode=bandwidth_by_mode(stats, [(t, m) for t, m, _ in engine.timeline]),
        link_coding={**_coding(codec, operator, engine, recon_err, stats),
                     **({} if direct else {"downlink": _display(sc.link.downlink.codec, down_encoder, arm_truth, shown)})},
        wall_s=time.perf_counter() - t_wall, sim_s=sim_s, seed=seed,
        operator_start_s=t0_op, link_states=link_states, link_start_s=link.t_start,
        time_origin={"timeline": "run_time", "clock": "virtual (fathom sim)"},
        reasons=[list(r) for r in engine.reasons], failure=failure,
        reach=reach_summary(engine.reach_log, engine.located_at, heard["unreachable"]),
    )


def _display(codec: str, encoder, arm_truth, shown) -> dict:
    """Mixed mode's downlink for the display: the coded tool pose's packets (if coded), and the
    pose the operator's side showed while mixed against the arm's true one at the time shown
    (error), and how old what it showed was (age: its clock minus the time shown)."""
    out = {"codec": codec}
    if encoder is not None:
        out.update(samples=encoder.stats.samples, packets=encoder.stats.packets, payload_bytes=encoder.stats.bytes,
                   packet_ratio=encoder.stats.packets / max(1, encoder.stats.samples))
    if shown:
        out["display"] = display_error(arm_truth, [[now, ts, *pose] for now, ts, pose in shown])
    return out


def _coding(codec, operator, engine, recon_err, stats) -> dict:
    """The operator stream's coding: packets sent, samples coded, what the receiver missed,
    and the reconstruction error while mixed (against the sender's true stream)."""
    out = {"codec": codec, "samples": len(operator.pose_log)}
    enc = operator.encoder
    if enc is not None:
        out.update(packets=enc.stats.packets, keyframes=int(enc.stats.keyframes), hedges=int(enc.stats.hedges), repeats=int(enc.stats.repeats), payload_bytes=enc.stats.bytes,
                   packet_ratio=enc.stats.packets / max(1, enc.stats.samples))
        dec = engine.stream_stats
        if dec is not None:
            out.update(received=dec.packets, missed=dec.missed, recovered=dec.recovered, rejected=dec.rejected,
                       waited_s=dec.waited_s, skipped_s=dec.skipped_s)
    else:
        out.update(packets=len(operator.pose_log), packet_ratio=1.0)
    out["reconstruction"] = reconstruction_error(recon_err)
    return out


def _core_target(msg) -> Target:
    """The engine's ArmTarget as the arm core's Target, in process (already validated)."""
    return Target(np.array(msg.pose), np.array(msg.twist), np.array(msg.stiffness).reshape(6, 6),
                  np.array(msg.damping).reshape(6, 6), msg.mode)


def direction_changes(path, min_step: float = 0.01) -> float:
    """Mean change of direction (rad) between successive ``min_step`` chords of a path of
    positions: a smoothness measure in the spirit of the paper's Fig. 11 (which does not say
    how it sampled); chords of a fixed length keep pauses and sub-centimetre tremor out of it."""
    pts = [tuple(np.asarray(p, dtype=float).tolist()) for p in path]
    if len(pts) < 3:
        return 0.0
    kept = [pts[0]]
    for p in pts[1:]:
        if math.dist(p, kept[-1]) >= min_step:
            kept.append(p)
    d = np.diff(np.array(kept), axis=0)
    if len(d) < 2:
        return 0.0
    d /= np.linalg.norm(d, axis=1, keepdims=True)
    return float(np.mean(np.arccos(np.clip(np.sum(d[1:] * d[:-1], axis=1), -1.0, 1.0))))
