"""The operator core: what the operator stand-in sends, step by step (pure, clock-injected).

Mixed mode: the scripted performance in the operator's own scene, with h_t computed by the
synchronized model (Eqs. 11-12), at ``rate_hz``. Direct mode: the move-and-wait person of the
baseline, commanding the robot's pose unmapped from the (delayed) feedback.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from fathom.linkcode import ArmDisplay, CodecConfig, StreamEncoder
from fathom.scenario import OperatorPlan
from fathom.scene import BASE_POSE
from fathom.tphsmm import TPHSMM, Frame
from fathom.wire.messages import ArmState, EnginePrediction, EngineStatus, OperatorCommand, OperatorFrames, OperatorState

from .direct import MoveAndWait
from .script import HOME_TOOL_POSE, TaskScript

FRAMES_PERIOD_S = 2.0  # operator frames are re-sent so a late (or restarted) engine still gets them,
FRAMES_HELD_PERIOD_S = 10.0  # and this seldom while the engine's fresh status shows it maps them


def frames_due(now: float, frames_at: float, status: EngineStatus | None, status_at: float | None) -> bool:
    """Whether the operator's frames go again at ``now`` (last sent at ``frames_at``). An engine
    in mixed mode maps the operator's motion with them, so it holds them: while its status says
    so (and is under 2.5 s old: it comes about once a second) they go only every
    FRAMES_HELD_PERIOD_S (at every 2 s they would be a fifth of the coded uplink); an engine
    that restarts or waits shows another mode and gets them every FRAMES_PERIOD_S."""
    held = status is not None and status.mode == "mixed" and status_at is not None and now - status_at < 2.5
    return now - frames_at >= (FRAMES_HELD_PERIOD_S if held else FRAMES_PERIOD_S)


def frames_message(seq: int, now: float, frame_poses: dict) -> OperatorFrames:
    names = list(frame_poses)
    return OperatorFrames(seq=seq, stamp=now, names=names, poses=[tuple(frame_poses[n]) for n in names])
def state_encoder(codec: CodecConfig | None, model: TPHSMM, mapper) -> StreamEncoder | None:
    """The coded operator stream's encoder (None: raw states): the receiver's predictor beside
    the truth; h_t of a predicted pose from the model on this side's frames, as the engine
    computes it on the frames it got. The scripted operator and the console both code with it."""
    if codec is None:
        return None
    return StreamEncoder(codec, bytes.fromhex(model.short_id), weights=mapper.importance)


def coded_state(encoder: StreamEncoder | None, state: OperatorState) -> bytes | None:
    """What goes on the state key for ``state`` with a codec: a packet, or None (the receiver
    predicts it well enough)."""
    if encoder is None:
        return None
    return encoder.offer(state.stamp, state.seq, state.pose, state.h, direct=state.direct)


HAND_OVER_AFTER_S = 2.0  # finished locally, robot not done for this long: ask for autonomy


@dataclass
class OperatorOutputs:
    state: OperatorState | None = None
    frames: OperatorFrames | None = None
    command: OperatorCommand | None = None
    packet: bytes | None = None  # with a codec: what goes on the state key instead of ``state``
    events: list[str] = field(default_factory=list)


class OperatorCore:
    def __init__(self, plan: OperatorPlan, model: TPHSMM, operator_valve, *, robot_valve=None,
                 start_time: float = 0.0, base_pose=BASE_POSE, keep_pose_log: bool = False,
                 codec: CodecConfig | None = None):
        self.plan = plan
        self.model = model
        self.valve = np.asarray(operator_valve, dtype=float)
        self.base = np.asarray(base_pose, dtype=float)
        names = model.metadata["frame_names"]
        self.frame_poses = dict(zip(names, [self.base, self.valve]))
        self.mapper = model.mapper([Frame.from_pose(self.frame_poses[n]) for n in names])
        self.t_start = start_time + plan.start_delay_s
        self.script = TaskScript(self.valve, seed=plan.seed, speed=plan.speed, hesitations=plan.hesitations, tremor_m=plan.tremor_m)
        self.direct = None
        if plan.mode == "direct":
            if robot_valve is None:
                raise ValueError("direct teleoperation needs the robot's valve pose (what the video shows)")
            self.direct = MoveAndWait(robot_valve, HOME_TOOL_POSE, seed=plan.seed, reaction_s=plan.reaction_s)
        self._period = 1.0 / plan.rate_hz
        self._next = self.t_start
        self._seq = 0
        self._frames_at = -1e9
        self._cmd_seq = 0
        self._asked = False
        self._confirmed = False
        self._was_autonomous = False
        self.engine_status: EngineStatus | None = None
        self._status_at = -1e9
        self.prediction: EnginePrediction | None = None
        self.arm_display = ArmDisplay()  # the arm as the downlink shows it (full states, coded tool pose)
        # (t, pose, h) of every tick, for the simulator's metrics only: a service runs for
        # hours, so it keeps none (keep_pose_log=False)
        self.keep_pose_log = keep_pose_log
        self.pose_log: list[tuple[float, np.ndarray, np.ndarray]] = []
        self._ahead: dict[float, tuple[np.ndarray, np.ndarray]] = {}  # tick time -> (pose, h)
        self.encoder = state_encoder(codec, model, self.mapper)

    def start_at(self, start_time: float) -> None:
        """Start the performance's clock at ``start_time`` (a shell that built the core
        before it was ready to run)."""
        self.t_start = start_time + self.plan.start_delay_s
        self._next = self.t_start

    def prefetch(self, ticks) -> None:
        """Evaluate the scripted performance and its h_t (Eqs. 11-12) for these future tick
        times in one batch; step() at exactly such a time uses them. For callers that know
        their clock ahead (the in-process simulator); the result is the same either way."""
        if self.direct is not None:
            return  # the move-and-wait person reacts to what it sees: nothing to compute ahead
        ticks = np.asarray(ticks, dtype=float).reshape(-1)
        if not len(ticks):
            return
        poses = self.script.poses(ticks - self.t_start)
        hs = self.mapper.importance(poses)
        self._ahead = {float(t): (x, h) for t, x, h in zip(ticks.tolist(), poses, hs)}

    def scripted_stream(self, tail_s: float = 1.0):
        """The scripted performance as the 50 Hz true stream the operator would send: (tick
        times, poses, h_t), from its start to ``tail_s`` past its end (the codec's benches)."""
        ts = self.t_start + np.arange(0.0, self.nominal_duration_s + tail_s, 1.0 / self.plan.rate_hz)
        poses = self.script.poses(ts - self.t_start)
        return ts, poses, self.mapper.importance(poses)

    @property
    def nominal_duration_s(self) -> float:
        """How long the scripted performance takes (for cuts at a fraction of the task)."""
        return self.script.duration_s

    def finished(self, now: float) -> bool:
        if self.direct is not None:
            return self.direct.phase == "done"
        return now >= self.t_start + self.script.duration_s

    # inputs (arriving over the downlink)
    def on_engine_status(self, now: float, msg: EngineStatus) -> None:
        self.engine_status = msg
        self._status_at = now

    def on_prediction(self, now: float, msg: EnginePrediction) -> None:
        self.prediction = msg

    def on_arm_state(self, now: float, msg: ArmState) -> None:
        self.arm_display.on_state(now, msg)
        if self.direct is not None:
            self.direct.on_feedback(now, msg.tool_pose, msg.tool_twist, msg.grasped, msg.valve_angle)

    def on_arm_packet(self, now: float, payload) -> bool:
        """A coded packet of the arm's tool pose (mixed mode's display stream)."""
        return self.arm_display.on_packet(now, payload)

    def _command(self, now: float, what: str, out: OperatorOutputs) -> None:
        self._cmd_seq += 1
        out.command = OperatorCommand(seq=self._cmd_seq, stamp=now, command=what)
        out.events.append(f"command: {what}")

    def step(self, now: float) -> OperatorOutputs:
        out = OperatorOutputs()
        if frames_due(now, self._frames_at, self.engine_status, self._status_at):
            self._frames_at = now
            out.frames = frames_message(self._seq + 1, now, self.frame_poses)
        p = self.plan
        if p.request_autonomous_at_s is not None and not self._asked and now >= self.t_start + p.request_autonomous_at_s:
            self._asked = True
            self._command(now, "request_autonomous", out)
        status = self.engine_status
        if status is not None and status.mode == "autonomous":
            self._was_autonomous = True
        if p.confirm_after_restore and self._was_autonomous and status is not None and status.link_up and not self._confirmed:
            self._confirmed = True
            self._command(now, "confirm", out)
        if (self.direct is None and not self._asked and self.finished(now) and status is not None
                and status.link_up and status.phase < 1.0 and status.mode != "autonomous"
                and now - self._status_at < 1.0 and now > self.t_start + self.script.duration_s + HAND_OVER_AFTER_S):
            # done locally but the robot is not (a cut hid part of the motion): hand it the rest
            self._asked = True
            self._command(now, "request_autonomous", out)
        if now < self._next or now < self.t_start:
            return out
        self._next = max(self._next + self._period, now)
        self._seq += 1
        if self.direct is not None:
            pose = self.direct.step(now)
            h = np.zeros(0)
        elif now in self._ahead:
            pose, h = self._ahead.pop(now)
        else:
            pose = self.script.pose(now - self.t_start)
            h = self.mapper.importance(pose)  # Eqs. 11-12 on the operator's side
        if self.keep_pose_log:
            self.pose_log.append((now, pose, h))
        out.state = OperatorState(seq=self._seq, stamp=now, model_id=self.model.short_id, pose=pose.tolist(),
                                  h=np.asarray(h, dtype=float).tolist(), direct=self.direct is not None)
        out.packet = coded_state(self.encoder, out.state)
        return out
