"""The operator station's core: what a person at the console sends (pure, clock-injected).

The page gives tool poses and button presses; the core turns them into exactly what the
scripted operator (services/operator) sends: an ``OperatorState`` at the scenario's rate
(50 Hz) with h_t from the synchronized model (Eqs. 11-12, the same ``mapper.importance`` call
on the same operator frames), coded with the scenario's codec by the operator's own encoder
(``out.packet``), the operator frames every 2 s, and ``OperatorCommand``s. The
engine cannot tell the two apart. The person's input is bounded: a pose outside the workspace
is clamped onto it, a non-finite one refused (the last valid pose stays), and when the page has
been silent for ``page_timeout_s`` the state stream stops, so the engine sees a stale stream
and does what it does on one today.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from fathom.linkcode import CodecConfig
from fathom.scene import BASE_POSE, HOME_TOOL_POSE
from fathom.services.operator.api import OperatorOutputs, coded_state, frames_due, frames_message, state_encoder
from fathom.tphsmm import TPHSMM, Frame
from fathom.wire.messages import EngineStatus, OperatorCommand, OperatorState

from .workspace import PoseRefused, Workspace, validate_pose

#: what the page's buttons ask, and the engine command each one sends (None: a local switch)
BUTTONS = {"mixed": None, "direct": None, "autonomous": "request_autonomous", "confirm": "confirm", "abort": "abort"}


@dataclass
class InputVerdict:
    accepted: bool
    clamped: bool = False
    reason: str = ""
    pose: np.ndarray | None = None  # the pose now held (after clamping)


class ConsoleCore:
    def __init__(self, model: TPHSMM, operator_valve, *, rate_hz: float = 50.0, page_timeout_s: float = 0.5,
                 workspace: Workspace | None = None, base_pose=BASE_POSE, start_pose=HOME_TOOL_POSE,
                 codec: CodecConfig | None = None):
        if rate_hz <= 0:
            raise ValueError("rate_hz must be positive")
        self.model = model
        self.valve = np.asarray(operator_valve, dtype=float)
        names = model.metadata["frame_names"]
        self.frame_poses = dict(zip(names, [np.asarray(base_pose, dtype=float), self.valve]))
        self.mapper = model.mapper([Frame.from_pose(self.frame_poses[n]) for n in names])
        self.workspace = workspace or Workspace()
        self.page_timeout_s = float(page_timeout_s)
        self.pose = np.asarray(start_pose, dtype=float).copy()
        self.direct = False
        self.h = np.asarray(self.mapper.importance(self.pose), dtype=float)
        # the scenario's coded stream, exactly as the scripted operator's (its encoder and packets)
        self.encoder = state_encoder(codec, model, self.mapper)
        self._period = 1.0 / rate_hz
        self._next = -1e9
        self._seq = 0
        self._cmd_seq = 0
        self._frames_at = -1e9
        self._page_at: float | None = None
        self._pending_cmd: list[str] = []
        self.input_stamp: float | None = None  # the page's time of the input the held pose came from
        self.published_input_stamp: float | None = None  # that of the last published state
        self.engine_status: EngineStatus | None = None
        self._status_at: float | None = None
        self.refused = 0
        self.clamped = 0
        self.last_refusal = ""
        self.streaming = False

    # ------------------------------------------------------------------ inputs from the page
    def on_page(self, now: float) -> None:
        """Any message from the page: it is there."""
        self._page_at = now

    def page_present(self, now: float) -> bool:
        return self._page_at is not None and now - self._page_at <= self.page_timeout_s

    def on_page_gone(self) -> None:
        self._page_at = None

    def on_pose(self, now: float, value, input_stamp: float | None = None) -> InputVerdict:
        self.on_page(now)
        try:
            pose = validate_pose(value)
        except PoseRefused as exc:
            self.refused += 1
            self.last_refusal = str(exc)
            return InputVerdict(False, reason=str(exc), pose=self.pose.copy())
        p = self.workspace.clamp(pose[:3])
        clamped = bool(np.linalg.norm(p - pose[:3]) > 1e-9)
        pose[:3] = p
        if float(np.dot(pose[3:], self.pose[3:])) < 0.0:
            pose[3:] = -pose[3:]  # q and -q are one rotation: stay in the held pose's hemisphere
        self.pose = pose
        self.input_stamp = input_stamp
        reason = ""
        if clamped:
            self.clamped += 1
            reason = f"outside the workspace: clamped to [{p[0]:.3f}, {p[1]:.3f}, {p[2]:.3f}]"
        return InputVerdict(True, clamped, reason, pose.copy())

    def on_button(self, now: float, what: str) -> str:
        """A control from the page; returns what it did (ValueError for an unknown one)."""
        if what not in BUTTONS:
            raise ValueError(f"unknown control {what!r}; expected one of {', '.join(BUTTONS)}")
        self.on_page(now)
        if what == "mixed":
            self.direct = False
            if self.engine_status is not None and self.engine_status.mode in ("autonomous", "hold"):
                self._pending_cmd.append("confirm")  # take back from autonomy, or clear an abort
            return "mixed teleoperation"
        if what == "direct":
            self.direct = True
            return "direct teleoperation"
        self._pending_cmd.append(BUTTONS[what])
        return f"command: {BUTTONS[what]}"

    # ------------------------------------------------------------------ inputs from the downlink
    def on_engine_status(self, now: float, msg: EngineStatus) -> None:
        self.engine_status = msg
        self._status_at = now

    # ------------------------------------------------------------------ the step
    def step(self, now: float) -> OperatorOutputs:
        out = OperatorOutputs()
        if frames_due(now, self._frames_at, self.engine_status, self._status_at):
            self._frames_at = now
            out.frames = frames_message(self._seq + 1, now, self.frame_poses)
        if self._pending_cmd:
            self._cmd_seq += 1
            what = self._pending_cmd.pop(0)
            out.command = OperatorCommand(seq=self._cmd_seq, stamp=now, command=what)
            out.events.append(f"command: {what}")
        present = self.page_present(now)
        if present != self.streaming:
            self.streaming = present
            out.events.append("page connected: streaming the operator state" if present
                              else f"page silent for {self.page_timeout_s:g} s: operator state stream stopped")
        if not present or now < self._next:
            return out
        # the scripted operator's schedule (OperatorCore.step): the phase kept, a late tick not made up
        self._next = now + self._period if self._seq == 0 else max(self._next + self._period, now)
        self._seq += 1
        if self.direct:
            h = np.zeros(0)  # direct mode: the robot's pose, unmapped (as the scripted baseline)
        else:
            h = np.asarray(self.mapper.importance(self.pose), dtype=float)  # Eqs. 11-12 onshore
        self.h = h
        self.published_input_stamp = self.input_stamp
        out.state = OperatorState(seq=self._seq, stamp=now, model_id=self.model.short_id, pose=self.pose.tolist(),
                                  h=h.tolist(), direct=self.direct)
        out.packet = coded_state(self.encoder, out.state)
        return out


def explain_mode(status: EngineStatus | None, last_command: str | None, status_age_s: float | None) -> str:
    """Why the engine is in its mode, as far as the onshore side can tell from the status it
    sends down (mode, link, phase) and what this console last asked."""
    if status is None:
        return "no engine status yet (the downlink is slow or the engine is not up)"
    stale = status_age_s is not None and status_age_s > 3.0
    suffix = f" (status {status_age_s:.0f} s old: the link may be down)" if stale else ""
    m = status.mode
    if m == "autonomous":
        why = "link lost: the engine finishes the task from the model" if not status.link_up else (
            "handed over by the operator" if last_command == "request_autonomous" else "autonomous, link up: press mixed to take back")
    elif m == "hold":
        if status.phase >= 1.0:
            why = "task done"
        elif last_command == "abort":
            why = "aborted by the operator"
        elif not status.model_id:
            why = "the engine has no model yet"
        else:
            why = "waiting for the operator's stream or the frames"
    elif m == "mixed":
        why = "operator in control: your motion is mapped onto the robot's scene"
    elif m == "direct":
        why = "direct teleoperation: your pose drives the robot unmapped"
    else:
        why = m
    return why + suffix
